// Quat<T>: the Hamilton algebra, storage order, and the active right-handed rotation.

#include "quatviz/core/quat.hpp"

#include <gtest/gtest.h>

#include "../support/generators.hpp"
#include "../support/typed.hpp"

namespace qv {
namespace {

using test::kEps;

QV_FLOATING_TEST_SUITE(QuatTest);

TYPED_TEST(QuatTest, HamiltonUnitsMultiplyAsHamiltonWrote) {
  using Q = Quat<TypeParam>;
  const Q one{1, 0, 0, 0}, i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  EXPECT_EQ(i * i, -one);
  EXPECT_EQ(j * j, -one);
  EXPECT_EQ(k * k, -one);
  EXPECT_EQ(i * j * k, -one);
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(j * i, -k);
  EXPECT_EQ(one * i, i);
}

TYPED_TEST(QuatTest, StorageIsScalarFirst) {
  using T = TypeParam;
  const Quat<T> a = Quat<T>::from_wxyz(1, 2, 3, 4);
  const Quat<T> b = Quat<T>::from_xyzw(2, 3, 4, 1);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.w, T(1));
  EXPECT_EQ(a.z, T(4));
  EXPECT_EQ(a.vec(), (Vec3<T>{{2, 3, 4}}));
  EXPECT_EQ(a.to_vec4(), (Vec4<T>{{1, 2, 3, 4}}));
  EXPECT_EQ(Quat<T>::identity(), Quat<T>::from_wxyz(1, 0, 0, 0));
  EXPECT_EQ(Quat<T>(), Quat<T>::identity());
}

TYPED_TEST(QuatTest, ProductIsAssociativeAndNormMultiplicative) {
  using T = TypeParam;
  std::mt19937_64 rng(11);
  for (int n = 0; n < 1000; ++n) {
    const Quat<T> a = test::random_unit<T>(rng) * T(2), b = test::random_unit<T>(rng) * T(0.5),
                  c = test::random_unit<T>(rng);
    EXPECT_LE(test::max_abs_diff((a * b) * c, a * (b * c)), 16 * kEps<T>);
    EXPECT_NEAR(norm(a * b), norm(a) * norm(b), 8 * kEps<T>);
    EXPECT_LE(test::max_abs_diff(conjugate(a * b), conjugate(b) * conjugate(a)), 8 * kEps<T>);
  }
}

TYPED_TEST(QuatTest, InverseAndNormalize) {
  using T = TypeParam;
  const Quat<T> q{1, 2, 3, 4};
  EXPECT_LE(test::max_abs_diff(q * inverse(q), Quat<T>::identity()), 8 * kEps<T>);
  EXPECT_LE(test::max_abs_diff(inverse(q) * q, Quat<T>::identity()), 8 * kEps<T>);
  EXPECT_NEAR(norm(normalized(q)), T(1), 2 * kEps<T>);
  EXPECT_TRUE(is_unit(normalized(q)));
  EXPECT_FALSE(is_unit(q));
  EXPECT_EQ(dot(q, q), T(30));
  EXPECT_EQ(squared_norm(q), T(30));
}

TYPED_TEST(QuatTest, ZeroAndNonFiniteAreRejectedByName) {
  using T = TypeParam;
  const Quat<T> zero{0, 0, 0, 0};
  EXPECT_THROW(normalized(zero), Error);
  EXPECT_THROW(inverse(zero), Error);
  EXPECT_THROW(normalized(Quat<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0, 0}), Error);
  try {
    (void)inverse(zero);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("invert"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(0, 0, 0, 0)"), std::string::npos) << e.what();
  }
}

// Active and right-handed: a quarter turn about ẑ carries x̂ to ŷ and ŷ to −x̂.
TYPED_TEST(QuatTest, RotationIsActiveAndRightHanded) {
  using T = TypeParam;
  const T h = std::sqrt(T(0.5));
  const Quat<T> qz{h, 0, 0, h};
  EXPECT_LE(test::max_abs_diff(rotate(qz, Vec3<T>{{1, 0, 0}}), Vec3<T>{{0, 1, 0}}), 4 * kEps<T>);
  EXPECT_LE(test::max_abs_diff(rotate(qz, Vec3<T>{{0, 1, 0}}), Vec3<T>{{-1, 0, 0}}), 4 * kEps<T>);
  const Quat<T> qx{h, h, 0, 0};
  EXPECT_LE(test::max_abs_diff(rotate(qx, Vec3<T>{{0, 1, 0}}), Vec3<T>{{0, 0, 1}}), 4 * kEps<T>);
  // rotate equals the sandwich q (0, v) q*, computed here by the product alone.
  std::mt19937_64 rng(12);
  for (int n = 0; n < 1000; ++n) {
    const Quat<T> q = test::random_unit<T>(rng);
    const Vec3<T> v = test::random_unit_vec3<T>(rng);
    const Quat<T> s = q * Quat<T>::pure(v) * conjugate(q);
    EXPECT_LE(test::max_abs_diff(rotate(q, v), s.vec()), 8 * kEps<T>);
    EXPECT_NEAR(s.w, T(0), 8 * kEps<T>);
  }
}

TEST(QuatToString, PrintsTheShortestDigitsThatReadBack) {
  EXPECT_EQ(to_string(Quatd{0.1, -2, 0, 1e-300}), "(0.1, -2, 0, 1e-300)");
  EXPECT_EQ(to_string(Quatd{1.0 / 3, 0, 0, 0}), "(0.3333333333333333, 0, 0, 0)");
}

}  // namespace
}  // namespace qv
