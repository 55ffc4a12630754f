// batch.hpp: the batched kernels agree with the scalar code, and the fast slerp holds its error
// bounds on random and hard inputs (measured against a long-double evaluation).

#include "quatviz/core/batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../support/batch_isa.hpp"
#include "../support/generators.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/double_cover.hpp"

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
// identical pairs: exact within 4e-7 rad in float (one cut, 6 terms) and 2e-15 rad in double
// (two cuts, 9 terms), as batch.hpp states, unit to the same bound plus 4 eps; fast within 2e-5
// rad (one cut and 3 terms: the series' 6e-6 plus rounding), its two
// coefficients' errors adding up in the norm, which stays within 4e-5 of 1.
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
// (not bit for bit: a vector skips its midpoint cut when all its lanes are near, and the
// streaming loop steps one vector at a time where the cached one steps two together).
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
  std::vector<Quat<T>> short_out(999);
  EXPECT_THROW(multiply(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<Quat<T>>(short_out)), Error);
}

// The run scan of sample_batched: for every length 0 … 70 and every place of the first element
// outside (below, above, NaN, or none), the count is the place, on every instruction set —
// against a plain loop.
TYPED_TEST(BatchTest, RunLengthWithinStopsAtTheFirstElementOutside) {
  using T = TypeParam;
  const T lo = T(1.5), hi = T(2.5);
  const T outside[] = {T(1.4999), T(2.5001), std::numeric_limits<T>::quiet_NaN(), -std::numeric_limits<T>::infinity()};
  for_each_batch_isa([&] {
    for (std::size_t n = 0; n <= 70; ++n) {
      std::vector<T> x(n);
      for (std::size_t i = 0; i < n; ++i) x[i] = lo + (hi - lo) * T(i % 7) / T(6);  // both ends included
      EXPECT_EQ(detail::run_length_within(x.data(), n, lo, hi), n);
      for (std::size_t at = 0; at < n; ++at) {
        for (const T bad : outside) {
          std::vector<T> y = x;
          y[at] = bad;
          if (at + 1 < n) y[n - 1] = bad;  // a second one after it changes nothing
          std::size_t want = 0;
          while (want < n && y[want] >= lo && y[want] <= hi) ++want;
          ASSERT_EQ(want, at);
          EXPECT_EQ(detail::run_length_within(y.data(), n, lo, hi), want) << "n " << n << " at " << at << " " << bad;
        }
      }
    }
  });
}

// The fitted-polynomial kernel: for every degree and every length 0 … 70 (whole pairs of
// vectors, single vectors, the overlapped last one, calls shorter than a vector) it is the
// polynomial at t = (x − x_begin)·scale − 1 (Horner's rule in double for reference), within
// float rounding, on every instruction set; it
// marks exactly the NaNs and the samples beyond the segment (unless clamped onto it), says
// whether it marked any, and writes nothing past n quaternions and n bits.
TEST(BatchPoly, FittedSegmentKernelIsThePolynomialAndMarksWhatLiesOutside) {
  std::mt19937_64 rng(211);
  std::uniform_real_distribution<double> u(-1, 1);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for (int degree = 3; degree <= detail::kPolyMaxDegree; ++degree) {
    for (bool clamped : {false, true}) {
      detail::PolySegmentConstants<float> g;
      g.degree = degree;
      g.x_begin = 5.0f, g.scale = 0.25f;  // the segment [5, 13]
      g.x_lo = clamped ? 5.0f : -inf, g.x_hi = clamped ? 13.0f : inf;
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k <= degree; ++k) g.coef[i][k] = float(u(rng) / ((k + 1) * (k + 1)));
      SCOPED_TRACE("degree " + std::to_string(degree) + (clamped ? " clamped" : ""));
      for_each_batch_isa([&] {
        for (std::size_t n = 0; n <= 70; ++n) {
          std::vector<float> x(n);
          for (std::size_t i = 0; i < n; ++i) {
            x[i] = float(5.0 + 8.0 * double((i * 37) % 101) / 100.0);  // both ends included
            if (i % 13 == 4) x[i] = nan;
            if (i % 17 == 6) x[i] = i % 2 ? 13.01f : 4.99f;
            if (i % 19 == 8) x[i] = i % 2 ? inf : -inf;
          }
          std::vector<float> out(4 * n + 8, 7.0f);
          std::vector<std::uint64_t> marks(3, ~std::uint64_t(0));
          const bool any = detail::sample_poly_segment(g, x.data(), out.data(), n, marks.data());
          bool want_any = false;
          for (std::size_t i = 0; i < n; ++i) {
            const float xc = std::isnan(x[i]) ? x[i] : std::clamp(x[i], g.x_lo, g.x_hi);
            want_any = want_any || std::isnan(x[i]) || std::abs((double(xc) - 5.0) * 0.25 - 1) > 1 + 1e-6;
          }
          EXPECT_EQ(any, want_any) << "n " << n;
          // The marks are written only when some sample is marked.
          if (!any) std::fill(marks.begin(), marks.begin() + std::ptrdiff_t((n + 63) / 64), std::uint64_t(0));
          for (std::size_t i = 0; i < n; ++i) {
            const bool is_nan = std::isnan(x[i]);
            const float xc = is_nan ? x[i] : std::clamp(x[i], g.x_lo, g.x_hi);
            const double t = (double(xc) - 5.0) * 0.25 - 1;
            const bool outside = is_nan || t < -1 - 1e-6 || t > 1 + 1e-6;
            const bool marked = marks[i / 64] >> (i % 64) & 1u;
            EXPECT_EQ(marked, outside) << "n " << n << " i " << i << " x " << x[i];
            if (outside) continue;
            for (int c = 0; c < 4; ++c) {
              double want = g.coef[c][degree], size = 0;
              for (int k = degree; k-- > 0;) want = want * t + g.coef[c][k];
              for (int k = 0; k <= degree; ++k) size += std::abs(g.coef[c][k]);
              // Two roundings a step without fused multiply-add, and t's own.
              const double bound = 2.4e-7 * (degree + 1) * size;
              EXPECT_NEAR(out[4 * i + std::size_t(c)], want, bound) << "n " << n << " i " << i << " component " << c;
            }
          }
          for (std::size_t j = 4 * n; j < out.size(); ++j) EXPECT_EQ(out[j], 7.0f) << "n " << n;
          for (std::size_t b = n; b < 3 * 64; ++b) {
            if (b % 64 == 0 && b / 64 >= (n + 63) / 64) {
              EXPECT_EQ(marks[b / 64], ~std::uint64_t(0)) << "a word past n, n " << n;  // untouched
              break;
            }
            EXPECT_FALSE(marks[b / 64] >> (b % 64) & 1u) << "n " << n << " bit " << b;
          }
        }
      });
    }
  }
  detail::PolySegmentConstants<float> unusable;
  float x = 0, out[4];
  std::uint64_t marks = 0;
  EXPECT_THROW(detail::sample_poly_segment(unusable, &x, out, 1, &marks), Error);
  detail::PolySegmentConstants<float> g;
  g.degree = 3;
  std::vector<float> many(detail::kCubicChunk + 1), many_out(4 * many.size());
  std::vector<std::uint64_t> many_marks(many.size() / 64 + 1);
  EXPECT_THROW(detail::sample_poly_segment(g, many.data(), many_out.data(), many.size(), many_marks.data()), Error);
}

// The evenly spaced sweep over fitted segments [0, 2], [2, 4], …, [8, 10] (t = x − 2s − 1 in
// segment s, the first and last open past clamped ends, the fourth without a fit): each
// sample x_i = a + h·i is its segment's polynomial at its t (against Horner's rule in double,
// within the rounding of t — one fused multiply-add from the run's start, which is rounded to
// float once — and of the evaluation), ascending and descending, for every degree and number
// of samples (runs longer than the sweep's pieces of 2^16 too) on every instruction set; the sweep stops at the segment with no fit where it
// holds samples (passes it where it holds none), says where, and writes nothing of its
// samples; it goes on from the segment after. A zero or
// non-finite step, or a segment past the span, is an error.
TEST(BatchPoly, UniformSweepIsEachSegmentsPolynomialAtEvenlySpacedSamples) {
  std::mt19937_64 rng(215);
  std::uniform_real_distribution<double> u(-1, 1);
  const float inf = std::numeric_limits<float>::infinity();
  for (int degree = 3; degree <= detail::kPolyMaxDegree; ++degree) {
    std::vector<detail::PolySegmentConstants<float>> segments(5);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      detail::PolySegmentConstants<float>& g = segments[s];
      g.degree = s == 3 ? 0 : 3 + (degree - 3 + int(s)) % (detail::kPolyMaxDegree - 2);
      g.x_begin = 2.0f * float(s), g.scale = 1.0f;
      g.x_lo = -inf, g.x_hi = inf;
      g.run_lo = s == 0 ? -inf : g.x_begin, g.run_hi = s == 4 ? inf : g.x_begin + 2.0f;
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k <= g.degree; ++k) g.coef[i][k] = float(u(rng) / ((k + 1) * (k + 1)));
    }
    SCOPED_TRACE("first degree " + std::to_string(degree));
    for_each_batch_isa([&] {
      // 400001: runs of 80000, over the 2^16 the sweep takes in one piece.
      for (std::size_t n : {std::size_t(2), std::size_t(3), std::size_t(7), std::size_t(50), std::size_t(401),
                            std::size_t(2000), std::size_t(degree == 7 ? 400001 : 0)}) {
        if (n == 0) continue;
        for (bool down : {false, true}) {
          const double a = down ? 10.0 : 0.0, h = (down ? -10.0 : 10.0) / double(n - 1);
          auto segment_of = [&](double x) {
            // Up to a run bound inclusive, as uniform_run_end takes it.
            std::size_t s = 0;
            if (!down) {
              while (s < 4 && x > double(segments[s].run_hi)) ++s;
            } else {
              s = 4;
              while (s > 0 && x < double(segments[s].run_lo)) --s;
            }
            return s;
          };
          std::vector<float> out(4 * n + 8, 7.0f);
          std::size_t k = down ? 4 : 0;
          const std::size_t stop = detail::sample_poly_uniform_sweep(segments, k, a, h, 0, n, out.data());
          std::size_t want_stop = 0;
          while (want_stop < n && segment_of(a + h * double(want_stop)) != 3) ++want_stop;
          EXPECT_EQ(stop, want_stop) << "n " << n;
          EXPECT_EQ(k, stop < n ? 3u : down ? 0u : 4u) << "n " << n;
          std::size_t resume = stop;
          while (resume < n && segment_of(a + h * double(resume)) == 3) ++resume;
          std::size_t next = down ? 2 : 4;
          if (resume < n) {
            EXPECT_EQ(detail::sample_poly_uniform_sweep(segments, next, a, h, resume, n, out.data()), n);
          }
          for (std::size_t i = 0; i < n; ++i) {
            const double x = a + h * double(i);
            const std::size_t s = segment_of(x);
            if (s == 3) {
              for (int c = 0; c < 4; ++c) ASSERT_EQ(out[4 * i + std::size_t(c)], 7.0f) << "no fit, i " << i;
              continue;
            }
            const detail::PolySegmentConstants<float>& g = segments[s];
            const double t = x - double(g.x_begin) - 1.0;
            for (int c = 0; c < 4; ++c) {
              double want = g.coef[c][g.degree], slope = 0, size = 0;
              for (int j = g.degree; j-- > 0;) slope = slope * t + want, want = want * t + g.coef[c][j];
              for (int j = 0; j <= g.degree; ++j) size += std::abs(g.coef[c][j]);
              // t's start rounded to float and its FMA, each within half an ulp of 2.
              const double bound = 3e-7 * std::abs(slope) + 2.4e-7 * (g.degree + 1) * size;
              ASSERT_NEAR(out[4 * i + std::size_t(c)], want, bound)
                  << "n " << n << " i " << i << " x " << x << " component " << c << (down ? " descending" : "");
            }
          }
          for (std::size_t j = 4 * n; j < out.size(); ++j) ASSERT_EQ(out[j], 7.0f) << "past the samples";
        }
      }
    });
    std::size_t k = 0;
    float out[4];
    EXPECT_THROW(detail::sample_poly_uniform_sweep(segments, k, 0.0, 0.0, 0, 1, out), Error);
    EXPECT_THROW(detail::sample_poly_uniform_sweep(segments, k, std::nan(""), 1.0, 0, 1, out), Error);
    k = 5;
    EXPECT_THROW(detail::sample_poly_uniform_sweep(segments, k, 0.0, 1.0, 0, 1, out), Error);
  }
}

// The sorted sweep over fitted segments: four segments [0, 2], [2, 4], [4, 6], [6, 8], the
// first and last open past the curve's clamped ends, the third without a fit. Ascending and
// descending runs give what the per-segment kernel gives (the same arithmetic: bit for bit);
// the sweep stops at the segment with no fit, at a run shorter than min_run, at a NaN and at a
// sample in no neighbouring segment, says how many it did and in which segment it stopped,
// and writes nothing past them. Past a clamped end the value is the end's.
TEST(BatchPoly, SweepTakesSortedRunsSegmentAfterSegment) {
  std::mt19937_64 rng(223);
  std::uniform_real_distribution<double> u(-1, 1);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<detail::PolySegmentConstants<float>> segs(4);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    detail::PolySegmentConstants<float>& g = segs[k];
    g.degree = k == 2 ? 0 : int(3 + 2 * k);
    g.x_begin = 2.0f * float(k), g.scale = 1.0f;
    g.x_lo = 0.0f, g.x_hi = 8.0f;  // the curve's clamp
    g.run_lo = k == 0 ? -inf : g.x_begin, g.run_hi = k == 3 ? inf : g.x_begin + 2.0f;
    for (int i = 0; i < 4; ++i)
      for (int m = 0; m <= g.degree; ++m) g.coef[i][m] = float(u(rng) / (m + 1));
  }
  // What the per-segment kernel gives at x in segment k.
  auto single = [&](std::size_t k, float x) {
    std::array<float, 4> q{};
    std::uint64_t marks = 0;
    EXPECT_FALSE(detail::sample_poly_segment(segs[k], &x, q.data(), 1, &marks)) << "x " << x;
    return q;
  };
  struct Case {
    const char* name;
    std::vector<float> x;
    std::size_t k_first, done, k_last;
  };
  auto ramp = [](float from, float to, int count) {
    std::vector<float> x;
    for (int i = 0; i < count; ++i) x.push_back(from + (to - from) * float(i) / float(count - 1));
    return x;
  };
  auto join = [](std::vector<float> a, const std::vector<float>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const std::vector<float> below = ramp(-3.0f, 3.9f, 70);  // past the clamped start, segments 0 and 1
  std::vector<Case> cases = {
      {"up into the unfitted segment", join(below, ramp(4.5f, 5.5f, 20)), 0, 70, 2},
      {"down from past the clamped end", join(ramp(11.0f, 6.1f, 40), ramp(5.9f, 4.1f, 9)), 3, 40, 2},
      {"a run shorter than min_run", join(ramp(0.1f, 1.9f, 30), ramp(2.1f, 2.3f, 5)), 0, 30, 1},
      {"a NaN", join(ramp(0.1f, 3.0f, 33), {nan, 3.5f}), 0, 33, 1},
      {"a jump past the neighbours", join(ramp(6.1f, 7.9f, 21), ramp(0.5f, 1.5f, 21)), 3, 21, 3},
      {"starting outside its guess", ramp(2.5f, 3.5f, 20), 3, 0, 3},
      {"empty", {}, 0, 0, 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    for_each_batch_isa([&] {
      std::vector<float> out(4 * c.x.size() + 8, 7.0f);
      std::size_t k = c.k_first;
      const std::size_t done = detail::sample_poly_sweep(segs, k, c.x.data(), out.data(), c.x.size(), 8);
      EXPECT_EQ(done, c.done);
      EXPECT_EQ(k, c.k_last);
      for (std::size_t i = 0; i < std::min(done, c.x.size()); ++i) {
        const float x = c.x[i];
        std::size_t seg = 0;
        while (seg < 3 && x > segs[seg].run_hi) ++seg;
        const std::array<float, 4> want = single(seg, std::clamp(x, 0.0f, 8.0f));
        for (int j = 0; j < 4; ++j) EXPECT_EQ(out[4 * i + std::size_t(j)], want[std::size_t(j)]) << "x " << x << " component " << j;
      }
      for (std::size_t j = 4 * done; j < out.size(); ++j) ASSERT_EQ(out[j], 7.0f) << "written past the sweep, at " << j / 4;
    });
  }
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
