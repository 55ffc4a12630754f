// frames.hpp: Frenet, parallel transport and double-reflection frames; their quaternion curves,
// holonomy, closure, and measures.

#include "quatviz/core/frames.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "../support/generators.hpp"
#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3<double> axis_of(const Quatd& q, std::size_t c) { return to_matrix(q).column(c); }

void check_frames_fit_curve(const FrameFamily<double>& f, const CurveSamples<double>& c, const char* what) {
  for (std::size_t i = 0; i < f.frames.size(); ++i) {
    const Mat3<double> m = to_matrix(f.frames[i].q);
    EXPECT_LE(orthonormality_error(m), 1e-14) << what;
    EXPECT_NEAR(determinant(m), 1.0, 1e-14) << what;
    EXPECT_LE(test::max_abs_diff(m.column(0), c.tangent[i]), 1e-10) << what << " i=" << i;  // T is the tangent
    if (i > 0) {
      EXPECT_GE(dot(f.frames[i - 1].q, f.frames[i].q), 0.0) << what << " i=" << i;  // sign-continuous
    }
    EXPECT_TRUE(std::isfinite(f.frames[i].q.w));
  }
}

TEST(Frames, EveryFamilyIsOrthonormalTangentAndSignContinuous) {
  for (const char* name : {"circle", "helix", "torus-knot", "inflection"}) {
    const auto curve = make_curve<double>(name);
    const auto samples = sample_curve(*curve, 500);
    for (FrameKind kind : {FrameKind::kFrenet, FrameKind::kParallelTransport, FrameKind::kRotationMinimizing})
      check_frames_fit_curve(compute_frames(samples, kind), samples, name);
  }
}

// The helix' Frenet frame against its closed form, and its total twist ∫ τ ds = τ · length.
TEST(Frames, HelixFrenetFrameHasItsClosedForm) {
  const double r = 1.5, pitch = 2.0, c = pitch / (2 * kPi), w = std::sqrt(r * r + c * c), turns = 2;
  const auto samples = sample_curve(*make_helix<double>(r, pitch, turns), 1000);
  const auto f = compute_frames(samples, FrameKind::kFrenet);
  EXPECT_EQ(f.normal_flips, 0u);
  EXPECT_EQ(f.undefined_count, 0u);
  for (std::size_t i = 0; i < samples.s.size(); ++i) {
    const double s = samples.s[i];
    EXPECT_LE(test::max_abs_diff(axis_of(f.frames[i].q, 1), Vec3<double>{{-std::cos(s), -std::sin(s), 0}}), 1e-13);
    EXPECT_LE(test::max_abs_diff(axis_of(f.frames[i].q, 2), Vec3<double>{{c * std::sin(s), -c * std::cos(s), r}} / w), 1e-13);
  }
  const double length = 2 * kPi * turns * w, tau = c / (w * w);
  EXPECT_NEAR(measure_frames(f, samples).total_twist, tau * length, 1e-6);
}

// Where κ = 0 the Frenet frame is flagged undefined; at the inflection the normal flips.
TEST(Frames, FrenetSaysWhereItIsUndefinedAndWhereItFlips) {
  const auto samples = sample_curve(*make_inflection_curve<double>(), 601);
  const auto f = compute_frames(samples, FrameKind::kFrenet);
  EXPECT_EQ(f.normal_flips, 1u);
  EXPECT_EQ(f.undefined_count, 302u);  // s = −1/3 and the 301 samples of s ∈ [0, 1]
  for (std::size_t i = 0; i < samples.s.size(); ++i) EXPECT_EQ(f.frames[i].defined, norm(samples.normal[i]) > 0);
  // Transported frames have no such trouble: no flips, every frame defined.
  const auto pt = compute_frames(samples, FrameKind::kParallelTransport);
  for (std::size_t i = 1; i < pt.frames.size(); ++i) EXPECT_LT(rotation_angle(pt.frames[i - 1].q, pt.frames[i].q), 0.05);
}

// Parallel transport has no twist: against the double-reflection reference within 1e-6 rad for
// 10^4 samples, and its quaternion curve is no longer than Frenet's (it does not spin about T).
TEST(Frames, ParallelTransportMatchesTheRotationMinimizingReference) {
  for (const char* name : {"torus-knot", "helix"}) {
    const auto samples = sample_curve(*make_curve<double>(name), 10000);
    const auto pt = compute_frames(samples, FrameKind::kParallelTransport);
    const auto rmf = compute_frames(samples, FrameKind::kRotationMinimizing);
    const auto frenet = compute_frames(samples, FrameKind::kFrenet);
    const auto m_pt = measure_frames(pt, samples), m_rmf = measure_frames(rmf, samples), m_fr = measure_frames(frenet, samples);
    EXPECT_LE(std::abs(m_pt.total_twist - m_rmf.total_twist), 1e-6) << name;
    EXPECT_LE(m_pt.quaternion_length, m_fr.quaternion_length) << name;
    double worst = 0;
    for (std::size_t i = 0; i < samples.s.size(); ++i) worst = std::max(worst, rotation_angle(pt.frames[i].q, rmf.frames[i].q));
    EXPECT_LE(worst, 1e-6) << name;
    if (samples.closed) {
      EXPECT_NEAR(pt.holonomy, rmf.holonomy, 1e-6) << name;
    }
  }
}

// The refined transport is fourth order (its gap to the double-reflection frame falls ~16× per
// doubling of the samples); Hanson and Ma's plain step is second order (~4×).
TEST(Frames, RefinedTransportIsFourthOrderPlainIsSecond) {
  auto gap = [](std::size_t n, bool refine) {
    const auto s = sample_curve(*make_trefoil<double>(), n);
    FrameOptions<double> o;
    o.refine = refine;
    const auto pt = compute_frames(s, FrameKind::kParallelTransport, o), rmf = compute_frames(s, FrameKind::kRotationMinimizing);
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, rotation_angle(pt.frames[i].q, rmf.frames[i].q));
    return worst;
  };
  const double refined = gap(1000, true) / gap(2000, true), plain = gap(1000, false) / gap(2000, false);
  EXPECT_GT(refined, 12.0);
  EXPECT_NEAR(plain, 4.0, 0.5);
}

// A closed curve's transported frame misses itself by the holonomy; the correction spreads it
// so the frame closes. The trefoil's Frenet quaternion curve needs two loops to close on S^3
// (the notes' "twice around"); the circle's returns to −q_0 as well (a 2π turn of the frame).
TEST(Frames, HolonomyAndClosure) {
  const auto knot = sample_curve(*make_trefoil<double>(), 2000);
  const auto open_pt = compute_frames(knot, FrameKind::kParallelTransport);
  EXPECT_GT(std::abs(open_pt.holonomy), 1e-3);
  EXPECT_EQ(open_pt.closure, QuaternionClosure::kOpen);
  FrameOptions<double> close;
  close.close = true;
  const auto closed_pt = compute_frames(knot, FrameKind::kParallelTransport, close);
  EXPECT_TRUE(closed_pt.holonomy_corrected);
  EXPECT_NE(closed_pt.closure, QuaternionClosure::kOpen);
  EXPECT_LE(rotation_angle(closed_pt.frames[0].q, closed_pt.end_frame), 1e-9);
  const auto frenet = compute_frames(knot, FrameKind::kFrenet);
  EXPECT_NE(frenet.closure, QuaternionClosure::kOpen);
  const auto circle = compute_frames(sample_curve(*make_circle<double>(), 100), FrameKind::kFrenet);
  EXPECT_EQ(circle.closure, QuaternionClosure::kEndsAtAntipode);
  EXPECT_EQ(to_string(circle.closure), "ends at -q0");
  // The closure follows the sign of the end frame against the start: −q_0 means twice around.
  EXPECT_LT(dot(circle.frames[0].q, circle.end_frame), 0.0);
}

TEST(Frames, InitialNormalIsTheCallersChoice) {
  const auto samples = sample_curve(*make_helix<double>(), 100);
  FrameOptions<double> o;
  o.initial_normal = Vec3<double>{{0, 0, 1}};
  const auto f = compute_frames(samples, FrameKind::kParallelTransport, o);
  const Vec3<double> t0 = samples.tangent[0];
  const Vec3<double> expected = normalized(Vec3<double>{{0, 0, 1}} - t0 * t0[2]);
  EXPECT_LE(test::max_abs_diff(axis_of(f.frames[0].q, 1), expected), 1e-14);
  o.initial_normal = t0;
  EXPECT_THROW(compute_frames(samples, FrameKind::kParallelTransport, o), Error);
  EXPECT_EQ(parse_frame_kind("rmf"), FrameKind::kRotationMinimizing);
  EXPECT_THROW(parse_frame_kind("bishop"), Error);
}

// Degenerate input: a straight line (no Frenet frame anywhere, a documented fallback normal),
// two points, a polyline that doubles back on itself.
TEST(Frames, DegenerateInputGetsDocumentedResults) {
  std::vector<Vec3<double>> line{{{0, 0, 0}}, {{1, 0, 0}}, {{2, 0, 0}}};
  const auto straight = sample_polyline(std::span<const Vec3<double>>(line));
  const auto f = compute_frames(straight, FrameKind::kFrenet);
  EXPECT_EQ(f.undefined_count, 3u);
  for (const auto& s : f.frames) EXPECT_LE(test::max_abs_diff(axis_of(s.q, 0), Vec3<double>{{1, 0, 0}}), 1e-15);
  std::vector<Vec3<double>> two{{{0, 0, 0}}, {{0, 0, 1}}};
  const auto pt = compute_frames(sample_polyline(std::span<const Vec3<double>>(two)), FrameKind::kParallelTransport);
  EXPECT_EQ(pt.frames.size(), 2u);
  std::vector<Vec3<double>> back{{{0, 0, 0}}, {{1, 0, 0}}, {{0, 0, 0}}, {{-1, 0.5, 0}}};
  const auto u = sample_polyline(std::span<const Vec3<double>>(back));
  for (FrameKind kind : {FrameKind::kFrenet, FrameKind::kParallelTransport, FrameKind::kRotationMinimizing})
    for (const auto& s : compute_frames(u, kind).frames) EXPECT_TRUE(std::isfinite(s.q.w) && std::isfinite(s.q.x));
}

}  // namespace
}  // namespace qv
