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
  kLinear,       ///< lerp of translations, slerp of rotations: exact for the decoupled motion at its keys
  kStep,         ///< each keyframe held until the next
  kCubicSpline,  ///< cubic Hermite with in and out tangents per unit time; rotations normalized after
};

/// A translation channel: keyframe times (seconds) and values.
struct GltfTranslationTrack {
  std::vector<double> times;
  std::vector<Vec3<double>> values;
  GltfInterpolation interpolation = GltfInterpolation::kLinear;
};

/// A rotation channel: keyframe times and unit quaternions, and for kCubicSpline the in and out
/// tangents (d/dt of the unnormalized quaternion curve, per second), one each a keyframe.
struct GltfRotationTrack {
  std::vector<double> times;
  std::vector<Quat<double>> values, in_tangents, out_tangents;
  GltfInterpolation interpolation = GltfInterpolation::kLinear;
};

/// An animated object: a mesh (with per-vertex colours, if it has them) on a node whose
/// translation and rotation follow the two tracks (each with its own keyframe times).
struct GltfAnimation {
  std::string name = "object";
  Mesh mesh;
  GltfTranslationTrack translation;
  GltfRotationTrack rotation;

  /// Both tracks from one list of poses at `times`, with one interpolation.
  static GltfAnimation from_poses(std::string name, Mesh mesh, const std::vector<double>& times,
                                  const std::vector<Pose<double>>& poses,
                                  GltfInterpolation interpolation = GltfInterpolation::kLinear);
};

/// Writes the animation to `path` (.gltf or .glb, by its extension) through an OutputFile (whole
/// or not at all). Rotations are written in glTF's x, y, z, w order, their values normalized in
/// float, each value's sign (with its tangents') chosen to continue the one before (so slerp
/// takes the short way); times as float seconds. Errors (qv::Error): another extension, a mesh
/// that fails validate (mesh.hpp), an empty track, times and values of different counts, tangents
/// missing for kCubicSpline (or given for another), times that are not finite or not strictly
/// increasing once rounded to float (the spec's requirement), a value that is not finite.
void write_gltf(const std::string& path, const GltfAnimation& animation);

}  // namespace qv
