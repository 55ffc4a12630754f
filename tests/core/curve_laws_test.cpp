// The laws of quaternion curves, in the style of Sophus's LieGroupTests: one generic test per
// law, run over every scheme × space (× ends, × uniform and timed) that claims it.
//
// - Left and right invariance: rotating every key by g (g q_i, or q_i g) rotates the curve the
//   same way, in every space — slerp is bi-invariant; lerp on R^4 commutes with the isometries
//   q ↦ g q and q ↦ q g (and so does normalizing); the exp-map forms take logs of relative
//   rotations (x_{j−1}⁻¹ x_j, p0⁻¹ p_i), which left factors cancel from and right factors
//   conjugate (a rotation of R^3 commuting with the Euclidean spline). An explicit base_point
//   breaks it for expmap-base (it is not moved with the keys).
// - Reversal: the keys reversed (times t'_i = −t_{n−1−i}) give the curve run backwards, for the
//   sphere and euclid spaces with symmetric schemes (Kochanek–Bartels with zero bias). The
//   exp-map forms are not symmetric: their products of non-commuting factors start from the
//   first key (expmap) or their logs are taken relative to it (expmap-base).
// - Time scaling: times multiplied by c give the same rotations at c·x, ω/c and α/c².
// - Interpolation: the curve passes through its keys where the scheme interpolates them.

#include <gtest/gtest.h>

#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "quatviz/core/core.hpp"

namespace qv {
namespace {

std::vector<Quatd> walk(std::size_t n, double step, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Quatd> q{normalized(Quatd{g(rng), g(rng), g(rng), g(rng)})};
  while (q.size() < n) q.push_back(q.back() * from_axis_angle(Vec3<double>{{g(rng), g(rng), g(rng)}}, step));
  return q;
}

std::vector<double> uneven_times(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> gap(0.3, 2.0);
  std::vector<double> t{0.25};
  while (t.size() < n) t.push_back(t.back() + gap(rng));
  return t;
}

struct Case {
  SplineScheme scheme;
  SplineEnds ends;
  std::size_t keys;
};

const Case kCases[] = {
    {SplineScheme::kSlerp, SplineEnds::kOpen, 7},          {SplineScheme::kSlerp, SplineEnds::kClosed, 7},
    {SplineScheme::kBezier, SplineEnds::kOpen, 7},         {SplineScheme::kCatmullRom, SplineEnds::kOpen, 7},
    {SplineScheme::kCatmullRom, SplineEnds::kExtrapolate, 7}, {SplineScheme::kCatmullRom, SplineEnds::kClamp, 7},
    {SplineScheme::kCatmullRom, SplineEnds::kClosed, 7},   {SplineScheme::kBSpline, SplineEnds::kOpen, 7},
    {SplineScheme::kBSpline, SplineEnds::kClosed, 7},      {SplineScheme::kDeCasteljau, SplineEnds::kOpen, 5},
    {SplineScheme::kSquad, SplineEnds::kExtrapolate, 7},   {SplineScheme::kSquad, SplineEnds::kClosed, 7},
    {SplineScheme::kKochanekBartels, SplineEnds::kClamp, 7}, {SplineScheme::kKochanekBartels, SplineEnds::kClosed, 7},
    {SplineScheme::kMinAccel, SplineEnds::kOpen, 6}};
const CurveSpace kSpaces[] = {CurveSpace::kSphere, CurveSpace::kEuclid, CurveSpace::kExpMap, CurveSpace::kExpMapBase};

std::string describe(const Case& c, CurveSpace space, bool timed) {
  return std::string(to_string(c.scheme)) + "/" + std::string(to_string(c.ends)) + "/" + std::string(to_string(space)) +
         (timed ? "/timed" : "/uniform");
}

QuatCurveOptions<double> options_of(const Case& c, CurveSpace space, const std::vector<double>& times) {
  QuatCurveOptions<double> o;
  o.spline.scheme = c.scheme;
  o.spline.ends = c.ends;
  o.spline.tension = c.scheme == SplineScheme::kKochanekBartels ? 0.3 : 0.0;
  o.spline.continuity = c.scheme == SplineScheme::kKochanekBartels ? -0.2 : 0.0;
  o.space = space;
  o.min_accel_samples_per_segment = 8;
  if (!times.empty() && c.ends == SplineEnds::kClosed) o.spline.period = times.back() - times.front() + 1.1;
  return o;
}

// Calls f(case, space, timed, keys, times, curve) for every combination a curve can be built for.
template <class F>
void for_every_curve(F&& f) {
  std::uint64_t seed = 1;
  for (const Case& c : kCases)
    for (CurveSpace space : kSpaces)
      for (bool timed : {false, true}) {
        const std::vector<Quatd> keys = walk(c.keys, 0.8, seed++);
        const std::vector<double> times = timed ? uneven_times(c.keys, seed++) : std::vector<double>{};
        const QuatCurve<double> curve(std::span<const Quatd>(keys), options_of(c, space, times), std::span<const double>(times));
        f(c, space, timed, keys, times, curve);
      }
}

std::vector<double> parameters(const QuatCurve<double>& curve, int count = 37) {
  std::vector<double> xs;
  for (int i = 0; i < count; ++i)
    xs.push_back(curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * (i + 0.37) / (count + 0.5));
  return xs;
}

TEST(CurveLaws, RotatingTheKeysRotatesTheCurve) {
  const Quatd g = from_axis_angle(Vec3<double>{{0.3, -1, 0.4}}, 2.1);
  for_every_curve([&](const Case& c, CurveSpace space, bool timed, const std::vector<Quatd>& keys,
                      const std::vector<double>& times, const QuatCurve<double>& curve) {
    for (bool left : {true, false}) {
      std::vector<Quatd> moved;
      for (const Quatd& q : keys) moved.push_back(left ? g * q : q * g);
      const QuatCurve<double> other(std::span<const Quatd>(moved), curve.options(), std::span<const double>(times));
      for (double x : parameters(curve)) {
        const CurveSample<double> a = curve.evaluate(x, 1), b = other.evaluate(x, 1);
        const Quatd want = left ? g * a.q : a.q * g;
        EXPECT_LT(rotation_angle(b.q, want), 1e-9) << describe(c, space, timed) << (left ? " left" : " right") << " x=" << x;
        // ω is a space-frame velocity: a left factor rotates it, a right one leaves it.
        const Vec3<double> w = left ? rotate(g, a.velocity) : a.velocity;
        EXPECT_LT(norm(b.velocity - w), 1e-6 * (1 + norm(w))) << describe(c, space, timed) << " ω x=" << x;
      }
    }
  });
}

TEST(CurveLaws, ReversingTheKeysReversesTheCurve) {
  std::size_t checked = 0;
  for_every_curve([&](const Case& c, CurveSpace space, bool timed, const std::vector<Quatd>& keys,
                      const std::vector<double>& times, const QuatCurve<double>& curve) {
    if (space == CurveSpace::kExpMap || space == CurveSpace::kExpMapBase) return;  // not symmetric (above)
    if (c.scheme == SplineScheme::kMinAccel || c.ends == SplineEnds::kClosed) return;  // closed: another start key
    const std::vector<Quatd> reversed(keys.rbegin(), keys.rend());
    std::vector<double> back;
    for (auto it = times.rbegin(); it != times.rend(); ++it) back.push_back(-*it);
    const QuatCurve<double> other(std::span<const Quatd>(reversed), curve.options(), std::span<const double>(back));
    EXPECT_NEAR(other.domain_end() - other.domain_begin(), curve.domain_end() - curve.domain_begin(), 1e-12);
    for (double x : parameters(curve)) {
      const double mirrored = other.domain_begin() + (curve.domain_end() - x);
      EXPECT_LT(rotation_angle(other(mirrored), curve(x)), 1e-9) << describe(c, space, timed) << " x=" << x;
    }
    ++checked;
  });
  EXPECT_GE(checked, 30u);
}

TEST(CurveLaws, ScalingTimeScalesTheDerivatives) {
  const double c = 2.5;
  for_every_curve([&](const Case& k, CurveSpace space, bool timed, const std::vector<Quatd>& keys,
                      const std::vector<double>& times, const QuatCurve<double>& curve) {
    if (!timed) return;
    std::vector<double> scaled;
    for (double t : times) scaled.push_back(c * t);
    QuatCurveOptions<double> o = curve.options();
    o.spline.period *= c;
    const QuatCurve<double> other(std::span<const Quatd>(keys), o, std::span<const double>(scaled));
    for (double x : parameters(curve, 17)) {
      const CurveSample<double> a = curve.evaluate(x, 2), b = other.evaluate(c * x, 2);
      EXPECT_LT(rotation_angle(a.q, b.q), 1e-9) << describe(k, space, timed) << " x=" << x;
      EXPECT_LT(norm(b.velocity * c - a.velocity), 1e-6 * (1 + norm(a.velocity))) << describe(k, space, timed);
      EXPECT_LT(norm(b.acceleration * (c * c) - a.acceleration), 1e-4 * (1 + norm(a.acceleration))) << describe(k, space, timed);
    }
  });
}

TEST(CurveLaws, InterpolatingSchemesPassThroughTheirKeys) {
  for_every_curve([&](const Case& c, CurveSpace space, bool timed, const std::vector<Quatd>& keys,
                      const std::vector<double>& times, const QuatCurve<double>& curve) {
    if (c.scheme == SplineScheme::kBSpline) return;  // approximates
    const std::size_t n = keys.size();
    for (std::size_t i = 0; i < n; ++i) {
      // Which keys lie on the curve, and where: Bezier's every third, de Casteljau's ends,
      // open Catmull-Rom's inner keys, every key of the others.
      if (c.scheme == SplineScheme::kBezier && i % 3 != 0) continue;
      if (c.scheme == SplineScheme::kDeCasteljau && i != 0 && i + 1 != n) continue;
      if (c.scheme == SplineScheme::kCatmullRom && c.ends == SplineEnds::kOpen && (i == 0 || i + 1 == n)) continue;
      double x;
      if (timed) {
        x = times[i];
      } else if (c.scheme == SplineScheme::kBezier) {
        x = double(i / 3);
      } else if (c.scheme == SplineScheme::kDeCasteljau) {
        x = i == 0 ? 0.0 : 1.0;
      } else if (c.scheme == SplineScheme::kCatmullRom && c.ends == SplineEnds::kOpen) {
        x = double(i - 1);
      } else {
        x = double(i);
      }
      EXPECT_LT(rotation_angle(curve(x), keys[i]), 1e-9) << describe(c, space, timed) << " key " << i;
    }
  });
}

}  // namespace
}  // namespace qv
