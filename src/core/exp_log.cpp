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

}  // namespace

template <class T>
Quat<T> exp(const Quat<T>& q) noexcept {
  const T n = stable_norm(q.vec());
  const T e = std::exp(q.w);
  const T s = detail::sinc(n);
  // Zero components stay zero even when e^w overflows (∞ · 0 would be NaN).
  auto scaled = [e](T c) { return c == T(0) ? c : c * e; };
  return Quat<T>{scaled(std::cos(n)), scaled(q.x * s), scaled(q.y * s), scaled(q.z * s)};
}

template <class T>
Quat<T> log(const Quat<T>& q) {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
    throw Error("log: the quaternion " + to_string(quat_cast<double>(q)) +
                " is not finite");
  const T n = stable_norm(q.vec());
  const T r = std::hypot(q.w, n);
  if (r == T(0)) throw Error("log: the zero quaternion has no logarithm (log 0 = -infinity)");
  const T angle = std::atan2(n, q.w);
  if (n == T(0)) return Quat<T>{std::log(r), q.w < T(0) ? angle : T(0), T(0), T(0)};
  const T k = angle / n;
  if (!plain_axis(n, k)) [[unlikely]] {
    const Vec3<T> v = unit_axis_times(q, angle);
    return Quat<T>{std::log(r), v[0], v[1], v[2]};
  }
  return Quat<T>{std::log(r), q.x * k, q.y * k, q.z * k};
}

template <class T>
Quat<T> exp_map(const Vec3<T>& v) noexcept {
  const T n = stable_norm(v);
  const T s = detail::sinc(n);
  return Quat<T>{std::cos(n), v[0] * s, v[1] * s, v[2] * s};
}

template <class T>
Vec3<T> log_map(const Quat<T>& q) noexcept {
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
  template Quat<T> exp(const Quat<T>&) noexcept;            \
  template Quat<T> log(const Quat<T>&);                     \
  template Quat<T> exp_map(const Vec3<T>&) noexcept;        \
  template Vec3<T> log_map(const Quat<T>&) noexcept;        \
  template Quat<T> pow(const Quat<T>&, T);
QV_INSTANTIATE_EXP_LOG(float)
QV_INSTANTIATE_EXP_LOG(double)
QV_INSTANTIATE_EXP_LOG(long double)

}  // namespace qv
