// quat_curve.hpp: every scheme in every space on quaternions — unit norm, the commuting-axis
// reduction to a Euclidean spline of angles, analytic derivatives against finite differences,
// the continuity the notes claim (measured), the optimizing spline, timed tracks.

#include "quatviz/core/quat_curve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "../support/batch_isa.hpp"
#include "../support/errors.hpp"
#include "../support/curve_keys.hpp"
#include "../support/generators.hpp"
#include "quatviz/core/compiled_curve.hpp"
#include "quatviz/core/min_accel.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

using test::kEps;

using test::options;
using test::walk;
using test::walk_float;
using test::widened;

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

// Antipodal keys kept as given: the euclid space's chord passes through the origin halfway, where
// normalizing has no direction; the value there is the slerp pyramid's on the same points (here
// one slerp, on its deterministic circle), unit and finite with its derivatives, and a compiled
// track gives the same.
TEST(QuatCurve, EuclidChordThroughTheOriginTakesTheSphereValue) {
  const Quatd a = normalized(Quatd{-1, -1, -1, -1}), b = from_axis_angle(Vec3<double>{{0, 0, 1}}, 0.5);
  const std::vector<Quatd> keys{a, -a, b};
  auto o = options(SplineScheme::kSlerp, CurveSpace::kEuclid);
  o.keep_signs = true;
  const QuatCurve<double> curve(keys, o);
  const CurveSample<double> mid = curve.evaluate(0.5, 2);
  EXPECT_NEAR(norm(mid.q), 1.0, 1e-15);
  EXPECT_LT(geodesic_distance(mid.q, slerp(a, -a, 0.5, QuatPath::kRaw)), 1e-15);
  for (double v : {mid.velocity[0], mid.velocity[1], mid.velocity[2], mid.acceleration[0], mid.acceleration[1],
                   mid.acceleration[2]})
    EXPECT_TRUE(std::isfinite(v));
  // Beside the crossing it is the normalized chord, on a's side before and on −a's after.
  EXPECT_LT(rotation_angle(curve(0.25), a), 1e-12);
  EXPECT_GT(dot(curve(0.25), a), 0.0);
  EXPECT_GT(dot(curve(0.75), -a), 0.0);
  const std::vector<double> xs{0.25, 0.5, 0.75, 1.5};
  std::vector<Quatd> got(xs.size());
  const CompiledCurve<double> track(curve);
  track.sample(xs, got);
  for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_EQ(got[i], curve(xs[i])) << "x=" << xs[i];
}

// The C2 rotation spline (scipy's RotationSpline): through every key at its time; ω and α
// continuous at the inner keys (one-sided evaluations of the two segments meeting there agree);
// two keys give the constant-rate slerp; the end keys turn at their segment's mean rate; timed
// and uniform; keys far apart as well as a smooth walk.
// Quarter turns between keys, one interval of 0.01 s among 1 s ones: the rate solve (scipy's
// fixed point) diverges, and both schemes that rest on it say so instead of returning NaN; at
// 0.2 s the same keys make a curve through every key.
TEST(QuatCurve, RotationSplineSaysWhenItsRatesDiverge) {
  const std::vector<Quatd> keys{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}, {1, 0, 0, 0}};
  for (SplineScheme scheme : {SplineScheme::kRotationSpline, SplineScheme::kMinAccel}) {
    const std::vector<double> uneven{0, 0.01, 1, 2, 3}, fine{0, 0.2, 1, 2, 3};
    const std::string e = test::error_of([&] { QuatCurve<double>(keys, options(scheme, CurveSpace::kSphere), uneven); });
    EXPECT_NE(e.find("the angular rates at the keys diverge"), std::string::npos) << e;
    if (scheme == SplineScheme::kRotationSpline) {
      EXPECT_NE(e.find("intervals from 0.01 to 1"), std::string::npos) << e;
    } else {
      EXPECT_NE(e.find("min-accel, through its optimized samples"), std::string::npos) << e;
    }
    const QuatCurve<double> curve(keys, options(scheme, CurveSpace::kSphere), fine);
    for (std::size_t k = 0; k < keys.size(); ++k) EXPECT_LT(rotation_angle(curve(fine[k]), keys[k]), 1e-12) << k;
    for (double t = 0; t <= 3; t += 0.01) ASSERT_TRUE(std::isfinite(curve(t).w)) << t;
  }
}

TEST(QuatCurve, RotationSplineIsC2ThroughEveryKey) {
  for (double step : {0.4, 2.5}) {
    const auto keys = walk(9, step, 131);
    std::vector<double> times{0};
    for (std::size_t i = 1; i < keys.size(); ++i) times.push_back(times.back() + 0.4 + 0.3 * double(i % 3));
    for (bool timed : {false, true}) {
      auto o = options(SplineScheme::kRotationSpline, CurveSpace::kSphere);
      const QuatCurve<double> curve(keys, o, timed ? std::span<const double>(times) : std::span<const double>());
      ASSERT_EQ(curve.segment_count(), keys.size() - 1);
      const auto& q = curve.control_points();
      for (std::size_t k = 0; k < keys.size(); ++k) {
        const double x = timed ? times[k] : double(k);
        EXPECT_LT(rotation_angle(curve(x), q[k]), 1e-14) << "key " << k;
      }
      double max_alpha = 0;
      for (double u = 0; u <= 1; u += 1.0 / 64) {
        const double x = timed ? times.front() + u * (times.back() - times.front()) : u * double(keys.size() - 1);
        max_alpha = std::max(max_alpha, norm(curve.evaluate(x, 2).acceleration));
      }
      for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
        const double x = timed ? times[k] : double(k);
        const CurveSample<double> before = curve.evaluate_segment(k - 1, x, 2), after = curve.evaluate_segment(k, x, 2);
        EXPECT_LT(rotation_angle(before.q, after.q), 1e-14);
        EXPECT_LT(norm(before.velocity - after.velocity), 1e-7 * (1 + norm(after.velocity))) << "ω at key " << k;
        EXPECT_LT(norm(before.acceleration - after.acceleration), 1e-4 * max_alpha) << "α at key " << k;
      }
      // The first key turns at its segment's mean rate: the space-frame ω there is the rotation
      // vector of q_0⁻¹ q_1 over the interval, seen in the world frame.
      const double h = timed ? times[1] - times[0] : 1;
      const Vec3<double> mean_rate = rotate(q[0], log_map(conjugate(q[0]) * q[1]) * (2 / h));
      EXPECT_LT(norm(curve.evaluate(timed ? times[0] : 0, 1).velocity - mean_rate), 1e-8 * norm(mean_rate));
    }
  }
  const std::vector<Quatd> two{Quatd::identity(), from_axis_angle(Vec3<double>{{0, 1, 0}}, 1.2)};
  const QuatCurve<double> line(two, options(SplineScheme::kRotationSpline, CurveSpace::kSphere));
  for (double u : {0.25, 0.5, 0.9}) EXPECT_LT(rotation_angle(line(u), slerp(two[0], two[1], u, QuatPath::kRaw)), 1e-15);
  auto closed = options(SplineScheme::kRotationSpline, CurveSpace::kSphere, SplineEnds::kClosed);
  EXPECT_THROW(QuatCurve<double>(two, closed), Error);
}

// Per-key tension, continuity and bias: the same triple at every key is the scalar options bit
// for bit; tension 1 at one key stops the rotation there (both its tangents vanish) and only
// there; a list of the wrong length is an error.
TEST(QuatCurve, KochanekBartelsTakesPerKeyParameters) {
  const auto keys = walk(7, 0.7, 141);
  for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMapBase}) {
    auto scalar = options(SplineScheme::kKochanekBartels, space);
    scalar.spline.tension = 0.3, scalar.spline.continuity = -0.2, scalar.spline.bias = 0.5;
    auto listed = options(SplineScheme::kKochanekBartels, space);
    listed.spline.key_tcb.assign(keys.size(), {0.3, -0.2, 0.5});
    const QuatCurve<double> a(keys, scalar), b(keys, listed);
    for (double u = 0; u <= 6; u += 0.25) EXPECT_EQ(a(u), b(u)) << u;
    auto stop = options(SplineScheme::kKochanekBartels, space);
    stop.spline.key_tcb.assign(keys.size(), {0, 0, 0});
    stop.spline.key_tcb[3] = {1, 0, 0};
    const QuatCurve<double> c(keys, stop);
    EXPECT_LT(norm(c.evaluate(3, 1).velocity), 1e-6);
    EXPECT_GT(norm(c.evaluate(2, 1).velocity), 0.1);
    auto wrong = stop;
    wrong.spline.key_tcb.pop_back();
    EXPECT_THROW(QuatCurve<double>(keys, wrong), Error);
  }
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

// sample() over an array takes the sphere-space spline two samples at a time
// (evaluate_pyramid_pair): its values are those of one call a sample, to the bit, for every
// scheme and space, float and double, smooth and independent random keys, parameters inside and
// outside the domain (clamped or extrapolated), an odd count, and the keys' signs kept (raw
// arcs past the equator, which take the trigonometric fallback).
template <class T>
void expect_sample_matches_one_at_a_time() {
  std::mt19937_64 rng(2026);
  std::normal_distribution<double> g;
  std::vector<Quat<T>> smooth, independent;
  for (const Quatd& q : walk(10, 0.7, 303)) smooth.push_back(quat_cast<T>(q));
  for (int i = 0; i < 10; ++i) independent.push_back(quat_cast<T>(normalized(Quatd{g(rng), g(rng), g(rng), g(rng)})));
  std::uniform_real_distribution<double> u(-1.5, 9.5);
  std::vector<T> xs(101);
  for (T& x : xs) x = T(u(rng));
  xs[3] = xs[4];  // two equal parameters side by side
  for (const auto& keys : {smooth, independent})
    for (const Case& c : kCases)
      for (CurveSpace space : kSpaces)
        for (OutsideRange outside : {OutsideRange::kClamp, OutsideRange::kExtrapolate})
          for (bool keep : {false, true}) {
            QuatCurveOptions<T> o;
            o.spline.scheme = c.scheme;
            o.spline.ends = c.ends;
            o.space = space;
            o.outside = outside;
            o.keep_signs = keep;
            const QuatCurve<T> curve(keys, o);
            std::vector<Quat<T>> out(xs.size());
            curve.sample(std::span<const T>(xs), std::span<Quat<T>>(out));
            for (std::size_t i = 0; i < xs.size(); ++i) {
              const Quat<T> one = curve(xs[i]);
              ASSERT_TRUE(out[i].w == one.w && out[i].x == one.x && out[i].y == one.y && out[i].z == one.z)
                  << to_string(c.scheme) << " " << to_string(space) << " keep " << keep << " at x " << xs[i];
            }
          }
}

TEST(QuatCurve, SamplingAnArrayGivesTheValuesOfOneCallASample) {
  expect_sample_matches_one_at_a_time<float>();
  expect_sample_matches_one_at_a_time<double>();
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

}  // namespace
}  // namespace qv
