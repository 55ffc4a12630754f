#include "quatviz/scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace qv {

Mat4f Mat4f::identity() noexcept {
  Mat4f r;
  for (int i = 0; i < 4; ++i) r(i, i) = 1.0f;
  return r;
}

Mat4f operator*(const Mat4f& a, const Mat4f& b) noexcept {
  Mat4f r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a(i, k) * b(k, j);
      r(i, j) = s;
    }
  return r;
}

Vec4<float> Mat4f::transform(const Vec3<float>& p) const noexcept {
  Vec4<float> r;
  for (int i = 0; i < 4; ++i) r[i] = (*this)(i, 0) * p[0] + (*this)(i, 1) * p[1] + (*this)(i, 2) * p[2] + (*this)(i, 3);
  return r;
}

Mat4f Camera::view_matrix() const noexcept {
  Vec3<float> f = target - eye;
  const float fl = norm(f);
  f = fl > 0 ? f / fl : Vec3<float>{{0, 0, -1}};
  Vec3<float> s = cross(f, up);
  if (norm(s) < 1e-6f * std::max(1.0f, norm(up))) {
    // up is parallel to the view: use the world axis least aligned with it.
    const int axis = std::abs(f[0]) < std::abs(f[1]) ? (std::abs(f[0]) < std::abs(f[2]) ? 0 : 2)
                                                     : (std::abs(f[1]) < std::abs(f[2]) ? 1 : 2);
    Vec3<float> a{};
    a[axis] = 1;
    s = cross(f, a);
  }
  s = normalized(s);
  const Vec3<float> u = cross(s, f);
  Mat4f v = Mat4f::identity();
  for (int k = 0; k < 3; ++k) {
    v(0, k) = s[k];
    v(1, k) = u[k];
    v(2, k) = -f[k];
  }
  v(0, 3) = -dot(s, eye);
  v(1, 3) = -dot(u, eye);
  v(2, 3) = dot(f, eye);
  return v;
}

Mat4f Camera::projection_matrix(float aspect) const noexcept {
  aspect = aspect > 0 ? aspect : 1.0f;
  const float n = near_plane, fa = far_plane;
  Mat4f p;
  // The lens's extent is the shorter side's: a tall viewport shows as much across as a square.
  const float fit = aspect < 1 ? aspect : 1.0f;
  if (lens == Lens::kPerspective) {
    const float t = fit / std::tan(fov_y / 2);
    p(0, 0) = t / aspect;
    p(1, 1) = t;
    p(2, 2) = (fa + n) / (n - fa);
    p(2, 3) = 2 * fa * n / (n - fa);
    p(3, 2) = -1;
  } else {
    const float h = half_height / fit, w = h * aspect;
    p(0, 0) = 1 / w;
    p(1, 1) = 1 / h;
    p(2, 2) = -2 / (fa - n);
    p(2, 3) = -(fa + n) / (fa - n);
    p(3, 3) = 1;
  }
  return p;
}

Camera OrbitCamera::to_camera() const noexcept {
  constexpr float kLimit = std::numbers::pi_v<float> / 2 - 1e-3f;
  const float el = std::clamp(elevation, -kLimit, kLimit);
  const float d = distance > 0 ? distance : 1e-3f;
  Camera c;
  c.target = target;
  c.eye = target + Vec3<float>{{std::sin(azimuth) * std::cos(el), -std::cos(azimuth) * std::cos(el), std::sin(el)}} * d;
  c.up = {{0, 0, 1}};
  c.lens = lens;
  c.fov_y = fov_y;
  c.half_height = d * std::tan(fov_y / 2);
  c.near_plane = d * 0.02f;
  c.far_plane = d * 20.0f;
  return c;
}

Camera camera_along_axis(int axis, float distance, float half_height, bool from_negative) {
  Camera c;
  Vec3<float> dir{};
  dir[std::clamp(axis, 0, 2)] = from_negative ? -1.0f : 1.0f;
  c.eye = dir * distance;
  c.up = axis == 2 ? Vec3<float>{{0, 1, 0}} : Vec3<float>{{0, 0, 1}};
  c.lens = Lens::kOrthographic;
  c.half_height = half_height;
  c.near_plane = 0.01f;
  c.far_plane = distance * 4;
  return c;
}

Camera plane_camera(Vec2<float> center, float half_height) {
  Camera c = camera_along_axis(2, 5.0f, half_height);
  c.eye = {{center[0], center[1], 5.0f}};
  c.target = {{center[0], center[1], 0.0f}};
  return c;
}

ScreenPoint project_to_screen(const Camera& camera, const Vec3<float>& p, float width, float height) noexcept {
  const Mat4f m = camera.projection_matrix(height > 0 ? width / height : 1.0f) * camera.view_matrix();
  const Vec4<float> c = m.transform(p);
  ScreenPoint s;
  if (c[3] <= 1e-6f) return s;
  s.visible = true;
  s.pixel = {{(c[0] / c[3] * 0.5f + 0.5f) * width, (0.5f - c[1] / c[3] * 0.5f) * height}};
  s.depth = c[2] / c[3] * 0.5f + 0.5f;
  return s;
}

}  // namespace qv
