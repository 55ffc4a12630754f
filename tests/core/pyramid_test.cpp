// pyramid.hpp: Schlag's cubic with the notes' f-parameters, against the textbook matrix forms;
// the general pyramid and its basis weights; de Casteljau of any degree.

#include "quatviz/core/pyramid.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "../support/generators.hpp"
#include "quatviz/core/interpolators.hpp"

namespace qv {
namespace {

using test::kEps;
using V2 = Vec<double, 2>;

// The textbook basis matrices, rows multiplying (t³, t², t, 1): Bernstein; Catmull-Rom with
// tension ½; the uniform cubic B-spline.
constexpr double kBezier[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
constexpr double kCatmullRom[4][4] = {{-0.5, 1.5, -1.5, 0.5}, {1, -2.5, 2, -0.5}, {-0.5, 0, 0.5, 0}, {0, 1, 0, 0}};
constexpr double kBSpline[4][4] = {{-1 / 6.0, 0.5, -0.5, 1 / 6.0}, {0.5, -1, 0.5, 0}, {-0.5, 0, 0.5, 0}, {1 / 6.0, 4 / 6.0, 1 / 6.0, 0}};

std::array<double, 4> matrix_basis(const double (&m)[4][4], double t) {
  const double powers[4] = {t * t * t, t * t, t, 1};
  std::array<double, 4> w{};
  for (int j = 0; j < 4; ++j)
    for (int r = 0; r < 4; ++r) w[std::size_t(j)] += powers[r] * m[r][j];
  return w;
}

const double (&matrix_of(CubicFamily f))[4][4] {
  return f == CubicFamily::kBezier ? kBezier : f == CubicFamily::kCatmullRom ? kCatmullRom : kBSpline;
}

Pyramid<double> uniform_pyramid(CubicFamily f) {
  switch (f) {
    case CubicFamily::kCatmullRom: return Pyramid<double>::barry_goldman(-1, 0, 1, 2);
    case CubicFamily::kBSpline: return Pyramid<double>::de_boor({-2, -1, 0, 1, 2, 3});
    case CubicFamily::kBezier: break;
  }
  return Pyramid<double>::bernstein(3);
}

// With lerp, Schlag's recursion with the notes' f-parameters is the textbook cubic.
TEST(Schlag, LerpEqualsTheTextbookMatrixForms) {
  std::mt19937_64 rng(81);
  std::uniform_real_distribution<double> c(-5, 5);
  for (CubicFamily family : {CubicFamily::kBezier, CubicFamily::kCatmullRom, CubicFamily::kBSpline}) {
    for (int n = 0; n < 200; ++n) {
      const std::array<V2, 4> x{V2{{c(rng), c(rng)}}, V2{{c(rng), c(rng)}}, V2{{c(rng), c(rng)}}, V2{{c(rng), c(rng)}}};
      for (double t : {0.0, 0.125, 0.5, 0.9, 1.0}) {
        const V2 s = schlag_cubic(x[0], x[1], x[2], x[3], schlag_params(family, t), Lerp<V2>{});
        const auto w = matrix_basis(matrix_of(family), t);
        V2 expected{};
        for (std::size_t j = 0; j < 4; ++j) expected = expected + x[j] * w[j];
        EXPECT_LE(test::max_abs_diff(s, expected), 64 * kEps<double>) << int(family) << " t=" << t;
        // The general pyramid with the family's uniform knots is the same construction.
        const V2 p = evaluate_pyramid(uniform_pyramid(family), std::span<const V2>(x), t, Lerp<V2>{});
        EXPECT_LE(test::max_abs_diff(p, s), 16 * kEps<double>);
      }
    }
  }
}

// The weights of the Euclidean pyramid are the basis functions, with exact derivatives.
TEST(PyramidWeights, AreTheBasisFunctionsWithTheirDerivatives) {
  for (CubicFamily family : {CubicFamily::kBezier, CubicFamily::kCatmullRom, CubicFamily::kBSpline}) {
    const Pyramid<double> pyr = uniform_pyramid(family);
    for (double t : {0.0, 0.3, 0.75, 1.0}) {
      std::array<Jet<double>, 4> w;
      pyramid_weights(pyr, t, std::span<Jet<double>>(w));
      const auto expected = matrix_basis(matrix_of(family), t);
      const double h = 1e-5;
      const auto plus = matrix_basis(matrix_of(family), t + h), minus = matrix_basis(matrix_of(family), t - h);
      double sum = 0;
      for (std::size_t j = 0; j < 4; ++j) {
        EXPECT_NEAR(w[j].v, expected[j], 1e-14);
        EXPECT_NEAR(w[j].d1, (plus[j] - minus[j]) / (2 * h), 1e-8);
        EXPECT_NEAR(w[j].d2, (plus[j] - 2 * expected[j] + minus[j]) / (h * h), 1e-4);
        sum += w[j].v;
      }
      EXPECT_NEAR(sum, 1.0, 1e-15);
    }
  }
  // Squad's tree: weights (1−t)(1−g), (1−t)g, tg, t(1−g) on (q_i, s_i, s_{i+1}, q_{i+1}), g = 2t(1−t).
  std::array<Jet<double>, 4> w;
  pyramid_weights(Pyramid<double>::squad(), 0.3, std::span<Jet<double>>(w));
  const double g = 2 * 0.3 * 0.7;
  EXPECT_NEAR(w[0].v, 0.7 * (1 - g), 1e-15);
  EXPECT_NEAR(w[1].v, 0.7 * g, 1e-15);
  EXPECT_NEAR(w[2].v, 0.3 * g, 1e-15);
  EXPECT_NEAR(w[3].v, 0.3 * (1 - g), 1e-15);
  std::array<Jet<double>, 3> wrong;
  EXPECT_THROW(pyramid_weights(Pyramid<double>::squad(), 0.3, std::span<Jet<double>>(wrong)), Error);
}

// de Casteljau of any degree with lerp is the Bernstein polynomial; with slerp it stays on S^2.
TEST(DeCasteljau, AnyDegreeAnyInterpolator) {
  std::mt19937_64 rng(82);
  for (int degree = 1; degree <= 9; ++degree) {
    std::vector<V2> pts;
    std::uniform_real_distribution<double> c(-1, 1);
    for (int i = 0; i <= degree; ++i) pts.push_back(V2{{c(rng), c(rng)}});
    for (double t : {0.0, 0.2, 0.5, 1.0}) {
      V2 expected{};
      double binom = 1;
      for (int i = 0; i <= degree; ++i) {
        expected = expected + pts[std::size_t(i)] * (binom * std::pow(t, i) * std::pow(1 - t, degree - i));
        binom = binom * (degree - i) / (i + 1);
      }
      EXPECT_LE(test::max_abs_diff(de_casteljau(std::span<const V2>(pts), t, Lerp<V2>{}), expected), 1e-14);
    }
    std::vector<Vec3<double>> sphere;
    for (int i = 0; i <= degree; ++i) sphere.push_back(test::random_unit_vec3<double>(rng));
    const Vec3<double> p = de_casteljau(std::span<const Vec3<double>>(sphere), 0.37, Slerp<Vec3<double>>{});
    EXPECT_NEAR(norm(p), 1.0, 1e-14);
    EXPECT_LE(test::max_abs_diff(de_casteljau(std::span<const Vec3<double>>(sphere), 0.0, Slerp<Vec3<double>>{}), sphere[0]), 1e-15);
  }
  EXPECT_THROW(de_casteljau(std::span<const V2>(), 0.5, Lerp<V2>{}), Error);
}

// The notes' spherical Schlag: every family stays on the sphere (S^2 and S^3) with slerp.
TEST(Schlag, SphericalFamiliesStayOnTheSphere) {
  std::mt19937_64 rng(83);
  for (CubicFamily family : {CubicFamily::kBezier, CubicFamily::kCatmullRom, CubicFamily::kBSpline}) {
    for (int n = 0; n < 100; ++n) {
      std::array<Quatd, 4> q;
      for (auto& v : q) v = test::random_unit<double>(rng);
      for (double t : {0.1, 0.5, 0.8}) {
        const Quatd s = schlag_cubic(q[0], q[1], q[2], q[3], schlag_params(family, t), Slerp<Quatd>{});
        EXPECT_NEAR(norm(s), 1.0, 1e-14);
      }
    }
  }
  EXPECT_THROW(Pyramid<double>::bernstein(0), Error);
}

}  // namespace
}  // namespace qv
