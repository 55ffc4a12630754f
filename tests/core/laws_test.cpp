// The laws of quatviz::core, one generic test per law, each run over thousands of random
// inputs and Eigen's adversarial list (tests/support/generators.hpp), for float and double.
// Every bound is stated in units of eps = numeric_limits<T>::epsilon() where it is a round-off
// bound, and in radians where it is an angle.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/generators.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/core.hpp"

namespace qv {
namespace {

using test::kEps;

QV_FLOATING_TEST_SUITE(Laws);

// |q| stays 1 under the product, exp_map and slerp: within 4 eps (a handful of roundings).
TYPED_TEST(Laws, UnitNormIsPreserved) {
  using T = TypeParam;
  const auto pairs = test::unit_pairs<T>();
  for (const auto& [a, b] : pairs) {
    EXPECT_NEAR(norm(a * b), T(1), 4 * kEps<T>);
    for (T t : {T(0.25), T(0.5), T(0.9), T(-0.5), T(1.5)})
      EXPECT_NEAR(norm(slerp(a, b, t, QuatPath::kRaw)), T(1), 4 * kEps<T>) << "t=" << t;
  }
  for (const Vec3<T>& v : test::exp_map_vectors<T>()) EXPECT_NEAR(norm(exp_map(v)), T(1), 4 * kEps<T>);
}

// exp(log q) = q for every unit q, within 8 eps per component (the atan2 angle carries ~1 ulp,
// and the axis is scaled by it).
TYPED_TEST(Laws, ExpOfLogIsIdentity) {
  using T = TypeParam;
  for (const Quat<T>& q : test::unit_quaternions<T>()) {
    EXPECT_LE(test::max_abs_diff(exp_map(log_map(q)), q), 8 * kEps<T>) << to_string(Quat<double>{q.w, q.x, q.y, q.z});
    EXPECT_LE(test::max_abs_diff(exp(log(q)), q), 8 * kEps<T>);
  }
}

// log(exp v) = v inside the principal ball |v| < π: relative error 8 eps of |v| plus an
// absolute floor, and the cone condition near |v| = π (cos|v| → −1 conditions the angle as
// eps/sin|v|, which for |v| ≤ 3.1 stays under 24 eps).
TYPED_TEST(Laws, LogOfExpIsIdentityInThePrincipalBall) {
  using T = TypeParam;
  for (const Vec3<T>& v : test::exp_map_vectors<T>()) {
    const Vec3<T> back = log_map(exp_map(v));
    const T scale = std::max(norm(v), std::numeric_limits<T>::min());
    EXPECT_LE(test::max_abs_diff(back, v), 24 * kEps<T> * scale) << "|v|=" << norm(v);
  }
}

// Rotating by q equals multiplying by its matrix: within 8 eps relative to |v|.
TYPED_TEST(Laws, RotationEqualsMatrixProduct) {
  using T = TypeParam;
  std::mt19937_64 rng(7);
  for (const Quat<T>& q : test::unit_quaternions<T>()) {
    const Vec3<T> v = test::random_unit_vec3<T>(rng) * T(3);
    EXPECT_LE(test::max_abs_diff(rotate(q, v), to_matrix(q) * v), 8 * kEps<T> * T(3));
  }
}

// The composition law: (a * b) applies b first, rotate(a * b, v) = rotate(a, rotate(b, v)).
TYPED_TEST(Laws, ProductAppliesRightFactorFirst) {
  using T = TypeParam;
  std::mt19937_64 rng(8);
  for (const auto& [a, b] : test::unit_pairs<T>()) {
    const Vec3<T> v = test::random_unit_vec3<T>(rng);
    EXPECT_LE(test::max_abs_diff(rotate(a * b, v), rotate(a, rotate(b, v))), 12 * kEps<T>);
    EXPECT_LE(test::max_abs_diff(to_matrix(a * b), to_matrix(a) * to_matrix(b)) , 12 * kEps<T>);
  }
}

// q and −q give one matrix, bit for bit (every entry is even in q).
TYPED_TEST(Laws, AntipodesGiveOneMatrix) {
  using T = TypeParam;
  for (const Quat<T>& q : test::unit_quaternions<T>()) EXPECT_EQ(to_matrix(q), to_matrix(-q));
}

// matrix → quat → matrix round-trips within 8 eps per entry, and quat → matrix → quat gives
// canonicalize(q) within 8 eps (as a rotation where |w| ≤ 8 eps).
TYPED_TEST(Laws, MatrixRoundTrips) {
  using T = TypeParam;
  for (const Quat<T>& q : test::unit_quaternions<T>()) {
    const Mat3<T> m = to_matrix(q);
    const Quat<T> back = from_matrix(m);
    // Where |w| is below the round-off of the conversion the canonical sign is itself round-off,
    // so the pair is compared as a rotation there; the result is canonical (w ≥ 0) always.
    if (std::abs(q.w) > 8 * kEps<T>)
      EXPECT_LE(test::max_abs_diff(back, canonicalize(q)), 8 * kEps<T>) << to_string(Quat<double>{q.w, q.x, q.y, q.z});
    else
      EXPECT_LE(test::rotation_diff(back, q), 8 * kEps<T>) << to_string(Quat<double>{q.w, q.x, q.y, q.z});
    EXPECT_FALSE(std::signbit(back.w));
    const Mat3<T> m2 = to_matrix(back);
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(m2.e[i], m.e[i], 8 * kEps<T>);
  }
}

// slerp hits its ends (a exactly at t = 0, b within 8 eps at t = 1), and moves at constant
// angular speed: over 16 equal steps of t, each step's angle equals θ/16 within 16 eps (an
// angle of a few ulps measured by sphere_angle) — on random, nearly identical, orthogonal and
// nearly antipodal pairs. Extrapolation keeps the speed: the step from t = 1 to 1 + 1/16 too.
TYPED_TEST(Laws, SlerpHitsEndsWithConstantAngularSpeed) {
  using T = TypeParam;
  for (const auto& [a, b] : test::unit_pairs<T>()) {
    EXPECT_EQ(slerp(a, b, T(0), QuatPath::kRaw), a);
    const T theta = geodesic_distance(a, b);
    // Exact antipodes define no great circle: their (documented) path is checked in sphere_test.
    if (theta > std::numbers::pi_v<T> - 64 * kEps<T>) continue;
    EXPECT_LE(test::max_abs_diff(slerp(a, b, T(1), QuatPath::kRaw), b), 8 * kEps<T>);
    constexpr int kSteps = 16;
    Quat<T> previous = a;
    for (int k = 1; k <= kSteps + 1; ++k) {
      const Quat<T> current = slerp(a, b, T(k) / T(kSteps), QuatPath::kRaw);
      EXPECT_NEAR(geodesic_distance(previous, current), theta / T(kSteps), 16 * kEps<T>) << "k=" << k;
      previous = current;
    }
  }
}

// Projection then lift is the identity: parallel within eps/|q0| (the square root's conditioning,
// capped where |q0| < sqrt(eps)), polar within 8 eps, for every unit quaternion but the south
// pole itself, whose image is the point at infinity (and lifts back to it).
TYPED_TEST(Laws, ProjectionThenLiftRoundTrips) {
  using T = TypeParam;
  for (const Quat<T>& q : test::unit_quaternions<T>()) {
    const Quat<T> parallel = parallel_lift_quat(parallel_project(q));
    const T bound = 4 * kEps<T> / std::max(std::abs(q.w), std::sqrt(kEps<T>));
    EXPECT_LE(std::abs(parallel.w - q.w), bound);
    EXPECT_EQ(std::signbit(parallel.w), std::signbit(q.w));
    EXPECT_EQ(parallel.vec(), q.vec());
    const Quat<T> polar = stereographic_lift_quat(stereographic_project(q));
    EXPECT_LE(test::max_abs_diff(polar, q), 8 * kEps<T>) << to_string(Quat<double>{q.w, q.x, q.y, q.z});
  }
}

}  // namespace
}  // namespace qv
