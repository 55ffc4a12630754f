# quatviz::scene: geometry for people to look at, built on quatviz::core. No GL.
quatviz_add_library(scene
  SOURCES
    mesh.cpp
    mesh_io.cpp
    sweep.cpp
  DEPENDS quatviz::core)
