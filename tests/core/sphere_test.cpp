// sphere.hpp: the notes' SLERP on S^(n−1) for any n, fixed and run-time sized, its branches
// (identical, antipodal, extrapolation), nlerp, and the quaternion path choice.

#include "quatviz/core/sphere.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

#include "../support/generators.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

using test::kEps;

QV_FLOATING_TEST_SUITE(SphereTest);

template <class T, std::size_t N>
Vec<T, N> random_point(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec<double, N> v;
  for (double& c : v) c = g(rng);
  v = v / norm(v);
  Vec<T, N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = T(v[i]);
  return r;
}

// The notes' formula n̂1 sin((1−t)θ)/sin θ + n̂2 sin(tθ)/sin θ evaluated in long double:
// the reference wherever sin θ is not small.
template <class T, std::size_t N>
Vec<T, N> notes_slerp(const Vec<T, N>& a, const Vec<T, N>& b, long double t) {
  long double c = 0;
  for (std::size_t i = 0; i < N; ++i) c += (long double)a[i] * b[i];
  const long double theta = std::acos(std::clamp(c, -1.0L, 1.0L));
  const long double wa = std::sin((1 - t) * theta) / std::sin(theta), wb = std::sin(t * theta) / std::sin(theta);
  Vec<T, N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = T(wa * a[i] + wb * b[i]);
  return r;
}

template <class T, std::size_t N>
void check_against_notes_formula(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int n = 0; n < 500; ++n) {
    const Vec<T, N> a = random_point<T, N>(rng), b = random_point<T, N>(rng);
    if (sphere_angle(a, b) > T(3.0) || sphere_angle(a, b) < T(0.01)) continue;
    for (long double t : {0.0L, 0.1L, 0.5L, 0.77L, 1.0L, -0.3L, 1.4L}) {
      EXPECT_LE(test::max_abs_diff(slerp(a, b, T(t)), notes_slerp(a, b, t)), 32 * kEps<T>) << "N=" << N;
      EXPECT_NEAR(norm(slerp(a, b, T(t))), T(1), 4 * kEps<T>);
    }
  }
}

// The same code serves S^1, S^2, S^3 and beyond (the notes: "in any dimension").
TYPED_TEST(SphereTest, MatchesTheNotesFormulaInAnyDimension) {
  using T = TypeParam;
  check_against_notes_formula<T, 2>(51);
  check_against_notes_formula<T, 3>(52);
  check_against_notes_formula<T, 4>(53);
  check_against_notes_formula<T, 7>(54);
}

TYPED_TEST(SphereTest, RunTimeSizedMatchesFixedSize) {
  using T = TypeParam;
  std::mt19937_64 rng(55);
  const Vec<T, 10> a = random_point<T, 10>(rng), b = random_point<T, 10>(rng);
  std::vector<T> out(10);
  slerp<T>(a.span(), b.span(), T(0.3), std::span<T>(out));
  const Vec<T, 10> fixed = slerp(a, b, T(0.3));
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(out[i], fixed[i]);
  nlerp<T>(a.span(), b.span(), T(0.3), std::span<T>(out));
  const Vec<T, 10> fixed_n = nlerp(a, b, T(0.3));
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(out[i], fixed_n[i]);
  EXPECT_EQ(sphere_angle<T>(a.span(), b.span()), sphere_angle(a, b));
  std::vector<T> wrong(9);
  EXPECT_THROW(slerp<T>(a.span(), b.span(), T(0.3), std::span<T>(wrong)), Error);
  EXPECT_THROW(sphere_angle<T>(a.span(), std::span<const T>(wrong)), Error);
  std::vector<T> alias(a.begin(), a.end());
  EXPECT_THROW(slerp<T>(std::span<const T>(alias), b.span(), T(0.3), std::span<T>(alias)), Error);
}

// t outside [0, 1] continues along the same great circle at the same speed: the point at t
// is at angle |t| θ from a and stays in the plane of a and b.
TYPED_TEST(SphereTest, ExtrapolatesAlongTheGreatCircle) {
  using T = TypeParam;
  std::mt19937_64 rng(56);
  for (int n = 0; n < 500; ++n) {
    const Vec<T, 3> a = random_point<T, 3>(rng), b = random_point<T, 3>(rng);
    const T theta = sphere_angle(a, b);
    const Vec<T, 3> normal = normalized(cross(a, b));
    for (T t : {T(-0.4), T(1.3), T(2.0)}) {
      const Vec<T, 3> p = slerp(a, b, t);
      EXPECT_NEAR(dot(p, normal), T(0), 16 * kEps<T>);
      const T expected = std::fmod(std::abs(t) * theta, 2 * std::numbers::pi_v<T>);
      const T wrapped = expected > std::numbers::pi_v<T> ? 2 * std::numbers::pi_v<T> - expected : expected;
      EXPECT_NEAR(sphere_angle(a, p), wrapped, 32 * kEps<T>);
    }
  }
}

// Identical inputs: the point stays put for every t (the limit θ → 0), never NaN.
TYPED_TEST(SphereTest, IdenticalInputsStayPut) {
  using T = TypeParam;
  std::mt19937_64 rng(57);
  for (int n = 0; n < 100; ++n) {
    const Vec<T, 4> a = random_point<T, 4>(rng);
    for (T t : {T(0), T(0.5), T(1), T(-3), T(7)}) EXPECT_LE(test::max_abs_diff(slerp(a, a, t), a), 4 * kEps<T>);
    EXPECT_LE(test::max_abs_diff(nlerp(a, a, T(0.5)), a), 4 * kEps<T>);
  }
}

// Antipodal inputs: the documented deterministic half circle through a and the unit vector
// made from e_k, k the index of a's smallest |a_k|: at t = ½ it is that perpendicular, at
// t = 1 it is −a = b, and it moves at constant speed π.
TYPED_TEST(SphereTest, AntipodalInputsTakeTheDocumentedHalfCircle) {
  using T = TypeParam;
  const Vec<T, 3> a{{T(0.6), T(0), T(0.8)}};  // smallest |a_k| is k = 1: the circle through ŷ
  const Vec<T, 3> b = -a;
  EXPECT_LE(test::max_abs_diff(slerp(a, b, T(0.5)), Vec<T, 3>{{0, 1, 0}}), 4 * kEps<T>);
  EXPECT_LE(test::max_abs_diff(slerp(a, b, T(1)), b), 4 * kEps<T>);
  EXPECT_LE(test::max_abs_diff(nlerp(a, b, T(0.5)), Vec<T, 3>{{0, 1, 0}}), 4 * kEps<T>);
  for (int k = 1; k <= 8; ++k)
    EXPECT_NEAR(sphere_angle(slerp(a, b, T(k - 1) / 8), slerp(a, b, T(k) / 8)), std::numbers::pi_v<T> / 8,
                16 * kEps<T>);
  // Nearly antipodal pairs, down to a few ulps apart, give unit results and never NaN.
  std::mt19937_64 rng(58);
  for (const auto& [qa, qb] : test::unit_pairs<T>()) {
    for (T t : {T(0.25), T(0.5), T(0.75)}) {
      const Quat<T> r = slerp(qa, qb, t, QuatPath::kRaw);
      EXPECT_TRUE(std::isfinite(r.w) && std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z));
      EXPECT_NEAR(norm(r), T(1), 4 * kEps<T>);
    }
  }
}

// nlerp follows slerp's great circle (same plane, between the ends), at a different speed.
TYPED_TEST(SphereTest, NlerpSharesThePathNotTheSpeed) {
  using T = TypeParam;
  std::mt19937_64 rng(59);
  for (int n = 0; n < 300; ++n) {
    const Vec<T, 3> a = random_point<T, 3>(rng), b = random_point<T, 3>(rng);
    const T theta = sphere_angle(a, b);
    if (theta > T(3)) continue;
    const Vec<T, 3> p = nlerp(a, b, T(0.25));
    EXPECT_NEAR(dot(p, normalized(cross(a, b))), T(0), 16 * kEps<T>);
    EXPECT_NEAR(sphere_angle(a, p) + sphere_angle(p, b), theta, 16 * kEps<T>);
    EXPECT_NEAR(norm(p), T(1), 4 * kEps<T>);
    if (theta > T(0.5)) {
      EXPECT_GT(std::abs(sphere_angle(a, p) - theta / 4), T(1e-4));
    }
  }
}

// kShortest turns by at most π as a rotation; kRaw follows the points as given.
TYPED_TEST(SphereTest, QuaternionPathChoice) {
  using T = TypeParam;
  constexpr T kPi = std::numbers::pi_v<T>;
  std::mt19937_64 rng(60);
  for (int n = 0; n < 500; ++n) {
    const Quat<T> a = test::random_unit<T>(rng), b = test::random_unit<T>(rng);
    const Quat<T> mid_raw = slerp(a, b, T(0.5), QuatPath::kRaw);
    const Quat<T> mid_short = slerp(a, b, T(0.5), QuatPath::kShortest);
    EXPECT_NEAR(geodesic_distance(a, mid_raw), geodesic_distance(a, b) / 2, 16 * kEps<T>);
    EXPECT_NEAR(rotation_angle(a, mid_short), rotation_angle(a, b) / 2, 64 * kEps<T>);
    EXPECT_LE(rotation_angle(a, mid_short), kPi / 2 + 16 * kEps<T>);
    if (dot(a, b) < T(0)) {
      EXPECT_LE(test::max_abs_diff(slerp(a, b, T(1), QuatPath::kShortest), -b), 8 * kEps<T>);
      EXPECT_LE(test::max_abs_diff(slerp(a, b, T(1), QuatPath::kRaw), b), 8 * kEps<T>);
    }
    EXPECT_LE(test::max_abs_diff(nlerp(a, b, T(0.5), QuatPath::kShortest), mid_short), 8 * kEps<T>);
  }
}

// Extra spins (GLM's k): each adds a full 2π turn of the object; the end is the same rotation.
TYPED_TEST(SphereTest, ExtraSpinsAddFullTurns) {
  using T = TypeParam;
  constexpr T kPi = std::numbers::pi_v<T>;
  const Quat<T> a = Quat<T>::identity();
  const Quat<T> b = test::rotation_about(Vec3<T>{{0, 0, 1}}, 0.5);
  for (int spins = 0; spins <= 3; ++spins) {
    const Quat<T> end = slerp(a, b, T(1), QuatPath::kShortest, spins);
    EXPECT_LE(test::rotation_diff(end, b), 8 * kEps<T>) << spins;
    // The total angle on S^3 is θ + kπ, travelled at constant speed.
    const T total = T(0.25) + T(spins) * kPi;
    const Quat<T> quarter = slerp(a, b, T(0.25), QuatPath::kShortest, spins);
    EXPECT_NEAR(to_axis_angle(quarter).angle / 2, std::fmod(total / 4, 2 * kPi), 32 * kEps<T>) << spins;
  }
  // Identical ends with spins turn about the documented perpendicular, a whole turn.
  const Quat<T> whole = slerp(a, a, T(0.5), QuatPath::kRaw, 2);
  EXPECT_LE(test::max_abs_diff(whole, -a), 8 * kEps<T>);
}

// Eberly's series one pair at a time (detail::eberly_pair, the scalar slerp's on arcs within its
// reach: θ ≤ π/4 in float, π/8 in double): both coefficients against sin((1 − s)θ)/sin θ and
// sin(sθ)/sin θ in long double on random arcs (a tenth of them 1e-6 of the reach to all of it)
// and s in [0, 1] with its ends, within 1.5e-7 (float) and 3e-16 (double): the products'
// rounding (1.15e-7 and 2.2e-16 over 2·10⁶ arcs), which the last term's μ keeps the series' own
// error under (with μ = 1 this test measures 2.4e-7 and 7.0e-16).
TYPED_TEST(SphereTest, EberlySeriesCoefficientsHoldTheirBound) {
  using T = TypeParam;
  constexpr bool kFloat = std::is_same_v<T, float>;
  const double reach = std::numbers::pi / (kFloat ? 4 : 8), bound = kFloat ? 1.5e-7 : 3e-16;
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(0, 1);
  long double worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const T c = T(std::cos(reach * (k % 10 == 0 ? std::pow(1e-6, u(rng)) : u(rng))));
    const T s = k % 97 == 0 ? T(0) : k % 89 == 0 ? T(1) : T(u(rng));
    const long double theta = std::acos((long double)c), sl = s;
    const long double want1 = theta == 0 ? sl : std::sin(sl * theta) / std::sin(theta);
    const long double want0 = theta == 0 ? 1 - sl : std::sin((1 - sl) * theta) / std::sin(theta);
    T c0, c1;
    detail::eberly_pair<T, kFloat ? 6 : 9, kFloat ? 0 : 1>(s, c - T(1), c0, c1);
    worst = std::max({worst, std::fabs(c0 - want0), std::fabs(c1 - want1)});
  }
  EXPECT_LE(double(worst), bound);
}

// Quaternion slerp by Eberly's polynomial (arcs a·b ≥ −0.9, t in [−1, 2]): against the notes'
// formula in long double on random arcs up to acos(−0.9) = 2.69 rad on S^3 (the raw path past
// the equator, as keys far apart give), near-identical pairs, arcs at the quarter turn and at
// the limit, over t from −1 to 2 (extrapolation by reflection included): within 4e-7 rad in
// float and 2e-15 in double for a·b ≥ 0, 1e-6 and 8e-15 past the equator (where the formula
// itself amplifies the inputs' rounding by 1/sin θ: the trigonometric form's errors there are
// of the same size), unit within 4e-7 and 2e-15; exactly a at t = 0 and b at t = 1. Past t = 2,
// before t = −1, and for a·b < −0.9 on the raw path the trigonometric form is used, and agrees
// with the formula too.
TYPED_TEST(SphereTest, QuaternionSlerpBySeriesHoldsItsBounds) {
  using T = TypeParam;
  const double bound = std::is_same_v<T, float> ? 4e-7 : 2e-15, far_bound = std::is_same_v<T, float> ? 1e-6 : 8e-15;
  std::mt19937_64 rng(307);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g;
  double worst = 0, worst_far = 0, worst_norm = 0;
  for (int n = 0; n < 3000; ++n) {
    const Quat<double> p = normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)});
    const Vec3<double> axis = normalized(Vec3<double>{{g(rng), g(rng), g(rng)}});
    // Angles on S^3: tiny, random up to the limit acos(−0.9), at the quarter turn and at the limit.
    constexpr double kLimit = 2.6905658417935308;
    const double half = n % 4 == 0   ? 1e-7 * std::pow(1e6, u(rng))
                        : n % 4 == 1 ? u(rng) * kLimit
                        : n % 4 == 2 ? 1.5707963267948966
                                     : kLimit * (1 - 1e-7 * u(rng));
    const Quat<double> q = p * Quat<double>{std::cos(half), axis[0] * std::sin(half), axis[1] * std::sin(half), axis[2] * std::sin(half)};
    const Quat<T> a = quat_cast<T>(p), b = quat_cast<T>(q);
    if (dot(a, b) < T(-0.9)) continue;
    for (double t : {0.0, 1.0, -1.0, 2.0, -0.999, 1.999, u(rng), 3 * u(rng) - 1}) {
      const Quat<T> r = slerp(a, b, T(t), QuatPath::kRaw);
      const Vec<T, 4> want = notes_slerp(a.to_vec4(), b.to_vec4(), (long double)T(t));
      if (half > 1e-3) {
        const double e = rotation_angle(quat_cast<double>(r), quat_cast<double>(Quat<T>::from_vec4(want)));
        double& w = dot(a, b) < T(0) ? worst_far : worst;
        w = std::max(w, e);
      }
      worst_norm = std::max(worst_norm, std::abs(double(norm(r)) - 1));
      if (t == 0.0) {
        EXPECT_EQ(r, a);
      }
      if (t == 1.0) {
        EXPECT_EQ(r, b);
      }
    }
  }
  EXPECT_LE(worst, bound) << "worst " << worst;
  EXPECT_LE(worst_far, far_bound) << "worst past the equator " << worst_far;
  EXPECT_LE(worst_norm, bound) << "worst norm " << worst_norm;
  // Outside the series' reach the trigonometric form: t = 2.5, t = −1.5, and a raw path nearly to the antipode.
  const Quat<T> a = quat_cast<T>(normalized(Quat<double>{1, 0.2, 0.1, 0})), b = quat_cast<T>(normalized(Quat<double>{0.3, 1, 0, 0.4}));
  for (double t : {2.5, -1.5}) {
    const Vec<T, 4> want = notes_slerp(a.to_vec4(), b.to_vec4(), (long double)t);
    EXPECT_LE(rotation_angle(quat_cast<double>(slerp(a, b, T(t), QuatPath::kRaw)), quat_cast<double>(Quat<T>::from_vec4(want))), 64 * kEps<T>);
  }
  const Quat<T> far = quat_cast<T>(normalized(quat_cast<double>(b) * 0.2 - quat_cast<double>(a)));  // a·far = −0.98
  const Vec<T, 4> want = notes_slerp(a.to_vec4(), far.to_vec4(), 0.3L);
  EXPECT_LE(test::max_abs_diff(slerp(a, far, T(0.3), QuatPath::kRaw).to_vec4(), want), 32 * kEps<T>);
}

}  // namespace
}  // namespace qv
