#pragma once
// Keyframe lists as CSV files (columns t,w,x,y,z, the form `quatviz interp` reads): loading one
// into a demo's keys parameter and saving one, for `render --keys` and the viewer's editor.

#include <string>
#include <string_view>

#include "quatviz/demos/params.hpp"

namespace qv::app {

// Reads FILE (t,w,x,y,z; times increasing; quaternions normalized, signs unflipped) into the
// demo's keys parameter. Errors name the file, line and value, or say the demo takes no keys.
void load_keyframes(demos::Params& params, std::string_view path);

// Writes the keys as t,w,x,y,z with 17 significant digits, whole or not at all.
void save_keyframes(const demos::KeyList& keys, std::string_view path);

}  // namespace qv::app
