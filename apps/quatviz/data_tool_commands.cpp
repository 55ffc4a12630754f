// The data tools' subcommands: the table the executable lists them from and the argument fuzzer
// drives.

#include "commands.hpp"

namespace qv::app {

std::span<const CommandSpec> data_tool_commands() {
  static constexpr CommandSpec kDataTools[] = {
      {"interp", "interpolate quaternions from a CSV file with any scheme, space and ends", declare_interp},
      {"frames", "write the Frenet, parallel-transport or rotation-minimizing frames of a curve", declare_frames},
      {"convert", "convert rotations between quaternions, matrices, axis-angle, rotation vectors, Euler angles",
       declare_convert},
      {"project", "project quaternions to R^3 by the parallel or the polar projection", declare_project},
      {"apply", "rotate vectors by each row's rotation (or one rotation)", declare_apply},
      {"random", "write uniformly distributed random rotations from a seed", declare_random},
      {"mean", "the chordal mean of rotations, with weights", declare_mean},
      {"align", "the rotation that best aligns two sets of vectors, with its residual", declare_align},
      {"export-gltf", "write key poses as a glTF 2.0 animation of the aircraft (and its paths as polylines)",
       declare_export_gltf},
  };
  return kDataTools;
}

}  // namespace qv::app
