// batch.hpp: the batched kernels agree with the scalar code, and the fast slerp holds its error
// bounds on random and hard inputs (measured against a long-double evaluation).

#include "quatviz/core/batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../support/batch_isa.hpp"
#include "../support/generators.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

QV_FLOATING_TEST_SUITE(BatchTest);

using test::for_each_batch_isa;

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

// The largest error of one mode against long double over the inputs, checking every element's
// angle against `bound` and its norm against 1 ± norm_bound.
template <class T>
long double check_mode(const Inputs<T>& in, SlerpMode mode, long double bound, long double norm_bound) {
  std::vector<Quat<T>> out(in.a.size());
  slerp(std::span<const Quat<T>>(in.a), std::span<const Quat<T>>(in.b), std::span<const T>(in.t), std::span<Quat<T>>(out),
        QuatPath::kShortest, mode);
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
    EXPECT_NEAR(double(norm(out[i])), 1.0, double(norm_bound));
  }
  return worst;
}

// The error bounds, against long double on random pairs, small angles (1e-6 to 0.5 rad) and
// identical pairs: exact within 4e-7 rad in float (6 + 5 terms) and 2e-15 rad in double (15 + 13
// terms), as batch.hpp states, unit to the same bound plus 4 eps; fast within 2e-5 rad (4 + 2
// terms: the series' 2e-6 plus rounding), its two coefficients' errors adding up in the norm,
// which stays within 4e-5 of 1.
TYPED_TEST(BatchTest, SlerpModesHoldTheirBounds) {
  using T = TypeParam;
  const Inputs<T> in = inputs<T>();
  const long double exact_bound = sizeof(T) == 4 ? 4e-7L : 2e-15L;
  std::string report;
  for_each_batch_isa([&] {
    const long double exact = check_mode(in, SlerpMode::kExact, exact_bound, exact_bound + 4 * test::kEps<T>);
    const long double fast = check_mode(in, SlerpMode::kFast, 2e-5L, 4e-5L);
    char text[96];
    std::snprintf(text, sizeof text, "%s: exact %.3g, fast %.3g; ", std::string(to_string(batch_isa())).c_str(),
                  double(exact), double(fast));
    report += text;
  });
  this->RecordProperty("worst_error_rad", report);
}

// At t = 0 and t = 1 the batched slerp returns its ends exactly (a, and b or −b on the shortest
// path), on every instruction set and in both modes, whatever the arc: random pairs, pairs far
// apart (a cut where a series takes one) and nearby ones. Batches of ends alone and ends mixed
// with other parameters in one vector, so that lanes of both kinds share a vector's branches.
TYPED_TEST(BatchTest, SlerpReturnsItsEndsExactly) {
  using T = TypeParam;
  const Inputs<T> in = inputs<T>();
  const std::size_t n = in.a.size();
  std::mt19937_64 rng(125);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<T> t(n);
  std::vector<Quat<T>> out(n);
  for (int pattern = 0; pattern < 3; ++pattern) {
    for (std::size_t i = 0; i < n; ++i)
      t[i] = pattern == 0 ? T(0) : pattern == 1 ? T(1) : (i % 3 == 0 ? T(0) : i % 3 == 1 ? T(1) : T(u(rng)));
    for_each_batch_isa([&] {
      for (SlerpMode mode : {SlerpMode::kExact, SlerpMode::kFast}) {
        slerp(std::span<const Quat<T>>(in.a), std::span<const Quat<T>>(in.b), std::span<const T>(t),
              std::span<Quat<T>>(out), QuatPath::kShortest, mode);
        for (std::size_t i = 0; i < n; ++i) {
          if (t[i] == T(0)) {
            EXPECT_EQ(out[i], in.a[i]) << to_string(batch_isa()) << ", element " << i;
          } else if (t[i] == T(1)) {
            // Near a·b = 0 the sign rests on the dot's rounding (fused or not): either end is right.
            const T d = dot(in.a[i], in.b[i]);
            if (std::abs(d) <= 8 * test::kEps<T> && out[i] == -in.b[i]) continue;
            EXPECT_EQ(out[i], d < T(0) ? -in.b[i] : in.b[i]) << to_string(batch_isa()) << ", element " << i;
          }
        }
      }
    });
  }
}

// The elements the polynomial cannot do — a raw path across the equator, t outside [0, 1] —
// are the scalar slerp, bit for bit, in both modes.
TYPED_TEST(BatchTest, OutsideThePolynomialIsTheScalarSlerp) {
  using T = TypeParam;
  Inputs<T> in = inputs<T>();
  for (std::size_t i = 0; i < in.t.size(); i += 3) in.t[i] = T(1.5);
  std::vector<Quat<T>> out(in.a.size());
  for_each_batch_isa([&] {
  for (SlerpMode mode : {SlerpMode::kExact, SlerpMode::kFast}) {
    slerp(std::span<const Quat<T>>(in.a), std::span<const Quat<T>>(in.b), std::span<const T>(in.t), std::span<Quat<T>>(out),
          QuatPath::kRaw, mode);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const T d = dot(in.a[i], in.b[i]);
      if (in.t[i] > T(1) || d < -8 * test::kEps<T>) {
        EXPECT_EQ(out[i], slerp(in.a[i], in.b[i], in.t[i], QuatPath::kRaw)) << i;
      }
    }
  }
  });
}

// Batches of 8 MB of output and more are written with non-temporal stores (and, when the output
// does not start on a vector boundary, a padded head first): the results are those of the same
// elements in small batches, on every instruction set, in both modes, within the mode's bound
// (not bit for bit: on AVX-512 the streaming loop steps one vector at a time where the cached
// one steps four together, and the compiler may fuse their operations differently).
// A batch's results do not depend on its length: 4096 pairs in one call (where the AVX2 kernels
// take blocks of two passes) and in calls of 8 (one vector each, no block) agree bit for bit, on
// every instruction set, both paths and both modes, with t past both ends and identical pairs.
TYPED_TEST(BatchTest, ResultsDoNotDependOnTheBatchLength) {
  using T = TypeParam;
  const std::size_t n = 4096 + 77, chunk = 8;
  std::mt19937_64 rng(127);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  std::vector<Quat<T>> a(n), b(n), whole(n), pieces(n);
  std::vector<T> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = test::random_unit<T>(rng), t[i] = T(u(rng));
    b[i] = i % 7 == 0 ? a[i] : test::random_unit<T>(rng);
  }
  for_each_batch_isa([&] {
    for (QuatPath path : {QuatPath::kShortest, QuatPath::kRaw}) {
      for (SlerpMode mode : {SlerpMode::kExact, SlerpMode::kFast}) {
        slerp(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<const T>(t), std::span<Quat<T>>(whole),
              path, mode);
        for (std::size_t start = 0; start < n; start += chunk) {
          const std::size_t m = std::min(chunk, n - start);
          slerp(std::span<const Quat<T>>(a).subspan(start, m), std::span<const Quat<T>>(b).subspan(start, m),
                std::span<const T>(t).subspan(start, m), std::span<Quat<T>>(pieces).subspan(start, m), path, mode);
        }
        std::size_t differ = 0;
        for (std::size_t i = 0; i < n; ++i)
          differ += !(whole[i].w == pieces[i].w && whole[i].x == pieces[i].x && whole[i].y == pieces[i].y && whole[i].z == pieces[i].z);
        EXPECT_EQ(differ, 0u) << (path == QuatPath::kShortest ? "shortest" : "raw") << (mode == SlerpMode::kExact ? " exact" : " fast");
      }
    }
  });
}

TYPED_TEST(BatchTest, LargeBatchesStreamTheSameResults) {
  using T = TypeParam;
  const std::size_t n = (std::size_t(8) << 20) / sizeof(Quat<T>) + 77;
  std::mt19937_64 rng(123);
  std::uniform_real_distribution<double> u(-0.25, 1.25);
  std::vector<Quat<T>> a(n), b(n);
  std::vector<T> t(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = test::random_unit<T>(rng), b[i] = test::random_unit<T>(rng), t[i] = T(u(rng));
  std::vector<Quat<T>> streamed(n + 1), reference(n);
  for_each_batch_isa([&] {
    for (SlerpMode mode : {SlerpMode::kExact, SlerpMode::kFast}) {
      for (std::size_t offset : {std::size_t(0), std::size_t(1)}) {
        slerp(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<const T>(t),
              std::span<Quat<T>>(streamed).subspan(offset, n), QuatPath::kShortest, mode);
        for (std::size_t start = 0; start < n; start += 4096) {
          const std::size_t m = std::min<std::size_t>(4096, n - start);
          slerp(std::span<const Quat<T>>(a).subspan(start, m), std::span<const Quat<T>>(b).subspan(start, m),
                std::span<const T>(t).subspan(start, m), std::span<Quat<T>>(reference).subspan(start, m),
                QuatPath::kShortest, mode);
        }
        const double bound = mode == SlerpMode::kFast ? 2e-5 : (sizeof(T) == 4 ? 4e-7 : 2e-15);
        std::size_t differ = 0;
        for (std::size_t i = 0; i < n; ++i) differ += !(double(rotation_angle(streamed[offset + i], reference[i])) <= bound);
        EXPECT_EQ(differ, 0u) << "offset " << offset;
      }
    }
  });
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
  for_each_batch_isa([&] {
    multiply(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<Quat<T>>(ab));
    rotate(std::span<const Quat<T>>(a), std::span<const Vec3<T>>(v), std::span<Vec3<T>>(rv));
    for (std::size_t i = 0; i < a.size(); ++i) {
      // Vector code may contract to fused multiply-adds: agreement within a few ulps.
      EXPECT_LE(test::max_abs_diff(ab[i], a[i] * b[i]), 8 * test::kEps<T>);
      EXPECT_LE(test::max_abs_diff(rv[i], rotate(a[i], v[i])), 8 * test::kEps<T>);
    }
  });
  // Every length from an empty span through several vectors of the widest set, so that each
  // kernel's tail (padded copies) runs; the element after the span must stay untouched.
  for (std::size_t n = 0; n <= 50; ++n) {
    for_each_batch_isa([&] {
      std::vector<Vec3<T>> out(n + 1, Vec3<T>{{T(7), T(7), T(7)}});
      rotate(std::span<const Quat<T>>(a).first(n), std::span<const Vec3<T>>(v).first(n), std::span<Vec3<T>>(out).first(n));
      for (std::size_t i = 0; i < n; ++i)
        EXPECT_LE(test::max_abs_diff(out[i], rotate(a[i], v[i])), 8 * test::kEps<T>) << "n " << n << ", element " << i;
      EXPECT_EQ(out[n], (Vec3<T>{{T(7), T(7), T(7)}})) << "n " << n;
    });
  }
  std::vector<Quat<T>> short_out(999);
  EXPECT_THROW(multiply(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<Quat<T>>(short_out)), Error);
}

// Matrices for every branch of Shepperd's method: random rotations, half turns about each axis
// and about diagonals (w = 0 exactly, where the scalar path decides the sign), turns near π and
// near 0, and rotations perturbed within the tolerance.
template <class T>
std::vector<Mat3<T>> shepperd_matrices() {
  std::mt19937_64 rng(123);
  std::vector<Mat3<T>> m;
  for (int i = 0; i < 1500; ++i) m.push_back(to_matrix(test::random_unit<T>(rng)));
  for (const Vec3<T>& axis : {Vec3<T>{{1, 0, 0}}, Vec3<T>{{0, 1, 0}}, Vec3<T>{{0, 0, 1}}, Vec3<T>{{1, -1, 1}}, Vec3<T>{{0, 1, -1}}})
    for (double angle : {std::numbers::pi, std::numbers::pi - 1e-7, 1e-9, 0.0, -2.5})
      m.push_back(to_matrix(test::rotation_about(normalized(axis), angle)));
  std::uniform_real_distribution<double> jitter(-1e-7, 1e-7);
  for (int i = 0; i < 200; ++i) {
    Mat3<T> r = to_matrix(test::random_unit<T>(rng));
    if constexpr (sizeof(T) == 8)
      for (T& e : r.e) e += T(jitter(rng));
    m.push_back(r);
  }
  return m;
}

// The batched from_matrix is the scalar one to rounding on every branch and instruction set,
// including the canonical sign (w ≥ 0, and the first nonzero component positive at w = 0).
TYPED_TEST(BatchTest, FromMatrixIsTheScalarOne) {
  using T = TypeParam;
  const std::vector<Mat3<T>> m = shepperd_matrices<T>();
  std::vector<Quat<T>> out(m.size());
  for_each_batch_isa([&] {
    from_matrix(std::span<const Mat3<T>>(m), std::span<Quat<T>>(out));
    for (std::size_t i = 0; i < m.size(); ++i) {
      const Quat<T> want = from_matrix(m[i]);
      EXPECT_LE(test::max_abs_diff(out[i], want), 8 * test::kEps<T>) << i;
      EXPECT_TRUE(out[i].w > T(0) || (out[i].w == T(0) && !std::signbit(out[i].w))) << i;
    }
  });
}

// A bad matrix anywhere in a batch (past the first block too) raises the scalar error with its
// index; kNearestRotation repairs what the default rejects, as the scalar call does; scaled
// rotations outside 2^-32..2^32 take the scalar path and are rejected as non-orthonormal.
TYPED_TEST(BatchTest, FromMatrixNamesTheBadMatrix) {
  using T = TypeParam;
  std::vector<Mat3<T>> m = shepperd_matrices<T>();
  std::vector<Quat<T>> out(m.size());
  auto message = [&](const std::vector<Mat3<T>>& in, MatrixRepair repair) -> std::string {
    try {
      from_matrix(std::span<const Mat3<T>>(in), std::span<Quat<T>>(out), repair);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  std::vector<Mat3<T>> bad = m;
  for (T& e : bad[700].e) e = -e;
  EXPECT_NE(message(bad, MatrixRepair::kReject).find("from_matrix: matrix 700: the matrix has determinant"), std::string::npos);
  bad = m;
  for (T& e : bad[3].e) e *= T(1.01);
  EXPECT_NE(message(bad, MatrixRepair::kReject).find("matrix 3: the matrix is not orthonormal"), std::string::npos);
  EXPECT_EQ(message(bad, MatrixRepair::kNearestRotation), "");
  EXPECT_LE(test::max_abs_diff(out[3], from_matrix(bad[3], MatrixRepair::kNearestRotation)), 8 * test::kEps<T>);
  bad = m;
  bad[1200].e[2] = std::numeric_limits<T>::quiet_NaN();
  EXPECT_NE(message(bad, MatrixRepair::kReject).find("matrix 1200: the matrix has a NaN or infinite entry"), std::string::npos);
  bad = m;
  for (T& e : bad[5].e) e *= T(1e-12);
  EXPECT_NE(message(bad, MatrixRepair::kReject).find("matrix 5: the matrix is not orthonormal"), std::string::npos);
  std::vector<Quat<T>> short_out(m.size() - 1);
  EXPECT_THROW(from_matrix(std::span<const Mat3<T>>(m), std::span<Quat<T>>(short_out)), Error);
}

}  // namespace
}  // namespace qv

namespace qv {
namespace {

TEST(BatchIsa, DispatchReportsAndRefusesWhatTheProcessorLacks) {
  EXPECT_EQ(batch_isa(), best_batch_isa());
  EXPECT_EQ(to_string(BatchIsa::kAvx2), "avx2");
  set_batch_isa(BatchIsa::kBaseline);
  EXPECT_EQ(batch_isa(), BatchIsa::kBaseline);
  set_batch_isa(best_batch_isa());
  if (best_batch_isa() != BatchIsa::kAvx512) {
    EXPECT_THROW(set_batch_isa(BatchIsa::kAvx512), Error);
  }
}

}  // namespace
}  // namespace qv
