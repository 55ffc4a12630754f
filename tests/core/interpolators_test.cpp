// interpolators.hpp: the interpolation policies one construction runs on — Lerp on R^n, Slerp on
// S^n and S^3, Nlerp — each hitting its ends, measuring distance as its knots need, and (where
// the space has them) tangent and offset inverse to each other.

#include "quatviz/core/interpolators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quatviz/core/double_cover.hpp"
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

}  // namespace
}  // namespace qv
