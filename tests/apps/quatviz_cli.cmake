# Runs as `cmake -P` with QUATVIZ (the executable) and SCRATCH_DIR: end-to-end checks of the
# subcommands on real files — outputs that exist and say what they should, errors that exit
# non-zero with a message naming the problem and leave no file behind.

file(REMOVE_RECURSE ${SCRATCH_DIR})
file(MAKE_DIRECTORY ${SCRATCH_DIR})

function(expect_success)
  execute_process(COMMAND ${QUATVIZ} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "quatviz ${ARGN} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
endfunction()

function(expect_failure pattern)
  execute_process(COMMAND ${QUATVIZ} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "quatviz ${ARGN} should have failed:\n${out}\n${err}")
  endif()
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "quatviz ${ARGN}: expected an error matching '${pattern}', got:\n${err}")
  endif()
endfunction()

# tour and continuity print what they promise.
expect_success(tour)
if(NOT last_out MATCHES "q +\\(\\+0\\.500000, \\+0\\.500000, \\+0\\.500000, \\+0\\.500000\\)")
  message(FATAL_ERROR "tour printed an unexpected quaternion:\n${last_out}")
endif()
expect_success(continuity --keys 8 --step 0.5 --seed 3)
if(NOT last_out MATCHES "catmull-rom +expmap")
  message(FATAL_ERROR "continuity printed no expmap Catmull-Rom row:\n${last_out}")
endif()

# mesh writes files that start as their format says, and reports the quaternion closure.
expect_success(mesh --curve trefoil --frame frenet --shape frames --samples 200 --out ${SCRATCH_DIR}/knot.ply)
file(READ ${SCRATCH_DIR}/knot.ply head LIMIT 64)
if(NOT head MATCHES "^ply\nformat binary_little_endian 1.0")
  message(FATAL_ERROR "knot.ply does not start as a binary PLY:\n${head}")
endif()
if(NOT last_err MATCHES "quaternion curve ends at -q0")
  message(FATAL_ERROR "the trefoil's Frenet frames should close only twice around:\n${last_err}")
endif()
expect_success(mesh --shape joint --samples 9 --out ${SCRATCH_DIR}/joint.obj)
file(STRINGS ${SCRATCH_DIR}/joint.obj faces REGEX "^f ")
list(LENGTH faces face_count)
if(NOT face_count EQUAL 128)  # 8 × 8 quads, two triangles each
  message(FATAL_ERROR "joint.obj has ${face_count} faces, expected 128")
endif()

expect_failure("unknown mesh format '.stl'" mesh --shape joint --out ${SCRATCH_DIR}/joint.stl)
expect_failure("common factor" mesh --curve torus-knot --p 2 --q 4 --out ${SCRATCH_DIR}/link.obj)
expect_failure("unknown argument '--bogus'" mesh --bogus)
expect_failure("--samples: 1 is outside" mesh --samples 1 --out ${SCRATCH_DIR}/one.obj)
expect_failure("unknown command 'spin'" spin)
foreach(f joint.stl link.obj one.obj)
  if(EXISTS ${SCRATCH_DIR}/${f})
    message(FATAL_ERROR "a failed command left ${f} behind")
  endif()
endforeach()
message(STATUS "quatviz subcommands behaved")
