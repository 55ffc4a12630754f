// spline.hpp: the piecewise curves over n control points — segment counts, what each scheme
// passes through, end conditions, knots from distances and from times, and the error messages.

#include "quatviz/core/spline.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../support/generators.hpp"

namespace qv {
namespace {

using V2 = Vec<double, 2>;
using V3 = Vec3<double>;

std::vector<V2> plane_points(std::size_t n, std::uint64_t seed = 91) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> c(-3, 3);
  std::vector<V2> p;
  for (std::size_t i = 0; i < n; ++i) p.push_back(V2{{double(i) + c(rng) * 0.2, c(rng)}});
  return p;
}

std::vector<V3> sphere_points(std::size_t n, std::uint64_t seed = 92) {
  std::mt19937_64 rng(seed);
  std::vector<V3> p;
  V3 v{{1, 0, 0}};
  for (std::size_t i = 0; i < n; ++i) {
    const V3 step = test::random_unit_vec3<double>(rng);
    v = normalized(v + step * 0.6);
    p.push_back(v);
  }
  return p;
}

template <class L, class P>
Spline<P, L> make(const std::vector<P>& pts, SplineScheme scheme, SplineEnds ends = SplineEnds::kOpen,
                  std::span<const double> times = {}) {
  SplineOptions<double> o;
  o.scheme = scheme;
  o.ends = ends;
  return Spline<P, L>(std::span<const P>(pts), o, L{}, times);
}

TEST(Spline, SegmentCountsFollowTheContract) {
  const auto p = plane_points(10);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kSlerp).segment_count(), 9u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kSlerp, SplineEnds::kClosed).segment_count(), 10u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kCatmullRom).segment_count(), 7u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kCatmullRom, SplineEnds::kExtrapolate).segment_count(), 9u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kCatmullRom, SplineEnds::kClamp).segment_count(), 9u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kCatmullRom, SplineEnds::kClosed).segment_count(), 10u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kBSpline).segment_count(), 7u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kBSpline, SplineEnds::kClosed).segment_count(), 10u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kDeCasteljau).segment_count(), 1u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kBezier).segment_count(), 3u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kSquad).segment_count(), 9u);
  EXPECT_EQ(make<Lerp<V2>>(p, SplineScheme::kKochanekBartels, SplineEnds::kClosed).segment_count(), 10u);
  const auto s = make<Lerp<V2>>(p, SplineScheme::kCatmullRom);
  EXPECT_EQ(s.domain_begin(), 0.0);
  EXPECT_EQ(s.domain_end(), 7.0);
  // The last sample u = S belongs to the last segment at t = 1.
  EXPECT_EQ(s.locate(7.0).segment, 6u);
  EXPECT_EQ(s.locate(7.0).s, 1.0);
  EXPECT_EQ(s.locate(2.0).segment, 2u);
}

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Spline, ErrorsSayWhatIsNeeded) {
  const auto p6 = plane_points(6), p3 = plane_points(3);
  EXPECT_EQ(error_of([&] { make<Lerp<V2>>(p6, SplineScheme::kBezier); }),
            "bezier with ends 'open' needs 3m + 1 control points (4, 7, 10, ...), got 6");
  EXPECT_EQ(error_of([&] { make<Lerp<V2>>(p3, SplineScheme::kCatmullRom); }),
            "catmull-rom with ends 'open' needs at least 4 control points, got 3");
  EXPECT_EQ(error_of([&] { make<Lerp<V2>>(p6, SplineScheme::kBSpline, SplineEnds::kClamp); }),
            "bspline has no ends 'clamp' (it takes 'open' or 'closed')");
  const auto s3 = sphere_points(5);
  EXPECT_NE(error_of([&] { make<Slerp<V3>>(s3, SplineScheme::kSquad); }).find("tangents"), std::string::npos);
  const std::vector<double> bad{0, 1, 1, 2, 3, 4};
  EXPECT_EQ(error_of([&] { make<Lerp<V2>>(p6, SplineScheme::kCatmullRom, SplineEnds::kOpen, bad); }),
            "times must increase strictly: key 2 has time 1, not after key 1 at 1");
  const std::vector<double> few{0, 1, 2};
  EXPECT_NE(error_of([&] { make<Lerp<V2>>(p6, SplineScheme::kCatmullRom, SplineEnds::kOpen, few); }).find("3 times for 6"),
            std::string::npos);
  const std::vector<double> times{0, 1, 2, 3, 4, 5};
  EXPECT_NE(error_of([&] { make<Lerp<V2>>(p6, SplineScheme::kCatmullRom, SplineEnds::kClosed, times); }).find("period"),
            std::string::npos);
  EXPECT_EQ(parse_spline_scheme("kochanek-bartels"), SplineScheme::kKochanekBartels);
  EXPECT_EQ(error_of([] { parse_spline_scheme("cubic"); }),
            "unknown scheme 'cubic' (use one of slerp, bezier, catmull-rom, bspline, decasteljau, squad, "
            "kochanek-bartels, min-accel, rotation-spline)");
  EXPECT_EQ(parse_spline_ends("clamp"), SplineEnds::kClamp);
  EXPECT_THROW(parse_spline_ends("loop"), Error);
  EXPECT_EQ(parse_knot_spacing("centripetal"), KnotSpacing::kCentripetal);
}

// The notes: "Bezier has to start matching all over at every fourth point; Catmull-Rom matches
// the first derivative; and B-spline is the cadillac, matching all derivatives but no control
// points." Here: what each passes through.
TEST(Spline, WhatEachSchemePassesThrough) {
  const auto p = plane_points(10);
  const auto bezier = make<Lerp<V2>>(p, SplineScheme::kBezier);
  for (std::size_t k = 0; k <= 3; ++k) EXPECT_LE(test::max_abs_diff(bezier(double(k)), p[3 * k]), 1e-14);
  const auto cr = make<Lerp<V2>>(p, SplineScheme::kCatmullRom);
  for (std::size_t k = 0; k <= 7; ++k) EXPECT_LE(test::max_abs_diff(cr(double(k)), p[k + 1]), 1e-14);
  const auto cr_ext = make<Lerp<V2>>(p, SplineScheme::kCatmullRom, SplineEnds::kExtrapolate);
  for (std::size_t k = 0; k <= 9; ++k) EXPECT_LE(test::max_abs_diff(cr_ext(double(k)), p[k]), 1e-14);
  const auto bs = make<Lerp<V2>>(p, SplineScheme::kBSpline);
  for (std::size_t k = 0; k <= 7; ++k) {
    // A uniform B-spline's joint is (p_k + 4 p_{k+1} + p_{k+2}) / 6, not the control point.
    const V2 expected = (p[k] + p[k + 1] * 4.0 + p[k + 2]) / 6.0;
    EXPECT_LE(test::max_abs_diff(bs(double(k)), expected), 1e-14);
    EXPECT_GT(norm(bs(double(k)) - p[k + 1]), 1e-3);
  }
  const auto loop = make<Lerp<V2>>(p, SplineScheme::kBSpline, SplineEnds::kClosed);
  EXPECT_LE(test::max_abs_diff(loop(0.0), loop(10.0)), 1e-14);
  const auto cr_loop = make<Lerp<V2>>(p, SplineScheme::kCatmullRom, SplineEnds::kClosed);
  EXPECT_LE(test::max_abs_diff(cr_loop(10.0), p[0]), 1e-14);
  EXPECT_LE(test::max_abs_diff(cr_loop(3.0), p[3]), 1e-14);
}

// Extrapolated phantom ends continue along the great circle on S^2; clamp repeats the end.
TEST(Spline, PhantomEndsOnTheSphere) {
  const auto p = sphere_points(6);
  const auto s = make<Slerp<V3>>(p, SplineScheme::kCatmullRom, SplineEnds::kExtrapolate);
  const auto pts = s.segment_points(0);
  EXPECT_LE(test::max_abs_diff(pts[0], slerp(p[0], p[1], -1.0)), 1e-15);
  EXPECT_NEAR(sphere_angle(pts[0], p[0]), sphere_angle(p[0], p[1]), 1e-14);
  for (double u = 0; u <= 5; u += 0.25) EXPECT_NEAR(norm(s(u)), 1.0, 1e-14);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_LE(test::max_abs_diff(s(double(k)), p[k]), 1e-14);
  const auto c = make<Slerp<V3>>(p, SplineScheme::kCatmullRom, SplineEnds::kClamp);
  EXPECT_EQ(c.segment_points(0)[0], p[0]);
  EXPECT_EQ(c.segment_points(4)[3], p[5]);
}

// Non-uniform Catmull-Rom (Barry–Goldman) against its Hermite form: the tangent at p1 is
// (p1−p0)/(t1−t0) − (p2−p0)/(t2−t0) + (p2−p1)/(t2−t1), for centripetal and chordal knots.
TEST(Spline, NonUniformCatmullRomMatchesItsHermiteForm) {
  const auto p = plane_points(4, 93);
  for (KnotSpacing spacing : {KnotSpacing::kCentripetal, KnotSpacing::kChordal}) {
    SplineOptions<double> o;
    o.spacing = spacing;
    const Spline<V2, Lerp<V2>> s(std::span<const V2>(p), o);
    const double alpha = spacing == KnotSpacing::kCentripetal ? 0.5 : 1.0;
    double t[4] = {0};
    for (int i = 1; i < 4; ++i) t[i] = t[i - 1] + std::pow(norm(p[std::size_t(i)] - p[std::size_t(i - 1)]), alpha);
    auto tangent = [&](int i) {
      return (p[std::size_t(i)] - p[std::size_t(i - 1)]) / (t[i] - t[i - 1]) -
             (p[std::size_t(i + 1)] - p[std::size_t(i - 1)]) / (t[i + 1] - t[i - 1]) +
             (p[std::size_t(i + 1)] - p[std::size_t(i)]) / (t[i + 1] - t[i]);
    };
    const double h = t[2] - t[1];
    const V2 m1 = tangent(1) * h, m2 = tangent(2) * h;
    for (double u : {0.0, 0.2, 0.5, 0.9, 1.0}) {
      const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u, h01 = -2 * u * u * u + 3 * u * u,
                   h11 = u * u * u - u * u;
      const V2 hermite = p[1] * h00 + m1 * h10 + p[2] * h01 + m2 * h11;
      EXPECT_LE(test::max_abs_diff(s(u), hermite), 1e-13) << to_string(spacing) << " u=" << u;
    }
  }
}

// On S^2 the knots come from great-circle angles; the curve still interpolates and stays on
// the sphere, and uneven steps change the curve (the knots are not silently uniform).
TEST(Spline, CentripetalCatmullRomOnTheSphere) {
  auto p = sphere_points(7, 96);
  p[3] = normalized(p[2] + (p[3] - p[2]) * 0.05);  // one very short step
  SplineOptions<double> o;
  o.ends = SplineEnds::kExtrapolate;
  o.spacing = KnotSpacing::kCentripetal;
  const Spline<V3, Slerp<V3>> s(std::span<const V3>(p), o);
  o.spacing = KnotSpacing::kUniform;
  const Spline<V3, Slerp<V3>> u(std::span<const V3>(p), o);
  double differ = 0;
  for (double x = 0; x <= 6; x += 0.05) {
    EXPECT_NEAR(norm(s(x)), 1.0, 1e-14);
    differ = std::max(differ, sphere_angle(s(x), u(x)));
  }
  for (std::size_t k = 0; k < 7; ++k) EXPECT_LE(sphere_angle(s(double(k)), p[k]), 1e-14);
  EXPECT_GT(differ, 1e-3);
}

// Times are knots: with integer times the timed curve is the uniform one; with uneven times
// each key is reached at its own time.
TEST(Spline, TimesAreKnots) {
  const auto p = plane_points(8, 94);
  std::vector<double> integer_times(8), uneven{0, 0.5, 2, 2.2, 4, 7, 7.5, 9};
  for (std::size_t i = 0; i < 8; ++i) integer_times[i] = double(i);
  for (SplineScheme scheme : {SplineScheme::kCatmullRom, SplineScheme::kBSpline, SplineScheme::kSlerp,
                              SplineScheme::kKochanekBartels, SplineScheme::kSquad}) {
    const SplineEnds ends = scheme == SplineScheme::kCatmullRom ? SplineEnds::kExtrapolate : SplineEnds::kOpen;
    const auto uniform = make<Lerp<V2>>(p, scheme, ends);
    const auto timed = make<Lerp<V2>>(p, scheme, ends, integer_times);
    const double offset = timed.domain_begin() - uniform.domain_begin();
    for (double u = 0; u <= uniform.domain_end(); u += 0.125)
      EXPECT_LE(test::max_abs_diff(uniform(u), timed(u + offset)), 1e-13) << to_string(scheme) << " u=" << u;
  }
  for (SplineScheme scheme : {SplineScheme::kCatmullRom, SplineScheme::kSlerp, SplineScheme::kKochanekBartels,
                              SplineScheme::kSquad}) {
    const SplineEnds ends = scheme == SplineScheme::kCatmullRom ? SplineEnds::kExtrapolate : SplineEnds::kOpen;
    const auto timed = make<Lerp<V2>>(p, scheme, ends, uneven);
    EXPECT_EQ(timed.domain_begin(), 0.0);
    EXPECT_EQ(timed.domain_end(), 9.0);
    for (std::size_t k = 0; k < 8; ++k) EXPECT_LE(test::max_abs_diff(timed(uneven[k]), p[k]), 1e-13) << to_string(scheme);
  }
  const std::vector<double> closed_times{0, 1, 2, 3, 4, 5, 6, 7};
  SplineOptions<double> o;
  o.ends = SplineEnds::kClosed;
  o.period = 8;
  const Spline<V2, Lerp<V2>> loop(std::span<const V2>(p), o, {}, closed_times);
  EXPECT_EQ(loop.domain_end(), 8.0);
  EXPECT_LE(test::max_abs_diff(loop(8.0), p[0]), 1e-13);
}

// Kochanek–Bartels with tension = continuity = bias = 0 is Catmull-Rom; tension 1 stops at keys.
TEST(Spline, KochanekBartelsGeneralisesCatmullRom) {
  const auto p = plane_points(7, 95);
  const auto cr = make<Lerp<V2>>(p, SplineScheme::kCatmullRom, SplineEnds::kExtrapolate);
  const auto kb = make<Lerp<V2>>(p, SplineScheme::kKochanekBartels);
  for (double u = 0; u <= 6; u += 0.1) EXPECT_LE(test::max_abs_diff(cr(u), kb(u)), 1e-13) << u;
  SplineOptions<double> o;
  o.scheme = SplineScheme::kKochanekBartels;
  o.tension = 1;
  const Spline<V2, Lerp<V2>> tight(std::span<const V2>(p), o);
  const double h = 1e-6;
  EXPECT_LE(norm(tight(2.0 + h) - tight(2.0)) / h, 1e-4);  // zero tangent at the key
}

// On uneven times the `splines` package's tangent rule (UnevenTangents::kCatmullRom) with zero
// tension, continuity and bias is the timed Catmull-Rom (Barry–Goldman) curve: both are the
// cubic Hermite segments through the keys with the three-point quadratic's velocity there.
// Kochanek and Bartels' own rule scales the even tangents instead and gives a different curve.
TEST(Spline, UnevenTangentsOfTheSplinesPackageGiveTimedCatmullRom) {
  const auto p = plane_points(8, 96);
  const std::vector<double> times{0, 0.5, 2, 2.2, 4, 7, 7.5, 9};
  const auto cr = make<Lerp<V2>>(p, SplineScheme::kCatmullRom, SplineEnds::kExtrapolate, times);
  SplineOptions<double> o;
  o.scheme = SplineScheme::kKochanekBartels;
  o.uneven_tangents = UnevenTangents::kCatmullRom;
  const Spline<V2, Lerp<V2>> splines_rule(std::span<const V2>(p), o, {}, times);
  o.uneven_tangents = UnevenTangents::kKochanekBartels;
  const Spline<V2, Lerp<V2>> kb_rule(std::span<const V2>(p), o, {}, times);
  double kb_gap = 0;
  // Interior segments: each end has its own extrapolated phantom key.
  for (double t = times[1]; t <= times[6]; t += 0.0625) {
    EXPECT_LE(test::max_abs_diff(cr(t), splines_rule(t)), 1e-12) << t;
    kb_gap = std::max(kb_gap, test::max_abs_diff(cr(t), kb_rule(t)));
  }
  EXPECT_GT(kb_gap, 1e-2);
  // Even keys: the two rules agree.
  std::vector<double> even(8);
  for (std::size_t i = 0; i < 8; ++i) even[i] = 2.0 * double(i);
  o.uneven_tangents = UnevenTangents::kCatmullRom;
  const Spline<V2, Lerp<V2>> a(std::span<const V2>(p), o, {}, even);
  o.uneven_tangents = UnevenTangents::kKochanekBartels;
  const Spline<V2, Lerp<V2>> b(std::span<const V2>(p), o, {}, even);
  for (double t = 0; t <= 14; t += 0.25) EXPECT_LE(test::max_abs_diff(a(t), b(t)), 1e-13) << t;
}

}  // namespace
}  // namespace qv
