#pragma once
// Each demo file adds its demos to the list, in the notes' order.

#include <vector>

#include "quatviz/demos/demo.hpp"

namespace qv::demos::detail {

void register_projection_demos(std::vector<Demo>& out);
void register_frame_demos(std::vector<Demo>& out);
void register_spline_demos(std::vector<Demo>& out);
void register_motion_demos(std::vector<Demo>& out);

}  // namespace qv::demos::detail
