// src/core/batch_kernels.hpp, the curve kernels private to the library behind CompiledCurve:
// each kernel and sweep against a plain reference on hand-made segment constants (every degree,
// every length, marks, bounds), on every instruction set. (compiled_curve_test.cpp tests the
// same paths through the public API, on real curves.)

#include "../../src/core/batch_kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../support/batch_isa.hpp"
#include "quatviz/core/error.hpp"

namespace qv {
namespace {

template <class T>
class BatchKernelsTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(BatchKernelsTest, Scalars);

// The run scan of CompiledCurve::sample: for every length 0 … 70 and every place of the first element
// outside (below, above, NaN, or none), the count is the place, on every instruction set —
// against a plain loop.
TYPED_TEST(BatchKernelsTest, RunLengthWithinStopsAtTheFirstElementOutside) {
  using T = TypeParam;
  const T lo = T(1.5), hi = T(2.5);
  const T outside[] = {T(1.4999), T(2.5001), std::numeric_limits<T>::quiet_NaN(), -std::numeric_limits<T>::infinity()};
  test::for_each_batch_isa([&] {
    for (std::size_t n = 0; n <= 70; ++n) {
      std::vector<T> x(n);
      for (std::size_t i = 0; i < n; ++i) x[i] = lo + (hi - lo) * T(i % 7) / T(6);  // both ends included
      EXPECT_EQ(kernels::run_length_within(x.data(), n, lo, hi), n);
      for (std::size_t at = 0; at < n; ++at) {
        for (const T bad : outside) {
          std::vector<T> y = x;
          y[at] = bad;
          if (at + 1 < n) y[n - 1] = bad;  // a second one after it changes nothing
          std::size_t want = 0;
          while (want < n && y[want] >= lo && y[want] <= hi) ++want;
          ASSERT_EQ(want, at);
          EXPECT_EQ(kernels::run_length_within(y.data(), n, lo, hi), want) << "n " << n << " at " << at << " " << bad;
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
  for (int degree = 3; degree <= kernels::kPolyMaxDegree; ++degree) {
    for (bool clamped : {false, true}) {
      kernels::PolySegmentConstants<float> g;
      g.degree = degree;
      g.x_begin = 5.0f, g.scale = 0.25f;  // the segment [5, 13]
      g.x_lo = clamped ? 5.0f : -inf, g.x_hi = clamped ? 13.0f : inf;
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k <= degree; ++k) g.coef[i][k] = float(u(rng) / ((k + 1) * (k + 1)));
      SCOPED_TRACE("degree " + std::to_string(degree) + (clamped ? " clamped" : ""));
      test::for_each_batch_isa([&] {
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
          const bool any = kernels::sample_poly_segment(g, x.data(), out.data(), n, marks.data());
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
  kernels::PolySegmentConstants<float> unusable;
  float x = 0, out[4];
  std::uint64_t marks = 0;
  EXPECT_THROW(kernels::sample_poly_segment(unusable, &x, out, 1, &marks), Error);
  kernels::PolySegmentConstants<float> g;
  g.degree = 3;
  std::vector<float> many(kernels::kCubicChunk + 1), many_out(4 * many.size());
  std::vector<std::uint64_t> many_marks(many.size() / 64 + 1);
  EXPECT_THROW(kernels::sample_poly_segment(g, many.data(), many_out.data(), many.size(), many_marks.data()), Error);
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
  for (int degree = 3; degree <= kernels::kPolyMaxDegree; ++degree) {
    std::vector<kernels::PolySegmentConstants<float>> segments(5);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      kernels::PolySegmentConstants<float>& g = segments[s];
      g.degree = s == 3 ? 0 : 3 + (degree - 3 + int(s)) % (kernels::kPolyMaxDegree - 2);
      g.x_begin = 2.0f * float(s), g.scale = 1.0f;
      g.x_lo = -inf, g.x_hi = inf;
      g.run_lo = s == 0 ? -inf : g.x_begin, g.run_hi = s == 4 ? inf : g.x_begin + 2.0f;
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k <= g.degree; ++k) g.coef[i][k] = float(u(rng) / ((k + 1) * (k + 1)));
    }
    SCOPED_TRACE("first degree " + std::to_string(degree));
    test::for_each_batch_isa([&] {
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
          const std::size_t stop = kernels::sample_poly_uniform_sweep(segments, k, a, h, 0, n, out.data());
          std::size_t want_stop = 0;
          while (want_stop < n && segment_of(a + h * double(want_stop)) != 3) ++want_stop;
          EXPECT_EQ(stop, want_stop) << "n " << n;
          EXPECT_EQ(k, stop < n ? 3u : down ? 0u : 4u) << "n " << n;
          std::size_t resume = stop;
          while (resume < n && segment_of(a + h * double(resume)) == 3) ++resume;
          std::size_t next = down ? 2 : 4;
          if (resume < n) {
            EXPECT_EQ(kernels::sample_poly_uniform_sweep(segments, next, a, h, resume, n, out.data()), n);
          }
          for (std::size_t i = 0; i < n; ++i) {
            const double x = a + h * double(i);
            const std::size_t s = segment_of(x);
            if (s == 3) {
              for (int c = 0; c < 4; ++c) ASSERT_EQ(out[4 * i + std::size_t(c)], 7.0f) << "no fit, i " << i;
              continue;
            }
            const kernels::PolySegmentConstants<float>& g = segments[s];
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
    EXPECT_THROW(kernels::sample_poly_uniform_sweep(segments, k, 0.0, 0.0, 0, 1, out), Error);
    EXPECT_THROW(kernels::sample_poly_uniform_sweep(segments, k, std::nan(""), 1.0, 0, 1, out), Error);
    k = 5;
    EXPECT_THROW(kernels::sample_poly_uniform_sweep(segments, k, 0.0, 1.0, 0, 1, out), Error);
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
  std::vector<kernels::PolySegmentConstants<float>> segs(4);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    kernels::PolySegmentConstants<float>& g = segs[k];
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
    EXPECT_FALSE(kernels::sample_poly_segment(segs[k], &x, q.data(), 1, &marks)) << "x " << x;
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
    test::for_each_batch_isa([&] {
      std::vector<float> out(4 * c.x.size() + 8, 7.0f);
      std::size_t k = c.k_first;
      const std::size_t done = kernels::sample_poly_sweep(segs, k, c.x.data(), out.data(), c.x.size(), 8);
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
