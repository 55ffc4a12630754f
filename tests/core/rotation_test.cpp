// rotation.hpp: frames, matrix conversion (with its errors), axis-angle, rotation vectors and
// Euler angles in all 24 conventions, including gimbal lock.

#include "quatviz/core/rotation.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "../support/generators.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/double_cover.hpp"

namespace qv {
namespace {

using test::kEps;

QV_FLOATING_TEST_SUITE(RotationTest);

// The elementary rotation matrix about axis 0/1/2, written out from the textbook, independent
// of the quaternion code.
template <class T>
Mat3<T> elementary(int axis, T a) {
  const T c = std::cos(a), s = std::sin(a);
  switch (axis) {
    case 0: return Mat3<T>{{1, 0, 0, 0, c, -s, 0, s, c}};
    case 1: return Mat3<T>{{c, 0, s, 0, 1, 0, -s, 0, c}};
    default: return Mat3<T>{{c, -s, 0, s, c, 0, 0, 0, 1}};
  }
}

template <class T>
std::string describe(const Mat3<T>& m) {
  std::string s;
  for (T v : m.e) s += std::to_string(double(v)) + " ";
  return s;
}

TYPED_TEST(RotationTest, FrameColumnsAreTheRotatedAxes) {
  using T = TypeParam;
  std::mt19937_64 rng(21);
  for (int n = 0; n < 500; ++n) {
    const Quat<T> q = test::random_unit<T>(rng);
    const Mat3<T> m = to_matrix(q);
    EXPECT_LE(orthonormality_error(m), 8 * kEps<T>);
    EXPECT_NEAR(determinant(m), T(1), 8 * kEps<T>);
    for (std::size_t c = 0; c < 3; ++c) {
      Vec3<T> e{};
      e[c] = T(1);
      EXPECT_LE(test::max_abs_diff(m.column(c), rotate(q, e)), 8 * kEps<T>);
    }
  }
  // A non-unit quaternion gives the rotation of its normalization.
  const Quat<T> q{2, 0, 0, 2};
  EXPECT_LE(test::max_abs_diff(to_matrix(q), elementary<T>(2, std::numbers::pi_v<T> / 2)), 4 * kEps<T>);
}

TYPED_TEST(RotationTest, FromMatrixRejectsWhatIsNotARotation) {
  using T = TypeParam;
  const Mat3<T> reflection{{1, 0, 0, 0, 1, 0, 0, 0, -1}};
  const Mat3<T> singular{{1, 0, 0, 0, 1, 0, 0, 0, 0}};
  const Mat3<T> sheared{{1, T(0.1), 0, 0, 1, 0, 0, 0, 1}};
  Mat3<T> with_nan = Mat3<T>::identity();
  with_nan(1, 2) = std::numeric_limits<T>::quiet_NaN();
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { (void)from_matrix(reflection); }).find("reflection"), std::string::npos);
  EXPECT_NE(message([&] { (void)from_matrix(reflection, MatrixRepair::kNearestRotation); }).find("reflection"),
            std::string::npos);
  EXPECT_NE(message([&] { (void)from_matrix(singular); }).find("singular"), std::string::npos);
  EXPECT_NE(message([&] { (void)from_matrix(with_nan); }).find("NaN"), std::string::npos);
  const std::string shear = message([&] { (void)from_matrix(sheared); });
  EXPECT_NE(shear.find("not orthonormal"), std::string::npos) << shear;
  EXPECT_NE(shear.find("0.1"), std::string::npos) << shear;
}

// The repair is the orthogonal polar factor: orthonormal, det +1, and Rᵀ M symmetric positive
// definite (the characterisation of the polar factor); for a slightly perturbed rotation it is
// within the perturbation of the original.
TYPED_TEST(RotationTest, NearestRotationIsThePolarFactor) {
  using T = TypeParam;
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  for (int n = 0; n < 300; ++n) {
    const Quat<T> q = test::random_unit<T>(rng);
    Mat3<T> m = to_matrix(q);
    for (T& v : m.e) v += T(noise(rng));
    const Mat3<T> r = nearest_rotation(m);
    EXPECT_LE(orthonormality_error(r), 16 * kEps<T>) << describe(m);
    EXPECT_NEAR(determinant(r), T(1), 16 * kEps<T>);
    const Mat3<T> s = transpose(r) * m;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) EXPECT_NEAR(s(i, j), s(j, i), 64 * kEps<T>);
    EXPECT_GT(s(0, 0), T(0));
    EXPECT_GT(determinant(s), T(0));
    EXPECT_LE(test::rotation_diff(from_matrix(m, MatrixRepair::kNearestRotation), q), T(0.1));
  }
}

TYPED_TEST(RotationTest, AxisAngleKeepsTheSignOfQ) {
  using T = TypeParam;
  constexpr T kPi = std::numbers::pi_v<T>;
  const Vec3<T> axis{{0, 3, 4}};  // not unit: from_axis_angle normalizes it
  const Quat<T> q = from_axis_angle(axis, kPi / 3);
  EXPECT_NEAR(q.w, std::cos(kPi / 6), 2 * kEps<T>);
  EXPECT_NEAR(q.y, T(0.6) * std::sin(kPi / 6), 2 * kEps<T>);
  EXPECT_NEAR(q.z, T(0.8) * std::sin(kPi / 6), 2 * kEps<T>);
  const AxisAngle<T> aa = to_axis_angle(q);
  EXPECT_NEAR(aa.angle, kPi / 3, 4 * kEps<T>);
  EXPECT_LE(test::max_abs_diff(aa.axis, Vec3<T>{{0, T(0.6), T(0.8)}}), 4 * kEps<T>);
  const AxisAngle<T> neg = to_axis_angle(-q);  // the other point of S^3: 2π − θ about −n̂
  EXPECT_NEAR(neg.angle, 2 * kPi - kPi / 3, 8 * kEps<T>);
  EXPECT_LE(test::max_abs_diff(neg.axis, Vec3<T>{{0, T(-0.6), T(-0.8)}}), 4 * kEps<T>);
  EXPECT_EQ(to_axis_angle(Quat<T>::identity()).angle, T(0));
  EXPECT_EQ(to_axis_angle(Quat<T>::identity()).axis, (Vec3<T>{{1, 0, 0}}));
  EXPECT_NEAR(to_axis_angle(-Quat<T>::identity()).angle, 2 * kPi, 2 * kEps<T>);
  EXPECT_EQ(from_axis_angle(Vec3<T>{}, T(0)), Quat<T>::identity());
  EXPECT_THROW(from_axis_angle(Vec3<T>{}, T(1)), Error);
  EXPECT_THROW(from_axis_angle(axis, std::numeric_limits<T>::infinity()), Error);
  // Tiny angles down to sqrt of the smallest normal keep their axis and full relative accuracy.
  for (T theta = T(0.1); theta > std::sqrt(std::numeric_limits<T>::min()); theta /= T(10)) {
    const AxisAngle<T> small = to_axis_angle(from_axis_angle(axis, theta));
    EXPECT_NEAR(small.angle / theta, T(1), 4 * kEps<T>) << theta;
    EXPECT_LE(test::max_abs_diff(small.axis, Vec3<T>{{0, T(0.6), T(0.8)}}), 4 * kEps<T>);
  }
}

TYPED_TEST(RotationTest, RotationVectorIsSignBlind) {
  using T = TypeParam;
  constexpr T kPi = std::numbers::pi_v<T>;
  std::mt19937_64 rng(23);
  for (int n = 0; n < 1000; ++n) {
    const Quat<T> q = test::random_unit<T>(rng);
    const Vec3<T> r = to_rotation_vector(q);
    EXPECT_LE(test::max_abs_diff(r, to_rotation_vector(-q)), 16 * kEps<T>);
    EXPECT_LE(norm(r), kPi * (1 + 4 * kEps<T>));
    EXPECT_LE(test::rotation_diff(from_rotation_vector(r), q), 8 * kEps<T>);
  }
  const Vec3<T> quarter = to_rotation_vector(from_axis_angle(Vec3<T>{{1, 0, 0}}, kPi / 2));
  EXPECT_LE(test::max_abs_diff(quarter, Vec3<T>{{kPi / 2, 0, 0}}), 4 * kEps<T>);
}

TEST(EulerSequence, ParsesTheTwentyFourConventionsAndRejectsTheRest) {
  const auto all = all_euler_sequences();
  for (const EulerSequence& s : all) EXPECT_EQ(EulerSequence::parse(s.name()), s);
  EXPECT_EQ(EulerSequence::parse("XYZ").intrinsic, true);
  EXPECT_EQ(EulerSequence::parse("zxz").intrinsic, false);
  EXPECT_TRUE(EulerSequence::parse("ZXZ").is_proper());
  EXPECT_FALSE(EulerSequence::parse("zyx").is_proper());
  for (const char* bad : {"XXY", "xYz", "XY", "XYZW", "abc", "XZZ", ""}) {
    try {
      (void)EulerSequence::parse(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("\"") + bad + "\""), std::string::npos) << e.what();
    }
  }
}

// from_euler against products of textbook matrices: intrinsic "XYZ" is Rx Ry Rz, extrinsic
// "xyz" is Rz Ry Rx, for every sequence.
TYPED_TEST(RotationTest, FromEulerMatchesMatrixProducts) {
  using T = TypeParam;
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (const EulerSequence& seq : all_euler_sequences()) {
    for (int n = 0; n < 50; ++n) {
      const Vec3<T> a{{T(angle(rng)), T(angle(rng)), T(angle(rng))}};
      const Mat3<T> r1 = elementary(seq.axes[0], a[0]), r2 = elementary(seq.axes[1], a[1]),
                    r3 = elementary(seq.axes[2], a[2]);
      const Mat3<T> expected = seq.intrinsic ? r1 * r2 * r3 : r3 * r2 * r1;
      EXPECT_LE(test::max_abs_diff(to_matrix(from_euler(seq, a)), expected), 16 * kEps<T>) << seq.name();
    }
  }
}

// to_euler inverts from_euler for every convention on random rotations, with the angles in
// their documented ranges, and reports no gimbal lock away from the singular middle angles.
TYPED_TEST(RotationTest, ToEulerRoundTripsInEveryConvention) {
  using T = TypeParam;
  constexpr T kPi = std::numbers::pi_v<T>;
  for (const EulerSequence& seq : all_euler_sequences()) {
    for (const Quat<T>& q : test::unit_quaternions<T>(25)) {
      const EulerAngles<T> e = to_euler(q, seq);
      for (std::size_t i : {0u, 2u}) {
        EXPECT_LE(std::abs(e.angles[i]), kPi * (1 + kEps<T>));
      }
      if (seq.is_proper()) {
        EXPECT_GE(e.angles[1], T(0));
        EXPECT_LE(e.angles[1], kPi * (1 + kEps<T>));
      } else {
        EXPECT_LE(std::abs(e.angles[1]), kPi / 2 * (1 + kEps<T>));
      }
      // Near the singularity the split of the free angle is conditioned as eps/d, d the middle
      // angle's distance from it. Below the threshold the lock branch merges the first and third
      // angles, which is exact at d = 0 and off by at most d (≤ the threshold) beside it.
      const T d = seq.is_proper() ? std::min(e.angles[1], kPi - e.angles[1]) : kPi / 2 - std::abs(e.angles[1]);
      const T bound = e.gimbal_lock ? default_gimbal_lock_threshold<T>() + 16 * kEps<T>
                                    : 16 * kEps<T> * (T(1) + T(1) / d);
      EXPECT_EQ(e.gimbal_lock, d <= default_gimbal_lock_threshold<T>() * (1 + 4 * kEps<T>)) << seq.name();
      EXPECT_LE(test::rotation_diff(from_euler(seq, e.angles), q), bound) << seq.name();
      EXPECT_EQ(to_euler(-q, seq).gimbal_lock, e.gimbal_lock);
    }
  }
}

// Gimbal lock: a middle angle at the singular value (±π/2 Tait-Bryan, 0 or π proper) is
// detected, the third angle is set to 0, and the angles still give the same rotation.
TYPED_TEST(RotationTest, GimbalLockIsDetectedAndReported) {
  using T = TypeParam;
  constexpr T kPi = std::numbers::pi_v<T>;
  for (const EulerSequence& seq : all_euler_sequences()) {
    const std::array<T, 2> singular = seq.is_proper() ? std::array<T, 2>{T(0), kPi}
                                                      : std::array<T, 2>{kPi / 2, -kPi / 2};
    for (T middle : singular) {
      const Vec3<T> a{{T(0.3), middle, T(-0.7)}};
      const Quat<T> q = from_euler(seq, a);
      const EulerAngles<T> e = to_euler(q, seq);
      EXPECT_TRUE(e.gimbal_lock) << seq.name() << " middle=" << middle;
      EXPECT_EQ(e.angles[2], T(0)) << seq.name();
      EXPECT_LE(test::rotation_diff(from_euler(seq, e.angles), q), 64 * kEps<T>) << seq.name();
    }
    const Quat<T> free = from_euler(seq, Vec3<T>{{T(0.3), seq.is_proper() ? T(1) : T(0.5), T(-0.7)}});
    EXPECT_FALSE(to_euler(free, seq).gimbal_lock) << seq.name();
  }
}

// Intrinsic "XYZ" angles are extrinsic "zyx" angles in reverse order (the same product).
TYPED_TEST(RotationTest, IntrinsicIsReversedExtrinsic) {
  using T = TypeParam;
  const Vec3<T> a{{T(0.4), T(-1.1), T(2.5)}};
  const Quat<T> intrinsic = from_euler(EulerSequence::parse("XYZ"), a);
  const Quat<T> extrinsic = from_euler(EulerSequence::parse("zyx"), Vec3<T>{{a[2], a[1], a[0]}});
  EXPECT_LE(test::max_abs_diff(intrinsic, extrinsic), 4 * kEps<T>);
}

}  // namespace
}  // namespace qv
