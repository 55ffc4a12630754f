# A separate project: it uses QuatViz only as an installed package.
cmake_minimum_required(VERSION 3.25)
project(quatviz_examples LANGUAGES CXX)

find_package(quatviz 0.1 REQUIRED)

add_executable(rotate_frame rotate_frame.cpp)
target_link_libraries(rotate_frame PRIVATE quatviz::core)

add_executable(keyframe_track keyframe_track.cpp)
target_link_libraries(keyframe_track PRIVATE quatviz::core)
