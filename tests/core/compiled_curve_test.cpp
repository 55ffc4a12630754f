// compiled_curve.hpp: every path of the compiled track (fitted polynomials, the fused kernels of
// the sphere and exponential-map spaces, the six slerp batches, evaluation) against the curve's
// own evaluate(), sorted, reversed, shuffled and evenly spaced, on every instruction set; the
// paths each segment takes; the scratch and its reuse. One file over 600 lines: the paths share
// its curve cases and helpers.

#include "quatviz/core/compiled_curve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include "../support/batch_isa.hpp"
#include "../support/curve_keys.hpp"
#include "../support/generators.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

using test::options;
using test::walk;
using test::walk_float;
using test::widened;

// Parameters far outside the domain, infinite or NaN, among sorted ones: CompiledCurve::sample gives
// what evaluate() gives (the clamped end, or NaN for NaN), in every space and outside mode.
TEST(CompiledCurve, BatchedSamplingOfNonFiniteAndFarParametersIsEvaluate) {
  const std::vector<Quatd> keys = walk(9, 0.7, 143);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
    for (OutsideRange outside : {OutsideRange::kClamp, OutsideRange::kExtrapolate}) {
      QuatCurveOptions<double> o = options(SplineScheme::kCatmullRom, space);
      o.outside = outside;
      const QuatCurve<double> curve(keys, o);
      const CompiledCurve<double> track(curve);
      SCOPED_TRACE(std::string(to_string(space)) + (outside == OutsideRange::kClamp ? " clamp" : " extrapolate"));
      std::vector<double> xs;
      for (int i = 0; i < 200; ++i) {
        xs.push_back(curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * i / 199.0);
        if (i % 37 == 5) xs.push_back(nan);
        if (i % 53 == 7) xs.push_back(i % 2 ? 1e30 : -1e30);
        if (i % 61 == 9) xs.push_back(i % 2 ? inf : -inf);
      }
      test::for_each_batch_isa([&] {
        std::vector<Quatd> out(xs.size());
        track.sample(xs, out);
        for (std::size_t i = 0; i < xs.size(); ++i) {
          const Quatd want = curve(xs[i]);
          const bool want_finite = std::isfinite(want.w) && std::isfinite(want.x);
          if (!want_finite) {
            EXPECT_FALSE(std::isfinite(out[i].w) && std::isfinite(out[i].x)) << xs[i];
          } else {
            EXPECT_LE(rotation_angle(out[i], want), 1e-13) << xs[i];
          }
        }
        if (outside == OutsideRange::kClamp) {
          // Clamped: every finite or infinite parameter gives a unit quaternion, NaN alone not.
          for (std::size_t i = 0; i < xs.size(); ++i) {
            if (!std::isnan(xs[i])) {
              EXPECT_NEAR(norm(out[i]), 1.0, 1e-12) << xs[i];
            }
          }
        }
      });
    }
  }
}

// The largest rotation angle between a float track's samples at xs and its curve's evaluate()
// there (measured in double).
double batched_error(const CompiledCurve<float>& track, const std::vector<float>& xs) {
  const QuatCurve<float>& curve = track.curve();
  std::vector<Quatf> out(xs.size());
  track.sample(xs, out);
  double worst = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    worst = std::max(worst, rotation_angle(quat_cast<double>(out[i]), quat_cast<double>(curve(xs[i]))));
  }
  return worst;
}

// A float curve's options: a scheme in a space.
QuatCurveOptions<float> float_options(SplineScheme scheme, CurveSpace space) {
  QuatCurveOptions<float> o;
  o.spline.scheme = scheme;
  o.space = space;
  return o;
}

// Compile options with the polynomial fits on or off.
CompileOptions fitting(bool fit, SlerpMode mode = SlerpMode::kExact) {
  CompileOptions c;
  c.fit_polynomials = fit;
  c.mode = mode;
  return c;
}

// More samples in no order than one block of the grouping (16384), on a curve long enough that
// float parameters late on it carry 4e-6 of a segment of rounding: the blocks flushed in the
// middle of the input and at its end give what evaluate() gives, within the 1e-6 rad bound, in
// every space with a fused kernel. (The exp-map kernels' fitted polynomials had taken that
// rounding in, 3.7e-6 rad.)
TEST(CompiledCurve, BatchedSamplingGroupsShuffledSamplesBlockByBlock) {
  const std::vector<Quatf> keys = walk_float(40, 0.6, 151);
  for (bool fit : {true, false})
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
      const CompiledCurve<float> track(QuatCurve<float>(keys, float_options(SplineScheme::kCatmullRom, space)),
                                       fitting(fit));
      const QuatCurve<float>& curve = track.curve();
      std::vector<float> xs(40000);
      std::mt19937_64 rng(152);
      std::uniform_real_distribution<float> u(curve.domain_begin(), curve.domain_end());
      for (float& x : xs) x = u(rng);
      EXPECT_LE(batched_error(track, xs), 1e-6) << to_string(space) << (fit ? " fitted" : "");
    }
}

// A float track keyed 25 times a second at t ≈ 1000 s, where a float time has 6e-5 s of
// rounding (0.15% of a key interval): the compiled track within 1e-6 rad of evaluate() in every
// space with a fused kernel, on every instruction set. (The exp-map kernels' fits, taken from the
// float pyramid's weights there, had failed their own check, and every sample went to evaluate.)
TEST(CompiledCurve, BatchedSamplingOfAFloatTrackLateInTime) {
  const std::vector<Quatf> keys = walk_float(60, 0.5, 161);
  std::vector<float> times;
  for (std::size_t i = 0; i < keys.size(); ++i) times.push_back(1000.0f + 0.04f * float(i) + 0.01f * float(i % 3));
  for (bool fit : {true, false})
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
      const CompiledCurve<float> track(QuatCurve<float>(keys, float_options(SplineScheme::kCatmullRom, space), times),
                                       fitting(fit));
      const QuatCurve<float>& curve = track.curve();
      std::vector<float> xs(5000);
      for (std::size_t i = 0; i < xs.size(); ++i)
        xs[i] = curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * float(i) / float(xs.size() - 1);
      test::for_each_batch_isa([&] { EXPECT_LE(batched_error(track, xs), 1e-6) << to_string(space) << (fit ? " fitted" : ""); });
    }
}

// Float curves fit every segment of smooth keys (a rotation of 0.6 rad from key to key) with
// polynomials of degree 3 … 11 in every space with a fused kernel, for every cubic family,
// uniform and timed, and the optimizing spline open and closed, each over one piece; none with
// the fits off, in euclid (no fused kernel) or in double. Keys 1.5 rad apart: every sphere-space
// segment fitted, some over several pieces — and every way, the compiled track stays within
// 1e-6 rad of evaluate(), at the segments' and pieces' ends too.
TEST(CompiledCurve, FloatCurvesFitTheirSegmentsWithPolynomials) {
  std::vector<float> times;
  for (int i = 0; i < 13; ++i) times.push_back(3.0f + 0.6f * float(i) + 0.1f * float(i % 3));
  auto degrees = [](const auto& track) {
    std::vector<int> d;
    for (std::size_t k = 0; k < track.curve().segment_count(); ++k) {
      d.push_back(track.fitted_degree(k));
      EXPECT_EQ(track.segment_path(k) == SegmentPath::kFitted, d.back() != 0) << "segment " << k;
    }
    return d;
  };
  // Samples across the domain and at every segment's two ends.
  auto samples = [](const QuatCurve<float>& curve) {
    std::vector<float> xs;
    for (int i = 0; i <= 2000; ++i)
      xs.push_back(curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * float(i) / 2000.0f);
    for (std::size_t k = 0; k < curve.segment_count(); ++k) {
      const auto [x0, x1] = curve.segment_span(k);
      for (int j = 0; j <= 8; ++j) xs.push_back(j == 8 ? x1 : x0 + (x1 - x0) * float(j) / 8.0f);
    }
    return xs;
  };
  for (double step : {0.6, 1.5}) {
    const std::vector<Quatf> keys = walk_float(13, step, 181);
    std::size_t unfitted = 0;
    for (SplineScheme scheme : {SplineScheme::kCatmullRom, SplineScheme::kBSpline, SplineScheme::kBezier})
      for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap, CurveSpace::kExpMapBase})
        for (bool timed : {false, true}) {
          SCOPED_TRACE(std::string(to_string(scheme)) + " " + std::string(to_string(space)) + (timed ? " timed" : "") +
                       " step " + std::to_string(step));
          QuatCurveOptions<float> o = float_options(scheme, space);
          const QuatCurve<float> curve(keys, o, timed ? std::span<const float>(times) : std::span<const float>());
          const CompiledCurve<float> track(curve);
          for (int d : degrees(track)) {
            if (step < 1 || space == CurveSpace::kSphere) {
              EXPECT_GE(d, 3);
            }
            EXPECT_LE(d, 11);  // the largest degree compiled_curve.hpp documents
          }
          for (std::size_t k = 0; k < curve.segment_count(); ++k) {
            const std::size_t p = track.fitted_pieces(k);
            EXPECT_TRUE(p == 0 || p == 1 || p == 2 || p == 4 || p == 8 || p == 16 || p == 32) << p;
            if (step < 1) {
              EXPECT_EQ(p, 1u) << "segment " << k;
            }
            unfitted += p > 1;  // segments that needed pieces
          }
          test::for_each_batch_isa([&] { EXPECT_LE(batched_error(track, samples(curve)), 1e-6); });
          const CompiledCurve<float> plain(curve, fitting(false));
          for (int d : degrees(plain)) EXPECT_EQ(d, 0);
          for (std::size_t k = 0; k < curve.segment_count(); ++k) EXPECT_NE(plain.segment_path(k), SegmentPath::kFitted);
        }
    if (step > 1) {
      EXPECT_GT(unfitted, 0u) << "keys 1.5 rad apart should need pieces somewhere";
    }
  }
  const std::vector<Quatf> keys = walk_float(13, 0.6, 181);
  // The optimizing spline: closed, an expmap Catmull-Rom through its many samples (fitted); open,
  // the C2 rotation spline through them (evaluated).
  for (SplineEnds ends : {SplineEnds::kOpen, SplineEnds::kClosed}) {
    QuatCurveOptions<float> o = float_options(SplineScheme::kMinAccel, CurveSpace::kSphere);
    o.spline.ends = ends;
    const CompiledCurve<float> track(QuatCurve<float>(keys, o));
    for (int d : degrees(track)) {
      if (ends == SplineEnds::kClosed) {
        EXPECT_GE(d, 3) << "min-accel closed";
      } else {
        EXPECT_EQ(d, 0) << "min-accel open";
      }
    }
    EXPECT_LE(batched_error(track, samples(track.curve())), 1e-6) << "min-accel " << to_string(ends);
  }
  QuatCurveOptions<float> euclid;
  euclid.space = CurveSpace::kEuclid;
  const CompiledCurve<float> euclid_track{QuatCurve<float>(keys, euclid)};
  for (int d : degrees(euclid_track)) EXPECT_EQ(d, 0);
  for (std::size_t k = 0; k < euclid_track.curve().segment_count(); ++k)
    EXPECT_EQ(euclid_track.segment_path(k), SegmentPath::kEvaluate);
  const std::vector<Quatd> dkeys = widened(keys);
  const CompiledCurve<double> double_track{QuatCurve<double>(dkeys, options(SplineScheme::kCatmullRom, CurveSpace::kSphere))};
  for (int d : degrees(double_track)) EXPECT_EQ(d, 0);
  for (std::size_t k = 0; k < double_track.curve().segment_count(); ++k)
    EXPECT_EQ(double_track.segment_path(k), SegmentPath::kFused);
}

// Sorted samples run through the fitted segments in one sweep:
// ascending and descending, from beyond one end of the domain to beyond the other, with a NaN
// and an infinity among them, segments too sparse for a run, and (keys 1.5 rad apart) segments
// with no fit, clamped and extrapolated, uniform and timed: every sample within 1e-6 rad of
// evaluate(), and a NaN wherever evaluate() gives one.
TEST(CompiledCurve, FloatSweepsOfSortedSamplesAreEvaluate) {
  std::vector<float> times;
  for (int i = 0; i < 13; ++i) times.push_back(3.0f + 0.6f * float(i) + 0.1f * float(i % 3));
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (double step : {0.6, 1.5}) {
    const std::vector<Quatf> keys = walk_float(13, step, 181);
    for (OutsideRange outside : {OutsideRange::kClamp, OutsideRange::kExtrapolate})
      for (bool timed : {false, true}) {
        QuatCurveOptions<float> o = float_options(SplineScheme::kCatmullRom, CurveSpace::kSphere);
        o.outside = outside;
        const QuatCurve<float> curve(keys, o, timed ? std::span<const float>(times) : std::span<const float>());
        const CompiledCurve<float> track(curve);
        SCOPED_TRACE(std::string(outside == OutsideRange::kClamp ? "clamp" : "extrapolate") + (timed ? " timed" : "") +
                     " step " + std::to_string(step));
        const float a = curve.domain_begin(), b = curve.domain_end(), width = b - a;
        std::vector<float> up;
        for (int i = 0; i <= 3000; ++i) up.push_back(a - 0.2f * width + 1.4f * width * float(i) / 3000.0f);
        up.insert(up.begin() + 1200, nan);
        up.insert(up.begin() + 2100, inf);
        // A stretch three samples a segment (runs too short to sweep), then dense again.
        for (int i = 0; i < 30; ++i) up.push_back(b + 0.3f * width * float(i) / 30.0f);
        std::vector<float> down(up.rbegin(), up.rend());
        for (const std::vector<float>* xs : {&up, &down}) {
          test::for_each_batch_isa([&] {
            std::vector<Quatf> out(xs->size());
            track.sample(*xs, out);
            for (std::size_t i = 0; i < xs->size(); ++i) {
              const Quatf want = curve((*xs)[i]);
              if (!std::isfinite(want.w)) {
                EXPECT_FALSE(std::isfinite(out[i].w)) << "x " << (*xs)[i];
                continue;
              }
              ASSERT_LE(rotation_angle(quat_cast<double>(out[i]), quat_cast<double>(want)), 1e-6)
                  << "x " << (*xs)[i] << (xs == &up ? " ascending" : " descending");
            }
          });
        }
      }
  }
}

// Timed Catmull-Rom keys 2 rad apart with knot intervals 0.75 and 0.15 side by side: a level-1
// node of the long segment after the short one spans 6 times its key arc (6 rad) — its ends
// 1.28 rad apart the other way round, which the fused kernel and the six batched slerps had
// taken (1.6 rad off). Such segments are now left to evaluate(): the double curve's batched
// sampling within 1e-13 rad, the float one's within 1e-6, fitted or not.
TEST(CompiledCurve, BatchedSamplingOfLongArcsOverUnevenKnots) {
  const std::vector<Quatd> keys = walk(13, 2.0, 191);
  std::vector<double> times;
  for (int i = 0; i < 13; ++i) times.push_back(3.0 + 0.6 * i + 0.15 * (i % 4));
  const QuatCurve<double> curve(keys, options(SplineScheme::kCatmullRom, CurveSpace::kSphere), times);
  std::vector<double> xs;
  for (int i = 0; i <= 3000; ++i) xs.push_back(curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * i / 3000.0);
  std::vector<Quatd> out(xs.size());
  CompiledCurve<double>(curve).sample(xs, out);
  double worst = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) worst = std::max(worst, rotation_angle(out[i], curve(xs[i])));
  EXPECT_LE(worst, 1e-13);
  const std::vector<Quatf> fkeys = walk_float(13, 2.0, 191);
  const std::vector<float> ftimes(times.begin(), times.end());
  const std::vector<float> fx(xs.begin(), xs.end());
  for (bool fit : {true, false}) {
    const CompiledCurve<float> ftrack(QuatCurve<float>(fkeys, float_options(SplineScheme::kCatmullRom, CurveSpace::kSphere), ftimes),
                                      fitting(fit));
    EXPECT_LE(batched_error(ftrack, fx), 1e-6) << (fit ? "fitted" : "");
  }
}

// The batched-sampling tests' curves: a family, its ends, space, timing and outside policy.
struct BatchCurveCase {
  SplineScheme scheme;
  SplineEnds ends;
  CurveSpace space;
  bool timed;
  OutsideRange outside;
};
const BatchCurveCase kBatchCurveCases[] = {
    {SplineScheme::kCatmullRom, SplineEnds::kOpen, CurveSpace::kSphere, false, OutsideRange::kClamp},
    {SplineScheme::kCatmullRom, SplineEnds::kExtrapolate, CurveSpace::kSphere, true, OutsideRange::kExtrapolate},
    {SplineScheme::kBSpline, SplineEnds::kClosed, CurveSpace::kSphere, false, OutsideRange::kClamp},
    {SplineScheme::kBezier, SplineEnds::kOpen, CurveSpace::kSphere, false, OutsideRange::kExtrapolate},
    {SplineScheme::kKochanekBartels, SplineEnds::kOpen, CurveSpace::kSphere, true, OutsideRange::kClamp},
    {SplineScheme::kCatmullRom, SplineEnds::kOpen, CurveSpace::kExpMap, false, OutsideRange::kClamp},
    {SplineScheme::kBSpline, SplineEnds::kOpen, CurveSpace::kExpMap, true, OutsideRange::kExtrapolate},
    {SplineScheme::kBezier, SplineEnds::kOpen, CurveSpace::kExpMap, false, OutsideRange::kClamp},
    {SplineScheme::kSlerp, SplineEnds::kOpen, CurveSpace::kSphere, false, OutsideRange::kClamp},
    {SplineScheme::kCatmullRom, SplineEnds::kExtrapolate, CurveSpace::kExpMapBase, false, OutsideRange::kExtrapolate},
    {SplineScheme::kBSpline, SplineEnds::kClosed, CurveSpace::kExpMapBase, true, OutsideRange::kClamp}};

// A case's curve on float keys and times (fitted and not), and in double on the same values
// (the reference).
struct BatchCurves {
  QuatCurve<double> dcurve;
  CompiledCurve<float> fitted, unfitted;
};
BatchCurves batch_curves(const BatchCurveCase& c, const std::vector<Quatf>& fkeys, const std::vector<float>& ftimes) {
  const std::vector<Quatd> keys = widened(fkeys);
  const std::vector<double> times(ftimes.begin(), ftimes.end());
  QuatCurveOptions<double> od = options(c.scheme, c.space, c.ends);
  od.outside = c.outside;
  od.spline.period = 7.5;
  QuatCurveOptions<float> of;
  of.spline.scheme = c.scheme;
  of.spline.ends = c.ends;
  of.spline.period = 7.5f;
  of.space = c.space;
  of.outside = c.outside;
  auto float_times = c.timed ? std::span<const float>(ftimes) : std::span<const float>();
  const QuatCurve<float> fcurve(fkeys, of, float_times);
  return {QuatCurve<double>(keys, od, c.timed ? std::span<const double>(times) : std::span<const double>()),
          CompiledCurve<float>(fcurve), CompiledCurve<float>(fcurve, fitting(false))};
}

// Float keys 0.9 rad apart, and times from t = 2 so that the segments' parameters are not small.
std::vector<float> batch_times(std::size_t n) {
  std::vector<float> t;
  for (std::size_t i = 0; i < n; ++i) t.push_back(2.0f + 0.5f * float(i) + 0.2f * float(i % 3));
  return t;
}

// Every path of CompiledCurve::sample — the fitted polynomials of float curves (and, with the fits
// off, the fused sphere kernel, the fused expmap and expmap-base kernels), the six-batch path
// for scattered samples, extrapolated samples sent to evaluate() — on every instruction set, against evaluate() in the same precision: float within 1e-6 rad in
// exact mode (the performance issue's bound) and 2e-5 rad in fast mode, double within 1e-13 rad,
// unit norm within 1e-6. Timed keys start at t = 2 so that the segments' parameters are not
// small numbers.
TEST(CompiledCurve, BatchedSamplingHoldsItsBoundsOnEveryPath) {
  const std::vector<Quatf> fkeys = walk_float(13, 0.9, 141);
  const std::vector<float> ftimes = batch_times(fkeys.size());
  std::mt19937_64 rng(142);
  for (const BatchCurveCase& c : kBatchCurveCases) {
    SCOPED_TRACE(std::string(to_string(c.scheme)) + " " + std::string(to_string(c.space)) + (c.timed ? " timed" : ""));
    const auto [dcurve, fitted, unfitted] = batch_curves(c, fkeys, ftimes);
    const CompiledCurve<double> dtrack(dcurve);
    // Sorted samples (long runs: the fused kernels), a margin outside the domain, then a
    // shuffled copy (runs of one, about a hundred a segment: grouped by segment into the fused
    // kernels); in calls of their own a few shuffled samples (a handful a segment), and shuffled
    // samples followed by sorted ones.
    const double a = dcurve.domain_begin(), b = dcurve.domain_end(), margin = 0.05 * (b - a);
    std::vector<double> many;
    for (int i = 0; i <= 1500; ++i) many.push_back(a - margin + (b - a + 2 * margin) * i / 1500.0);
    std::vector<double> shuffled = many;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    std::vector<double> few(shuffled.begin(), shuffled.begin() + 40);
    // Shuffled first (taken for samples in no order after a few short runs), sorted after.
    std::vector<double> late_sorted(shuffled.begin(), shuffled.begin() + 200);
    late_sorted.insert(late_sorted.end(), many.begin(), many.end());
    many.insert(many.end(), shuffled.begin(), shuffled.end());
    for (const std::vector<double>* samples : {&many, &few, &late_sorted})
    for (const CompiledCurve<float>* fc : {&fitted, &unfitted}) {
      const QuatCurve<float>& fcurve = fc->curve();
      const CompiledCurve<float> fc_fast(fcurve, fitting(fc == &fitted, SlerpMode::kFast));
      const std::vector<double>& dx = *samples;
      SCOPED_TRACE(std::to_string(dx.size()) + " samples" + (fc == &fitted ? ", fitted" : ""));
      const std::vector<float> fx(dx.begin(), dx.end());
      test::for_each_batch_isa([&] {
        std::vector<Quatd> dout(dx.size());
        std::vector<Quatf> exact(fx.size()), fast(fx.size());
        dtrack.sample(dx, dout);
        fc->sample(fx, exact);
        fc_fast.sample(fx, fast);
        double worst_double = 0, worst_exact = 0, worst_fast = 0, worst_norm = 0;
        for (std::size_t i = 0; i < dx.size(); ++i) {
          const Quatd want = quat_cast<double>(fcurve(fx[i]));
          worst_double = std::max(worst_double, rotation_angle(dout[i], dcurve(dx[i])));
          worst_norm = std::max(worst_norm, std::abs(norm(quat_cast<double>(exact[i])) - 1));
          if (fx[i] >= fcurve.domain_begin() && fx[i] <= fcurve.domain_end()) {
            worst_exact = std::max(worst_exact, rotation_angle(quat_cast<double>(exact[i]), want));
            worst_fast = std::max(worst_fast, rotation_angle(quat_cast<double>(fast[i]), want));
          } else {
            // Extrapolating a float curve is ill-conditioned (evaluate() itself is 1e-4 rad from the
            // double curve there): the batched result may be no further from the double curve.
            const Quatd truth = dcurve(double(fx[i]));
            EXPECT_LE(rotation_angle(quat_cast<double>(exact[i]), truth), 2 * rotation_angle(want, truth) + 1e-6) << fx[i];
          }
        }
        EXPECT_LE(worst_double, 1e-13);
        EXPECT_LE(worst_exact, 1e-6);
        EXPECT_LE(worst_fast, 2e-5);
        EXPECT_LE(worst_norm, 1e-6);
      });
    }
  }
}

// Evenly spaced sampling of a compiled track: sample i is the curve at x_i = begin + (end − begin)·i/(N − 1)
// (within 1e-6 rad of the double curve on the same keys there, float; 1e-13, double — plus,
// where a sample's parameter is rounded to float first, what that rounding moves the curve),
// and outside the domain what evaluate() gives at the rounded parameter (the outside policy):
// for every family and space, fitted or not, timed or not, over the whole domain, past both
// ends, backwards, within one segment, sparser than the segments, at one point, on every
// instruction set. Ranges that are not finite are errors.
TEST(CompiledCurve, BatchedUniformSamplingIsTheCurveAtEvenlySpacedParameters) {
  const std::vector<Quatf> fkeys = walk_float(13, 0.9, 147);
  const std::vector<float> ftimes = batch_times(fkeys.size());
  for (const BatchCurveCase& c : kBatchCurveCases) {
    SCOPED_TRACE(std::string(to_string(c.scheme)) + " " + std::string(to_string(c.space)) + (c.timed ? " timed" : ""));
    const auto [dcurve, fitted, unfitted] = batch_curves(c, fkeys, ftimes);
    const double a = dcurve.domain_begin(), b = dcurve.domain_end(), w = b - a;
    struct Range {
      double begin, end;
      std::size_t n;
    };
    const Range ranges[] = {{a, b, 4097},
                            {a - 0.1 * w, b + 0.1 * w, 3001},
                            {b, a, 2000},
                            {a + 0.31 * w, a + 0.36 * w, 500},
                            {a, b, 7},
                            {a + 0.5 * w, a + 0.5 * w, 40},
                            {a + 0.2 * w, b, 1},
                            {a, b, 2},
                            {a, b, 0}};
    for (const Range& r : ranges) {
      SCOPED_TRACE("[" + std::to_string(r.begin) + ", " + std::to_string(r.end) + "] N " + std::to_string(r.n));
      const float fb = float(r.begin), fe = float(r.end);
      auto x_at = [&](std::size_t i) {
        return r.n == 1 ? double(fb) : i + 1 == r.n ? double(fe) : double(fb) + (double(fe) - double(fb)) * double(i) / double(r.n - 1);
      };
      std::vector<Quatd> dout(r.n);
      CompiledCurve<double>(dcurve).sample_uniform(double(fb), double(fe), dout);
      for (std::size_t i = 0; i < r.n; ++i) ASSERT_LE(rotation_angle(dout[i], dcurve(x_at(i))), 1e-13) << "double, i " << i;
      for (const CompiledCurve<float>* fc : {&fitted, &unfitted}) {
        SCOPED_TRACE(fc == &fitted ? "fitted" : "not fitted");
        test::for_each_batch_isa([&] {
          for (SlerpMode mode : {SlerpMode::kExact, SlerpMode::kFast}) {
            std::vector<Quatf> out(r.n);
            CompiledCurve<float>(fc->curve(), fitting(fc == &fitted, mode)).sample_uniform(fb, fe, out);
            const double bound = mode == SlerpMode::kExact || fc == &fitted ? 1e-6 : 2e-5;
            for (std::size_t i = 0; i < r.n; ++i) {
              const double x = x_at(i);
              const float xf = float(x);
              const Quatd got = quat_cast<double>(out[i]);
              ASSERT_NEAR(norm(got), 1.0, bound) << "i " << i;
              if (x >= a && x <= b) {
                const Quatd truth = dcurve(x);
                const double rounding = rotation_angle(truth, dcurve(double(xf)));
                ASSERT_LE(rotation_angle(got, truth), bound + rounding) << "i " << i << " x " << x;
              } else {
                ASSERT_LE(rotation_angle(got, quat_cast<double>(fc->curve()(xf))), bound) << "outside, i " << i << " x " << x;
              }
            }
          }
        });
      }
    }
  }
  const CompiledCurve<float> track(QuatCurve<float>(fkeys, float_options(SplineScheme::kCatmullRom, CurveSpace::kSphere)));
  std::vector<Quatf> out(10, Quatf{7.0f, 7.0f, 7.0f, 7.0f});
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_THROW(track.sample_uniform(nan, 1.0f, out), Error);
  EXPECT_THROW(track.sample_uniform(0.0f, inf, out), Error);
  EXPECT_THROW(track.curve().sample_uniform(0.0f, inf, out), Error);
  for (const Quatf& q : out) EXPECT_EQ(q.w, 7.0f);  // nothing written
}

// The batched sampling of cubic slerp pyramids agrees with evaluate(): within 1e-14 rad (exact,
// double), 2e-6 rad (exact, float) and 1e-4 rad (fast) — six kernel slerps, each within its
// bound — for every cubic family, end condition, knot spacing and timed keys.
TEST(CompiledCurve, BatchedSamplingMatchesEvaluate) {
  const auto keys = walk(13, 0.7, 131);
  std::vector<double> times;
  for (std::size_t i = 0; i < keys.size(); ++i) times.push_back(0.4 * double(i) + 0.15 * double(i % 3));
  struct BatchCase {
    SplineScheme scheme;
    SplineEnds ends;
    KnotSpacing spacing;
    bool timed;
  };
  const BatchCase cases[] = {{SplineScheme::kCatmullRom, SplineEnds::kOpen, KnotSpacing::kUniform, false},
                        {SplineScheme::kCatmullRom, SplineEnds::kExtrapolate, KnotSpacing::kUniform, false},
                        {SplineScheme::kCatmullRom, SplineEnds::kClamp, KnotSpacing::kCentripetal, false},
                        {SplineScheme::kCatmullRom, SplineEnds::kClosed, KnotSpacing::kUniform, false},
                        {SplineScheme::kCatmullRom, SplineEnds::kExtrapolate, KnotSpacing::kUniform, true},
                        {SplineScheme::kBSpline, SplineEnds::kOpen, KnotSpacing::kUniform, false},
                        {SplineScheme::kBSpline, SplineEnds::kClosed, KnotSpacing::kUniform, true},
                        {SplineScheme::kBezier, SplineEnds::kOpen, KnotSpacing::kUniform, false},
                        {SplineScheme::kKochanekBartels, SplineEnds::kOpen, KnotSpacing::kUniform, true}};
  for (const BatchCase& c : cases) {
    auto o = options(c.scheme, CurveSpace::kSphere, c.ends);
    o.spline.spacing = c.spacing;
    o.spline.period = 6.5;
    const std::vector<Quatd> pts(keys.begin(), keys.begin() + (c.scheme == SplineScheme::kBezier ? 13 : 13));
    const QuatCurve<double> curve(pts, o, c.timed ? std::span<const double>(times) : std::span<const double>());
    std::vector<double> xs;
    for (int i = 0; i <= 700; ++i) xs.push_back(curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * i / 700.0);
    std::vector<Quatd> exact(xs.size()), fast(xs.size());
    CompiledCurve<double>(curve, fitting(true, SlerpMode::kExact)).sample(xs, exact);
    CompiledCurve<double>(curve, fitting(true, SlerpMode::kFast)).sample(xs, fast);
    double worst_exact = 0, worst_fast = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      worst_exact = std::max(worst_exact, rotation_angle(exact[i], curve(xs[i])));
      worst_fast = std::max(worst_fast, rotation_angle(fast[i], curve(xs[i])));
    }
    EXPECT_LE(worst_exact, 1e-14) << to_string(c.scheme) << " " << to_string(c.ends);
    EXPECT_LE(worst_fast, 1e-4) << to_string(c.scheme) << " " << to_string(c.ends);
  }
  // Float, and a construction that is not a cubic slerp pyramid (squad) falling back.
  std::vector<Quatf> fkeys;
  for (const Quatd& q : keys) fkeys.push_back(quat_cast<float>(q));
  QuatCurveOptions<float> fo;
  fo.spline.ends = SplineEnds::kExtrapolate;
  const QuatCurve<float> fcurve(fkeys, fo);
  std::vector<float> fx;
  for (int i = 0; i <= 500; ++i) fx.push_back(12.0f * float(i) / 500.0f);
  std::vector<Quatf> fout(fx.size());
  CompiledCurve<float>(fcurve).sample(fx, fout);
  for (std::size_t i = 0; i < fx.size(); ++i) EXPECT_LE(rotation_angle(fout[i], fcurve(fx[i])), 2e-6f);
  const QuatCurve<double> squad(keys, options(SplineScheme::kSquad, CurveSpace::kSphere));
  std::vector<double> sx{0.0, 1.5, 7.25};
  std::vector<Quatd> sout(3);
  const CompiledCurve<double> squad_track(squad);
  for (std::size_t k = 0; k < squad.segment_count(); ++k) EXPECT_EQ(squad_track.segment_path(k), SegmentPath::kEvaluate);
  squad_track.sample(sx, sout);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(sout[i], squad(sx[i]));
}

// Keys as given (keep_signs) with one negated: the raw path's arcs through it are over a quarter
// turn on S^3, which the fused kernel cannot take; those segments go through the six slerp
// batches, the others stay fused, and every sample, sorted or shuffled, is evaluate()'s
// (double within 1e-13 rad, float within 1e-6). The path names are the documented ones.
TEST(CompiledCurve, SegmentsTheFusedKernelCannotTakeGoThroughSlerpBatches) {
  std::vector<Quatd> keys = walk(9, 0.5, 197);
  keys[4] = -keys[4];
  QuatCurveOptions<double> o = options(SplineScheme::kCatmullRom, CurveSpace::kSphere);
  o.keep_signs = true;
  const CompiledCurve<double> track{QuatCurve<double>(keys, o)};
  const QuatCurve<double>& curve = track.curve();
  std::size_t batches = 0, fused = 0;
  for (std::size_t k = 0; k < curve.segment_count(); ++k) {
    const SegmentPath path = track.segment_path(k);
    batches += path == SegmentPath::kSlerpBatches;
    fused += path == SegmentPath::kFused;
  }
  EXPECT_GT(batches, 0u);
  EXPECT_GT(fused, 0u);
  EXPECT_EQ(track.segment_path(curve.segment_count()), SegmentPath::kEvaluate);
  std::vector<double> xs;
  for (int i = 0; i <= 800; ++i) xs.push_back(curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * i / 800.0);
  std::vector<double> shuffled = xs;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(198));
  CurveSampleScratch<double> scratch;
  for (const std::vector<double>* x : {&xs, &shuffled}) {
    test::for_each_batch_isa([&] {
      std::vector<Quatd> out(x->size());
      track.sample(*x, out, scratch);
      for (std::size_t i = 0; i < x->size(); ++i) ASSERT_LE(rotation_angle(out[i], curve((*x)[i])), 1e-13) << (*x)[i];
    });
  }
  std::vector<Quatf> fkeys;
  for (const Quatd& q : keys) fkeys.push_back(quat_cast<float>(q));
  QuatCurveOptions<float> fo;
  fo.keep_signs = true;
  const CompiledCurve<float> ftrack{QuatCurve<float>(fkeys, fo)};
  std::vector<float> fx(shuffled.begin(), shuffled.end());
  std::vector<Quatf> fout(fx.size());
  ftrack.sample(fx, fout);
  for (std::size_t i = 0; i < fx.size(); ++i)
    ASSERT_LE(rotation_angle(quat_cast<double>(fout[i]), quat_cast<double>(ftrack.curve()(fx[i]))), 1e-6) << fx[i];
  EXPECT_EQ(to_string(SegmentPath::kFitted), "fitted");
  EXPECT_EQ(to_string(SegmentPath::kFused), "fused");
  EXPECT_EQ(to_string(SegmentPath::kSlerpBatches), "slerp-batches");
  EXPECT_EQ(to_string(SegmentPath::kEvaluate), "evaluate");
}

// One scratch serves many calls and many tracks (a long curve's grouping, then a short one's,
// then the long one's again) with the results a fresh scratch gives, bit for bit; a moved-from
// scratch's successor works; copies of a track share its constants and sample alike; spans of
// different sizes are an error that names both sizes.
TEST(CompiledCurve, ScratchIsReusedAcrossCallsAndTracks) {
  const CompiledCurve<float> long_track{QuatCurve<float>(walk_float(60, 0.6, 199), QuatCurveOptions<float>{})};
  const CompiledCurve<float> short_track{QuatCurve<float>(walk_float(5, 0.6, 200), QuatCurveOptions<float>{})};
  auto shuffled_over = [](const CompiledCurve<float>& t, std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(t.curve().domain_begin(), t.curve().domain_end());
    std::vector<float> xs(n);
    for (float& x : xs) x = u(rng);
    return xs;
  };
  const std::vector<float> long_x = shuffled_over(long_track, 20000, 201), short_x = shuffled_over(short_track, 300, 202);
  auto fresh = [](const CompiledCurve<float>& t, const std::vector<float>& xs) {
    std::vector<Quatf> out(xs.size());
    t.sample(xs, out);
    return out;
  };
  const std::vector<Quatf> long_want = fresh(long_track, long_x), short_want = fresh(short_track, short_x);
  CurveSampleScratch<float> scratch;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Quatf> a(long_x.size()), b(short_x.size());
    long_track.sample(long_x, a, scratch);
    short_track.sample(short_x, b, scratch);
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], long_want[i]) << "pass " << pass << " i " << i;
    for (std::size_t i = 0; i < b.size(); ++i) ASSERT_EQ(b[i], short_want[i]) << "pass " << pass << " i " << i;
  }
  CurveSampleScratch<float> moved(std::move(scratch));
  std::vector<Quatf> c(long_x.size());
  long_track.sample(long_x, c, moved);
  for (std::size_t i = 0; i < c.size(); ++i) ASSERT_EQ(c[i], long_want[i]) << i;
  const CompiledCurve<float> copy = long_track;
  EXPECT_EQ(&copy.curve(), &long_track.curve());
  std::vector<Quatf> too_few(3);
  try {
    copy.sample(long_x, too_few);
    ADD_FAILURE() << "spans of different sizes were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("20000 parameters but room for 3"), std::string::npos) << e.what();
  }
}

// Evenly spaced samples with derivatives: on double sphere-space pyramids, the central
// differences of the fused kernel's values give evaluate()'s q within 1e-13 rad, ω within 1e-7
// and α within 1e-4 of the curve's largest |ω| and |α| — for every cubic family, open, closed and
// timed, clamped and extrapolated, over the domain and past both ends, at joints and at a
// domain end where a step leaves the segment; orders 0 and 1 give the same q and ω; float tracks
// and the expmap spaces are evaluate() bit for bit. An order past 2, or a range that is not
// finite, is an error.
TEST(CompiledCurve, EvenlySpacedSamplesWithDerivativesAreEvaluates) {
  const std::vector<Quatd> keys = walk(11, 0.8, 203);
  std::vector<double> times;
  for (std::size_t i = 0; i < keys.size(); ++i) times.push_back(1.0 + 0.5 * double(i) + 0.2 * double(i % 3));
  struct Case {
    SplineScheme scheme;
    SplineEnds ends;
    bool timed;
    OutsideRange outside;
  };
  const Case cases[] = {{SplineScheme::kCatmullRom, SplineEnds::kOpen, false, OutsideRange::kClamp},
                        {SplineScheme::kCatmullRom, SplineEnds::kExtrapolate, true, OutsideRange::kExtrapolate},
                        {SplineScheme::kCatmullRom, SplineEnds::kClosed, false, OutsideRange::kExtrapolate},
                        {SplineScheme::kBSpline, SplineEnds::kOpen, true, OutsideRange::kClamp},
                        {SplineScheme::kBezier, SplineEnds::kOpen, false, OutsideRange::kExtrapolate},
                        {SplineScheme::kKochanekBartels, SplineEnds::kOpen, true, OutsideRange::kClamp}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.scheme)) + " " + std::string(to_string(c.ends)) + (c.timed ? " timed" : ""));
    QuatCurveOptions<double> o = options(c.scheme, CurveSpace::kSphere, c.ends);
    o.outside = c.outside;
    o.spline.period = 6.5;
    const std::size_t count = c.scheme == SplineScheme::kBezier ? 10 : keys.size();
    const std::vector<Quatd> k(keys.begin(), keys.begin() + std::ptrdiff_t(count));
    const std::vector<double> t(times.begin(), times.begin() + std::ptrdiff_t(count));
    const CompiledCurve<double> track{QuatCurve<double>(k, o, c.timed ? std::span<const double>(t) : std::span<const double>())};
    const QuatCurve<double>& curve = track.curve();
    const double a = curve.domain_begin(), b = curve.domain_end(), w = b - a;
    for (const auto& [begin, end, n] : {std::tuple{a, b, std::size_t(1201)}, std::tuple{a - 0.1 * w, b + 0.1 * w, std::size_t(777)},
                                       std::tuple{b, a, std::size_t(300)}, std::tuple{a, b, std::size_t(1)}}) {
      std::vector<CurveSample<double>> got(n), first(n);
      track.sample_uniform(begin, end, got, 2);
      track.sample_uniform(begin, end, first, 1);
      std::vector<CurveSample<double>> want(n);
      double speed = 0, accel = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double x = n == 1 ? begin : i + 1 == n ? end : begin + (end - begin) * double(i) / double(n - 1);
        want[i] = curve.evaluate(x, 2);
        speed = std::max(speed, norm(want[i].velocity));
        accel = std::max(accel, norm(want[i].acceleration));
      }
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_LE(rotation_angle(got[i].q, want[i].q), 1e-13) << "i " << i;
        ASSERT_LE(norm(got[i].velocity - want[i].velocity), 1e-7 * std::max(speed, 1.0)) << "i " << i;
        ASSERT_LE(norm(got[i].acceleration - want[i].acceleration), 1e-4 * std::max(accel, 1.0)) << "i " << i;
        ASSERT_EQ(first[i].q, got[i].q) << "i " << i;
        ASSERT_EQ(first[i].velocity, got[i].velocity) << "i " << i;
      }
    }
  }
  // Float tracks and the expmap spaces: evaluate() itself.
  const CompiledCurve<float> ftrack{QuatCurve<float>(walk_float(9, 0.8, 204), QuatCurveOptions<float>{})};
  std::vector<CurveSample<float>> fout(200);
  ftrack.sample_uniform(ftrack.curve().domain_begin(), ftrack.curve().domain_end(), fout, 2);
  for (std::size_t i = 0; i < fout.size(); ++i) {
    const float x = float(double(ftrack.curve().domain_begin()) +
                          (double(ftrack.curve().domain_end()) - double(ftrack.curve().domain_begin())) * double(i) / 199.0);
    const CurveSample<float> e = ftrack.curve().evaluate(x, 2);
    ASSERT_EQ(fout[i].q, e.q) << i;
    ASSERT_EQ(fout[i].acceleration, e.acceleration) << i;
  }
  const CompiledCurve<double> etrack{QuatCurve<double>(keys, options(SplineScheme::kCatmullRom, CurveSpace::kExpMap))};
  std::vector<CurveSample<double>> eout(50);
  etrack.sample_uniform(1.0, 4.0, eout, 2);
  for (std::size_t i = 0; i < eout.size(); ++i) {
    const CurveSample<double> e = etrack.curve().evaluate(1.0 + 3.0 * double(i) / 49.0, 2);
    ASSERT_EQ(eout[i].velocity, e.velocity) << i;
  }
  EXPECT_THROW(etrack.sample_uniform(0.0, 1.0, eout, 3), Error);
  EXPECT_THROW(etrack.sample_uniform(0.0, std::numeric_limits<double>::infinity(), eout, 1), Error);
}

// The key sets users have — a smooth walk, large steps (0.8–2.0 rad of rotation from key to
// key: 46°–115°) and independent random keys — compile with every sphere-space segment fitted
// (pieces where needed), and sample within 1e-6 rad of the construction in double on the same
// keys: sorted and shuffled parameters at those parameters, evenly spaced samples at the exact
// x_i (no allowance for rounding x_i to float), on every instruction set; Catmull-Rom, B-spline
// and Kochanek–Bartels, uniform and timed (the errors below are in units of the bound).
TEST(CompiledCurve, LargeStepsAndRandomKeysAreFittedAndAccurate) {
  std::mt19937_64 rng(211);
  std::normal_distribution<double> g;
  auto keys_of = [&](int kind) {
    std::vector<Quatd> q{normalized(Quatd{g(rng), g(rng), g(rng), g(rng)})};
    std::uniform_real_distribution<double> step(kind == 0 ? 0.2 : 0.8, kind == 0 ? 0.8 : 2.0);
    while (q.size() < 40) {
      if (kind == 2) q.push_back(normalized(Quatd{g(rng), g(rng), g(rng), g(rng)}));
      else q.push_back(q.back() * test::rotation_about(test::random_unit_vec3<double>(rng), step(rng)));
    }
    return q;
  };
  std::vector<double> times;
  for (int i = 0; i < 40; ++i) times.push_back(2.0 + 0.5 * i + 0.2 * (i % 3));
  const std::vector<float> ftimes(times.begin(), times.end());
  const std::vector<double> dtimes(ftimes.begin(), ftimes.end());
  for (int kind : {0, 1, 2})
    for (SplineScheme scheme : {SplineScheme::kCatmullRom, SplineScheme::kBSpline, SplineScheme::kKochanekBartels})
      for (bool timed : {false, true}) {
        SCOPED_TRACE(std::string(kind == 0 ? "walk" : kind == 1 ? "large steps" : "random keys") + " " +
                     std::string(to_string(scheme)) + (timed ? " timed" : ""));
        const std::vector<Quatd> dkeys = keys_of(kind);
        std::vector<Quatf> fkeys;
        for (const Quatd& q : dkeys) fkeys.push_back(quat_cast<float>(q));
        QuatCurveOptions<float> of;
        of.spline.scheme = scheme;
        const CompiledCurve<float> track{QuatCurve<float>(fkeys, of, timed ? std::span<const float>(ftimes) : std::span<const float>())};
        const QuatCurve<float>& curve = track.curve();
        // The float curve's own control points (normalized in float), in double: on segments
        // this ill-conditioned, keys normalized in double instead move the curve by more than
        // 1e-6 rad themselves.
        std::vector<Quatf> prepared(curve.control_points().begin(), curve.control_points().end());
        QuatCurveOptions<double> od = options(scheme, CurveSpace::kSphere);
        od.keep_signs = true;
        const QuatCurve<double> exact(widened(prepared), od,
                                      timed ? std::span<const double>(dtimes) : std::span<const double>());
        // Against the construction in double at the same (float) parameters: float evaluate()
        // itself drifts from it by up to 1e-6 rad and more on keys this far apart.
        // Timed Catmull-Rom on keys this far apart has segments whose float knots alone move them
        // by more than 1e-6 rad; there the track may be no further from the double curve than the
        // float curve's own evaluate() is (twice that).
        const bool ill_conditioned = timed && scheme == SplineScheme::kCatmullRom && kind > 0;
        auto excess = [&](const Quatf& got, double x) {
          const Quatd truth = exact(x);
          double allowed = 1e-6;
          if (ill_conditioned) allowed = std::max(allowed, 2 * rotation_angle(quat_cast<double>(curve(float(x))), truth));
          return rotation_angle(quat_cast<double>(got), truth) / allowed;
        };
        auto error_at = [&](const std::vector<float>& at) {
          std::vector<Quatf> got(at.size());
          track.sample(at, got);
          double worst = 0;
          for (std::size_t i = 0; i < at.size(); ++i) worst = std::max(worst, excess(got[i], double(at[i])));
          return worst;
        };
        // Every segment fitted; timed Catmull-Rom with uneven knots extrapolates its level-1 arcs
        // over several key intervals, and keys this far apart leave a few segments no 32 pieces
        // fit (they are evaluated, in double).
        std::size_t fitted = 0;
        for (std::size_t k = 0; k < curve.segment_count(); ++k) fitted += track.segment_path(k) == SegmentPath::kFitted;
        if (timed && scheme == SplineScheme::kCatmullRom && kind > 0) {
          EXPECT_GE(double(fitted), 0.8 * double(curve.segment_count()));
        } else {
          EXPECT_EQ(fitted, curve.segment_count());
        }
        const double a = exact.domain_begin(), b = exact.domain_end();
        std::vector<float> xs;
        for (int i = 0; i <= 3000; ++i) xs.push_back(float(a + (b - a) * i / 3000.0));
        std::vector<float> shuffled = xs;
        std::shuffle(shuffled.begin(), shuffled.end(), rng);
        test::for_each_batch_isa([&] {
          EXPECT_LE(error_at(xs), 1.0);
          EXPECT_LE(error_at(shuffled), 1.0);
          std::vector<Quatf> even(2501);
          track.sample_uniform(float(a), float(b), even);
          double worst = 0;
          for (std::size_t i = 0; i < even.size(); ++i) {
            const double x = i + 1 == even.size() ? double(float(b)) : double(float(a)) + (double(float(b)) - double(float(a))) * double(i) / 2500.0;
            worst = std::max(worst, excess(even[i], x));
          }
          EXPECT_LE(worst, 1.0);
        });
      }
}

}  // namespace
}  // namespace qv
