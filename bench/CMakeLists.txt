find_package(benchmark REQUIRED)

add_executable(quatviz_curves_bench curves_bench.cpp)
target_link_libraries(quatviz_curves_bench PRIVATE quatviz::core benchmark::benchmark quatviz_build_flags)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
add_executable(quatviz_kernels_bench kernels_bench.cpp)
target_link_libraries(quatviz_kernels_bench PRIVATE quatviz::core benchmark::benchmark Eigen3::Eigen glm::glm quatviz_build_flags)

# Pose sampling: the motions of rigid_motion.hpp against decoupled Eigen (slerp + lerp).
add_executable(quatviz_motions_bench motions_bench.cpp)
target_link_libraries(quatviz_motions_bench PRIVATE quatviz::core benchmark::benchmark Eigen3::Eigen quatviz_build_flags)

# The table of Eberly's last-term scales used by the batched slerp kernels (eberly_mu).
add_executable(quatviz_eberly_mu eberly_mu.cpp)
target_link_libraries(quatviz_eberly_mu PRIVATE quatviz_build_flags)

# Heap bytes a curve takes per key (its own operator new counts them).
add_executable(quatviz_curve_memory_bench curve_memory_bench.cpp)
target_link_libraries(quatviz_curve_memory_bench PRIVATE quatviz::core benchmark::benchmark quatviz_build_flags)

# The scene half of each demo's frame (build_scene), where the demos are built.
if(TARGET quatviz::demos)
  add_executable(quatviz_scene_bench scene_bench.cpp)
  target_link_libraries(quatviz_scene_bench PRIVATE quatviz::demos benchmark::benchmark quatviz_build_flags)
endif()
