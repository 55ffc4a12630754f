# Runs as `cmake -P`: installs the build tree into a scratch prefix, builds examples/ as a
# separate project that finds the package, runs every example, and checks its output.

file(REMOVE_RECURSE ${SCRATCH_DIR})
set(prefix ${SCRATCH_DIR}/prefix)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install ${QUATVIZ_BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/lib/cmake/quatviz/quatvizConfig.cmake)
  message(FATAL_ERROR "the install has no lib/cmake/quatviz/quatvizConfig.cmake")
endif()
run_step("configure examples" ${CMAKE_COMMAND} -S ${QUATVIZ_EXAMPLES_DIR} -B ${SCRATCH_DIR}/build
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release)
run_step("build examples" ${CMAKE_COMMAND} --build ${SCRATCH_DIR}/build)
run_step("run rotate_frame" ${SCRATCH_DIR}/build/rotate_frame)
# The example rotates x̂ a quarter turn about ẑ and prints the image; it must be ŷ.
if(NOT step_output MATCHES "x -> \\(0\\.000000, 1\\.000000, 0\\.000000\\)")
  message(FATAL_ERROR "rotate_frame printed an unexpected result:\n${step_output}")
endif()
run_step("run keyframe_track" ${SCRATCH_DIR}/build/keyframe_track)
# The track passes its keys: 90 degrees about z at t = 1 and 180 at t = 2.5.
# Its float copy, exported at 24 frames a second, passes them too (frame 24 and the last, 60).
if(NOT step_output MATCHES "t = 1\\.0  angle about z =  90\\.000 deg" OR
   NOT step_output MATCHES "t = 2\\.5  angle about z = 180\\.000 deg" OR
   NOT step_output MATCHES "exported 61 frames at 24 fps: frame 24 \\(t = 1 s\\) 90\\.00 deg, last frame 180\\.00 deg")
  message(FATAL_ERROR "keyframe_track printed an unexpected result:\n${step_output}")
endif()
message(STATUS "examples built and ran against the installed package:\n${step_output}")
