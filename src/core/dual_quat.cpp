#include "quatviz/core/dual_quat.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/sphere.hpp"

namespace qv {
namespace {

// Half angles below this are treated with series (the closed forms cancel there).
template <class T>
constexpr T series_below() noexcept {
  return sizeof(T) <= sizeof(float) ? T(0.05) : T(1e-3);
}
// Half angles below this: to_screw takes the motion as a translation.
template <class T>
constexpr T screw_rotation_floor() noexcept {
  return sizeof(T) <= sizeof(float) ? T(1e-6) : T(1e-12);
}

template <class T>
bool finite(const Quat<T>& q) noexcept {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

}  // namespace

template <class T>
Mat4<T> to_matrix(const Pose<T>& p) noexcept {
  const Mat3<T> r = to_matrix(p.rotation);
  Mat4<T> m{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) m[4 * i + j] = r(i, j);
    m[4 * i + 3] = p.translation[i];
  }
  m[15] = T(1);
  return m;
}

template <class T>
Pose<T> pose_from_matrix(const Mat4<T>& m) {
  for (std::size_t i = 0; i < 16; ++i)
    if (!std::isfinite(m[i]))
      throw Error("pose_from_matrix: entry (" + std::to_string(i / 4 + 1) + ", " + std::to_string(i % 4 + 1) +
                  ") is not finite (" + detail::format_number(double(m[i])) + ")");
  if (m[12] != T(0) || m[13] != T(0) || m[14] != T(0) || m[15] != T(1))
    throw Error("pose_from_matrix: the last row is (" + detail::format_number(double(m[12])) + ", " +
                detail::format_number(double(m[13])) + ", " + detail::format_number(double(m[14])) + ", " +
                detail::format_number(double(m[15])) + "), not (0, 0, 0, 1): not a rigid motion");
  Mat3<T> r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r(i, j) = m[4 * i + j];
  try {
    return Pose<T>{from_matrix(r), Vec3<T>{{m[3], m[7], m[11]}}};
  } catch (const Error& e) {
    throw Error(std::string("pose_from_matrix: the 3x3 block: ") + e.what());
  }
}

template <class T>
DualNumber<T> dual_norm(const DualQuat<T>& a) noexcept {
  const T n = norm(a.real);
  return DualNumber<T>{n, dot(a.real, a.dual) / n};
}

template <class T>
DualQuat<T> normalized(const DualQuat<T>& a) {
  if (!finite(a.real) || !finite(a.dual))
    throw Error("normalized: the dual quaternion (" + to_string(quat_cast<double>(a.real)) + ") + ε (" +
                to_string(quat_cast<double>(a.dual)) + ") has a non-finite component");
  const T n = norm(a.real);
  if (!(n > T(0))) throw Error("normalized: the dual quaternion's real part is 0: it is no rotation");
  // Divided, not multiplied by 1/|r|, which overflows for a subnormal |r|; r's direction from
  // the scaled real part, for an |r| that overflows or is subnormal.
  const Quat<T> r = detail::unit_direction(a.real);
  const Quat<T> d{a.dual.w / n, a.dual.x / n, a.dual.y / n, a.dual.z / n};
  if (!finite(d))
    throw Error("normalized: the dual quaternion's dual part (" + to_string(quat_cast<double>(a.dual)) +
                ") divided by the length of its real part (" + detail::format_number(double(n)) + ") overflows");
  return DualQuat<T>{r, d - r * dot(r, d)};
}

template <class T>
Twist<T> log_map(const DualQuat<T>& a) noexcept {
  const DualQuat<T> q = a.real.w < T(0) ? -a : a;
  const Vec3<T> omega = log_map(q.real);  // (θ/2) l, |ω| = φ ∈ [0, π/2]
  const Vec3<T> t = (q.dual * conjugate(q.real)).vec() * T(2);
  const T phi = norm(omega);
  // v = ½ (f t + g (t·ω) ω − ω × t) with f = φ cot φ and g = (1 − f)/φ².
  T f, g;
  if (phi < series_below<T>()) {
    const T p2 = phi * phi;
    f = T(1) - p2 * (T(1) / 3 + p2 * (T(1) / 45 + p2 * (T(2) / 945)));
    g = T(1) / 3 + p2 * (T(1) / 45 + p2 * (T(2) / 945 + p2 * (T(1) / 4725)));
  } else {
    f = phi * std::cos(phi) / std::sin(phi);
    g = (T(1) - f) / (phi * phi);
  }
  const Vec3<T> v = (t * f + omega * (g * dot(t, omega)) - cross(omega, t)) * T(0.5);
  return Twist<T>{omega, v};
}

template <class T>
DualQuat<T> exp_map(const Twist<T>& xi) noexcept {
  const Vec3<T>& w = xi.rotation;
  const Vec3<T>& v = xi.translation;
  const T phi = norm(w);
  // One sine and one cosine serve the rotation and the translation: r = (cos φ, ω sin φ/φ) and
  // t = c1 v + c2 (v·ω) ω + c3 ω × v with c1 = sin 2φ/φ, c2 = (2 − c1)/φ², c3 = 2 (sin φ/φ)².
  T cs, sinc, c1, c2;
  if (phi < series_below<T>()) {
    const T p2 = phi * phi;
    cs = T(1) - p2 * (T(1) / 2 - p2 * (T(1) / 24 - p2 * (T(1) / 720)));
    sinc = T(1) - p2 * (T(1) / 6 - p2 * (T(1) / 120 - p2 * (T(1) / 5040)));
    c1 = T(2) - p2 * (T(4) / 3 - p2 * (T(4) / 15 - p2 * (T(8) / 315)));
    c2 = T(4) / 3 - p2 * (T(4) / 15 - p2 * (T(8) / 315 - p2 * (T(4) / 2835)));
  } else {
    const T sn = std::sin(phi);
    cs = std::cos(phi);
    sinc = sn / phi;
    c1 = T(2) * sinc * cs;
    c2 = (T(2) - c1) / (phi * phi);
  }
  const T c3 = T(2) * sinc * sinc;
  const Quat<T> r{cs, w[0] * sinc, w[1] * sinc, w[2] * sinc};
  const Vec3<T> t = v * c1 + w * (c2 * dot(v, w)) + cross(w, v) * c3;
  return DualQuat<T>{r, Quat<T>::pure(t) * r * T(0.5)};
}

template <class T>
Screw<T> to_screw(const DualQuat<T>& a) noexcept {
  const Twist<T> xi = log_map(a);
  const T phi = norm(xi.rotation);
  Screw<T> s;
  if (phi < screw_rotation_floor<T>()) {
    const Vec3<T> t = xi.translation * T(2);
    const T d = norm(t);
    if (d > T(0)) s.direction = t * (T(1) / d);
    s.distance = d;
    return s;
  }
  s.direction = xi.rotation * (T(1) / phi);
  s.angle = T(2) * phi;
  const T along = dot(xi.translation, s.direction);
  s.distance = T(2) * along;
  s.moment = (xi.translation - s.direction * along) * (T(1) / phi);
  return s;
}

template <class T>
DualQuat<T> from_screw(const Screw<T>& s) noexcept {
  const T half = s.angle * T(0.5);
  return exp_map(Twist<T>{s.direction * half, s.moment * half + s.direction * (s.distance * T(0.5))});
}

template <class T>
DualQuat<T> pow(const DualQuat<T>& a, T u) noexcept {
  const Twist<T> xi = log_map(a);
  return exp_map(Twist<T>{xi.rotation * u, xi.translation * u});
}

template <class T>
DualQuat<T> sclerp(const DualQuat<T>& a, const DualQuat<T>& b, T u) noexcept {
  const DualQuat<T> bb = dot(a.real, b.real) < T(0) ? -b : b;
  return a * pow(quaternion_conjugate(a) * bb, u);
}

template <class T>
Pose<T> sclerp(const Pose<T>& a, const Pose<T>& b, T u) noexcept {
  return to_pose(sclerp(to_dual_quat(a), to_dual_quat(b), u));
}

template <class T>
DualQuat<T> dual_quaternion_blend(std::span<const DualQuat<T>> poses, std::span<const T> weights) {
  if (poses.empty()) throw Error("dual_quaternion_blend: no poses to blend");
  if (weights.size() != poses.size())
    throw Error("dual_quaternion_blend: " + std::to_string(weights.size()) + " weights for " +
                std::to_string(poses.size()) + " poses: give one weight a pose");
  DualQuat<T> sum{Quat<T>{T(0), T(0), T(0), T(0)}, Quat<T>{T(0), T(0), T(0), T(0)}};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!std::isfinite(weights[i]))
      throw Error("dual_quaternion_blend: weight " + std::to_string(i + 1) + " is not finite (" +
                  detail::format_number(double(weights[i])) + ")");
    const T sign = dot(poses[i].real, poses[0].real) < T(0) ? T(-1) : T(1);
    sum = sum + poses[i] * (weights[i] * sign);
  }
  if (!(norm(sum.real) > T(0)))
    throw Error("dual_quaternion_blend: the weights cancel (the blend's real part is 0): no pose to give");
  return normalized(sum);
}

template <class T>
Pose<T> decoupled_interpolate(const Pose<T>& a, const Pose<T>& b, T u) noexcept {
  return Pose<T>{slerp(a.rotation, b.rotation, u, QuatPath::kShortest), a.translation + (b.translation - a.translation) * u};
}

#define QV_DUAL_QUAT_INSTANTIATE(T)                                                                \
  template Mat4<T> to_matrix(const Pose<T>&) noexcept;                                             \
  template Pose<T> pose_from_matrix(const Mat4<T>&);                                               \
  template DualNumber<T> dual_norm(const DualQuat<T>&) noexcept;                                   \
  template DualQuat<T> normalized(const DualQuat<T>&);                                             \
  template Screw<T> to_screw(const DualQuat<T>&) noexcept;                                         \
  template DualQuat<T> from_screw(const Screw<T>&) noexcept;                                       \
  template DualQuat<T> exp_map(const Twist<T>&) noexcept;                                          \
  template Twist<T> log_map(const DualQuat<T>&) noexcept;                                          \
  template DualQuat<T> pow(const DualQuat<T>&, T) noexcept;                                        \
  template DualQuat<T> sclerp(const DualQuat<T>&, const DualQuat<T>&, T) noexcept;                 \
  template Pose<T> sclerp(const Pose<T>&, const Pose<T>&, T) noexcept;                             \
  template DualQuat<T> dual_quaternion_blend(std::span<const DualQuat<T>>, std::span<const T>);    \
  template Pose<T> decoupled_interpolate(const Pose<T>&, const Pose<T>&, T) noexcept;
QV_DUAL_QUAT_INSTANTIATE(float)
QV_DUAL_QUAT_INSTANTIATE(double)
#undef QV_DUAL_QUAT_INSTANTIATE

}  // namespace qv
