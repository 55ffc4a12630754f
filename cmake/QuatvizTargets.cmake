# The build flags every QuatViz target gets, and the one function that makes a library layer.
# Flags travel through a BUILD_INTERFACE-only target, so an installed quatviz imposes none of
# them on its users.

include(GNUInstallDirs)

set(quatviz_warning_flags -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  $<$<BOOL:${QUATVIZ_WARNINGS_AS_ERRORS}>:-Werror>)

add_library(quatviz_build_flags INTERFACE)
target_compile_features(quatviz_build_flags INTERFACE cxx_std_20)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(quatviz_build_flags INTERFACE ${quatviz_warning_flags})
  if(QUATVIZ_SANITIZERS)
    target_compile_options(quatviz_build_flags INTERFACE
      -fsanitize=${QUATVIZ_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(quatviz_build_flags INTERFACE -fsanitize=${QUATVIZ_SANITIZERS})
  endif()
endif()

# The tests' flags: the same warnings; their own sources compiled with QUATVIZ_TEST_SANITIZERS
# (the asan preset: AddressSanitizer alone, as UndefinedBehaviorSanitizer triples the compile time
# of a test file), linked with every sanitizer the libraries and the executable are built with.
set(QUATVIZ_TEST_SANITIZERS "${QUATVIZ_SANITIZERS}" CACHE STRING
  "Comma-separated -fsanitize= list for the test sources (the code under test takes QUATVIZ_SANITIZERS)")
add_library(quatviz_test_flags INTERFACE)
target_compile_features(quatviz_test_flags INTERFACE cxx_std_20)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(quatviz_test_flags INTERFACE ${quatviz_warning_flags})
  if(QUATVIZ_TEST_SANITIZERS)
    target_compile_options(quatviz_test_flags INTERFACE
      -fsanitize=${QUATVIZ_TEST_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  endif()
  if(QUATVIZ_SANITIZERS)
    target_link_options(quatviz_test_flags INTERFACE -fsanitize=${QUATVIZ_SANITIZERS})
  endif()
endif()

# quatviz_add_library(<module> SOURCES ... [DEPENDS quatviz::<lower> ...] [PUBLIC_LINK ...] [PRIVATE_LINK ...])
# Makes target quatviz_<module>, alias quatviz::<module>, exported as quatviz::<module>.
function(quatviz_add_library module)
  cmake_parse_arguments(arg "" "" "SOURCES;DEPENDS;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  set(target quatviz_${module})
  add_library(${target} ${arg_SOURCES})
  add_library(quatviz::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${module}
    OUTPUT_NAME quatviz_${module}
    POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${arg_DEPENDS} ${arg_PUBLIC_LINK}
    PRIVATE ${arg_PRIVATE_LINK} $<BUILD_INTERFACE:quatviz_build_flags>)
  set_property(GLOBAL APPEND PROPERTY QUATVIZ_LIBRARIES ${target})
endfunction()
