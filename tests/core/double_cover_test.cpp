// double_cover.hpp: canonical representatives, unflipping, and the two distances.

#include "quatviz/core/double_cover.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <numbers>
#include <vector>

#include "../support/generators.hpp"
#include "../support/typed.hpp"

namespace qv {
namespace {

using test::kEps;

QV_FLOATING_TEST_SUITE(DoubleCoverTest);

template <class T>
bool same_bits(const Quat<T>& a, const Quat<T>& b) {
  auto bits = [](T v) { return std::bit_cast<std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>(v); };
  return bits(a.w) == bits(b.w) && bits(a.x) == bits(b.x) && bits(a.y) == bits(b.y) && bits(a.z) == bits(b.z);
}

TYPED_TEST(DoubleCoverTest, CanonicalizeIsUniqueIncludingTiesAndNegativeZero) {
  using T = TypeParam;
  for (const Quat<T>& q : test::unit_quaternions<T>()) {
    const Quat<T> c = canonicalize(q);
    EXPECT_TRUE(same_bits(c, canonicalize(-q)));
    EXPECT_TRUE(c == q || c == -q);
    EXPECT_FALSE(std::signbit(c.w));
  }
  // Ties on w = ±0 are broken on x, then y, then z, and zeros come back as +0.0.
  EXPECT_TRUE(same_bits(canonicalize(Quat<T>{-0.0, -1, 0, 0}), Quat<T>{0, 1, 0, 0}));
  EXPECT_TRUE(same_bits(canonicalize(Quat<T>{0, -0.0, -1, 0}), Quat<T>{0, 0, 1, 0}));
  EXPECT_TRUE(same_bits(canonicalize(Quat<T>{-0.0, 0, -0.0, -1}), Quat<T>{0, 0, 0, 1}));
  EXPECT_TRUE(same_bits(canonicalize(Quat<T>{0, 0.6, -0.8, 0}), Quat<T>{0, 0.6, -0.8, 0}));
  EXPECT_TRUE(same_bits(canonicalize(Quat<T>{-1, -0.0, 0, 0}), Quat<T>{1, 0, 0, 0}));
}

TYPED_TEST(DoubleCoverTest, UnflipMakesNeighboursTakeTheShortWay) {
  using T = TypeParam;
  std::mt19937_64 rng(41);
  std::vector<Quat<T>> track;
  Quat<T> q = Quat<T>::identity();
  for (int i = 0; i < 200; ++i) {
    q = q * test::rotation_about(test::random_unit_vec3<T>(rng), 0.3);
    track.push_back(i % 3 == 0 ? -q : q);  // a sign flip on every third key
  }
  std::vector<Quat<T>> unflipped = track;
  unflip(std::span<Quat<T>>(unflipped));
  EXPECT_EQ(unflipped[0], track[0]);
  for (std::size_t i = 1; i < track.size(); ++i) {
    EXPECT_GE(dot(unflipped[i - 1], unflipped[i]), T(0));
    EXPECT_TRUE(unflipped[i] == track[i] || unflipped[i] == -track[i]);
  }
}

TYPED_TEST(DoubleCoverTest, RotationAngleIsSignBlindGeodesicDistanceIsNot) {
  using T = TypeParam;
  constexpr T kPi = std::numbers::pi_v<T>;
  for (const auto& [a, b] : test::unit_pairs<T>()) {
    EXPECT_NEAR(rotation_angle(a, b), rotation_angle(a, -b), 4 * kEps<T>);
    EXPECT_NEAR(geodesic_distance(a, b) + geodesic_distance(a, -b), kPi, 8 * kEps<T>);
    // The rotation angle is twice the shorter geodesic.
    EXPECT_NEAR(rotation_angle(a, b), 2 * std::min(geodesic_distance(a, b), geodesic_distance(a, -b)),
                16 * kEps<T>);
  }
  const Vec3<T> axis{{0, 0, 1}};
  for (long double theta : {1e-30L, 1e-8L, 0.5L, 3.0L, 3.14159L}) {
    const Quat<T> r = test::rotation_about(axis, theta);
    EXPECT_NEAR(double(rotation_angle(Quat<T>::identity(), r)), double(theta), double(4 * kEps<T> * T(theta)));
    EXPECT_NEAR(double(rotation_angle(Quat<T>::identity(), -r)), double(theta), double(4 * kEps<T> * T(theta)));
  }
  EXPECT_NEAR(geodesic_distance(Quat<T>::identity(), -Quat<T>::identity()), kPi, 2 * kEps<T>);
  EXPECT_EQ(rotation_angle(Quat<T>::identity(), -Quat<T>::identity()), T(0));
}

}  // namespace
}  // namespace qv
