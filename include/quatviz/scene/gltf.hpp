#pragma once
/// @file
/// glTF 2.0 export (Khronos, https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html): one mesh
/// on one node animated by a translation and a rotation channel, written as .gltf (JSON with the
/// buffer embedded as a base64 data URI) or .glb (the binary container). Blender, three.js, game
/// engines and Khronos's validator read it; docs/motions.md gives the import steps.

#include <string>
#include <vector>

#include "quatviz/core/dual_quat.hpp"
#include "quatviz/scene/mesh.hpp"

namespace qv {

/// How glTF interpolates between a channel's keyframes.
enum class GltfInterpolation {
  kLinear,  ///< lerp of translations, slerp of rotations: exact for the decoupled motion at its keys
  kStep,    ///< each keyframe held until the next
};

/// An animated object: a mesh (with per-vertex colours, if it has them) whose node follows
/// `poses` at `times` (seconds).
struct GltfAnimation {
  std::string name = "object";
  Mesh mesh;
  std::vector<double> times;
  std::vector<Pose<double>> poses;
  GltfInterpolation interpolation = GltfInterpolation::kLinear;
};

/// Writes the animation to `path` (.gltf or .glb, by its extension) through an OutputFile (whole
/// or not at all). The rotations are written in glTF's x, y, z, w order, normalized in float, each
/// sign chosen to continue the one before (so slerp between them takes the short way); the
/// times as float seconds. Errors (qv::Error): another extension, a mesh that fails validate
/// (mesh.hpp), no poses, times and poses of different counts, times that are not finite or not
/// strictly increasing once rounded to float (the spec's requirement), a pose that is not finite.
void write_gltf(const std::string& path, const GltfAnimation& animation);

}  // namespace qv
