#include "quatviz/core/rigid_motion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {
namespace {

// A dual quaternion as a point of R^8 (the spline is built component-wise there).
template <class T>
using V8 = std::array<T, 8>;

template <class T>
V8<T> to_v8(const DualQuat<T>& q) noexcept {
  return {q.real.w, q.real.x, q.real.y, q.real.z, q.dual.w, q.dual.x, q.dual.y, q.dual.z};
}
template <class T>
DualQuat<T> from_v8(const V8<T>& v) noexcept {
  return DualQuat<T>{Quat<T>{v[0], v[1], v[2], v[3]}, Quat<T>{v[4], v[5], v[6], v[7]}};
}
template <class T>
V8<T> axpy(const V8<T>& y, T a, const V8<T>& x) noexcept {  // y + a x
  V8<T> r;
  for (std::size_t i = 0; i < 8; ++i) r[i] = y[i] + a * x[i];
  return r;
}

// The cubic Bernstein basis and its derivative at u.
template <class T>
std::array<T, 4> bernstein3(T u) noexcept {
  const T v = T(1) - u;
  return {v * v * v, T(3) * u * v * v, T(3) * u * u * v, u * u * u};
}
template <class T>
std::array<T, 4> bernstein3_derivative(T u) noexcept {
  const T v = T(1) - u;
  return {T(-3) * v * v, T(3) * v * v - T(6) * u * v, T(6) * u * v - T(3) * u * u, T(3) * u * u};
}

template <class T>
DualQuat<T> combine(std::span<const DualQuat<T>> c, const std::array<T, 4>& b) noexcept {
  DualQuat<T> r{Quat<T>{T(0), T(0), T(0), T(0)}, Quat<T>{T(0), T(0), T(0), T(0)}};
  for (std::size_t i = 0; i < 4; ++i) r = r + c[i] * b[i];
  return r;
}

// The key tangents (per unit time) of the C1 rule: the three-point quadratic's derivative at
// interior keys, and at the ends the natural end condition 2 m₀ + m₁ = 3 Δ₀.
template <class T>
std::vector<V8<T>> bessel_tangents(const std::vector<V8<T>>& y, const std::vector<T>& t) {
  const std::size_t n = y.size();
  std::vector<V8<T>> m(n);
  auto delta = [&](std::size_t k) {
    V8<T> d;
    for (std::size_t c = 0; c < 8; ++c) d[c] = (y[k + 1][c] - y[k][c]) / (t[k + 1] - t[k]);
    return d;
  };
  if (n == 2) {
    m[0] = m[1] = delta(0);
    return m;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const T hb = t[i] - t[i - 1], ha = t[i + 1] - t[i];
    for (std::size_t c = 0; c < 8; ++c)
      m[i][c] = (ha * ha * (y[i][c] - y[i - 1][c]) + hb * hb * (y[i + 1][c] - y[i][c])) / (hb * ha * (hb + ha));
  }
  const V8<T> d0 = delta(0), dl = delta(n - 2);
  for (std::size_t c = 0; c < 8; ++c) {
    m[0][c] = (T(3) * d0[c] - m[1][c]) / T(2);
    m[n - 1][c] = (T(3) * dl[c] - m[n - 2][c]) / T(2);
  }
  return m;
}

// The key tangents of the C2 interpolating cubic spline with natural ends (zero second
// derivative at both ends): the tridiagonal system, solved by the Thomas algorithm (the matrix
// is diagonally dominant).
template <class T>
std::vector<V8<T>> spline_tangents(const std::vector<V8<T>>& y, const std::vector<T>& t) {
  const std::size_t n = y.size();
  std::vector<T> sub(n, 0), diag(n, 0), sup(n, 0);
  std::vector<V8<T>> rhs(n);
  auto delta = [&](std::size_t k, std::size_t c) { return (y[k + 1][c] - y[k][c]) / (t[k + 1] - t[k]); };
  diag[0] = 2, sup[0] = 1;
  for (std::size_t c = 0; c < 8; ++c) rhs[0][c] = T(3) * delta(0, c);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const T hb = t[i] - t[i - 1], ha = t[i + 1] - t[i];
    sub[i] = ha, diag[i] = T(2) * (hb + ha), sup[i] = hb;
    for (std::size_t c = 0; c < 8; ++c) rhs[i][c] = T(3) * (ha * delta(i - 1, c) + hb * delta(i, c));
  }
  sub[n - 1] = 1, diag[n - 1] = 2;
  for (std::size_t c = 0; c < 8; ++c) rhs[n - 1][c] = T(3) * delta(n - 2, c);
  for (std::size_t i = 1; i < n; ++i) {
    const T f = sub[i] / diag[i - 1];
    diag[i] -= f * sup[i - 1];
    for (std::size_t c = 0; c < 8; ++c) rhs[i][c] -= f * rhs[i - 1][c];
  }
  std::vector<V8<T>> m(n);
  for (std::size_t c = 0; c < 8; ++c) m[n - 1][c] = rhs[n - 1][c] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;)
    for (std::size_t c = 0; c < 8; ++c) m[i][c] = (rhs[i][c] - sup[i] * m[i + 1][c]) / diag[i];
  return m;
}

template <class T>
Mat3<T> matrix_of(const Quat<T>& a) noexcept {
  const T w = a.w, x = a.x, y = a.y, z = a.z;
  const T s = T(1) / (w * w + x * x + y * y + z * z);
  Mat3<T> m;
  m(0, 0) = (w * w + x * x - y * y - z * z) * s;
  m(0, 1) = T(2) * (x * y - w * z) * s;
  m(0, 2) = T(2) * (x * z + w * y) * s;
  m(1, 0) = T(2) * (x * y + w * z) * s;
  m(1, 1) = (w * w - x * x + y * y - z * z) * s;
  m(1, 2) = T(2) * (y * z - w * x) * s;
  m(2, 0) = T(2) * (x * z - w * y) * s;
  m(2, 1) = T(2) * (y * z + w * x) * s;
  m(2, 2) = (w * w - x * x - y * y + z * z) * s;
  return m;
}

}  // namespace

template <class T>
Vec3<T> RationalBezier<T>::evaluate(T t) const noexcept {
  const T u = end > begin ? (t - begin) / (end - begin) : T(0);
  std::vector<std::array<T, 4>> h(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const T w = weights[k];
    const Vec3<T> p = w != T(0) ? points[k] * w : points[k];
    h[k] = {p[0], p[1], p[2], w};
  }
  for (std::size_t r = 1; r < h.size(); ++r)
    for (std::size_t k = 0; k + r < h.size(); ++k)
      for (std::size_t c = 0; c < 4; ++c) h[k][c] = h[k][c] * (T(1) - u) + h[k + 1][c] * u;
  return Vec3<T>{{h[0][0] / h[0][3], h[0][1] / h[0][3], h[0][2] / h[0][3]}};
}

// The keys' unit dual quaternions, each sign-aligned to the one before, and the times (0, 1, …
// without them), checked (check_key_poses); `who` names the class in messages.
template <class T>
std::vector<DualQuat<T>> checked_keys(const char* who, std::span<const Pose<T>> keys, std::span<const T> times,
                                      std::vector<T>& times_out) {
  times_out = check_key_poses(who, keys, times);
  std::vector<DualQuat<T>> y(keys.size());
  Quat<T> previous{};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Pose<T>& k = keys[i];
    Pose<T> aligned{k.rotation * (T(1) / norm(k.rotation)), k.translation};
    if (i > 0 && dot(aligned.rotation, previous) < T(0)) aligned.rotation = -aligned.rotation;
    previous = aligned.rotation;
    y[i] = to_dual_quat(aligned);
  }
  return y;
}

// The segment of t in sorted times (clamped) and its local parameter u ∈ [0, 1].
template <class T>
std::size_t locate_in(const std::vector<T>& times, T t, T& u) noexcept {
  const T tc = std::clamp(t, times.front(), times.back());
  const auto it = std::upper_bound(times.begin(), times.end(), tc);
  std::size_t k = it == times.begin() ? 0 : std::size_t(it - times.begin()) - 1;
  if (k + 1 >= times.size()) k = times.size() - 2;
  u = (tc - times[k]) / (times[k + 1] - times[k]);
  return k;
}

template <class T>
std::vector<T> check_key_poses(const char* who, std::span<const Pose<T>> keys, std::span<const T> times) {
  const std::size_t n = keys.size();
  const std::string name(who);
  if (n < 2) throw Error(name + ": " + std::to_string(n) + " key pose" + (n == 1 ? "" : "s") + ": a motion needs at least 2");
  if (!times.empty() && times.size() != n)
    throw Error(name + ": " + std::to_string(times.size()) + " times for " + std::to_string(n) + " keys: give one time a key");
  std::vector<T> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = times.empty() ? T(i) : times[i];
    if (!std::isfinite(out[i])) throw Error(name + ": key " + std::to_string(i + 1) + "'s time is not finite");
    if (i > 0 && !(out[i] > out[i - 1]))
      throw Error(name + ": key " + std::to_string(i + 1) + "'s time " + detail::format_number(double(out[i])) +
                  " is not after the one before (" + detail::format_number(double(out[i - 1])) + ")");
    if (i > 0 && !std::isfinite(out[i] - out[i - 1]))
      throw Error(name + ": key " + std::to_string(i + 1) + "'s time " + detail::format_number(double(out[i])) +
                  " is so far from the one before (" + detail::format_number(double(out[i - 1])) +
                  ") that the interval overflows");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Pose<T>& k = keys[i];
    const T len = norm(k.rotation);
    if (!(std::abs(len - T(1)) <= T(1e-6)))
      throw Error(name + ": key " + std::to_string(i + 1) + "'s rotation has length " + detail::format_number(double(len)) +
                  ", not 1 (within 1e-06)");
    for (std::size_t c = 0; c < 3; ++c) {
      if (!std::isfinite(k.translation[c])) throw Error(name + ": key " + std::to_string(i + 1) + "'s translation is not finite");
      if (i > 0 && !std::isfinite(k.translation[c] - keys[i - 1].translation[c]))
        throw Error(name + ": key " + std::to_string(i + 1) + "'s translation is so far from key " + std::to_string(i) +
                    "'s that their difference overflows (component " + std::to_string(c) + ": " +
                    detail::format_number(double(keys[i - 1].translation[c])) + " to " +
                    detail::format_number(double(k.translation[c])) + ")");
    }
  }
  return out;
}

template <class T>
RationalMotion<T>::RationalMotion(std::span<const Pose<T>> keys, std::span<const T> times, MotionContinuity continuity) {
  const std::vector<DualQuat<T>> dq = checked_keys("RationalMotion", keys, times, times_);
  const std::size_t n = dq.size();
  std::vector<V8<T>> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = to_v8(dq[i]);
  const std::vector<V8<T>> m = continuity == MotionContinuity::kC2 ? spline_tangents(y, times_) : bessel_tangents(y, times_);
  controls_.reserve(4 * (n - 1));
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const T h = times_[k + 1] - times_[k];
    controls_.push_back(from_v8(y[k]));
    controls_.push_back(from_v8(axpy(y[k], h / T(3), m[k])));
    controls_.push_back(from_v8(axpy(y[k + 1], -h / T(3), m[k + 1])));
    controls_.push_back(from_v8(y[k + 1]));
    // A = 0 leaves the rotation undefined: the keys then turn against their neighbours' tangents.
    for (int j = 0; j <= 64; ++j) {
      const Quat<T> a = combine(controls(k), bernstein3(T(j) / T(64))).real;
      if (!(squared_norm(a) > T(1e-12)))
        throw Error("RationalMotion: the spline's rotation part passes through 0 between keys " + std::to_string(k + 1) + " and " +
                    std::to_string(k + 2) + " (keys turning against their neighbours): no rotation is defined there");
    }
  }
}

template <class T>
std::size_t RationalMotion<T>::locate(T t, T& u) const noexcept {
  return locate_in(times_, t, u);
}

template <class T>
ScrewMotion<T>::ScrewMotion(std::span<const Pose<T>> keys, std::span<const T> times) {
  const std::vector<DualQuat<T>> dq = checked_keys("ScrewMotion", keys, times, times_);
  for (std::size_t k = 0; k + 1 < dq.size(); ++k) {
    starts_.push_back(dq[k]);
    twists_.push_back(log_map(quaternion_conjugate(dq[k]) * dq[k + 1]));
  }
}

template <class T>
std::size_t ScrewMotion<T>::locate(T t, T& u) const noexcept {
  return locate_in(times_, t, u);
}

template <class T>
Pose<T> ScrewMotion<T>::pose(T t) const noexcept {
  T u;
  const std::size_t k = locate(t, u);
  const Twist<T>& xi = twists_[k];
  return to_pose(starts_[k] * exp_map(Twist<T>{xi.rotation * u, xi.translation * u}));
}

template <class T>
MotionVelocity<T> ScrewMotion<T>::velocity(T t) const noexcept {
  T u;
  const std::size_t k = locate(t, u);
  const Twist<T>& xi = twists_[k];
  const Quat<T> r = (starts_[k] * exp_map(Twist<T>{xi.rotation * u, xi.translation * u})).real;
  const T s = T(2) / (times_[k + 1] - times_[k]);
  return MotionVelocity<T>{rotate(r, xi.rotation) * s, rotate(r, xi.translation) * s};
}

template <class T>
Pose<T> RationalMotion<T>::pose(T t) const noexcept {
  T u;
  const std::size_t k = locate(t, u);
  const DualQuat<T> a = combine(controls(k), bernstein3(u));
  const T w = squared_norm(a.real);
  return Pose<T>{a.real * (T(1) / std::sqrt(w)), (a.dual * conjugate(a.real)).vec() * (T(2) / w)};
}

template <class T>
Mat3<T> RationalMotion<T>::rotation_matrix(T t) const noexcept {
  T u;
  const std::size_t k = locate(t, u);
  return matrix_of(combine(controls(k), bernstein3(u)).real);
}

template <class T>
Vec3<T> RationalMotion<T>::transform_point(T t, const Vec3<T>& x) const noexcept {
  T u;
  const std::size_t k = locate(t, u);
  const DualQuat<T> a = combine(controls(k), bernstein3(u));
  const T w = squared_norm(a.real);
  return matrix_of(a.real) * x + (a.dual * conjugate(a.real)).vec() * (T(2) / w);
}

template <class T>
MotionVelocity<T> RationalMotion<T>::velocity(T t) const noexcept {
  T u;
  const std::size_t k = locate(t, u);
  const T h = times_[k + 1] - times_[k];
  const DualQuat<T> a = combine(controls(k), bernstein3(u));
  const DualQuat<T> da = combine(controls(k), bernstein3_derivative(u)) * (T(1) / h);
  const T w = squared_norm(a.real), dw = T(2) * dot(a.real, da.real);
  MotionVelocity<T> v;
  v.angular = (da.real * conjugate(a.real)).vec() * (T(2) / w);
  const Vec3<T> num = (a.dual * conjugate(a.real)).vec() * T(2);
  const Vec3<T> dnum = (da.dual * conjugate(a.real) + a.dual * conjugate(da.real)).vec() * T(2);
  v.origin = (dnum - num * (dw / w)) * (T(1) / w);
  return v;
}

template <class T>
Vec3<T> RationalMotion<T>::point_velocity(T t, const Vec3<T>& x) const noexcept {
  const MotionVelocity<T> v = velocity(t);
  return cross(v.angular, rotation_matrix(t) * x) + v.origin;
}

template <class T>
RationalBezier<T> RationalMotion<T>::trajectory(std::size_t k, const Vec3<T>& x) const {
  if (k >= segment_count())
    throw Error("RationalMotion::trajectory: segment " + std::to_string(k) + " of " + std::to_string(segment_count()));
  const auto c = controls(k);
  constexpr T kChoose3[4] = {1, 3, 3, 1};
  constexpr T kChoose6[7] = {1, 6, 15, 20, 15, 6, 1};
  std::array<Vec3<T>, 7> num{};
  std::array<T, 7> wt{};
  const Quat<T> xq = Quat<T>::pure(x);
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) {
      const T f = kChoose3[i] * kChoose3[j] / kChoose6[i + j];
      const Quat<T> aj = conjugate(c[j].real);
      num[i + j] = num[i + j] + ((c[i].real * xq * aj).vec() + (c[i].dual * aj).vec() * T(2)) * f;
      wt[i + j] += f * dot(c[i].real, c[j].real);
    }
  RationalBezier<T> r;
  r.begin = times_[k], r.end = times_[k + 1];
  for (std::size_t m = 0; m < 7; ++m) {
    r.weights.push_back(wt[m]);
    r.points.push_back(wt[m] != T(0) ? num[m] * (T(1) / wt[m]) : num[m]);
  }
  return r;
}

template <class T>
std::vector<RationalBezier<T>> RationalMotion<T>::trajectory(const Vec3<T>& x) const {
  std::vector<RationalBezier<T>> r;
  r.reserve(segment_count());
  for (std::size_t k = 0; k < segment_count(); ++k) r.push_back(trajectory(k, x));
  return r;
}

template <class T>
std::vector<Pose<T>> pose_track(const FrameFamily<T>& family) {
  std::vector<Pose<T>> r;
  r.reserve(family.frames.size());
  for (const auto& f : family.frames) r.push_back(Pose<T>{f.q, f.position});
  return r;
}

template struct RationalBezier<float>;
template struct RationalBezier<double>;
template class RationalMotion<float>;
template class RationalMotion<double>;
template class ScrewMotion<float>;
template class ScrewMotion<double>;
template std::vector<float> check_key_poses(const char*, std::span<const Pose<float>>, std::span<const float>);
template std::vector<double> check_key_poses(const char*, std::span<const Pose<double>>, std::span<const double>);
template std::vector<Pose<float>> pose_track(const FrameFamily<float>&);
template std::vector<Pose<double>> pose_track(const FrameFamily<double>&);

}  // namespace qv
