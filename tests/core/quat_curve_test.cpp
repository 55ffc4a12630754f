// quat_curve.hpp: every scheme in every space on quaternions — unit norm, the commuting-axis
// reduction to a Euclidean spline of angles, analytic derivatives against finite differences,
// the continuity the notes claim (measured), the optimizing spline, timed tracks.

#include "quatviz/core/quat_curve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "../support/batch_isa.hpp"
#include "../support/generators.hpp"
#include "quatviz/core/min_accel.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

using test::kEps;

// A random walk on S^3 with steps of about `step` radians of rotation: smooth-ish keys.
std::vector<Quatd> walk(std::size_t n, double step, std::uint64_t seed = 101) {
  std::mt19937_64 rng(seed);
  std::vector<Quatd> q{test::random_unit<double>(rng)};
  while (q.size() < n) q.push_back(q.back() * test::rotation_about(test::random_unit_vec3<double>(rng), step));
  return q;
}

// The same walk rounded to float (float curves' keys).
std::vector<Quatf> walk_float(std::size_t n, double step, std::uint64_t seed = 101) {
  std::vector<Quatf> q;
  for (const Quatd& k : walk(n, step, seed)) q.push_back(quat_cast<float>(k));
  return q;
}

// Float keys widened to double: a double curve on the very values a float one is built from.
std::vector<Quatd> widened(const std::vector<Quatf>& keys) {
  std::vector<Quatd> q;
  for (const Quatf& k : keys) q.push_back(quat_cast<double>(k));
  return q;
}

QuatCurveOptions<double> options(SplineScheme scheme, CurveSpace space, SplineEnds ends = SplineEnds::kOpen) {
  QuatCurveOptions<double> o;
  o.spline.scheme = scheme;
  o.spline.ends = ends;
  o.space = space;
  return o;
}

struct Case {
  SplineScheme scheme;
  SplineEnds ends;
};
const std::vector<Case> kCases{{SplineScheme::kSlerp, SplineEnds::kOpen},        {SplineScheme::kBezier, SplineEnds::kOpen},
                               {SplineScheme::kCatmullRom, SplineEnds::kOpen},   {SplineScheme::kCatmullRom, SplineEnds::kExtrapolate},
                               {SplineScheme::kCatmullRom, SplineEnds::kClamp},  {SplineScheme::kCatmullRom, SplineEnds::kClosed},
                               {SplineScheme::kBSpline, SplineEnds::kOpen},      {SplineScheme::kBSpline, SplineEnds::kClosed},
                               {SplineScheme::kDeCasteljau, SplineEnds::kOpen},  {SplineScheme::kSquad, SplineEnds::kOpen},
                               {SplineScheme::kKochanekBartels, SplineEnds::kOpen}};
const std::vector<CurveSpace> kSpaces{CurveSpace::kSphere, CurveSpace::kEuclid, CurveSpace::kExpMap, CurveSpace::kExpMapBase};

// Unit norm everywhere; the expmap space gets it without renormalizing (a product of unit
// factors), within 16 eps.
TEST(QuatCurve, EverySchemeInEverySpaceStaysOnS3) {
  const auto keys = walk(10, 0.7);
  for (const Case& c : kCases) {
    for (CurveSpace space : kSpaces) {
      const QuatCurve<double> curve(keys, options(c.scheme, space, c.ends));
      for (int i = 0; i <= 200; ++i) {
        const double x = curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * i / 200.0;
        EXPECT_NEAR(norm(curve(x)), 1.0, 16 * kEps<double>) << to_string(c.scheme) << " " << to_string(space);
      }
    }
  }
}

// Rotations about one fixed axis commute, so every construction but euclid's (which moves
// along chords) reduces to the Euclidean spline of the rotation angles: checked against the
// generic Spline on R^1, for every scheme.
TEST(QuatCurve, CommutingRotationsReduceToTheEuclideanSplineOfAngles) {
  const std::vector<double> angles{0.1, 0.9, 1.3, 2.4, 2.0, 2.9, 3.6, 4.0, 5.1, 5.3};
  const Vec3<double> axis{{0, 0.6, 0.8}};
  std::vector<Quatd> keys;
  std::vector<Vec<double, 1>> halves;
  for (double a : angles) {
    keys.push_back(from_axis_angle(axis, a));
    halves.push_back(Vec<double, 1>{{a / 2}});
  }
  for (const Case& c : kCases) {
    if (c.ends == SplineEnds::kClosed) continue;  // a closed loop of angles is not a loop of rotations
    SplineOptions<double> so;
    so.scheme = c.scheme;
    so.ends = c.ends;
    const Spline<Vec<double, 1>, Lerp<Vec<double, 1>>> reference(std::span<const Vec<double, 1>>(halves), so);
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
      auto o = options(c.scheme, space, c.ends);
      o.keep_signs = true;  // half-angles beyond π/2 are part of the data here
      const QuatCurve<double> curve(keys, o);
      for (int i = 0; i <= 50; ++i) {
        const double x = curve.domain_end() * i / 50.0;
        const Quatd expected = exp_map(axis * reference(x)[0]);
        EXPECT_LE(test::max_abs_diff(curve(x), expected), 1e-13) << to_string(c.scheme) << " " << to_string(space) << " x=" << x;
      }
    }
  }
}

// The test's own finite differences (h = 1e-5), independent of the library's numeric scheme.
CurveSample<double> finite_differences(const QuatCurve<double>& c, std::size_t k, double x) {
  const double h = 1e-5;
  auto q = [&](double at) { return c.evaluate_segment(k, at, 0).q; };
  CurveSample<double> r;
  r.q = q(x);
  r.velocity = log_map(q(x + h) * conjugate(q(x - h))) / h;
  const Vec3<double> ahead = log_map(q(x + h) * conjugate(r.q)) * (2 / h), behind = log_map(r.q * conjugate(q(x - h))) * (2 / h);
  r.acceleration = (ahead - behind) / h;
  return r;
}

// The analytic derivatives (expmap: the product rule on the cumulative form; sphere slerp: its
// constant ω) and the numeric ones (every other space) agree with the test's finite
// differences to 1e-6 of the curve's own scale.
TEST(QuatCurve, DerivativesMatchFiniteDifferences) {
  const auto keys = walk(10, 0.8, 102);
  for (const Case& c : kCases) {
    for (CurveSpace space : kSpaces) {
      const QuatCurve<double> curve(keys, options(c.scheme, space, c.ends));
      for (std::size_t k = 0; k < curve.segment_count(); ++k) {
        const auto [x0, x1] = curve.segment_span(k);
        for (double f : {0.0, 0.3, 0.77, 1.0}) {
          const double x = x0 + (x1 - x0) * f;
          const CurveSample<double> got = curve.evaluate_segment(k, x), want = finite_differences(curve, k, x);
          const double vs = std::max(1.0, norm(want.velocity)), as = std::max(1.0, norm(want.acceleration));
          EXPECT_LE(norm(got.velocity - want.velocity), 1e-6 * vs) << to_string(c.scheme) << " " << to_string(space) << " k=" << k;
          EXPECT_LE(norm(got.acceleration - want.acceleration), 2e-4 * as)
              << to_string(c.scheme) << " " << to_string(space) << " k=" << k;
        }
      }
    }
  }
  // Slerp: constant ω = 2 log(q_{i+1} q_i*) per unit u, zero α, in the sphere space.
  const QuatCurve<double> s(keys, options(SplineScheme::kSlerp, CurveSpace::kSphere));
  const CurveSample<double> mid = s.evaluate(2.5);
  EXPECT_LE(norm(mid.velocity - log_map(keys[3] * conjugate(keys[2])) * 2.0), 1e-14);
  EXPECT_EQ(norm(mid.acceleration), 0.0);
}

double jump_velocity_scale(const ContinuityReport<double>& r) { return r.max_velocity_jump / std::max(r.max_speed, 1e-300); }
double jump_acceleration_scale(const ContinuityReport<double>& r) {
  return r.max_acceleration_jump / std::max(r.max_acceleration, 1e-300);
}

// What the notes claim, measured: Catmull-Rom interpolates and is C1 but not C2; the uniform
// B-spline is C2 and does not interpolate; Bezier only meets at every third point (C0). The
// spherical and exponential-map forms keep Catmull-Rom's C1 (shown exactly by the symmetry of
// the pyramid at a joint, and by the cumulative basis' derivatives); the bounds are those of
// the numeric derivatives.
TEST(QuatCurve, ContinuityIsWhatTheNotesSay) {
  const auto keys = walk(12, 0.6, 103);
  for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kEuclid, CurveSpace::kExpMap}) {
    const std::string name(to_string(space));
    const QuatCurve<double> cr(keys, options(SplineScheme::kCatmullRom, space));
    const auto rc = continuity_report(cr);
    EXPECT_LE(rc.max_value_jump, 1e-13) << name;
    EXPECT_LE(jump_velocity_scale(rc), 1e-7) << name;
    EXPECT_GE(jump_acceleration_scale(rc), 1e-2) << name;  // C1, not C2
    for (std::size_t k = 0; k + 2 < keys.size(); ++k) EXPECT_LE(geodesic_distance(cr(double(k)), keys[k + 1]), 1e-13) << name;

    const QuatCurve<double> bs(keys, options(SplineScheme::kBSpline, space));
    const auto rb = continuity_report(bs);
    EXPECT_LE(rb.max_value_jump, 1e-13) << name;
    if (space != CurveSpace::kSphere) {
      EXPECT_LE(jump_velocity_scale(rb), 1e-7) << name;
      EXPECT_LE(jump_acceleration_scale(rb), 1e-5) << name;  // C2
    }
    double nearest = 1;
    for (std::size_t k = 0; k + 3 < keys.size(); ++k) nearest = std::min(nearest, geodesic_distance(bs(double(k)), keys[k + 1]));
    EXPECT_GT(nearest, 1e-3) << name;  // approximates, does not interpolate

    std::vector<Quatd> bezier_keys(keys.begin(), keys.begin() + 10);
    const QuatCurve<double> bz(bezier_keys, options(SplineScheme::kBezier, space));
    const auto rz = continuity_report(bz);
    EXPECT_LE(rz.max_value_jump, 1e-13) << name;
    EXPECT_GE(jump_velocity_scale(rz), 1e-2) << name;  // C0 only
    for (std::size_t k = 0; k <= 3; ++k) EXPECT_LE(geodesic_distance(bz(double(k)), bezier_keys[3 * k]), 1e-13) << name;
  }
}

// The optimizing spline interpolates its keys and has less integrated squared angular
// acceleration than Catmull-Rom through the same keys (the same domain: extrapolated ends).
TEST(QuatCurve, MinAccelBeatsCatmullRomOnItsOwnEnergy) {
  for (bool closed : {false, true}) {
    const auto keys = walk(12, 0.9, 104);
    auto o = options(SplineScheme::kMinAccel, CurveSpace::kSphere, closed ? SplineEnds::kClosed : SplineEnds::kOpen);
    const QuatCurve<double> opt(keys, o);
    EXPECT_EQ(opt.domain_end(), closed ? 12.0 : 11.0);
    for (std::size_t k = 0; k < keys.size(); ++k) EXPECT_LE(geodesic_distance(opt(double(k)), keys[k]), 1e-12);
    const SplineEnds cr_ends = closed ? SplineEnds::kClosed : SplineEnds::kExtrapolate;
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap}) {
      const QuatCurve<double> cr(keys, options(SplineScheme::kCatmullRom, space, cr_ends));
      const double e_opt = integrated_squared_acceleration(opt), e_cr = integrated_squared_acceleration(cr);
      EXPECT_LT(e_opt, e_cr) << "closed=" << closed << " " << to_string(space);
    }
    const MinAccelResult<double> r = min_accel_spline(std::span<const Quatd>(keys), {}, closed, 12.0);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(r.energy, r.initial_energy);
    EXPECT_EQ(r.samples.size(), closed ? 12u * 16u : 11u * 16u + 1u);
  }
}

// A float optimizing spline keyed 25 times a second at t ≈ 1000 s follows the double one built
// from the same float keys and times within 1e-4 rad (its samples are optimized at the float
// parameters its spline then uses; rounded after the solve, they had put it 2.3e-3 rad off).
TEST(QuatCurve, FloatMinAccelTrackLateInTimeFollowsTheDoubleOne) {
  const std::vector<Quatf> fkeys = walk_float(30, 0.5, 171);
  std::vector<float> ftimes;
  for (std::size_t i = 0; i < fkeys.size(); ++i) ftimes.push_back(1000.0f + 0.04f * float(i) + 0.01f * float(i % 3));
  const std::vector<Quatd> dkeys = widened(fkeys);
  const std::vector<double> dtimes(ftimes.begin(), ftimes.end());
  QuatCurveOptions<float> fo;
  fo.spline.scheme = SplineScheme::kMinAccel;
  const QuatCurve<float> fcurve(fkeys, fo, ftimes);
  const QuatCurve<double> dcurve(dkeys, options(SplineScheme::kMinAccel, CurveSpace::kSphere), dtimes);
  double worst = 0;
  for (int i = 0; i <= 2000; ++i) {
    const float x = fcurve.domain_begin() + (fcurve.domain_end() - fcurve.domain_begin()) * float(i) / 2000.0f;
    worst = std::max(worst, rotation_angle(quat_cast<double>(fcurve(x)), dcurve(double(x))));
  }
  EXPECT_LE(worst, 1e-4);
}

// Timed tracks: keys reached at their times, velocity per unit time, explicit outside policy.
TEST(QuatCurve, TimedTracks) {
  const auto keys = walk(6, 0.5, 105);
  std::vector<Key<double>> track;
  const std::vector<double> times{0.0, 0.5, 2.0, 2.25, 4.0, 6.5};
  for (std::size_t i = 0; i < keys.size(); ++i) track.push_back(Key<double>{times[i], keys[i]});
  for (SplineScheme scheme : {SplineScheme::kSlerp, SplineScheme::kCatmullRom, SplineScheme::kSquad,
                              SplineScheme::kKochanekBartels, SplineScheme::kMinAccel}) {
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap}) {
      auto o = options(scheme, space, scheme == SplineScheme::kCatmullRom ? SplineEnds::kExtrapolate : SplineEnds::kOpen);
      const QuatCurve<double> c = make_track(std::span<const Key<double>>(track), o, OutsideRange::kClamp);
      EXPECT_TRUE(c.timed());
      EXPECT_EQ(c.domain_begin(), 0.0);
      EXPECT_EQ(c.domain_end(), 6.5);
      for (std::size_t i = 0; i < keys.size(); ++i)
        EXPECT_LE(geodesic_distance(c(times[i]), keys[i]), 1e-12) << to_string(scheme) << " " << to_string(space);
      EXPECT_EQ(c(-1.0), c(0.0));
      EXPECT_EQ(c(9.0), c(6.5));
      EXPECT_EQ(norm(c.evaluate(9.0).velocity), 0.0);
      const QuatCurve<double> e = make_track(std::span<const Key<double>>(track), o, OutsideRange::kExtrapolate);
      EXPECT_GT(geodesic_distance(e(8.0), e(6.5)), 1e-3);
    }
  }
  // Doubling every time halves the angular velocity: derivatives are per unit of time.
  std::vector<double> doubled;
  for (double t : times) doubled.push_back(2 * t);
  const auto o = options(SplineScheme::kCatmullRom, CurveSpace::kExpMap, SplineEnds::kExtrapolate);
  const QuatCurve<double> c1(keys, o, times), c2(keys, o, doubled);
  EXPECT_LE(norm(c1.evaluate(1.0).velocity - c2.evaluate(2.0).velocity * 2.0), 1e-12);
  std::vector<Key<double>> bad = track;
  bad[3].time = 1.0;
  try {
    (void)make_track(std::span<const Key<double>>(bad), o, OutsideRange::kClamp);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "times must increase strictly: key 3 has time 1, not after key 2 at 2");
  }
}

// Unflipping by default; keep_signs uses the points of S^3 as given.
TEST(QuatCurve, SignsAreUnflippedUnlessKept) {
  auto keys = walk(5, 0.4, 106);
  keys[2] = -keys[2];
  const auto o = options(SplineScheme::kSlerp, CurveSpace::kSphere);
  const QuatCurve<double> unflipped(keys, o);
  EXPECT_LT(rotation_angle(unflipped(1.0), unflipped(1.5)), 0.3);
  auto kept = o;
  kept.keep_signs = true;
  const QuatCurve<double> raw(keys, kept);
  EXPECT_GT(rotation_angle(raw(1.0), raw(1.5)), 1.0);  // the long way round
  EXPECT_EQ(raw.control_points()[2], keys[2]);
  std::vector<Quatd> zero = keys;
  zero[1] = Quatd{0, 0, 0, 0};
  EXPECT_THROW(QuatCurve<double>(zero, o), Error);
}

// A loop of rotations whose quaternions come back as −q_0 (three keys a third of a turn apart
// about z): the closed curve wraps through −q_0, so it is the uniform turn about z everywhere,
// the closing segment included, and the joint there is continuous.
TEST(QuatCurve, ClosedLoopsThroughTheAntipode) {
  const Vec3<double> z{{0, 0, 1}};
  std::vector<Quatd> keys;
  for (int k = 0; k < 3; ++k) keys.push_back(from_axis_angle(z, 2 * std::numbers::pi * k / 3));
  for (SplineScheme scheme : {SplineScheme::kSlerp, SplineScheme::kCatmullRom, SplineScheme::kBSpline,
                              SplineScheme::kSquad, SplineScheme::kKochanekBartels, SplineScheme::kMinAccel}) {
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap}) {
      const QuatCurve<double> loop(keys, options(scheme, space, SplineEnds::kClosed));
      EXPECT_TRUE(loop.options().spline.negate_on_wrap);
      for (double u = 0; u <= 3.0; u += 0.125)
        EXPECT_LE(rotation_angle(loop(u), from_axis_angle(z, 2 * std::numbers::pi * u / 3)), 1e-9)
            << to_string(scheme) << " " << to_string(space) << " u=" << u;
      EXPECT_LE(continuity_report(loop).max_value_jump, 1e-12) << to_string(scheme);
    }
  }
}

TEST(QuatCurve, FloatCurvesWork) {
  const std::vector<Quatf> keys = walk_float(8, 0.6, 107);
  QuatCurveOptions<float> o;
  o.space = CurveSpace::kExpMap;
  const QuatCurve<float> c(keys, o);
  std::vector<Quatf> out(100);
  c.sample_uniform(std::span<Quatf>(out));
  for (const Quatf& q : out) EXPECT_NEAR(norm(q), 1.0f, 16 * kEps<float>);
  EXPECT_LE(geodesic_distance(out.front(), keys[1]), 1e-6f);
  EXPECT_EQ(parse_curve_space("expmap-base"), CurveSpace::kExpMapBase);
  EXPECT_THROW(parse_curve_space("log"), Error);
}

// Parameters far outside the domain, infinite or NaN, among sorted ones: sample_batched gives
// what evaluate() gives (the clamped end, or NaN for NaN), in every space and outside mode.
TEST(QuatCurve, BatchedSamplingOfNonFiniteAndFarParametersIsEvaluate) {
  const std::vector<Quatd> keys = walk(9, 0.7, 143);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
    for (OutsideRange outside : {OutsideRange::kClamp, OutsideRange::kExtrapolate}) {
      QuatCurveOptions<double> o = options(SplineScheme::kCatmullRom, space);
      o.outside = outside;
      const QuatCurve<double> curve(keys, o);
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
        curve.sample_batched(xs, out);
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

// The largest rotation angle between a float curve's sample_batched at xs and its evaluate()
// there (measured in double).
double batched_error(const QuatCurve<float>& curve, const std::vector<float>& xs) {
  std::vector<Quatf> out(xs.size());
  curve.sample_batched(xs, out);
  double worst = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    worst = std::max(worst, rotation_angle(quat_cast<double>(out[i]), quat_cast<double>(curve(xs[i]))));
  }
  return worst;
}

// A float curve's options: a scheme in a space, sample_batched's polynomial fits on or off.
QuatCurveOptions<float> float_options(SplineScheme scheme, CurveSpace space, bool fit = true) {
  QuatCurveOptions<float> o;
  o.spline.scheme = scheme;
  o.space = space;
  o.fit_batched_polynomials = fit;
  return o;
}

// More samples in no order than one block of the grouping (16384), on a curve long enough that
// float parameters late on it carry 4e-6 of a segment of rounding: the blocks flushed in the
// middle of the input and at its end give what evaluate() gives, within the 1e-6 rad bound, in
// every space with a fused kernel. (The exp-map kernels' fitted polynomials had taken that
// rounding in, 3.7e-6 rad.)
TEST(QuatCurve, BatchedSamplingGroupsShuffledSamplesBlockByBlock) {
  const std::vector<Quatf> keys = walk_float(40, 0.6, 151);
  for (bool fit : {true, false})
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
      const QuatCurve<float> curve(keys, float_options(SplineScheme::kCatmullRom, space, fit));
      std::vector<float> xs(40000);
      std::mt19937_64 rng(152);
      std::uniform_real_distribution<float> u(curve.domain_begin(), curve.domain_end());
      for (float& x : xs) x = u(rng);
      EXPECT_LE(batched_error(curve, xs), 1e-6) << to_string(space) << (fit ? " fitted" : "");
    }
}

// A float track keyed 25 times a second at t ≈ 1000 s, where a float time has 6e-5 s of
// rounding (0.15% of a key interval): sample_batched within 1e-6 rad of evaluate() in every
// space with a fused kernel, on every instruction set. (The exp-map kernels' fits, taken from the
// float pyramid's weights there, had failed their own check, and every sample went to evaluate.)
TEST(QuatCurve, BatchedSamplingOfAFloatTrackLateInTime) {
  const std::vector<Quatf> keys = walk_float(60, 0.5, 161);
  std::vector<float> times;
  for (std::size_t i = 0; i < keys.size(); ++i) times.push_back(1000.0f + 0.04f * float(i) + 0.01f * float(i % 3));
  for (bool fit : {true, false})
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
      const QuatCurve<float> curve(keys, float_options(SplineScheme::kCatmullRom, space, fit), times);
      std::vector<float> xs(5000);
      for (std::size_t i = 0; i < xs.size(); ++i)
        xs[i] = curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * float(i) / float(xs.size() - 1);
      test::for_each_batch_isa([&] { EXPECT_LE(batched_error(curve, xs), 1e-6) << to_string(space) << (fit ? " fitted" : ""); });
    }
}

// Float curves fit every segment of smooth keys (a rotation of 0.6 rad from key to key) with
// polynomials of degree 3 … 11 in every space with a fused kernel, for every cubic family,
// uniform and timed, and the optimizing spline open and closed; none with the fits off, in
// euclid (no fused kernel) or in double;
// keys 1.5 rad apart leave segments no fit reaches, whose samples keep their fused kernel — and
// every way, sample_batched stays within 1e-6 rad of evaluate(), at the segments' ends too.
TEST(QuatCurve, FloatCurvesFitTheirSegmentsWithPolynomials) {
  std::vector<float> times;
  for (int i = 0; i < 13; ++i) times.push_back(3.0f + 0.6f * float(i) + 0.1f * float(i % 3));
  auto degrees = [](const auto& curve) {
    std::vector<int> d;
    for (std::size_t k = 0; k < curve.segment_count(); ++k) d.push_back(curve.batched_polynomial_degree(k));
    return d;
  };
  // Samples across the domain and at every segment's two ends.
  auto samples = [](const QuatCurve<float>& curve) {
    std::vector<float> xs;
    for (int i = 0; i <= 2000; ++i)
      xs.push_back(curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * float(i) / 2000.0f);
    for (std::size_t k = 0; k < curve.segment_count(); ++k) {
      xs.push_back(curve.segment_span(k).first);
      xs.push_back(curve.segment_span(k).second);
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
          for (int d : degrees(curve)) {
            if (step < 1) {
              EXPECT_GE(d, 3);
            }
            EXPECT_LE(d, detail::kPolyMaxDegree);
            unfitted += d == 0;
          }
          test::for_each_batch_isa([&] { EXPECT_LE(batched_error(curve, samples(curve)), 1e-6); });
          o.fit_batched_polynomials = false;
          const QuatCurve<float> plain(keys, o, timed ? std::span<const float>(times) : std::span<const float>());
          for (int d : degrees(plain)) EXPECT_EQ(d, 0);
        }
    if (step > 1) {
      EXPECT_GT(unfitted, 0u) << "keys 1.5 rad apart should leave segments no fit reaches";
    }
  }
  const std::vector<Quatf> keys = walk_float(13, 0.6, 181);
  // The optimizing spline (an expmap Catmull-Rom through its many samples), open and closed.
  for (SplineEnds ends : {SplineEnds::kOpen, SplineEnds::kClosed}) {
    QuatCurveOptions<float> o = float_options(SplineScheme::kMinAccel, CurveSpace::kSphere);
    o.spline.ends = ends;
    const QuatCurve<float> curve(keys, o);
    for (int d : degrees(curve)) EXPECT_GE(d, 3) << "min-accel " << to_string(ends);
    EXPECT_LE(batched_error(curve, samples(curve)), 1e-6) << "min-accel " << to_string(ends);
  }
  QuatCurveOptions<float> euclid;
  euclid.space = CurveSpace::kEuclid;
  for (int d : degrees(QuatCurve<float>(keys, euclid))) EXPECT_EQ(d, 0);
  const std::vector<Quatd> dkeys = widened(keys);
  for (int d : degrees(QuatCurve<double>(dkeys, options(SplineScheme::kCatmullRom, CurveSpace::kSphere)))) EXPECT_EQ(d, 0);
}

// Sorted samples run through the fitted segments in one sweep (detail::sample_poly_sweep):
// ascending and descending, from beyond one end of the domain to beyond the other, with a NaN
// and an infinity among them, segments too sparse for a run, and (keys 1.5 rad apart) segments
// with no fit, clamped and extrapolated, uniform and timed: every sample within 1e-6 rad of
// evaluate(), and a NaN wherever evaluate() gives one.
TEST(QuatCurve, FloatSweepsOfSortedSamplesAreEvaluate) {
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
            curve.sample_batched(*xs, out);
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
TEST(QuatCurve, BatchedSamplingOfLongArcsOverUnevenKnots) {
  const std::vector<Quatd> keys = walk(13, 2.0, 191);
  std::vector<double> times;
  for (int i = 0; i < 13; ++i) times.push_back(3.0 + 0.6 * i + 0.15 * (i % 4));
  const QuatCurve<double> curve(keys, options(SplineScheme::kCatmullRom, CurveSpace::kSphere), times);
  std::vector<double> xs;
  for (int i = 0; i <= 3000; ++i) xs.push_back(curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * i / 3000.0);
  std::vector<Quatd> out(xs.size());
  curve.sample_batched(xs, out);
  double worst = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) worst = std::max(worst, rotation_angle(out[i], curve(xs[i])));
  EXPECT_LE(worst, 1e-13);
  const std::vector<Quatf> fkeys = walk_float(13, 2.0, 191);
  const std::vector<float> ftimes(times.begin(), times.end());
  const std::vector<float> fx(xs.begin(), xs.end());
  for (bool fit : {true, false}) {
    const QuatCurve<float> fcurve(fkeys, float_options(SplineScheme::kCatmullRom, CurveSpace::kSphere, fit), ftimes);
    EXPECT_LE(batched_error(fcurve, fx), 1e-6) << (fit ? "fitted" : "");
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
  QuatCurve<float> fitted, unfitted;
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
  QuatCurveOptions<float> unfit = of;
  unfit.fit_batched_polynomials = false;
  auto float_times = c.timed ? std::span<const float>(ftimes) : std::span<const float>();
  return {QuatCurve<double>(keys, od, c.timed ? std::span<const double>(times) : std::span<const double>()),
          QuatCurve<float>(fkeys, of, float_times), QuatCurve<float>(fkeys, unfit, float_times)};
}

// Float keys 0.9 rad apart, and times from t = 2 so that the segments' parameters are not small.
std::vector<float> batch_times(std::size_t n) {
  std::vector<float> t;
  for (std::size_t i = 0; i < n; ++i) t.push_back(2.0f + 0.5f * float(i) + 0.2f * float(i % 3));
  return t;
}

// Every path of sample_batched — the fitted polynomials of float curves (and, with the fits
// off, the fused sphere kernel, the fused expmap and expmap-base kernels), the six-batch path
// for scattered samples, extrapolated samples sent to evaluate() — on every instruction set, against evaluate() in the same precision: float within 1e-6 rad in
// exact mode (the performance issue's bound) and 2e-5 rad in fast mode, double within 1e-13 rad,
// unit norm within 1e-6. Timed keys start at t = 2 so that the segments' parameters are not
// small numbers.
TEST(QuatCurve, BatchedSamplingHoldsItsBoundsOnEveryPath) {
  const std::vector<Quatf> fkeys = walk_float(13, 0.9, 141);
  const std::vector<float> ftimes = batch_times(fkeys.size());
  std::mt19937_64 rng(142);
  for (const BatchCurveCase& c : kBatchCurveCases) {
    SCOPED_TRACE(std::string(to_string(c.scheme)) + " " + std::string(to_string(c.space)) + (c.timed ? " timed" : ""));
    const auto [dcurve, fitted, unfitted] = batch_curves(c, fkeys, ftimes);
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
    for (const QuatCurve<float>* fc : {&fitted, &unfitted}) {
      const QuatCurve<float>& fcurve = *fc;
      const std::vector<double>& dx = *samples;
      SCOPED_TRACE(std::to_string(dx.size()) + " samples" + (fc == &fitted ? ", fitted" : ""));
      const std::vector<float> fx(dx.begin(), dx.end());
      test::for_each_batch_isa([&] {
        std::vector<Quatd> dout(dx.size());
        std::vector<Quatf> exact(fx.size()), fast(fx.size());
        dcurve.sample_batched(dx, dout);
        fcurve.sample_batched(fx, exact, SlerpMode::kExact);
        fcurve.sample_batched(fx, fast, SlerpMode::kFast);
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

// Evenly spaced batched sampling: sample i is the curve at x_i = begin + (end − begin)·i/(N − 1)
// (within 1e-6 rad of the double curve on the same keys there, float; 1e-13, double — plus,
// where a sample's parameter is rounded to float first, what that rounding moves the curve),
// and outside the domain what evaluate() gives at the rounded parameter (the outside policy):
// for every family and space, fitted or not, timed or not, over the whole domain, past both
// ends, backwards, within one segment, sparser than the segments, at one point, on every
// instruction set. Ranges that are not finite are errors.
TEST(QuatCurve, BatchedUniformSamplingIsTheCurveAtEvenlySpacedParameters) {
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
      dcurve.sample_batched_uniform(double(fb), double(fe), dout);
      for (std::size_t i = 0; i < r.n; ++i) ASSERT_LE(rotation_angle(dout[i], dcurve(x_at(i))), 1e-13) << "double, i " << i;
      for (const QuatCurve<float>* fc : {&fitted, &unfitted}) {
        SCOPED_TRACE(fc == &fitted ? "fitted" : "not fitted");
        test::for_each_batch_isa([&] {
          for (SlerpMode mode : {SlerpMode::kExact, SlerpMode::kFast}) {
            std::vector<Quatf> out(r.n);
            fc->sample_batched_uniform(fb, fe, out, mode);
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
                ASSERT_LE(rotation_angle(got, quat_cast<double>((*fc)(xf))), bound) << "outside, i " << i << " x " << x;
              }
            }
          }
        });
      }
    }
  }
  const QuatCurve<float> curve(fkeys, float_options(SplineScheme::kCatmullRom, CurveSpace::kSphere));
  std::vector<Quatf> out(10, Quatf{7.0f, 7.0f, 7.0f, 7.0f});
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_THROW(curve.sample_batched_uniform(nan, 1.0f, out), Error);
  EXPECT_THROW(curve.sample_batched_uniform(0.0f, inf, out), Error);
  for (const Quatf& q : out) EXPECT_EQ(q.w, 7.0f);  // nothing written
}

}  // namespace
}  // namespace qv

namespace qv {
namespace {

// The batched sampling of cubic slerp pyramids agrees with evaluate(): within 1e-14 rad (exact,
// double), 2e-6 rad (exact, float) and 1e-4 rad (fast) — six kernel slerps, each within its
// bound — for every cubic family, end condition, knot spacing and timed keys.
TEST(QuatCurve, BatchedSamplingMatchesEvaluate) {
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
    curve.sample_batched(xs, exact, SlerpMode::kExact);
    curve.sample_batched(xs, fast, SlerpMode::kFast);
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
  fcurve.sample_batched(fx, fout);
  for (std::size_t i = 0; i < fx.size(); ++i) EXPECT_LE(rotation_angle(fout[i], fcurve(fx[i])), 2e-6f);
  const QuatCurve<double> squad(keys, options(SplineScheme::kSquad, CurveSpace::kSphere));
  std::vector<double> sx{0.0, 1.5, 7.25};
  std::vector<Quatd> sout(3);
  squad.sample_batched(sx, sout);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(sout[i], squad(sx[i]));
}

}  // namespace
}  // namespace qv
