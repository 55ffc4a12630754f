# quatviz::core: the algebra of the notes. C++ standard library only.
quatviz_add_library(core
  SOURCES
    error.cpp
    min_accel.cpp
    quat_curve.cpp
    pyramid.cpp
    spline.cpp
    exp_log.cpp
    rotation.cpp
    space_curve.cpp
    frames.cpp
    quat_surface.cpp)
