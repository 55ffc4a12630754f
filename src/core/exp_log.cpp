#include "quatviz/core/exp_log.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {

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
  const T k = std::atan2(n, q.w) / n;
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
