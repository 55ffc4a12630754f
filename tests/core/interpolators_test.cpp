// interpolators.hpp: the interpolation policies one construction runs on — Lerp on R^n, Slerp on
// S^n and S^3, Nlerp — each hitting its ends, measuring distance as its knots need, and (where
// the space has them) tangent and offset inverse to each other.

#include "quatviz/core/interpolators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <array>
#include <numbers>
#include <random>
#include <span>
#include <type_traits>

#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/pyramid.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

TEST(Interpolators, LerpIsTheEuclideanSegment) {
  const Lerp<Vec3<double>> L;
  const Vec3<double> a{{1, 2, 3}}, b{{-1, 0, 5}};
  EXPECT_EQ(L(a, b, 0.0), a);
  EXPECT_EQ(L(a, b, 1.0), b);
  EXPECT_EQ(L(a, b, 0.5), (Vec3<double>{{0, 1, 4}}));
  EXPECT_EQ(L(a, b, -1.0), (Vec3<double>{{3, 4, 1}}));  // extrapolates along the line
  EXPECT_DOUBLE_EQ(L.distance(a, b), std::sqrt(12.0));
  EXPECT_EQ(L.offset(a, L.tangent(a, b)), b);
  static_assert(Lerp<Vec3<double>>::kHasTangents);
}

TEST(Interpolators, SlerpOnSpheresMovesAtConstantSpeed) {
  const Slerp<Vec3<double>> L;
  const Vec3<double> a{{1, 0, 0}}, b{{0, 1, 0}};
  EXPECT_NEAR(L.distance(a, b), std::numbers::pi / 2, 1e-15);
  for (double t : {0.25, 0.5, 0.75, 1.5}) {
    const Vec3<double> p = L(a, b, t);
    EXPECT_NEAR(norm(p), 1.0, 1e-15);
    EXPECT_NEAR(L.distance(a, p), t * std::numbers::pi / 2, 1e-14) << t;
  }
  static_assert(!Slerp<Vec3<double>>::kHasTangents);  // no transport between tangent planes of S^n
}

TEST(Interpolators, SlerpOnQuaternionsHasTangentsInverseToOffsets) {
  const Slerp<Quat<double>> L;
  const Quatd a = from_axis_angle(Vec3<double>{{0, 0, 1}}, 0.4), b = from_axis_angle(Vec3<double>{{1, 1, 0}}, 1.9);
  EXPECT_EQ(L(a, b, 0.0), a);
  EXPECT_LT(geodesic_distance(L(a, b, 1.0), b), 1e-15);
  EXPECT_NEAR(L.distance(a, b), geodesic_distance(a, b), 1e-15);
  const Vec3<double> v = L.tangent(a, b);
  EXPECT_LT(geodesic_distance(L.offset(a, v), b), 1e-15);
  // The tangent is the log of the relative rotation: half its angle is its length.
  EXPECT_NEAR(norm(v), geodesic_distance(a, b), 1e-15);
  static_assert(Slerp<Quat<double>>::kHasTangents);
}

TEST(Interpolators, NlerpHitsItsEndsAndStaysUnit) {
  const Nlerp<Quat<double>> L;
  const Quatd a = from_axis_angle(Vec3<double>{{0, 1, 0}}, 0.3), b = from_axis_angle(Vec3<double>{{1, 0, 1}}, 2.2);
  EXPECT_LT(geodesic_distance(L(a, b, 0.0), a), 1e-15);
  EXPECT_LT(geodesic_distance(L(a, b, 1.0), b), 1e-15);
  for (double t : {0.1, 0.5, 0.9}) EXPECT_NEAR(norm(L(a, b, t)), 1.0, 1e-15);
  // Not constant speed: the chord's midpoint is the arc's, its quarter points are not.
  EXPECT_LT(geodesic_distance(L(a, b, 0.5), slerp(a, b, 0.5, QuatPath::kRaw)), 1e-15);
  EXPECT_GT(geodesic_distance(L(a, b, 0.25), slerp(a, b, 0.25, QuatPath::kRaw)), 1e-3);
}

// The quaternion slerp's pyramid (the processor-specific path where it applies: a raw-path cubic
// triangle) is the generic construction: Catmull-Rom, Bezier and B-spline pyramids over
// independent random keys (any angle apart, each sign the one nearer its predecessor), at
// parameters inside and one step outside the segment, within `bound` of a reference: in float,
// both paths against the same construction in double from the same keys (the extrapolated
// levels' rounding: 3.4e-6 and 3.8e-6 rad seen); in double, the fast path against the generic
// one (the series' fused steps against the generic slerp: 7.8e-15 seen). The shortest path and
// squad's pyramid take the generic loop itself (equal).
template <class T>
void check_slerp_pyramid(double bound) {
  std::mt19937_64 rng(401);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  const Slerp<Quat<T>> raw{QuatPath::kRaw}, shortest{QuatPath::kShortest};
  // Bezier, uniform Catmull-Rom (Barry–Goldman over knots −1, 0, 1, 2), the uniform cubic B-spline.
  const auto make = [](auto zero) {
    using U = decltype(zero);
    return std::array<Pyramid<U>, 3>{Pyramid<U>::bernstein(3), Pyramid<U>::barry_goldman(U(-1), U(0), U(1), U(2)),
                                     Pyramid<U>::de_boor({U(-2), U(-1), U(0), U(1), U(2), U(3)})};
  };
  const auto pyramids = make(T(0));
  const auto pyramids_double = make(0.0);
  double worst_fast = 0, worst_generic = 0;
  for (int n = 0; n < 400; ++n) {
    std::array<Quat<T>, 4> p;
    p[0] = quat_cast<T>(normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)}));
    for (std::size_t k = 1; k < 4; ++k) {
      Quat<T> q = quat_cast<T>(normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)}));
      if (dot(q, p[k - 1]) < T(0)) q = -q;
      p[k] = q;
    }
    for (std::size_t i = 0; i < pyramids.size(); ++i) {
      const Pyramid<T>& pyramid = pyramids[i];
      const T s = T(u(rng));
      const std::span<const Quat<T>> pts(p.data(), 4);
      const Quat<double> fast = quat_cast<double>(evaluate_pyramid(pyramid, pts, s, raw));
      const Quat<double> generic = quat_cast<double>(evaluate_pyramid<Quat<T>, Slerp<Quat<T>>>(pyramid, pts, s, raw));
      if constexpr (std::is_same_v<T, float>) {
        std::array<Quat<double>, 4> pd;
        for (std::size_t k = 0; k < 4; ++k) pd[k] = quat_cast<double>(p[k]);
        const Quat<double> exact = evaluate_pyramid<Quat<double>, Slerp<Quat<double>>>(
            pyramids_double[i], std::span<const Quat<double>>(pd.data(), 4), double(s), Slerp<Quat<double>>{QuatPath::kRaw});
        worst_fast = std::max(worst_fast, rotation_angle(fast, exact));
        worst_generic = std::max(worst_generic, rotation_angle(generic, exact));
      } else {
        worst_fast = std::max(worst_fast, rotation_angle(fast, generic));
      }
      EXPECT_EQ(evaluate_pyramid(pyramid, pts, s, shortest), (evaluate_pyramid<Quat<T>, Slerp<Quat<T>>>(pyramid, pts, s, shortest)));
    }
  }
  EXPECT_LE(worst_fast, bound);
  if constexpr (std::is_same_v<T, float>) {
    EXPECT_LE(worst_generic, bound);
  }
}

TEST(Interpolators, QuaternionSlerpPyramidIsTheGenericConstruction) {
  check_slerp_pyramid<float>(1e-5);
  check_slerp_pyramid<double>(2e-14);
}

}  // namespace
}  // namespace qv
