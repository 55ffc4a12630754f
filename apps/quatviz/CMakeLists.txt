# The quatviz executable: its subcommands live in an internal library that the executable and
# the fuzzers (fuzz/) share; main.cpp only dispatches.
add_library(quatviz_app STATIC
  continuity.cpp
  convert.cpp
  csv.cpp
  frames.cpp
  interp.cpp
  mesh.cpp
  keyframes.cpp
  render.cpp
  tour.cpp
  view.cpp
  viewer_session.cpp)
target_include_directories(quatviz_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatviz_app PUBLIC quatviz::core quatviz::scene quatviz::demos quatviz::gl quatviz::platform
  PRIVATE glfw quatviz_build_flags)

add_executable(quatviz main.cpp)
target_link_libraries(quatviz PRIVATE quatviz_app quatviz_build_flags)
install(TARGETS quatviz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(QUATVIZ_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
