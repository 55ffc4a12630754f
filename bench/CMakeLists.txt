find_package(benchmark REQUIRED)

add_executable(quatviz_curves_bench curves_bench.cpp)
target_link_libraries(quatviz_curves_bench PRIVATE quatviz::core benchmark::benchmark quatviz_build_flags)
