# quatviz::core: the algebra of the notes. C++ standard library only.
quatviz_add_library(core
  SOURCES
    error.cpp
    pyramid.cpp
    spline.cpp
    exp_log.cpp
    rotation.cpp)
