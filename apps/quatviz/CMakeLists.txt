# The quatviz executable: its subcommands live in internal libraries that the executable and
# the fuzzers (fuzz/) share; main.cpp only dispatches. The data tools (interp, frames, convert,
# project, apply, random, mean, align, mesh, continuity, tour) need only core and scene; the demos' commands (render,
# gallery, demos, view) need the renderer and are built with QUATVIZ_BUILD_GL. A build without it
# (the sanitizer preset) has the data tools alone, and the other commands say so.
# The command line is CLI11 (Debian: libcli11-dev): each option declared once (cli.hpp).
find_package(CLI11 CONFIG REQUIRED)
add_library(quatviz_data_tools STATIC
  cli.cpp
  continuity.cpp
  convert.cpp
  csv.cpp
  data_tool_commands.cpp
  export_gltf.cpp
  frames.cpp
  interp.cpp
  mesh.cpp
  number_format.cpp
  pose_interp.cpp
  rotation_tools.cpp
  tour.cpp)
target_include_directories(quatviz_data_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatviz_data_tools PUBLIC quatviz::core quatviz::scene CLI11::CLI11 PRIVATE quatviz_build_flags)

if(QUATVIZ_BUILD_APPS)
  add_executable(quatviz main.cpp command_table.cpp)
  if(QUATVIZ_BUILD_GL)
    add_library(quatviz_app STATIC
      keyframes.cpp
      render.cpp
      view.cpp)
    target_include_directories(quatviz_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(quatviz_app PUBLIC quatviz_data_tools quatviz::demos quatviz::gl quatviz::platform
      PRIVATE glfw quatviz_build_flags)
    target_link_libraries(quatviz PRIVATE quatviz_app)
    target_compile_definitions(quatviz PRIVATE QUATVIZ_HAS_RENDERER=1)
  else()
    target_link_libraries(quatviz PRIVATE quatviz_data_tools)
  endif()
  target_link_libraries(quatviz PRIVATE quatviz_build_flags)
  install(TARGETS quatviz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(QUATVIZ_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
