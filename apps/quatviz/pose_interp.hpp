#pragma once
// interp --motion: key poses (t?, px, py, pz, w, x, y, z) interpolated as rigid motions.

#include <optional>
#include <string>

#include "csv.hpp"

namespace qv::app {

struct PoseInterpOptions {
  std::string in, out, at, motion, continuity = "c2";
  std::optional<long> samples;
  bool times = false, velocity = false, scalar_last = false, strict = false, normalize = false;
  long precision = 17;
  TableOptions table;
};

// Reads the keys, writes the samples (u or t, px, py, pz, the quaternion, and with velocity
// wx, wy, wz, vx, vy, vz). Errors (qv::Error) name the file and line, or the option.
void interp_poses(const PoseInterpOptions& o);

}  // namespace qv::app
