// interpolators.hpp: the interpolation policies one construction runs on — Lerp on R^n, Slerp on
// S^n and S^3, Nlerp — each hitting its ends, measuring distance as its knots need, and (where
// the space has them) tangent and offset inverse to each other.

#include "quatviz/core/interpolators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <numbers>
#include <random>
#include <span>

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
// triangle) is the generic construction: Catmull-Rom, Bezier and B-spline pyramids over random
// keys up to a quarter turn apart on S^3, at parameters inside and one step outside the segment,
// within 4e-7 rad in float and 2e-15 in double of evaluate_pyramid's generic loop; the shortest
// path and squad's pyramid take the generic loop itself (equal).
template <class T>
void check_slerp_pyramid(double bound) {
  std::mt19937_64 rng(401);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  const Slerp<Quat<T>> raw{QuatPath::kRaw}, shortest{QuatPath::kShortest};
  // Bezier, uniform Catmull-Rom (Barry–Goldman over knots −1, 0, 1, 2), the uniform cubic B-spline.
  const Pyramid<T> pyramids[] = {Pyramid<T>::bernstein(3), Pyramid<T>::barry_goldman(T(-1), T(0), T(1), T(2)),
                                 Pyramid<T>::de_boor({T(-2), T(-1), T(0), T(1), T(2), T(3)})};
  double worst = 0;
  for (int n = 0; n < 400; ++n) {
    std::array<Quat<T>, 4> p;
    p[0] = quat_cast<T>(normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)}));
    for (std::size_t k = 1; k < 4; ++k) {
      Quat<T> q = quat_cast<T>(normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)}));
      if (dot(q, p[k - 1]) < T(0)) q = -q;
      p[k] = q;
    }
    for (const Pyramid<T>& pyramid : pyramids) {
      const T s = T(u(rng));
      const std::span<const Quat<T>> pts(p.data(), 4);
      const Quat<T> fast = evaluate_pyramid(pyramid, pts, s, raw);
      const Quat<T> generic = evaluate_pyramid<Quat<T>, Slerp<Quat<T>>>(pyramid, pts, s, raw);
      worst = std::max(worst, rotation_angle(quat_cast<double>(fast), quat_cast<double>(generic)));
      EXPECT_EQ(evaluate_pyramid(pyramid, pts, s, shortest), (evaluate_pyramid<Quat<T>, Slerp<Quat<T>>>(pyramid, pts, s, shortest)));
    }
  }
  EXPECT_LE(worst, bound);
}

TEST(Interpolators, QuaternionSlerpPyramidIsTheGenericConstruction) {
  check_slerp_pyramid<float>(4e-7);
  check_slerp_pyramid<double>(2e-15);
}

}  // namespace
}  // namespace qv
