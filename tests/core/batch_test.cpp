// batch.hpp: the batched kernels agree with the scalar code, and the fast slerp holds its error
// bounds on random and hard inputs (measured against a long-double evaluation).

#include "quatviz/core/batch.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "../support/generators.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/double_cover.hpp"

namespace qv {
namespace {

QV_FLOATING_TEST_SUITE(BatchTest);

template <class T>
Quat<long double> widen(const Quat<T>& q) {
  return Quat<long double>{q.w, q.x, q.y, q.z};
}

// The angle between a computed and a long-double reference rotation, in radians (2 asin of the
// chord / 2 would do; the geodesic distance on S^3 doubled is the rotation angle).
template <class T>
long double error_angle(const Quat<T>& got, const Quat<long double>& want) {
  return 2 * geodesic_distance(normalized(widen(got)), want);
}

template <class T>
struct Inputs {
  std::vector<Quat<T>> a, b;
  std::vector<T> t;
};

// Random pairs, small angles from 1e-6 to 0.5 rad, identical pairs, and t across [0, 1].
template <class T>
Inputs<T> inputs() {
  Inputs<T> in;
  std::mt19937_64 rng(121);
  std::uniform_real_distribution<double> u(0, 1);
  for (const auto& [a, b] : test::unit_pairs<T>()) {
    in.a.push_back(a);
    in.b.push_back(b);
    in.t.push_back(T(u(rng)));
  }
  for (double angle = 1e-6; angle <= 0.5; angle *= 1.5) {
    const Quat<T> a = test::random_unit<T>(rng);
    in.a.push_back(a);
    in.b.push_back(a * test::rotation_about(test::random_unit_vec3<T>(rng), angle));
    in.t.push_back(T(u(rng)));
  }
  for (T t : {T(0), T(1), T(0.5)}) {
    const Quat<T> a = test::random_unit<T>(rng);
    in.a.push_back(a);
    in.b.push_back(a);
    in.t.push_back(t);
  }
  return in;
}

TYPED_TEST(BatchTest, ExactModeIsTheScalarSlerp) {
  using T = TypeParam;
  const Inputs<T> in = inputs<T>();
  std::vector<Quat<T>> out(in.a.size());
  for (QuatPath path : {QuatPath::kRaw, QuatPath::kShortest}) {
    slerp(std::span<const Quat<T>>(in.a), std::span<const Quat<T>>(in.b), std::span<const T>(in.t), std::span<Quat<T>>(out), path);
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], slerp(in.a[i], in.b[i], in.t[i], path));
  }
}

// The fast mode's error against long double: within 1e-6 rad in float (float round-off over the
// split arc; measured 3.2e-7) and 3e-8 rad in double (the polynomial's 1.4e-8 on each half arc;
// measured 7e-9), never NaN, unit to the same bound; the elements it cannot do (raw path across
// the equator, t outside [0, 1]) are the exact slerp.
TYPED_TEST(BatchTest, FastModeHoldsItsBounds) {
  using T = TypeParam;
  const long double bound = sizeof(T) == 4 ? 1e-6L : 3e-8L;
  Inputs<T> in = inputs<T>();
  std::vector<Quat<T>> out(in.a.size());
  slerp(std::span<const Quat<T>>(in.a), std::span<const Quat<T>>(in.b), std::span<const T>(in.t), std::span<Quat<T>>(out),
        QuatPath::kShortest, SlerpMode::kFast);
  long double worst = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Quat<long double> want = slerp(widen(in.a[i]), widen(in.b[i]), (long double)in.t[i], QuatPath::kShortest);
    long double e = error_angle(out[i], want);
    // At a·b = 0 both arcs are shortest; which one is taken rests on the rounding of the dot
    // (fused or not), so either is right.
    if (std::abs(dot(in.a[i], in.b[i])) <= 8 * test::kEps<T>)
      e = std::min(e, error_angle(out[i], slerp(widen(in.a[i]), -widen(in.b[i]), (long double)in.t[i], QuatPath::kRaw)));
    worst = std::max(worst, e);
    EXPECT_LE(e, bound) << i;
    EXPECT_NEAR(double(norm(out[i])), 1.0, double(bound));
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", double(worst));
  this->RecordProperty("worst_error_rad", text);
  // Fallbacks: t outside [0, 1] and the raw path across the equator are exact.
  for (std::size_t i = 0; i < in.t.size(); i += 3) in.t[i] = T(1.5);
  slerp(std::span<const Quat<T>>(in.a), std::span<const Quat<T>>(in.b), std::span<const T>(in.t), std::span<Quat<T>>(out),
        QuatPath::kRaw, SlerpMode::kFast);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const T d = dot(in.a[i], in.b[i]);
    if (std::abs(d) <= 8 * test::kEps<T>) continue;  // which side of the equator is rounding
    const bool outside = in.t[i] > T(1) || d < T(0);
    if (outside) {
      EXPECT_EQ(out[i], slerp(in.a[i], in.b[i], in.t[i], QuatPath::kRaw)) << i;
    } else {
      EXPECT_LE(error_angle(out[i], slerp(widen(in.a[i]), widen(in.b[i]), (long double)in.t[i], QuatPath::kRaw)), bound);
    }
  }
}

TYPED_TEST(BatchTest, RotateAndMultiplyAreTheScalarOnes) {
  using T = TypeParam;
  std::mt19937_64 rng(122);
  std::vector<Quat<T>> a(1000), b(1000), ab(1000);
  std::vector<Vec3<T>> v(1000), rv(1000);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = test::random_unit<T>(rng);
    b[i] = test::random_unit<T>(rng);
    v[i] = test::random_unit_vec3<T>(rng);
  }
  multiply(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<Quat<T>>(ab));
  rotate(std::span<const Quat<T>>(a), std::span<const Vec3<T>>(v), std::span<Vec3<T>>(rv));
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Vector code may contract to fused multiply-adds: agreement within a few ulps.
    EXPECT_LE(test::max_abs_diff(ab[i], a[i] * b[i]), 8 * test::kEps<T>);
    EXPECT_LE(test::max_abs_diff(rv[i], rotate(a[i], v[i])), 8 * test::kEps<T>);
  }
  std::vector<Quat<T>> short_out(999);
  EXPECT_THROW(multiply(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<Quat<T>>(short_out)), Error);
}

}  // namespace
}  // namespace qv
