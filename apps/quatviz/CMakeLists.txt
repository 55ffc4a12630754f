add_executable(quatviz
  continuity.cpp
  convert.cpp
  frames.cpp
  csv.cpp
  interp.cpp
  main.cpp
  mesh.cpp
  tour.cpp)
target_link_libraries(quatviz PRIVATE quatviz::core quatviz::scene quatviz_build_flags)
install(TARGETS quatviz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
