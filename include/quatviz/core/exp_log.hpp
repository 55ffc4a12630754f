#pragma once
/// @file
/// The quaternion exponential and logarithm: the full maps on all quaternions, and the
/// notes' exponential map of unit quaternions ("Exponential Quaternion Map": n⃗ = n̂ θ/2,
/// q(n⃗) = e^(n⃗) = (cos θ/2, n̂ sin θ/2), log q = cos⁻¹(q0) q⃗/|q⃗|, here computed with atan2).

#include "quatviz/core/quat.hpp"
#include "quatviz/core/vec.hpp"

namespace qv {

/// The full exponential e^q = e^w (cos |q⃗|, q⃗ sin|q⃗| / |q⃗|) of any finite quaternion.
/// sin|q⃗|/|q⃗| uses its Taylor series 1 − x²/6 + x⁴/120 when x² < sqrt(eps), where the series'
/// first omitted term is below eps/5040, so there is no 0/0 at q⃗ = 0. Where e^w overflows
/// (w > ln(max)), each component is formed as (c e^(w/2)) e^(w/2), finite where its value is;
/// a zero component stays zero. Errors (qv::Error): a non-finite q, or a component of e^q
/// beyond the largest finite value.
template <class T>
Quat<T> exp(const Quat<T>& q);

/// The principal logarithm log q = (ln|q|, q⃗/|q⃗| · atan2(|q⃗|, w)) of any non-zero quaternion,
/// with the angle atan2(|q⃗|, w) ∈ [0, π] (never acos, which loses half the digits near 0 and π).
/// For a negative real q (q⃗ = 0, w < 0) the axis is undefined and x̂ is chosen:
/// log(−r) = (ln r, π, 0, 0). Errors (qv::Error): q = 0 (log 0 = −∞) or a non-finite q.
template <class T>
Quat<T> log(const Quat<T>& q);

/// The notes' exponential map of R^3 onto S^3: v = n̂ θ/2 ↦ (cos|v|, v̂ sin|v|), the
/// rotation by θ = 2|v| about n̂ (note the half angle). Unit norm without renormalizing.
/// Same series threshold as exp.
template <class T>
Quat<T> exp_map(const Vec3<T>& v) noexcept;

/// The notes' logarithm of a unit quaternion: n⃗ = n̂ θ/2 = q⃗/|q⃗| · atan2(|q⃗|, q0), with
/// |n⃗| ∈ [0, π]. Keeps the sign: q and −q give n⃗ and n⃗ − π n̂ (|n⃗| > π/2 when q0 < 0), so
/// exp_map(log_map(q)) = q for every unit q and log_map(exp_map(v)) = v for |v| < π.
/// At q⃗ = 0, q0 < 0 (the rotation by 2π) the axis is x̂ and the result is (π, 0, 0).
/// Any non-zero q is accepted; it is treated as q/|q|.
template <class T>
Vec3<T> log_map(const Quat<T>& q) noexcept;

/// q^t = exp(t log q) for any non-zero quaternion and real t (|q|^t times the unit power):
/// for unit q, the rotation by t θ about the same axis, along the great circle from 1
/// through q (so pow(q, t) = slerp(1, q, t) with the raw path). Errors as for log, and where
/// |q|^t overflows (as for exp).
template <class T>
Quat<T> pow(const Quat<T>& q, T t);

namespace detail {

/// sin(x)/x for x ≥ 0, with the Taylor series below the threshold given above.
template <class T>
inline T sinc(T x) noexcept {
  const T x2 = x * x;
  if (x2 < std::sqrt(std::numeric_limits<T>::epsilon())) return T(1) - x2 / T(6) * (T(1) - x2 / T(20));
  return std::sin(x) / x;
}

}  // namespace detail

#define QV_DECLARE_EXP_LOG(T)                                      \
  extern template Quat<T> exp(const Quat<T>&);                     \
  extern template Quat<T> log(const Quat<T>&);                     \
  extern template Quat<T> exp_map(const Vec3<T>&) noexcept;        \
  extern template Vec3<T> log_map(const Quat<T>&) noexcept;        \
  extern template Quat<T> pow(const Quat<T>&, T);
QV_DECLARE_EXP_LOG(float)
QV_DECLARE_EXP_LOG(double)
QV_DECLARE_EXP_LOG(long double)
#undef QV_DECLARE_EXP_LOG

}  // namespace qv
