# quatviz::core: the algebra of the notes. C++ standard library only.
quatviz_add_library(core
  SOURCES
    batch.cpp
    error.cpp
    min_accel.cpp
    quat_curve.cpp
    quat_curve_stream.cpp
    pyramid.cpp
    spline.cpp
    exp_log.cpp
    rotation.cpp
    space_curve.cpp
    frames.cpp
    quat_surface.cpp)

# The batched kernels' plain loops (rotate, multiply) vectorize only when sqrt need not set
# errno and floating-point operations may be speculated past a select (no code here reads the
# floating-point exception flags). GCC 12's AVX-512 intrinsic headers start some intrinsics from
# a deliberately undefined register (_mm512_undefined_ps), which -Wuninitialized and
# -Wmaybe-uninitialized report once inlined at -O2 (under the sanitizers): false positives in the
# compiler's own header, reported at its lines, so a diagnostic pragma here cannot reach them.
# With debug information at -O2 (the sanitizer builds), GCC's variable tracking exceeds its size
# limit on the kernels' largest functions and starts them over without it: asking for none
# from the start compiles batch.cpp, the longest step of a sanitizer build, in 4 min 22 s
# instead of 5 min 50 s (asan preset, alone); line information stays.
set_source_files_properties(batch.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math;$<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized;-Wno-maybe-uninitialized;-fno-var-tracking-assignments>")
