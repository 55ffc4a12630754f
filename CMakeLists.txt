cmake_minimum_required(VERSION 3.25)
project(quatviz
  VERSION 0.1.0
  DESCRIPTION "Seeing and using quaternion geometry, after Hanson's Visualizing Quaternions"
  LANGUAGES CXX)

option(QUATVIZ_BUILD_TESTS "Build the tests (GoogleTest; Eigen 3.4 as a peer)" ${PROJECT_IS_TOP_LEVEL})
option(QUATVIZ_BUILD_APPS "Build the quatviz executable" ${PROJECT_IS_TOP_LEVEL})
option(QUATVIZ_BUILD_GL "Build quatviz::gl, quatviz::platform and quatviz::demos (OpenGL, EGL, FreeType, libpng)" ON)
option(QUATVIZ_BUILD_FUZZERS "Build the libFuzzer targets of the quatviz data tools (clang)" OFF)
option(QUATVIZ_BUILD_BENCH "Build the Google Benchmark suites in bench/" OFF)
option(QUATVIZ_PYTHON "Build the Python extension (pybind11, Debian's python3 and numpy) into build/<preset>/python" OFF)
option(QUATVIZ_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(QUATVIZ_SANITIZERS "" CACHE STRING "Comma-separated -fsanitize= list for every target (e.g. address,undefined)")
set(QUATVIZ_KERNEL_SANITIZERS "${QUATVIZ_SANITIZERS}" CACHE STRING
  "The -fsanitize= list for the batched kernels (src/core/batch.cpp), the costliest file to instrument; empty: none")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(QuatvizTargets)

# The Python extension is a shared object that links the static libraries: they are built
# position-independent then.
if(QUATVIZ_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(src/core)
add_subdirectory(src/scene)

# The web build (emcmake, Debian's emscripten; scripts/web): the core, the scenes, the demos and
# the renderer on WebGL 2, compiled to WebAssembly for the page in web/; nothing else.
if(EMSCRIPTEN)
  add_subdirectory(src/gl)
  add_subdirectory(demos)
  add_subdirectory(web)
  return()
endif()
if(QUATVIZ_BUILD_GL)
  add_subdirectory(src/gl)
  add_subdirectory(src/platform)
  add_subdirectory(demos)
endif()

# Without QUATVIZ_BUILD_GL the executable has the data tools alone.
if(QUATVIZ_BUILD_APPS OR QUATVIZ_BUILD_FUZZERS)
  add_subdirectory(apps/quatviz)
endif()

if(QUATVIZ_PYTHON)
  add_subdirectory(python)
endif()

if(QUATVIZ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(QUATVIZ_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(QuatvizInstall)
