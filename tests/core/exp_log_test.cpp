// exp_log.hpp: the full exp/log of any quaternion, the notes' half-angle exp map, and pow.

#include "quatviz/core/exp_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "../support/generators.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/sphere.hpp"

namespace qv {
namespace {

using test::kEps;

QV_FLOATING_TEST_SUITE(ExpLogTest);

// The notes' half angle: exp_map(n̂ θ/2) is the rotation by θ about n̂.
TYPED_TEST(ExpLogTest, ExpMapUsesTheHalfAngle) {
  using T = TypeParam;
  constexpr T kPi = std::numbers::pi_v<T>;
  const Quat<T> q = exp_map(Vec3<T>{{0, 0, kPi / 4}});
  const Vec3<T> y = rotate(q, Vec3<T>{{1, 0, 0}});
  EXPECT_LE(test::max_abs_diff(y, Vec3<T>{{0, 1, 0}}), 4 * kEps<T>);
  EXPECT_LE(test::max_abs_diff(log_map(q), Vec3<T>{{0, 0, kPi / 4}}), 4 * kEps<T>);
  // exp_map is the full exp of the pure quaternion.
  std::mt19937_64 rng(31);
  for (const Vec3<T>& v : test::exp_map_vectors<T>()) {
    EXPECT_LE(test::max_abs_diff(exp_map(v), exp(Quat<T>::pure(v))), 2 * kEps<T>);
  }
}

// Full exp and log on non-unit quaternions: e^(w) scales, log's scalar part is ln|q|, and
// exp(log q) = q with relative error 16 eps.
TYPED_TEST(ExpLogTest, FullExpAndLogOfAnyQuaternion) {
  using T = TypeParam;
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> scale(0.01, 50.0);
  for (int n = 0; n < 2000; ++n) {
    const Quat<T> q = test::random_unit<T>(rng) * T(scale(rng));
    const Quat<T> l = log(q);
    EXPECT_NEAR(l.w, std::log(norm(q)), 4 * kEps<T> * std::max(T(1), std::abs(l.w)));
    EXPECT_LE(test::max_abs_diff(exp(l), q), 16 * kEps<T> * norm(q));
  }
  const Quat<T> e = exp(Quat<T>{1, 0, 0, 0});
  EXPECT_NEAR(e.w, std::numbers::e_v<T>, 2 * kEps<T>);
  EXPECT_EQ(e.x, T(0));
  // e^(π i) = −1 (Euler's identity in the quaternions).
  const Quat<T> minus_one = exp(Quat<T>{0, std::numbers::pi_v<T>, 0, 0});
  EXPECT_LE(test::max_abs_diff(minus_one, Quat<T>{-1, 0, 0, 0}), 4 * kEps<T>);
  // Where e^w alone overflows but every component of e^q is finite, the components are
  // accurate and zero ones stay zero: w just past ln(max), q⃗ = (0.7, 0, 0) and (2.4, 0, 0), whose
  // e^w cos|q⃗| and e^w sin|q⃗| are below the largest value, against long double.
  const T w = std::log(std::numeric_limits<T>::max()) + T(0.1);
  for (const T angle : {T(0.7), T(2.4)}) {
    const long double e_w = std::exp((long double)w);
    const T c = T(e_w * std::cos((long double)angle)), s = T(e_w * std::sin((long double)angle));
    if (!std::isfinite(c) || !std::isfinite(s)) continue;  // long double's own range is no wider
    const Quat<T> past = exp(Quat<T>{w, angle, 0, 0});
    EXPECT_NEAR(past.w / c, T(1), 8 * kEps<T>) << past.w;
    EXPECT_NEAR(past.x / s, T(1), 8 * kEps<T>) << past.x;
    EXPECT_EQ(past.y, T(0));
    EXPECT_EQ(past.z, T(0));
  }
  // A component beyond the largest value is an error that names the quaternion, never ∞.
  EXPECT_THROW((void)exp(Quat<T>{w + T(10), 0, 0, 0}), Error);
  EXPECT_THROW((void)exp(Quat<T>{w, T(1.57), 0, 0}), Error);  // e^w sin 1.57 > max
  try {
    (void)exp(Quat<T>{w + T(10), 0, 0, 0});
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("overflows"), std::string::npos) << error.what();
  }
  EXPECT_THROW((void)pow(Quat<T>{T(10), 0, 0, 0}, T(1e6)), Error);
  // Non-finite input is named, not turned into NaN.
  EXPECT_THROW((void)exp(Quat<T>{0, std::numeric_limits<T>::infinity(), 0, 0}), Error);
  EXPECT_THROW((void)exp(Quat<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0, 0}), Error);
}

// The branches: log of a negative real picks x̂; log of 0 and of non-finite input is an error.
TYPED_TEST(ExpLogTest, LogBranchesAndErrors) {
  using T = TypeParam;
  constexpr T kPi = std::numbers::pi_v<T>;
  const Quat<T> l = log(Quat<T>{-2, 0, 0, 0});
  EXPECT_NEAR(l.w, std::log(T(2)), 2 * kEps<T>);
  EXPECT_EQ(l.vec(), (Vec3<T>{{kPi, 0, 0}}));
  EXPECT_EQ(log_map(Quat<T>{-1, 0, 0, 0}), (Vec3<T>{{kPi, 0, 0}}));
  EXPECT_EQ(log_map(Quat<T>{-1, 0, 0, 0}) , log_map(Quat<T>{-1, -0.0, 0, 0}));
  EXPECT_EQ(log_map(Quat<T>::identity()), (Vec3<T>{}));
  EXPECT_EQ(log_map(Quat<T>{-0.0, 0, 0, 1}), (Vec3<T>{{0, 0, kPi / 2}}));
  EXPECT_THROW(log(Quat<T>{0, 0, 0, 0}), Error);
  EXPECT_THROW(log(Quat<T>{std::numeric_limits<T>::infinity(), 0, 0, 0}), Error);
  EXPECT_THROW(pow(Quat<T>{0, 0, 0, 0}, T(2)), Error);
}

// Eigen's small-angle list: |v| from 0.1 down to sqrt of the smallest normal (and a subnormal)
// survives exp then log with relative error 4 eps — no series cut-off, no underflow to 0.
TYPED_TEST(ExpLogTest, TinyAnglesKeepFullRelativeAccuracy) {
  using T = TypeParam;
  const Vec3<T> dir{{T(0.48), T(-0.6), T(0.64)}};
  for (T r = T(0.1); r > std::sqrt(std::numeric_limits<T>::min()); r /= T(3)) {
    const Vec3<T> v = dir * r;
    const Vec3<T> back = log_map(exp_map(v));
    EXPECT_LE(test::max_abs_diff(back, v), 4 * kEps<T> * r) << r;
  }
  const T subnormal = std::numeric_limits<T>::denorm_min() * T(1024);
  const Vec3<T> tiny{{subnormal, 0, 0}};
  EXPECT_EQ(log_map(exp_map(tiny)), tiny);
}

// Near θ = π (w → 0) and θ → 2π (w → −1) the atan2 form stays exact where acos would not:
// |log_map| is within 4 eps of the half angle θ/2 that built the quaternion.
TYPED_TEST(ExpLogTest, NearPiAndTwoPi) {
  using T = TypeParam;
  constexpr long double kPi = std::numbers::pi_v<long double>;
  const Vec3<T> axis{{0, T(0.6), T(0.8)}};
  for (long double d = 0.5L; d > 1e-30L; d /= 10) {
    for (long double theta : {kPi - d, kPi + d, 2 * kPi - d}) {
      const Quat<T> q = test::rotation_about(axis, theta);
      EXPECT_NEAR(double(norm(log_map(q))), double(theta / 2), double(4 * kEps<T> * T(theta)));
    }
  }
}

// pow: integer powers are products, pow(q, ½)² = q, and pow(q, t) is the raw slerp from 1.
TYPED_TEST(ExpLogTest, PowFollowsTheGreatCircleFromOne) {
  using T = TypeParam;
  std::mt19937_64 rng(33);
  for (int n = 0; n < 1000; ++n) {
    const Quat<T> q = test::random_unit<T>(rng);
    EXPECT_LE(test::max_abs_diff(pow(q, T(2)), q * q), 16 * kEps<T>);
    EXPECT_LE(test::max_abs_diff(pow(q, T(3)), q * q * q), 32 * kEps<T>);
    const Quat<T> root = pow(q, T(0.5));
    EXPECT_LE(test::max_abs_diff(root * root, q), 16 * kEps<T>);
    EXPECT_EQ(pow(q, T(0)), Quat<T>::identity());
    for (T t : {T(0.3), T(-0.4), T(1.7)})
      EXPECT_LE(test::max_abs_diff(pow(q, t), slerp(Quat<T>::identity(), q, t, QuatPath::kRaw)), 16 * kEps<T>);
  }
  const Quat<T> q2 = Quat<T>{1, 1, 0, 0};  // |q| = √2: pow scales the norm too
  EXPECT_NEAR(norm(pow(q2, T(2))), T(2), 8 * kEps<T>);
}

}  // namespace
}  // namespace qv
