#include "quatviz/core/exp_log.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {

namespace {

// q⃗/|q⃗| · angle where |q⃗| is subnormal or angle/|q⃗| overflows: q⃗ is first scaled by the
// power of two that brings its largest component into [1, 2) (exact), so its direction keeps
// every digit.
template <class T>
Vec3<T> unit_axis_times(const Quat<T>& q, T angle) noexcept {
  const Quat<T> s = detail::scaled_to_unit_range(Quat<T>{T(0), q.x, q.y, q.z});
  const T k = angle / std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z);
  return Vec3<T>{{s.x * k, s.y * k, s.z * k}};
}

// Whether angle/n is safe to use: n normal and the quotient finite.
template <class T>
bool plain_axis(T n, T k) noexcept {
  return n >= std::numeric_limits<T>::min() && std::isfinite(k);
}

// Throws qv::Error "WHO: the quaternion (…) is not finite" unless every component is finite.
template <class T>
void require_finite(const char* who, const Quat<T>& q) {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
    throw Error(std::string(who) + ": the quaternion " + to_string(quat_cast<double>(q)) + " is not finite");
}

}  // namespace

template <class T>
Quat<T> exp(const Quat<T>& q) {
  require_finite("exp", q);
  const T n = stable_norm(q.vec());
  const T e = std::exp(q.w);
  const T s = detail::sinc(n);
  const Quat<T> unscaled{std::cos(n), q.x * s, q.y * s, q.z * s};
  if (std::isfinite(e)) return unscaled * e;
  // Each component is e^w times a number of magnitude at most 1, so it can be finite where e^w
  // is not: (c e^(w/2)) e^(w/2). Zero components stay zero (∞ · 0 would be NaN).
  const T e_half = std::exp(q.w / 2);
  auto scaled = [&](T c) {
    const T v = c == T(0) ? c : (c * e_half) * e_half;
    if (!std::isfinite(v))
      throw Error("exp: e^q of the quaternion " + to_string(quat_cast<double>(q)) +
                  " overflows (e^w = e^" + detail::format_number(double(q.w)) + ")");
    return v;
  };
  return Quat<T>{scaled(unscaled.w), scaled(unscaled.x), scaled(unscaled.y), scaled(unscaled.z)};
}

template <class T>
Quat<T> log(const Quat<T>& q) {
  require_finite("log", q);
  // The angle and the axis do not change when q is scaled: where |q|² is unsafe, q = 2^e s with
  // s's largest component in [1, 2) (exact), and ln|q| = ln|s| + e ln 2 keeps every digit that a
  // subnormal |q| would lose.
  int e = 0;
  Quat<T> s = q;
  if (!detail::squared_norm_is_safe(squared_norm(q))) [[unlikely]] {
    const T m = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    if (m == T(0)) throw Error("log: the zero quaternion has no logarithm (log 0 = -infinity)");
    e = std::ilogb(m);
    s = detail::scaled_to_unit_range(q);
  }
  const T n = stable_norm(s.vec());
  const T r = std::hypot(s.w, n);
  if (r == T(0)) throw Error("log: the zero quaternion has no logarithm (log 0 = -infinity)");
  const T ln_r = std::log(r) + T(e) * std::numbers::ln2_v<T>;
  const T angle = std::atan2(n, s.w);
  if (n == T(0)) return Quat<T>{ln_r, s.w < T(0) ? angle : T(0), T(0), T(0)};
  const T k = angle / n;
  if (!plain_axis(n, k)) [[unlikely]] {
    const Vec3<T> v = unit_axis_times(s, angle);
    return Quat<T>{ln_r, v[0], v[1], v[2]};
  }
  return Quat<T>{ln_r, s.x * k, s.y * k, s.z * k};
}

template <class T>
Quat<T> exp_map(const Vec3<T>& v) noexcept {
  const T n = stable_norm(v);
  const T s = detail::sinc(n);
  return Quat<T>{std::cos(n), v[0] * s, v[1] * s, v[2] * s};
}

template <class T>
Vec3<T> log_map(const Quat<T>& in) noexcept {
  // Scaling q changes neither the angle nor the axis: where |q|² is unsafe, q is first brought
  // to unit range (exact), so that |q⃗| below keeps its digits when q0 and q⃗ are both tiny.
  const Quat<T> q = detail::scaled_if_unsafe(in);
  const T n = stable_norm(q.vec());
  if (n == T(0)) return Vec3<T>{{q.w < T(0) ? std::numbers::pi_v<T> : T(0), T(0), T(0)}};
  const T angle = std::atan2(n, q.w);
  const T k = angle / n;
  if (!plain_axis(n, k)) [[unlikely]]
    return unit_axis_times(q, angle);
  return Vec3<T>{{q.x * k, q.y * k, q.z * k}};
}

template <class T>
Quat<T> pow(const Quat<T>& q, T t) {
  const Quat<T> l = log(q);
  return exp(l * t);
}

#define QV_INSTANTIATE_EXP_LOG(T)                           \
  template Quat<T> exp(const Quat<T>&);                     \
  template Quat<T> log(const Quat<T>&);                     \
  template Quat<T> exp_map(const Vec3<T>&) noexcept;        \
  template Vec3<T> log_map(const Quat<T>&) noexcept;        \
  template Quat<T> pow(const Quat<T>&, T);
QV_INSTANTIATE_EXP_LOG(float)
QV_INSTANTIATE_EXP_LOG(double)
QV_INSTANTIATE_EXP_LOG(long double)

}  // namespace qv
