#pragma once
/// @file
/// The spherical projection trick of the notes ("Visualizing a Quaternion??", "Displaying
/// spherical points", "Displaying S^3"): a point (q0, q⃗) of S^n ⊂ R^(n+1) is shown by its
/// vector part q⃗ ∈ R^n and q0 = ±sqrt(1 − |q⃗|²) is inferred.
///  - Parallel projection drops q0 but keeps its sign (the hemisphere), so the North vector
///    (h, q⃗) and the South vector (−h, q⃗) stay apart.
///  - Polar (stereographic) projection from the south pole (−1, 0⃗):  x = q⃗ / (1 + q0); the
///    north pole goes to the origin, the equator to the unit sphere, the south pole to ∞.
/// The first component of a Vec is q0; for a Quat it is w.

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>

#include "quatviz/core/error.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/vec.hpp"

namespace qv {

/// The sign of q0, which parallel projection keeps: the sign bit, so q0 = −0.0 is kSouth.
enum class Hemisphere : int { kSouth = -1, kNorth = 1 };

/// The hemisphere of q0 from its sign bit.
template <class T>
Hemisphere hemisphere_of(T q0) noexcept {
  return std::signbit(q0) ? Hemisphere::kSouth : Hemisphere::kNorth;
}

/// A parallel projection: the vector part and the hemisphere it came from.
template <class T, std::size_t M>
struct ParallelPoint {
  Vec<T, M> vector{};
  Hemisphere hemisphere = Hemisphere::kNorth;
};

/// A polar projection: the point of R^M, or the point at infinity (the south pole's image,
/// or a point so near it that |x| overflows). At infinity, each component is ±∞ with the
/// sign of q⃗'s component (0 where that component is 0), and +∞ in all when q⃗ = 0.
template <class T, std::size_t M>
struct StereographicPoint {
  Vec<T, M> point{};
  bool at_infinity = false;
};

namespace detail {

[[noreturn]] void throw_lift_outside_ball(const char* function, double length);
[[noreturn]] void throw_not_finite(const char* function);

template <class T>
Hemisphere parallel_project(const T* p, std::size_t m, T* out) noexcept {
  for (std::size_t i = 0; i < m; ++i) out[i] = p[i + 1];
  return hemisphere_of(p[0]);
}

template <class T>
void parallel_lift(const T* v, std::size_t m, Hemisphere h, T* out) {
  T r2 = T(0);
  for (std::size_t i = 0; i < m; ++i) {
    if (!std::isfinite(v[i])) throw_not_finite("parallel_lift");
    r2 += v[i] * v[i];
  }
  // A vector part a few ulps longer than 1 is round-off of a point on the equator.
  constexpr T kSlack = T(16) * std::numeric_limits<T>::epsilon();
  if (r2 > T(1) + kSlack) throw_lift_outside_ball("parallel_lift", double(std::sqrt(r2)));
  const T q0 = std::sqrt(r2 < T(1) ? T(1) - r2 : T(0));
  out[0] = h == Hemisphere::kSouth ? -q0 : q0;
  for (std::size_t i = 0; i < m; ++i) out[i + 1] = v[i];
}

template <class T>
bool stereographic_project(const T* p, std::size_t m, T* out) noexcept {
  const T q0 = p[0];
  const T r = detail::stable_norm(p + 1, m);
  // 1 + q0 cancels catastrophically near the south pole; there 1 + q0 = |q⃗|²/(1 − q0) on the
  // sphere, which keeps full relative accuracy. It is applied as (q⃗/|q⃗|)·((1 − q0)/|q⃗|) so that
  // |q⃗|² cannot underflow before the quotient does.
  bool finite = true;
  if (q0 >= T(0)) {
    const T scale = T(1) / (T(1) + q0);
    for (std::size_t i = 0; i < m; ++i) out[i] = p[i + 1] * scale;
  } else if (r > T(0)) {
    const T scale = (T(1) - q0) / r;
    finite = std::isfinite(scale);
    for (std::size_t i = 0; i < m && finite; ++i) {
      out[i] = (p[i + 1] / r) * scale;
      finite = std::isfinite(out[i]);
    }
  } else {
    finite = false;
  }
  if (finite) return false;
  constexpr T kInf = std::numeric_limits<T>::infinity();
  for (std::size_t i = 0; i < m; ++i) {
    const T c = p[i + 1];
    out[i] = r > T(0) ? (c > T(0) ? kInf : (c < T(0) ? -kInf : T(0))) : kInf;
  }
  return true;
}

template <class T>
void stereographic_lift(const T* x, std::size_t m, bool at_infinity, T* out) {
  bool infinite = at_infinity;
  T r2 = T(0);
  for (std::size_t i = 0; i < m; ++i) {
    if (std::isnan(x[i])) throw_not_finite("stereographic_lift");
    if (std::isinf(x[i])) infinite = true;
    r2 += x[i] * x[i];
  }
  if (infinite || std::isinf(r2)) {
    out[0] = T(-1);
    for (std::size_t i = 0; i < m; ++i) out[i + 1] = T(0);
    return;
  }
  if (r2 <= T(1)) {
    const T inv = T(1) / (T(1) + r2);
    out[0] = (T(1) - r2) * inv;
    for (std::size_t i = 0; i < m; ++i) out[i + 1] = T(2) * x[i] * inv;
  } else {
    // Outside the unit ball divide through by r² so that large |x| neither overflows nor
    // loses q0's digits: q0 = (s − 1)/(s + 1), q⃗ = 2 x s/(1 + s), s = 1/r².
    const T s = T(1) / r2;
    const T inv = T(1) / (T(1) + s);
    out[0] = (s - T(1)) * inv;
    for (std::size_t i = 0; i < m; ++i) out[i + 1] = T(2) * (x[i] * s) * inv;
  }
}

}  // namespace detail

/// Parallel projection of a point p = (q0, q⃗) of S^(N−1): q⃗ and the hemisphere of q0.
/// Exact (a copy and a sign bit); never fails.
template <class T, std::size_t N>
ParallelPoint<T, N - 1> parallel_project(const Vec<T, N>& p) noexcept {
  static_assert(N >= 2, "S^0 has no vector part to show");
  ParallelPoint<T, N - 1> r;
  r.hemisphere = detail::parallel_project(p.data(), N - 1, r.vector.data());
  return r;
}

/// Parallel projection of a unit quaternion: q⃗ in the solid ball, hemisphere from w.
template <class T>
ParallelPoint<T, 3> parallel_project(const Quat<T>& q) noexcept {
  return parallel_project(q.to_vec4());
}

/// Parallel projection of a run-time sized p (|p| ≥ 2) into out (|out| = |p| − 1).
template <class T>
Hemisphere parallel_project(std::span<const T> p, std::span<T> out) {
  if (p.size() < 2 || out.size() + 1 != p.size())
    throw Error("parallel_project: needs a point of size n >= 2 and an output of size n - 1, got " +
                std::to_string(p.size()) + " and " + std::to_string(out.size()));
  return detail::parallel_project(p.data(), out.size(), out.data());
}

/// The inverse of parallel projection: (±sqrt(1 − |q⃗|²), q⃗) with the sign of the hemisphere.
/// |q⃗| up to 1 + 16 eps is taken as 1 (q0 = ±0). Errors (qv::Error): |q⃗| > 1 + 16 eps (no
/// point of the sphere projects there; the message gives |q⃗|), or a non-finite component.
/// Accuracy: q0 has absolute error about eps/|q0|, the conditioning of the square root.
template <class T, std::size_t M>
Vec<T, M + 1> parallel_lift(const ParallelPoint<T, M>& p) {
  Vec<T, M + 1> r;
  detail::parallel_lift(p.vector.data(), M, p.hemisphere, r.data());
  return r;
}

/// parallel_lift to a unit quaternion.
template <class T>
Quat<T> parallel_lift_quat(const ParallelPoint<T, 3>& p) {
  return Quat<T>::from_vec4(parallel_lift(p));
}

/// parallel_lift of a run-time sized vector part v into out (|out| = |v| + 1).
template <class T>
void parallel_lift(std::span<const T> v, Hemisphere h, std::span<T> out) {
  if (out.size() != v.size() + 1)
    throw Error("parallel_lift: the output needs size " + std::to_string(v.size() + 1) + ", got " +
                std::to_string(out.size()));
  detail::parallel_lift(v.data(), v.size(), h, out.data());
}

/// Polar (stereographic) projection from the south pole of a unit point p = (q0, q⃗):
/// x = q⃗/(1 + q0), computed as q⃗ (1 − q0)/|q⃗|² when q0 < 0 (same value on the sphere,
/// full relative accuracy near the pole). The south pole, and points whose image overflows,
/// give at_infinity = true with the infinite point described at StereographicPoint; never NaN.
/// Precondition |p| = 1.
template <class T, std::size_t N>
StereographicPoint<T, N - 1> stereographic_project(const Vec<T, N>& p) noexcept {
  static_assert(N >= 2, "S^0 has no vector part to show");
  StereographicPoint<T, N - 1> r;
  r.at_infinity = detail::stereographic_project(p.data(), N - 1, r.point.data());
  return r;
}

/// Polar projection of a unit quaternion into R^3 (north pole 1 at the origin).
template <class T>
StereographicPoint<T, 3> stereographic_project(const Quat<T>& q) noexcept {
  return stereographic_project(q.to_vec4());
}

/// Polar projection of a run-time sized p into out (|out| = |p| − 1); returns at_infinity.
template <class T>
bool stereographic_project(std::span<const T> p, std::span<T> out) {
  if (p.size() < 2 || out.size() + 1 != p.size())
    throw Error("stereographic_project: needs a point of size n >= 2 and an output of size n - 1, got " +
                std::to_string(p.size()) + " and " + std::to_string(out.size()));
  return detail::stereographic_project(p.data(), out.size(), out.data());
}

/// The inverse polar projection: ((1 − |x|²), 2x)/(1 + |x|²), evaluated as ((s − 1), 2xs)/(s + 1)
/// with s = 1/|x|² when |x| > 1 so it neither overflows nor loses digits. The point at infinity
/// (at_infinity, or any infinite component, or |x|² overflowing) lifts to the south pole
/// (−1, 0⃗). Errors (qv::Error): a NaN component.
template <class T, std::size_t M>
Vec<T, M + 1> stereographic_lift(const StereographicPoint<T, M>& x) {
  Vec<T, M + 1> r;
  detail::stereographic_lift(x.point.data(), M, x.at_infinity, r.data());
  return r;
}

/// stereographic_lift of a finite point of R^M (not flagged at infinity).
template <class T, std::size_t M>
Vec<T, M + 1> stereographic_lift(const Vec<T, M>& x) {
  return stereographic_lift(StereographicPoint<T, M>{x, false});
}

/// stereographic_lift to a unit quaternion.
template <class T>
Quat<T> stereographic_lift_quat(const StereographicPoint<T, 3>& x) {
  return Quat<T>::from_vec4(stereographic_lift(x));
}

/// stereographic_lift of a run-time sized x into out (|out| = |x| + 1).
template <class T>
void stereographic_lift(std::span<const T> x, bool at_infinity, std::span<T> out) {
  if (out.size() != x.size() + 1)
    throw Error("stereographic_lift: the output needs size " + std::to_string(x.size() + 1) + ", got " +
                std::to_string(out.size()));
  detail::stereographic_lift(x.data(), x.size(), at_infinity, out.data());
}

}  // namespace qv
