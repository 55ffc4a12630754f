# quatviz::demos: every demo of the notes as data (typed parameters and a scene builder). It
# builds scenes only: no GL, no GUI.
quatviz_add_library(demos
  SOURCES
    common.cpp
    frame_demos.cpp
    motion_demos.cpp
    params.cpp
    projection_demos.cpp
    registry.cpp
    session.cpp
    spline_demos.cpp
  DEPENDS quatviz::scene)
