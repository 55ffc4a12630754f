// rotation_sets.hpp: uniform random rotations (their distribution on SO(3)), the chordal mean
// (symmetry, sign blindness, weights, its defining minimum) and the alignment of vector sets
// (exact recovery, the minimum of its objective, the parallel case), with their errors.

#include "quatviz/core/rotation_sets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "../support/errors.hpp"
#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/mat3.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

Vec3<double> gaussian_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vec3<double>{{g(rng), g(rng), g(rng)}};
}

// Unit, reproducible from the seed, and uniform: E[q qᵀ] = I/4 and the rotation angle's
// distribution F(θ) = (θ − sin θ)/π (Kolmogorov–Smirnov distance below 0.01 on 40000 draws).
TEST(RandomRotations, AreUnitReproducibleAndUniform) {
  RandomRotations a(7), b(7), c(8);
  constexpr int kDraws = 40000;
  double m[4][4] = {};
  std::vector<double> angles;
  bool differs = false;
  for (int i = 0; i < kDraws; ++i) {
    const Quatd q = a.next();
    EXPECT_EQ(q, b.next());
    differs = differs || !(q == c.next());
    ASSERT_NEAR(norm(q), 1.0, 1e-15);
    const double v[4] = {q.w, q.x, q.y, q.z};
    for (int r = 0; r < 4; ++r)
      for (int s = 0; s < 4; ++s) m[r][s] += v[r] * v[s] / kDraws;
    angles.push_back(rotation_angle(q, Quatd::identity()));
  }
  EXPECT_TRUE(differs);
  for (int r = 0; r < 4; ++r)
    for (int s = 0; s < 4; ++s) EXPECT_NEAR(m[r][s], r == s ? 0.25 : 0.0, 0.006) << r << "," << s;
  std::sort(angles.begin(), angles.end());
  double ks = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double f = (angles[i] - std::sin(angles[i])) / std::numbers::pi;
    ks = std::max({ks, std::abs(f - double(i) / kDraws), std::abs(f - double(i + 1) / kDraws)});
  }
  EXPECT_LT(ks, 0.01);
}

// Rotations spread symmetrically about a centre (pairs c·exp(±v)) average to the centre, whatever
// their signs; two rotations about one axis average to the halfway rotation, and weights move it.
TEST(RotationMean, IsTheCentreOfSymmetricSetsAndBlindToSigns) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Quatd centre = normalized(Quatd{1, 0.3, -0.2, 0.5});
    std::vector<Quatd> set;
    for (int k = 0; k < 5; ++k) {
      const Vec3<double> v = gaussian_vector(rng) * 0.4;
      set.push_back(centre * exp_map(v));
      set.push_back(-(centre * exp_map(-v)));  // the other sign: the mean must not care
    }
    const Quatd mean = rotation_mean<double>(set);
    EXPECT_LT(rotation_angle(mean, centre), 1e-12);
    EXPECT_GE(mean.w, 0.0);
  }
  const Vec3<double> z{{0, 0, 1}};
  const std::vector<Quatd> two{from_axis_angle(z, 0.2), from_axis_angle(z, 1.4)};
  EXPECT_LT(rotation_angle(rotation_mean<double>(two), from_axis_angle(z, 0.8)), 1e-14);
  const std::vector<double> only_first{1, 0};
  EXPECT_LT(rotation_angle(rotation_mean<double>(two, only_first), two[0]), 1e-14);
  // Weights 3:1 — about one axis the quaternions lie on a circle (cos h, sin h) and M's principal
  // axis there is at the weighted mean of the doubled half-angles: tan 2h = Σ w sin 2hᵢ / Σ w cos 2hᵢ,
  // so the mean turns by 2h = atan2(3 sin 0.2 + sin 1.4, 3 cos 0.2 + cos 1.4).
  const std::vector<double> w{3, 1};
  const double angle = std::atan2(3 * std::sin(0.2) + std::sin(1.4), 3 * std::cos(0.2) + std::cos(1.4));
  EXPECT_LT(rotation_angle(rotation_mean<double>(two, w), from_axis_angle(z, angle)), 1e-14);
}

// The mean minimizes Σ ‖R − Rᵢ‖²_F: no nearby rotation does better.
TEST(RotationMean, MinimizesTheChordalDistance) {
  std::mt19937_64 rng(12);
  RandomRotations random(5);
  std::vector<Quatd> set;
  const Quatd centre = random.next();
  for (int i = 0; i < 30; ++i) set.push_back(centre * exp_map(gaussian_vector(rng) * 0.5));
  auto cost = [&](const Quatd& q) {
    double c = 0;
    for (const Quatd& r : set) {
      const Mat3<double> d = to_matrix(q), e = to_matrix(r);
      for (int k = 0; k < 9; ++k) c += (d.e[k] - e.e[k]) * (d.e[k] - e.e[k]);
    }
    return c;
  };
  const Quatd mean = rotation_mean<double>(set);
  const double best = cost(mean);
  for (int k = 0; k < 200; ++k) EXPECT_GE(cost(mean * exp_map(gaussian_vector(rng) * 1e-3)), best);
}

TEST(RotationMean, NamesWhatItCannotAverage) {
  const std::vector<Quatd> none;
  EXPECT_THROW(rotation_mean<double>(none), Error);
  const std::vector<Quatd> zero{Quatd::identity(), Quatd{0, 0, 0, 0}};
  EXPECT_THROW(rotation_mean<double>(zero), Error);
  const std::vector<Quatd> two{Quatd::identity(), Quatd{0, 1, 0, 0}};  // a half turn apart: no unique mean
  EXPECT_THROW(rotation_mean<double>(two), Error);
  const std::vector<double> negative{1, -1}, short_list{1}, zeros{0, 0};
  const std::vector<Quatd> fine{Quatd::identity(), from_axis_angle(Vec3<double>{{1, 0, 0}}, 0.3)};
  EXPECT_THROW(rotation_mean<double>(fine, negative), Error);
  EXPECT_THROW(rotation_mean<double>(fine, short_list), Error);
  EXPECT_THROW(rotation_mean<double>(fine, zeros), Error);
}

// a = R b exactly: R is recovered with zero residual; with noise, no nearby rotation has a
// smaller weighted residual than the one found.
TEST(AlignVectors, RecoversTheRotationAndMinimizesTheResidual) {
  std::mt19937_64 rng(13);
  RandomRotations random(9);
  for (int trial = 0; trial < 50; ++trial) {
    const Quatd r = random.next();
    std::vector<Vec3<double>> a, b;
    std::vector<double> w;
    for (int i = 0; i < 6; ++i) {
      b.push_back(gaussian_vector(rng));
      a.push_back(rotate(r, b.back()));
      w.push_back(0.5 + i);
    }
    const VectorAlignment<double> exact = align_vectors<double>(a, b);
    EXPECT_LT(rotation_angle(exact.rotation, r), 1e-12);
    EXPECT_LT(exact.rssd, 1e-12);
    for (auto& v : a) v = v + gaussian_vector(rng) * 0.05;
    const VectorAlignment<double> noisy = align_vectors<double>(a, b, w);
    auto residual = [&](const Quatd& q) {
      double s = 0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const Vec3<double> d = a[i] - rotate(q, b[i]);
        s += w[i] * dot(d, d);
      }
      return s;
    };
    EXPECT_NEAR(noisy.rssd, std::sqrt(residual(noisy.rotation)), 1e-12);
    double total = 0;
    for (double x : w) total += x;
    EXPECT_NEAR(noisy.rmsd, std::sqrt(residual(noisy.rotation) / total), 1e-12);
    for (int k = 0; k < 20; ++k)
      EXPECT_GE(residual(noisy.rotation * exp_map(gaussian_vector(rng) * 1e-4)), residual(noisy.rotation));
  }
}

// One pair (or pairs along one line): the shortest arc, as scipy takes for one pair.
TEST(AlignVectors, ParallelPairsTakeTheShortestArc) {
  const std::vector<Vec3<double>> b{{{1, 0, 0}}}, a{{{0, 2, 0}}};
  const VectorAlignment<double> r = align_vectors<double>(a, b);
  EXPECT_LT(rotation_angle(r.rotation, from_axis_angle(Vec3<double>{{0, 0, 1}}, std::numbers::pi / 2)), 1e-15);
  const std::vector<Vec3<double>> b2{{{1, 0, 0}}, {{-3, 0, 0}}}, a2{{{0, 0, 1}}, {{0, 0, -3}}};
  EXPECT_LT(rotation_angle(align_vectors<double>(a2, b2).rotation,
                           from_axis_angle(Vec3<double>{{0, 1, 0}}, -std::numbers::pi / 2)),
            1e-15);
  const std::vector<Vec3<double>> opposite{{{-1, 0, 0}}};
  EXPECT_NEAR(rotation_angle(align_vectors<double>(opposite, b).rotation, Quatd::identity()), std::numbers::pi, 1e-15);
}

// The rotation does not depend on the scale of the a's, of the b's or of the weights, so sets
// and weights from 2^-1000 to 2^1000 give the rotation of the unit-scale problem, and when a and
// b share one scale 2^k the residuals are those of the unit problem times 2^k · 2^(kw/2): no
// product or square underflows or overflows on the way. One pair of tiny vectors takes the
// shortest arc as a unit pair does.
TEST(AlignVectors, SetsAndWeightsOfAnyScale) {
  std::mt19937_64 rng(21);
  const Quatd r = RandomRotations(5).next();
  std::vector<Vec3<double>> a, b;
  std::vector<double> w;
  for (int i = 0; i < 7; ++i) {
    b.push_back(gaussian_vector(rng));
    a.push_back(rotate(r, b.back()) + gaussian_vector(rng) * 0.05);
    w.push_back(0.25 + i);
  }
  const VectorAlignment<double> unit = align_vectors<double>(a, b, w);
  auto scaled = [](std::vector<Vec3<double>> v, int k) {
    for (auto& x : v) x = Vec3<double>{{std::ldexp(x[0], k), std::ldexp(x[1], k), std::ldexp(x[2], k)}};
    return v;
  };
  for (int ka : {-1000, 0, 1000})
    for (int kb : {-1000, 0, 1000})
      for (int kw : {-1001, 0, 1000}) {
        std::vector<double> ws = w;
        for (double& x : ws) x = std::ldexp(x, kw);
        // Where a and b share a scale, the residual is 2^(ka + kw/2) that of the unit problem,
        // otherwise about the larger set's scale times 2^(kw/2): beyond 2^1024 it overflows,
        // which is said; below 2^-1074 it is 0.
        const double exponent = (ka == kb ? std::log2(unit.rssd) + ka : std::max(ka, kb)) + kw / 2.0;
        if (exponent > 1024) {
          const std::string e = test::error_of([&] { align_vectors<double>(scaled(a, ka), scaled(b, kb), ws); });
          EXPECT_NE(e.find("the residual overflows"), std::string::npos) << e;
          continue;
        }
        const VectorAlignment<double> got = align_vectors<double>(scaled(a, ka), scaled(b, kb), ws);
        EXPECT_LT(rotation_angle(got.rotation, unit.rotation), 1e-12) << ka << " " << kb << " " << kw;
        ASSERT_TRUE(std::isfinite(got.rssd) && std::isfinite(got.rmsd)) << ka << " " << kb << " " << kw;
        if (ka == kb && exponent > -1000) {
          EXPECT_NEAR(got.rssd / std::ldexp(unit.rssd, ka) / std::pow(2.0, kw / 2.0), 1.0, 1e-12) << ka << " " << kw;
          EXPECT_NEAR(got.rmsd / std::ldexp(unit.rmsd, ka), 1.0, 1e-12) << ka << " " << kw;
        }
      }
  const std::vector<Vec3<double>> tiny_b{{{1e-300, 0, 0}}}, tiny_a{{{0, 5e-324, 0}}};
  EXPECT_LT(rotation_angle(align_vectors<double>(tiny_a, tiny_b).rotation,
                           from_axis_angle(Vec3<double>{{0, 0, 1}}, std::numbers::pi / 2)),
            1e-15);
}

TEST(AlignVectors, NamesWhatItCannotAlign) {
  const std::vector<Vec3<double>> none, one{{{1, 0, 0}}}, two{{{1, 0, 0}}, {{0, 1, 0}}};
  EXPECT_THROW(align_vectors<double>(none, none), Error);
  EXPECT_THROW(align_vectors<double>(one, two), Error);
  const std::vector<Vec3<double>> zero{{{0, 0, 0}}, {{0, 1, 0}}};
  EXPECT_THROW(align_vectors<double>(zero, two), Error);
  const std::vector<Vec3<double>> nan{{{std::nan(""), 0, 0}}, {{0, 1, 0}}};
  EXPECT_THROW(align_vectors<double>(nan, two), Error);
  const std::vector<double> negative{1, -1};
  EXPECT_THROW(align_vectors<double>(two, two, negative), Error);
}

// MRPs: p = tan(θ/4) n̂ with |p| ≤ 1, the polar projection of the canonical quaternion, and
// from_mrp its inverse (the shadow set |p| > 1 gives the same rotation).
TEST(Mrp, IsTheQuarterAngleTangentAndRoundTrips) {
  std::mt19937_64 rng(14);
  RandomRotations random(3);
  for (int i = 0; i < 1000; ++i) {
    const Quatd q = random.next();
    const Vec3<double> p = to_mrp(q);
    const AxisAngle<double> aa = to_axis_angle(canonicalize(q));
    EXPECT_LE(norm(p), 1.0 + 1e-15);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], std::tan(aa.angle / 4) * aa.axis[k], 1e-14);
    EXPECT_LT(rotation_angle(from_mrp(p), q), 1e-14);
    EXPECT_EQ(to_mrp(-q), p);
    const Vec3<double> shadow = p * (-1 / dot(p, p));
    if (norm(p) > 1e-3) {
      EXPECT_LT(rotation_angle(from_mrp(shadow), q), 1e-12);
    }
  }
  EXPECT_EQ(from_mrp(Vec3<double>{{1, 0, 0}}), (Quatd{0, 1, 0, 0}));  // |p| = 1: a half turn
  // |p| → ∞: θ/4 → π/2, the full turn (w = −1), at any scale without overflow.
  const Quatd far = from_mrp(Vec3<double>{{1e300, 0, 0}});
  EXPECT_LT(rotation_angle(far, Quatd::identity()), 1e-15);
  EXPECT_LT(far.w, 0.0);
  EXPECT_THROW(from_mrp(Vec3<double>{{std::nan(""), 0, 0}}), Error);
}

}  // namespace
}  // namespace qv
