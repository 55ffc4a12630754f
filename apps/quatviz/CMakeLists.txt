# The quatviz executable: its subcommands live in internal libraries that the executable and
# the fuzzers (fuzz/) share; main.cpp only dispatches. The data tools (interp, frames, convert,
# project, continuity, tour) need only core and scene, so the fuzzers build no GL.
add_library(quatviz_data_tools STATIC
  continuity.cpp
  convert.cpp
  csv.cpp
  frames.cpp
  interp.cpp
  tour.cpp)
target_include_directories(quatviz_data_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatviz_data_tools PUBLIC quatviz::core quatviz::scene PRIVATE quatviz_build_flags)

if(QUATVIZ_BUILD_APPS)
  add_library(quatviz_app STATIC
    mesh.cpp
    keyframes.cpp
    render.cpp
    view.cpp
    viewer_session.cpp)
  target_include_directories(quatviz_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(quatviz_app PUBLIC quatviz_data_tools quatviz::demos quatviz::gl quatviz::platform
    PRIVATE glfw quatviz_build_flags)

  add_executable(quatviz main.cpp)
  target_link_libraries(quatviz PRIVATE quatviz_app quatviz_build_flags)
  install(TARGETS quatviz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(QUATVIZ_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
