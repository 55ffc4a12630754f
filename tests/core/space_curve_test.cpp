// space_curve.hpp: analytic curves with exact derivatives, and sampled polylines.

#include "quatviz/core/space_curve.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "../support/generators.hpp"

namespace qv {
namespace {

constexpr double kPi = std::numbers::pi;

// Every analytic curve's derivatives agree with central differences of its positions.
TEST(SpaceCurve, DerivativesAreExact) {
  for (const char* name : {"circle", "helix", "torus-knot", "trefoil", "inflection"}) {
    const auto c = make_curve<double>(name, 3, 5, 1.2, 0.5, 0.7, 2.5);
    for (int i = 1; i < 50; ++i) {
      const double s = c->begin() + (c->end() - c->begin()) * i / 50.0;
      // The inflection curve is C2 but not C3 at s = 0, where a central difference of x' is O(h).
      if (std::string(name) == "inflection" && std::abs(s) < 1e-9) continue;
      const double h = 1e-5;
      const CurveJet<double> j = c->jet(s), p = c->jet(s + h), m = c->jet(s - h);
      EXPECT_LE(test::max_abs_diff(j.d1, (p.position - m.position) / (2 * h)), 1e-8) << name << " s=" << s;
      EXPECT_LE(test::max_abs_diff(j.d2, (p.d1 - m.d1) / (2 * h)), 1e-7) << name << " s=" << s;
    }
  }
  const auto knot = make_torus_knot<double>(2, 3, 1.0, 0.4);
  EXPECT_LE(test::max_abs_diff(knot->jet(0).position, knot->jet(2 * kPi).position), 1e-14);
  EXPECT_TRUE(knot->closed());
  EXPECT_EQ(knot->name(), "torus-knot p=2 q=3 R=1 r=0.4");
}

TEST(SpaceCurve, BadParametersAreNamed) {
  EXPECT_THROW(make_circle<double>(0), Error);
  EXPECT_THROW(make_helix<double>(1, 1, 0), Error);
  try {
    (void)make_torus_knot<double>(2, 4, 1, 0.4);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("common factor"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_torus_knot<double>(2, 3, 0.3, 0.4), Error);
  EXPECT_THROW(make_curve<double>("spiral"), Error);
}

// The helix' curvature against its closed form κ = r/(r² + c²); the inflection curve's normal
// is undefined on its straight stretch and at the inflection itself.
TEST(SpaceCurve, CurvatureAndUndefinedNormals) {
  const double r = 1.5, pitch = 2.0, c = pitch / (2 * kPi);
  const auto helix = sample_curve(*make_helix<double>(r, pitch, 3), 200);
  for (double k : helix.curvature) EXPECT_NEAR(k, r / (r * r + c * c), 1e-14);
  const auto bent = sample_curve(*make_inflection_curve<double>(), 601);  // s = −1, …, 1 in steps of 1/300
  for (std::size_t i = 0; i < bent.s.size(); ++i) {
    const double s = bent.s[i];
    const bool zero_curvature = s >= -1e-12 || std::abs(s + 1.0 / 3.0) < 1e-9;
    EXPECT_EQ(norm(bent.normal[i]) == 0.0, zero_curvature) << "s=" << s;
  }
}

// A polyline sampled from a circle, unevenly, gets the circle's tangents and curvature.
TEST(SpaceCurve, PolylineOfACircleIsExact) {
  std::vector<Vec3<double>> pts;
  std::mt19937_64 rng(111);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const double radius = 2.0;
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * kPi * (i + jitter(rng)) / 40;
    pts.push_back(Vec3<double>{{radius * std::cos(a), radius * std::sin(a), 0}});
  }
  const auto c = sample_polyline(std::span<const Vec3<double>>(pts), true);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3<double> radial = pts[i] / radius;
    EXPECT_NEAR(dot(c.tangent[i], radial), 0.0, 1e-14);
    EXPECT_NEAR(c.curvature[i], 1 / radius, 1e-13);
    EXPECT_LE(test::max_abs_diff(c.normal[i], -radial), 1e-13);
  }
  std::vector<Vec3<double>> line{{{0, 0, 0}}, {{1, 0, 0}}, {{2, 0, 0}}, {{3, 0, 0}}};
  const auto straight = sample_polyline(std::span<const Vec3<double>>(line));
  for (const auto& n : straight.normal) EXPECT_EQ(norm(n), 0.0);
  std::vector<Vec3<double>> repeated{{{0, 0, 0}}, {{1, 0, 0}}, {{1, 0, 0}}, {{2, 0, 0}}};
  try {
    (void)sample_polyline(std::span<const Vec3<double>>(repeated));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "polyline: points 1 and 2 are equal, so there is no tangent between them");
  }
  std::vector<Vec3<double>> one{{{0, 0, 0}}};
  EXPECT_THROW(sample_polyline(std::span<const Vec3<double>>(one)), Error);
  std::vector<Vec3<double>> two{{{0, 0, 0}}, {{1, 1, 0}}};
  const auto segment = sample_polyline(std::span<const Vec3<double>>(two));
  EXPECT_LE(test::max_abs_diff(segment.tangent[0], normalized(Vec3<double>{{1, 1, 0}})), 1e-15);
}

}  // namespace
}  // namespace qv
