#pragma once
/// @file
/// Cameras for scenes: a look-at camera with a perspective or an orthographic lens, an orbit
/// camera (azimuth, elevation, distance about a target, +z up) that the viewer drives, and the
/// 4×4 matrices the renderer needs (column-major, OpenGL clip conventions: x, y, z in [−1, 1]).

#include <array>

#include "quatviz/core/vec.hpp"

namespace qv {

/// A 4×4 matrix of floats, column-major (m[col * 4 + row]), as OpenGL reads it.
struct Mat4f {
  std::array<float, 16> m{};

  /// The identity matrix.
  static Mat4f identity() noexcept;
  float& operator()(int row, int col) noexcept { return m[col * 4 + row]; }
  float operator()(int row, int col) const noexcept { return m[col * 4 + row]; }
  friend Mat4f operator*(const Mat4f& a, const Mat4f& b) noexcept;
  /// The homogeneous image of (p, 1).
  Vec4<float> transform(const Vec3<float>& p) const noexcept;
};

/// Which lens a camera has.
enum class Lens { kPerspective, kOrthographic };

/// A camera: where it is, what it looks at, which way is up, and its lens.
struct Camera {
  Vec3<float> eye{{0.0f, -4.0f, 0.0f}};
  Vec3<float> target{{0.0f, 0.0f, 0.0f}};
  Vec3<float> up{{0.0f, 0.0f, 1.0f}};  ///< need not be perpendicular to the view direction
  Lens lens = Lens::kPerspective;
  float fov_y = 0.6f;        ///< perspective: the field of view across the shorter side, radians
  float half_height = 1.3f;  ///< orthographic: half the shorter side of the view at the target
  float near_plane = 0.05f;
  float far_plane = 100.0f;

  /// The world-to-eye matrix (right-handed, the eye looks along −z). If `up` is parallel to the
  /// view direction, the most perpendicular world axis takes its place, so no NaN appears.
  Mat4f view_matrix() const noexcept;
  /// The eye-to-clip matrix for a viewport of this width / height. fov_y and half_height
  /// measure the viewport's shorter side, so a tall panel shows as much across as a square one.
  Mat4f projection_matrix(float aspect) const noexcept;
};

/// An orbit camera about a target: the viewer's mouse moves azimuth and elevation, the wheel
/// the distance; `to_camera` gives the look-at camera.
struct OrbitCamera {
  Vec3<float> target{{0.0f, 0.0f, 0.0f}};
  float azimuth = 0.6f;     ///< radians about +z, 0 looks along +y from −y
  float elevation = 0.35f;  ///< radians above the xy plane, clamped to ±(π/2 − 1e-3)
  float distance = 4.0f;    ///< > 0
  Lens lens = Lens::kPerspective;
  float fov_y = 0.6f;

  /// The camera: at distance from the target, seeing a view of half-height distance·tan(fov/2)
  /// in either lens (so switching lens keeps the picture's size at the target).
  Camera to_camera() const noexcept;
};

/// A camera looking at the origin along −axis' direction from `distance` away (axis 0, 1, 2 for
/// x, y, z; the up vector is +z, or +y when looking along z), orthographic with `half_height`.
Camera camera_along_axis(int axis, float distance = 4.0f, float half_height = 1.3f, bool from_negative = false);

/// A top-down orthographic camera for plane figures: it looks along −z at `center` and shows
/// [center ± half_height] vertically.
Camera plane_camera(Vec2<float> center = {}, float half_height = 1.3f);

/// Where a world point lands in a viewport of width × height pixels (origin top-left, y down),
/// with its depth in [0, 1]; `visible` is false behind the eye.
struct ScreenPoint {
  Vec2<float> pixel{};
  float depth = 0;
  bool visible = false;
};
/// Projects p with the camera's matrices for a viewport of this size.
ScreenPoint project_to_screen(const Camera& camera, const Vec3<float>& p, float width, float height) noexcept;

}  // namespace qv
