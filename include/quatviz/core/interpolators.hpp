#pragma once
/// @file
/// The interpolator L(a, b, t) of the notes' "Spline Families" as a small policy object, so that
/// one construction (de Casteljau, Schlag's cubics, the piecewise splines) draws the plane, the
/// sphere and the quaternion pictures alike:
///  - Lerp:  L(a, b, t) = a(1 − t) + bt on R^n (Vec) or R^4 (Quat);
///  - Slerp: the spherical interpolator on S^n (Vec) or S^3 (Quat, with a QuatPath);
///  - Nlerp: lerp then normalize, for comparison.
/// Each policy also gives the distance that chord-length knot spacings use, and, where the space
/// has one, `tangent(a, b)` (the log, a vector at a pointing to b) and `offset(a, v)` (the exp,
/// inverse of tangent), which Squad and Kochanek–Bartels need to place their inner points.

#include <cstddef>
#include <span>
#include <type_traits>

#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/pyramid.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/sphere.hpp"
#include "quatviz/core/vec.hpp"

namespace qv {

/// The scalar type of a point type: T for Vec<T, N> and for Quat<T>.
template <class P>
struct scalar_of;
template <class T, std::size_t N>
struct scalar_of<Vec<T, N>> {
  using type = T;
};
template <class T>
struct scalar_of<Quat<T>> {
  using type = T;
};
template <class P>
using scalar_t = typename scalar_of<P>::type;

/// The Euclidean interpolator a + t (b − a), on R^n (Vec) or on R^4 (Quat, no normalization).
template <class P>
struct Lerp {
  using Scalar = scalar_t<P>;
  using Tangent = P;
  static constexpr bool kHasTangents = true;

  /// a + t (b − a); t outside [0, 1] extrapolates along the line.
  P operator()(const P& a, const P& b, Scalar t) const noexcept { return a + (b - a) * t; }
  /// |b − a|, the chord length.
  Scalar distance(const P& a, const P& b) const noexcept { return norm(b - a); }
  /// b − a.
  Tangent tangent(const P& a, const P& b) const noexcept { return b - a; }
  /// a + v.
  P offset(const P& a, const Tangent& v) const noexcept { return a + v; }
};

/// The spherical interpolator on S^(N−1): the notes' SLERP (sphere.hpp). No tangents: a tangent
/// at one point of S^n is not a tangent at another without a transport, so Squad and
/// Kochanek–Bartels are offered on R^n and on the quaternions, not on S^n.
template <class P>
struct Slerp;

template <class T, std::size_t N>
struct Slerp<Vec<T, N>> {
  using Scalar = T;
  static constexpr bool kHasTangents = false;

  /// slerp(a, b, t), extrapolating along the great circle.
  Vec<T, N> operator()(const Vec<T, N>& a, const Vec<T, N>& b, T t) const noexcept { return slerp(a, b, t); }
  /// The great-circle angle.
  T distance(const Vec<T, N>& a, const Vec<T, N>& b) const noexcept { return sphere_angle(a, b); }
};

/// SLERP of unit quaternions with a fixed path choice. The default, QuatPath::kRaw, treats
/// control points as the notes do, as points of S^3: unflip them first (double_cover.hpp) when
/// they stand for rotations and neighbours should take the short way.
template <class T>
struct Slerp<Quat<T>> {
  using Scalar = T;
  using Tangent = Vec3<T>;
  static constexpr bool kHasTangents = true;
  QuatPath path = QuatPath::kRaw;

  /// slerp(a, b, t, path), extrapolating along the great circle. The series form
  /// (detail::slerp_by_series) is inlined into the spline's pyramid, where its independent nodes
  /// overlap in the processor.
  Quat<T> operator()(const Quat<T>& a, const Quat<T>& b, T t) const noexcept {
    if (path == QuatPath::kRaw) {
      Quat<T> r;
      return detail::slerp_by_series(a, b, t, r) ? r : detail::slerp_trigonometric(a, b, t, 0);
    }
    return slerp(a, b, t, path);
  }
  /// The geodesic distance on S^3 (sign-sensitive, as the raw path is).
  T distance(const Quat<T>& a, const Quat<T>& b) const noexcept { return geodesic_distance(a, b); }
  /// log(a⁻¹ b) in the half-angle convention of log_map: the body-frame vector from a to b.
  Tangent tangent(const Quat<T>& a, const Quat<T>& b) const noexcept { return log_map(conjugate(a) * b); }
  /// a exp(v), the inverse of tangent.
  Quat<T> offset(const Quat<T>& a, const Tangent& v) const noexcept { return a * exp_map(v); }
};

/// Lerp, then normalize: the same path as Slerp at a different speed; falls back to Slerp's
/// deterministic circle where the chord passes through the origin.
template <class P>
struct Nlerp;

template <class T, std::size_t N>
struct Nlerp<Vec<T, N>> {
  using Scalar = T;
  static constexpr bool kHasTangents = false;
  /// nlerp(a, b, t).
  Vec<T, N> operator()(const Vec<T, N>& a, const Vec<T, N>& b, T t) const noexcept { return nlerp(a, b, t); }
  /// The great-circle angle.
  T distance(const Vec<T, N>& a, const Vec<T, N>& b) const noexcept { return sphere_angle(a, b); }
};

template <class T>
struct Nlerp<Quat<T>> {
  using Scalar = T;
  static constexpr bool kHasTangents = false;
  QuatPath path = QuatPath::kRaw;
  /// nlerp(a, b, t, path).
  Quat<T> operator()(const Quat<T>& a, const Quat<T>& b, T t) const noexcept { return nlerp(a, b, t, path); }
  /// The geodesic distance on S^3.
  T distance(const Quat<T>& a, const Quat<T>& b) const noexcept { return geodesic_distance(a, b); }
};

namespace detail {

#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__)
#define QV_SLERP_PYRAMID_FMA 1
// Whether this processor has AVX2 and FMA (asked once).
inline bool processor_has_fma() noexcept {
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}

// Whether slerp_triangle_fma takes this pyramid: a triangle of degree ≤ 3 over its own points,
// on a processor with AVX2 and FMA.
template <class T>
bool fits_slerp_triangle_fma(const Pyramid<T>& pyramid, std::span<const Quat<T>> points) noexcept {
  return pyramid.kind() == Pyramid<T>::Kind::kTriangle && pyramid.degree() <= 3 &&
         points.size() == std::size_t(pyramid.degree()) + 1 && processor_has_fma();
}

// A triangle of raw-path slerps (degree ≤ 3) compiled for AVX2 + FMA, called only where the
// processor has them: the series' steps fuse their multiply-adds (half the length of its chains),
// the rest is evaluate_pyramid's own loop, unrolled for each degree.
template <int kDegree, class T>
[[gnu::target("avx2,fma")]] Quat<T> slerp_triangle_of_degree(const Pyramid<T>& pyramid, std::span<const Quat<T>> points,
                                                             T s) {
  Quat<T> level[kDegree + 1];
  for (int i = 0; i <= kDegree; ++i) level[i] = points[std::size_t(i)];
#pragma GCC unroll 3
  for (int r = 1; r <= kDegree; ++r)
#pragma GCC unroll 3
    for (int j = 0; j <= kDegree - r; ++j) {
      const auto n = pyramid.node(r, j);
      const T f = (s - n.a) / (n.b - n.a);
      Quat<T> q;
      if (!slerp_by_series(level[j], level[j + 1], f, q)) q = slerp_trigonometric(level[j], level[j + 1], f, 0);
      level[j] = q;
    }
  return level[0];
}

template <class T>
[[gnu::target("avx2,fma")]] Quat<T> slerp_triangle_fma(const Pyramid<T>& pyramid, std::span<const Quat<T>> points, T s) {
  switch (pyramid.degree()) {
    case 3: return slerp_triangle_of_degree<3>(pyramid, points, s);
    case 2: return slerp_triangle_of_degree<2>(pyramid, points, s);
    default: return slerp_triangle_of_degree<1>(pyramid, points, s);
  }
}

// Two such triangles side by side, level by level: the same operations as two calls of
// slerp_triangle_fma (so the same values, to the bit), with each level's slerps of the two
// written next to each other so that the processor overlaps their dependency chains. The
// degree is a constant here, so the levels unroll and stay in registers.
template <int kDegree, class T>
[[gnu::target("avx2,fma")]] void slerp_triangle_pair_of_degree(const Pyramid<T>& pyramid0,
                                                               std::span<const Quat<T>> points0, T s0,
                                                               const Pyramid<T>& pyramid1,
                                                               std::span<const Quat<T>> points1, T s1,
                                                               Quat<T>& out0, Quat<T>& out1) {
  Quat<T> level0[kDegree + 1], level1[kDegree + 1];
  for (int i = 0; i <= kDegree; ++i) {
    level0[i] = points0[std::size_t(i)];
    level1[i] = points1[std::size_t(i)];
  }
#pragma GCC unroll 3
  for (int r = 1; r <= kDegree; ++r)
#pragma GCC unroll 3
    for (int j = 0; j <= kDegree - r; ++j) {
      const auto n0 = pyramid0.node(r, j), n1 = pyramid1.node(r, j);
      const T f0 = (s0 - n0.a) / (n0.b - n0.a), f1 = (s1 - n1.a) / (n1.b - n1.a);
      Quat<T> q0, q1;
      const bool series0 = slerp_by_series(level0[j], level0[j + 1], f0, q0);
      const bool series1 = slerp_by_series(level1[j], level1[j + 1], f1, q1);
      if (!series0) q0 = slerp_trigonometric(level0[j], level0[j + 1], f0, 0);
      if (!series1) q1 = slerp_trigonometric(level1[j], level1[j + 1], f1, 0);
      level0[j] = q0;
      level1[j] = q1;
    }
  out0 = level0[0];
  out1 = level1[0];
}

template <class T>
[[gnu::target("avx2,fma")]] void slerp_triangle_pair_fma(const Pyramid<T>& pyramid0, std::span<const Quat<T>> points0,
                                                         T s0, const Pyramid<T>& pyramid1,
                                                         std::span<const Quat<T>> points1, T s1, Quat<T>& out0,
                                                         Quat<T>& out1) {
  switch (pyramid0.degree()) {
    case 3: return slerp_triangle_pair_of_degree<3>(pyramid0, points0, s0, pyramid1, points1, s1, out0, out1);
    case 2: return slerp_triangle_pair_of_degree<2>(pyramid0, points0, s0, pyramid1, points1, s1, out0, out1);
    default: return slerp_triangle_pair_of_degree<1>(pyramid0, points0, s0, pyramid1, points1, s1, out0, out1);
  }
}
#endif

}  // namespace detail

/// evaluate_pyramid (pyramid.hpp) for the quaternion slerp: the same construction, through a
/// path compiled for AVX2 + FMA where the processor has them (raw-path triangles of degree ≤ 3:
/// the cubic splines), the generic one elsewhere.
template <class T>
Quat<T> evaluate_pyramid(const Pyramid<T>& pyramid, std::span<const Quat<T>> points, T s, const Slerp<Quat<T>>& interp) {
#ifdef QV_SLERP_PYRAMID_FMA
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    if (interp.path == QuatPath::kRaw && detail::fits_slerp_triangle_fma(pyramid, points))
      return detail::slerp_triangle_fma(pyramid, points, s);
  }
#endif
  return evaluate_pyramid<Quat<T>, Slerp<Quat<T>>>(pyramid, points, s, interp);
}

/// evaluate_pyramid_pair (pyramid.hpp) for the quaternion slerp: two raw-path triangles of the
/// same degree ≤ 3 side by side through the AVX2 + FMA path where the processor has it (the
/// same values as two evaluate_pyramid calls), two separate evaluations elsewhere.
template <class T>
void evaluate_pyramid_pair(const Pyramid<T>& pyramid0, std::span<const Quat<T>> points0, T s0,
                           const Pyramid<T>& pyramid1, std::span<const Quat<T>> points1, T s1,
                           const Slerp<Quat<T>>& interp, Quat<T>& out0, Quat<T>& out1) {
#ifdef QV_SLERP_PYRAMID_FMA
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    if (interp.path == QuatPath::kRaw && detail::fits_slerp_triangle_fma(pyramid0, points0) &&
        detail::fits_slerp_triangle_fma(pyramid1, points1) && pyramid0.degree() == pyramid1.degree()) {
      detail::slerp_triangle_pair_fma(pyramid0, points0, s0, pyramid1, points1, s1, out0, out1);
      return;
    }
  }
#endif
  out0 = evaluate_pyramid(pyramid0, points0, s0, interp);
  out1 = evaluate_pyramid(pyramid1, points1, s1, interp);
}

}  // namespace qv
