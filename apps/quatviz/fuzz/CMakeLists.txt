# libFuzzer targets (clang only): the CSV reader, the argument parsing of every data tool, and the
# streaming curve against the whole one.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "QUATVIZ_BUILD_FUZZERS needs clang (libFuzzer): configure with the 'fuzz' preset")
endif()
foreach(name csv_reader_fuzz arguments_fuzz stream_curve_fuzz)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE quatviz_data_tools quatviz_build_flags)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
