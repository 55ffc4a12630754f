# quatviz::core: the algebra of the notes. C++ standard library only.
quatviz_add_library(core
  SOURCES
    batch.cpp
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

# The batched kernels' loops vectorize only when sqrt need not set errno (its inputs are never
# negative there) and floating-point operations may be speculated past a select (no code here
# reads the floating-point exception flags).
set_source_files_properties(batch.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
