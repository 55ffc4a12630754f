# quatviz::core: the algebra of the notes. C++ standard library only.
quatviz_add_library(core
  SOURCES
    batch.cpp
    error.cpp
    min_accel.cpp
    quat_curve.cpp
    compiled_curve.cpp
    compiled_curve_build.cpp
    curve_analysis.cpp
    quat_curve_stream.cpp
    pyramid.cpp
    spline.cpp
    exp_log.cpp
    rotation.cpp
    rotation_sets.cpp
    rotation_spline.cpp
    space_curve.cpp
    frames.cpp
    quat_surface.cpp
    dual_quat.cpp
    rigid_motion.cpp)

# The batched kernels' plain loops (rotate, multiply) vectorize only when sqrt need not set
# errno and floating-point operations may be speculated past a select (no code here reads the
# floating-point exception flags). GCC 12's AVX-512 intrinsic headers start some intrinsics from
# a deliberately undefined register (_mm512_undefined_ps), which -Wuninitialized and
# -Wmaybe-uninitialized report once inlined at -O2 (under the sanitizers): false positives in the
# compiler's own header, reported at its lines, so a diagnostic pragma here cannot reach them.
# With debug information at -O2 (the sanitizer builds), GCC's variable tracking exceeds its size
# limit on the kernels' largest functions and starts them over without it, so none is asked for;
# line information stays.
# The kernels are by far the costliest file to instrument, so they take their own sanitizer list,
# QUATVIZ_KERNEL_SANITIZERS: the asan preset keeps AddressSanitizer on them (their tails' loads
# and stores), the fuzz preset none (its targets never reach the kernels).
set(kernel_options -fno-math-errno -fno-trapping-math
  $<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized> $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>
  $<$<CXX_COMPILER_ID:GNU>:-fno-var-tracking-assignments>)
if(QUATVIZ_SANITIZERS AND NOT QUATVIZ_KERNEL_SANITIZERS STREQUAL QUATVIZ_SANITIZERS)
  list(APPEND kernel_options -fno-sanitize=all)
  if(QUATVIZ_KERNEL_SANITIZERS)
    list(APPEND kernel_options -fsanitize=${QUATVIZ_KERNEL_SANITIZERS})
  endif()
endif()
# Instrumented, the kernels compile unoptimized (the option comes after the build type's): with
# AddressSanitizer GCC takes about four times as long over them at -O1 as at -O0, and the
# sanitized tests take about a tenth longer.
if(QUATVIZ_SANITIZERS AND QUATVIZ_KERNEL_SANITIZERS)
  list(APPEND kernel_options -O0)
endif()
set_source_files_properties(batch.cpp PROPERTIES COMPILE_OPTIONS "${kernel_options}")
