find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per module, its files mirroring the module's headers.
file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  # Eigen is the peer the core is cross-checked against; scripts/setup installs it.
  message(WARNING "Eigen 3.4 not found (Debian: libeigen3-dev): the Eigen peer test is skipped")
  list(FILTER core_test_sources EXCLUDE REGEX "eigen_peer_test\\.cpp$")
endif()
add_executable(quatviz_core_tests ${core_test_sources})
target_link_libraries(quatviz_core_tests PRIVATE quatviz::core GTest::gtest_main quatviz_test_flags)
if(Eigen3_FOUND)
  target_link_libraries(quatviz_core_tests PRIVATE Eigen3::Eigen)
endif()
gtest_discover_tests(quatviz_core_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS core)

file(GLOB scene_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*_test.cpp)
add_executable(quatviz_scene_tests ${scene_test_sources})
target_link_libraries(quatviz_scene_tests PRIVATE quatviz::scene GTest::gtest_main quatviz_test_flags)
gtest_discover_tests(quatviz_scene_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS scene)

# Each public header compiles on its own (rtm's check): one translation unit per header, built
# by a test so that a failure is reported as one.
file(GLOB_RECURSE public_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/include/quatviz/*.hpp)
set(header_check_sources)
foreach(header IN LISTS public_headers)
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n#include <${header}>\n")
  list(APPEND header_check_sources ${source})
endforeach()
add_library(quatviz_header_check OBJECT EXCLUDE_FROM_ALL ${header_check_sources})
target_link_libraries(quatviz_header_check PRIVATE quatviz::core quatviz::scene quatviz_build_flags)
if(TARGET quatviz::demos)
  target_link_libraries(quatviz_header_check PRIVATE quatviz::gl quatviz::platform quatviz::demos)
endif()
# COST on the longest tests (about their seconds on a 2-core machine): a clean checkout has no
# timing history, and ctest -j starts tests in descending cost, so these no longer start last.
add_test(NAME headers_compile_alone
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target quatviz_header_check)
set_tests_properties(headers_compile_alone PROPERTIES LABELS build COST 35)

# The installed package works for a consumer: install into a scratch prefix, then configure,
# build and run examples/ against it with find_package(quatviz).
add_test(NAME examples_against_installed_package
  COMMAND ${CMAKE_COMMAND}
    -DQUATVIZ_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DQUATVIZ_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
    -DSCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_package
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/examples_against_install.cmake)
set_tests_properties(examples_against_installed_package PROPERTIES LABELS install COST 15)

# The quatviz executable end to end, on real files.
if(TARGET quatviz)
  add_test(NAME quatviz_cli
    COMMAND ${CMAKE_COMMAND} -DQUATVIZ=$<TARGET_FILE:quatviz> -DSCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli
      -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/quatviz_cli.cmake)
  set_tests_properties(quatviz_cli PROPERTIES LABELS apps)

  add_executable(quatviz_cli_tests apps/cli_test.cpp apps/data_chain_test.cpp apps/hardening_test.cpp apps/mesh_cli_test.cpp)
  target_link_libraries(quatviz_cli_tests PRIVATE quatviz::core GTest::gtest_main quatviz_test_flags)
  target_compile_definitions(quatviz_cli_tests PRIVATE QUATVIZ_EXE="$<TARGET_FILE:quatviz>"
    QUATVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(quatviz_cli_tests quatviz)
  gtest_discover_tests(quatviz_cli_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS apps)

  # The data tools' own pieces, as units.
  add_executable(quatviz_data_tool_unit_tests apps/number_format_test.cpp)
  target_link_libraries(quatviz_data_tool_unit_tests PRIVATE quatviz_data_tools GTest::gtest_main quatviz_test_flags)
  gtest_discover_tests(quatviz_data_tool_unit_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS apps)

  # The data tools against scipy's Rotation and Slerp, with Debian's python3 (not whichever one is
  # first on PATH); skipped, saying so, where python3-scipy is not installed.
  if(EXISTS /usr/bin/python3)
    add_test(NAME scipy_peer COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/peer/scipy_peer.py $<TARGET_FILE:quatviz>)
    set_tests_properties(scipy_peer PROPERTIES LABELS apps SKIP_RETURN_CODE 77)
  endif()
endif()

if(TARGET quatviz AND TARGET quatviz_app)
  # The rendering commands, headless: labelled gl with the renderer's own tests.
  add_executable(quatviz_render_cli_tests apps/render_cli_test.cpp)
  target_link_libraries(quatviz_render_cli_tests PRIVATE quatviz::gl quatviz::demos GTest::gtest_main quatviz_test_flags)
  target_compile_definitions(quatviz_render_cli_tests PRIVATE QUATVIZ_EXE="$<TARGET_FILE:quatviz>")
  add_dependencies(quatviz_render_cli_tests quatviz)
  gtest_discover_tests(quatviz_render_cli_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gl)

  # The viewer in real windows, on a virtual display (Debian's xvfb).
  add_executable(quatviz_view_tests apps/view_test.cpp)
  target_link_libraries(quatviz_view_tests PRIVATE quatviz::gl quatviz::demos GTest::gtest_main quatviz_test_flags)
  target_compile_definitions(quatviz_view_tests PRIVATE QUATVIZ_EXE="$<TARGET_FILE:quatviz>")
  add_dependencies(quatviz_view_tests quatviz)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME quatviz_view_in_xvfb
      COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:quatviz_view_tests>)
    set_tests_properties(quatviz_view_in_xvfb PROPERTIES LABELS viewer TIMEOUT 600 COST 30)
  else()
    message(WARNING "xvfb-run not found (Debian: xvfb): the viewer's window tests are skipped")
  endif()
endif()

# The demos as data (no GL), and the renderer headless (EGL; llvmpipe in CI).
if(TARGET quatviz::demos)
  file(GLOB demos_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demos/*_test.cpp)
  add_executable(quatviz_demos_tests ${demos_test_sources})
  target_link_libraries(quatviz_demos_tests PRIVATE quatviz::demos GTest::gtest_main quatviz_test_flags)
  gtest_discover_tests(quatviz_demos_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS demos)

  file(GLOB gl_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*_test.cpp)
  add_executable(quatviz_gl_tests ${gl_test_sources})
  target_link_libraries(quatviz_gl_tests PRIVATE quatviz::platform quatviz::demos GTest::gtest_main quatviz_test_flags)
  target_compile_definitions(quatviz_gl_tests PRIVATE QUATVIZ_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
  gtest_discover_tests(quatviz_gl_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gl)

  # The platform layer: the headless context, and windows where a display is (labelled gl: EGL).
  file(GLOB platform_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/platform/*_test.cpp)
  add_executable(quatviz_platform_tests ${platform_test_sources})
  target_link_libraries(quatviz_platform_tests PRIVATE quatviz::platform GTest::gtest_main quatviz_test_flags)
  gtest_discover_tests(quatviz_platform_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gl)
endif()

# The Python module's tests (pytest, Debian's python3), on the extension as built.
if(TARGET quatviz_python)
  add_test(NAME python_tests
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_tests PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()

# The test sources share one precompiled header of GoogleTest and the standard headers they use
# most (parsing gtest.h alone is about two seconds a file in a debug build). It holds no project
# header, so a change in the library does not rebuild it; the test files keep their own includes.
set(quatviz_test_executables
  quatviz_core_tests quatviz_scene_tests quatviz_cli_tests quatviz_data_tool_unit_tests quatviz_render_cli_tests
  quatviz_view_tests quatviz_demos_tests quatviz_gl_tests quatviz_platform_tests)
list(POP_FRONT quatviz_test_executables quatviz_pch_owner)
target_precompile_headers(${quatviz_pch_owner} PRIVATE
  <gtest/gtest.h> <algorithm> <array> <cmath> <filesystem> <fstream> <limits> <numbers> <random> <string> <vector>)
foreach(test_target IN LISTS quatviz_test_executables)
  if(TARGET ${test_target})
    target_precompile_headers(${test_target} REUSE_FROM ${quatviz_pch_owner})
  endif()
endforeach()
