# The Python extension: quatviz/_quatviz (pybind11 from Debian's pybind11-dev, for Debian's
# /usr/bin/python3 and its numpy), built with quatviz/__init__.py into
# ${CMAKE_BINARY_DIR}/python/quatviz so that PYTHONPATH=build/<preset>/python imports it; installed
# into lib/python3/dist-packages under the prefix, where Debian's python3 looks.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the extension is built for (Debian's)")
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(quatviz_python MODULE
  src/module.cpp src/conversions.cpp src/kernels.cpp src/curves.cpp src/pictures.cpp)
set_target_properties(quatviz_python PROPERTIES
  OUTPUT_NAME _quatviz
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/quatviz)
target_link_libraries(quatviz_python PRIVATE quatviz::core quatviz_build_flags)
# pybind11's headers take about five seconds a file to parse: parsed once for the module's files.
target_precompile_headers(quatviz_python PRIVATE <pybind11/pybind11.h> <pybind11/numpy.h> <pybind11/stl.h>)
if(TARGET quatviz::demos)
  target_link_libraries(quatviz_python PRIVATE quatviz::demos quatviz::gl quatviz::platform)
  target_compile_definitions(quatviz_python PRIVATE QUATVIZ_PYTHON_RENDER=1)
endif()

# The pure-Python half beside the extension, copied at build time.
set(python_sources quatviz/__init__.py quatviz/_quatviz.pyi quatviz/py.typed)
foreach(f IN LISTS python_sources)
  add_custom_command(TARGET quatviz_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CMAKE_BINARY_DIR}/python/${f})
endforeach()

install(TARGETS quatviz_python LIBRARY DESTINATION lib/python3/dist-packages/quatviz)
install(FILES ${python_sources} DESTINATION lib/python3/dist-packages/quatviz)
