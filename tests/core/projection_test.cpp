// projection.hpp: the spherical projection trick on S^1, S^2, S^3 — parallel projection with
// its hemisphere, its lift, and the polar (stereographic) projection with its inverse.

#include "quatviz/core/projection.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "../support/generators.hpp"
#include "../support/typed.hpp"

namespace qv {
namespace {

using test::kEps;

QV_FLOATING_TEST_SUITE(ProjectionTest);

// The notes' S^1 picture: (a, b) with a² + b² = 1 shows b; the upper and lower points share it.
TYPED_TEST(ProjectionTest, CircleNorthAndSouthShareAProjection) {
  using T = TypeParam;
  const T a = T(0.6), b = T(0.8);
  const auto up = parallel_project(Vec<T, 2>{{a, b}});
  const auto down = parallel_project(Vec<T, 2>{{-a, b}});
  EXPECT_EQ(up.vector, down.vector);
  EXPECT_EQ(up.hemisphere, Hemisphere::kNorth);
  EXPECT_EQ(down.hemisphere, Hemisphere::kSouth);
  EXPECT_LE(test::max_abs_diff(parallel_lift(up), Vec<T, 2>{{a, b}}), 2 * kEps<T>);
  EXPECT_LE(test::max_abs_diff(parallel_lift(down), Vec<T, 2>{{-a, b}}), 2 * kEps<T>);
  // Polar projection separates them: b/(1 + a) and b/(1 − a).
  EXPECT_NEAR(stereographic_project(Vec<T, 2>{{a, b}}).point[0], b / (1 + a), 2 * kEps<T>);
  // (a, b) rounded to T is a few ulps off the circle, where the two forms differ by that much.
  EXPECT_NEAR(stereographic_project(Vec<T, 2>{{-a, b}}).point[0], b / (1 - a), 8 * kEps<T>);
}

TYPED_TEST(ProjectionTest, HemisphereIsTheSignBitOfQ0) {
  using T = TypeParam;
  EXPECT_EQ(parallel_project(Quat<T>{-0.0, 1, 0, 0}).hemisphere, Hemisphere::kSouth);
  EXPECT_EQ(parallel_project(Quat<T>{0.0, 1, 0, 0}).hemisphere, Hemisphere::kNorth);
  const Quat<T> lifted = parallel_lift_quat(parallel_project(Quat<T>{-0.0, 1, 0, 0}));
  EXPECT_TRUE(std::signbit(lifted.w));
  EXPECT_EQ(lifted.x, T(1));
}

TYPED_TEST(ProjectionTest, ParallelLiftRejectsPointsOutsideTheBall) {
  using T = TypeParam;
  try {
    (void)parallel_lift(ParallelPoint<T, 3>{Vec3<T>{{1, 1, 0}}, Hemisphere::kNorth});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("1.414"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parallel_lift(ParallelPoint<T, 3>{Vec3<T>{{std::numeric_limits<T>::quiet_NaN(), 0, 0}}}), Error);
  // Within 16 eps of the unit sphere is round-off of an equator point: q0 = 0.
  const Vec<T, 4> equator = parallel_lift(ParallelPoint<T, 3>{Vec3<T>{{1 + 4 * kEps<T>, 0, 0}}});
  EXPECT_EQ(equator[0], T(0));
}

// The polar projection's landmarks: north pole → origin, equator → unit sphere, south pole →
// the point at infinity (flagged, never NaN), and back.
TYPED_TEST(ProjectionTest, PolarProjectionLandmarks) {
  using T = TypeParam;
  const auto north = stereographic_project(Quat<T>::identity());
  EXPECT_FALSE(north.at_infinity);
  EXPECT_EQ(north.point, (Vec3<T>{}));
  std::mt19937_64 rng(61);
  for (int n = 0; n < 200; ++n) {
    const Vec3<T> v = test::random_unit_vec3<T>(rng);
    EXPECT_NEAR(norm(stereographic_project(Quat<T>::pure(v)).point), T(1), 4 * kEps<T>);
  }
  const auto south = stereographic_project(Quat<T>{-1, 0, 0, 0});
  EXPECT_TRUE(south.at_infinity);
  for (T c : south.point) EXPECT_TRUE(std::isinf(c));
  EXPECT_EQ(stereographic_lift_quat(south), (Quat<T>{-1, 0, 0, 0}));
  // An infinite component lifts to the south pole too; a NaN is an error.
  EXPECT_EQ(stereographic_lift(Vec3<T>{{std::numeric_limits<T>::infinity(), 1, 0}}), (Vec4<T>{{-1, 0, 0, 0}}));
  EXPECT_THROW(stereographic_lift(Vec3<T>{{std::numeric_limits<T>::quiet_NaN(), 1, 0}}), Error);
  // Points of the northern hemisphere land inside the unit ball, southern ones outside.
  for (const Quat<T>& q : test::unit_quaternions<T>()) {
    const auto x = stereographic_project(q);
    if (x.at_infinity) continue;
    if (q.w > T(0)) {
      EXPECT_LT(norm(x.point), T(1) + 4 * kEps<T>);
    } else if (q.w < T(0)) {
      EXPECT_GT(norm(x.point), T(1) - 4 * kEps<T>);
    }
  }
}

// Near the south pole 1 + q0 cancels; the projection uses |q⃗|²/(1 − q0) instead. Against a
// long-double evaluation, the relative error stays at a few eps down to |q⃗| = 1e-20.
TYPED_TEST(ProjectionTest, PolarProjectionNearTheSouthPoleKeepsItsDigits) {
  using T = TypeParam;
  const Vec3<T> axis{{T(0.48), T(-0.6), T(0.64)}};
  for (long double s = 0.5L; s > 1e-20L; s /= 10) {
    const long double c = -std::sqrt(1 - s * s);
    const Quat<T> q{T(c), T(s * axis[0]), T(s * axis[1]), T(s * axis[2])};
    const auto x = stereographic_project(q);
    ASSERT_FALSE(x.at_infinity);
    for (std::size_t i = 0; i < 3; ++i) {
      const long double qi = (long double)(i == 0 ? q.x : i == 1 ? q.y : q.z);
      const long double r2 = (long double)q.x * q.x + (long double)q.y * q.y + (long double)q.z * q.z;
      const long double w = q.w;
      // 1 + w on the sphere through the T-rounded point, exact in long double.
      const long double expected = qi * (1 - w) / r2;
      EXPECT_NEAR(double(x.point[i] / expected), 1.0, double(8 * kEps<T>)) << double(s);
    }
  }
}

TYPED_TEST(ProjectionTest, RunTimeSizedSpansAndSizeErrors) {
  using T = TypeParam;
  const std::vector<T> p{T(0.6), T(0), T(0), T(0), T(0.8)};  // a point of S^4
  std::vector<T> out(4), back(5);
  EXPECT_EQ(parallel_project<T>(p, std::span<T>(out)), Hemisphere::kNorth);
  EXPECT_EQ(out[3], T(0.8));
  parallel_lift<T>(out, Hemisphere::kNorth, std::span<T>(back));
  EXPECT_NEAR(back[0], T(0.6), 4 * kEps<T>);
  EXPECT_FALSE(stereographic_project<T>(p, std::span<T>(out)));
  EXPECT_NEAR(out[3], T(0.5), 2 * kEps<T>);
  stereographic_lift<T>(out, false, std::span<T>(back));
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(back[i], p[i], 4 * kEps<T>);
  std::vector<T> wrong(3);
  EXPECT_THROW(parallel_project<T>(p, std::span<T>(wrong)), Error);
  EXPECT_THROW(stereographic_project<T>(p, std::span<T>(wrong)), Error);
  EXPECT_THROW(parallel_lift<T>(out, Hemisphere::kNorth, std::span<T>(wrong)), Error);
  EXPECT_THROW(stereographic_lift<T>(out, false, std::span<T>(wrong)), Error);
}

}  // namespace
}  // namespace qv
