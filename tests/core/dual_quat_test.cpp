// dual_quat.hpp: poses and dual quaternions — products against pose composition, the three
// conjugates, normalization, matrices, screw parameters both ways, exp/log laws with the edge
// cases (θ → 0, θ = π, pure translations, w = −0.0), and ScLERP, DLB and decoupled interpolation
// each against its definition.

#include "quatviz/core/dual_quat.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "../support/errors.hpp"
#include "../support/generators.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/sphere.hpp"

namespace qv {
namespace {

using V3 = Vec3<double>;
constexpr double kPi = std::numbers::pi;

V3 random_vec(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> g;
  return V3{{g(rng) * scale, g(rng) * scale, g(rng) * scale}};
}

Pose<double> random_pose(std::mt19937_64& rng, double scale = 3.0) {
  return Pose<double>{test::random_unit<double>(rng), random_vec(rng, scale)};
}

double pose_gap(const Pose<double>& a, const Pose<double>& b) {
  const double dq = std::min(norm(a.rotation - b.rotation), norm(a.rotation + b.rotation));
  return std::max(dq, norm(a.translation - b.translation));
}

double dq_gap(const DualQuat<double>& a, const DualQuat<double>& b) {
  const double plus = std::max(norm(a.real - b.real), norm(a.dual - b.dual));
  const double minus = std::max(norm(a.real + b.real), norm(a.dual + b.dual));
  return std::min(plus, minus);
}

// The poses the laws run on: random ones, and the edge cases of the rotation part (identity,
// tiny angles, angles at and near π, w = −0.0) with and without translation.
std::vector<Pose<double>> law_poses() {
  std::mt19937_64 rng(2026);
  std::vector<Pose<double>> p;
  for (int i = 0; i < 300; ++i) p.push_back(random_pose(rng));
  const V3 axis = normalized(V3{{0.3, -0.5, 0.8}});
  for (double angle : {0.0, 1e-12, 1e-8, 1e-4, 0.5, kPi - 1e-6, kPi}) {
    p.push_back({from_axis_angle(axis, angle), V3{}});
    p.push_back({from_axis_angle(axis, angle), V3{{1.5, -2, 0.25}}});
    p.push_back({from_axis_angle(axis, angle), axis * 2.0});  // a slide along the axis
  }
  p.push_back({Quat<double>{-0.0, 0, 0, 1}, V3{{0, 1, 0}}});
  p.push_back({Quat<double>{1, 0, 0, 0}, V3{{1e-9, 0, 0}}});
  return p;
}

TEST(DualQuat, ProductsComposePosesAndTransformPoints) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 200; ++i) {
    const Pose<double> a = random_pose(rng), b = random_pose(rng);
    const V3 x = random_vec(rng, 2);
    // a * b applies b first, for poses and their dual quaternions alike.
    EXPECT_LE(norm(transform_point(a * b, x) - transform_point(a, transform_point(b, x))), 1e-12);
    EXPECT_LE(pose_gap(to_pose(to_dual_quat(a) * to_dual_quat(b)), a * b), 1e-12);
    EXPECT_LE(pose_gap(to_pose(to_dual_quat(a)), a), 1e-14);
    EXPECT_LE(norm(transform_point(inverse(a), transform_point(a, x)) - x), 1e-12);
    // The quaternion conjugate is the inverse motion; the combined conjugate moves points:
    // q̂ (1 + ε x) q̂^‡ = 1 + ε (R x + t).
    const DualQuat<double> q = to_dual_quat(a);
    EXPECT_LE(dq_gap(q * quaternion_conjugate(q), DualQuat<double>::identity()), 1e-14);
    const DualQuat<double> moved = q * DualQuat<double>{Quat<double>::identity(), Quat<double>::pure(x)} * combined_conjugate(q);
    EXPECT_LE(norm(moved.real - Quat<double>::identity()), 1e-14);
    EXPECT_LE(std::abs(moved.dual.w), 1e-12);
    EXPECT_LE(norm(moved.dual.vec() - transform_point(a, x)), 1e-12);
    EXPECT_EQ(dual_conjugate(q).dual, q.dual * -1.0);
    // Lines move as their points do.
    const V3 l = normalized(random_vec(rng, 1)), p = random_vec(rng, 1);
    const PluckerLine<double> moved_line = transform_line(a, PluckerLine<double>{l, cross(p, l)});
    EXPECT_LE(norm(moved_line.moment - cross(transform_point(a, p), moved_line.direction)), 1e-12);
  }
}

TEST(DualQuat, NormalizationMakesTheStudyConditionHold) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 200; ++i) {
    const DualQuat<double> q = to_dual_quat(random_pose(rng));
    const DualNumber<double> n = dual_norm(q);
    EXPECT_NEAR(n.real, 1.0, 1e-15);
    EXPECT_NEAR(n.dual, 0.0, 1e-14);
    // Scaled and pushed off the Study quadric, it comes back to the same pose.
    DualQuat<double> off = q * 3.7;
    off.dual = off.dual + off.real * 0.4;
    const DualQuat<double> back = normalized(off);
    EXPECT_NEAR(norm(back.real), 1.0, 1e-15);
    EXPECT_NEAR(dot(back.real, back.dual), 0.0, 1e-14);
    EXPECT_LE(dq_gap(back, q), 1e-14);
  }
  EXPECT_NE(test::error_of([] { normalized(DualQuat<double>{Quat<double>{0, 0, 0, 0}, Quat<double>{}}); }).find("real part is 0"),
            std::string::npos);
  EXPECT_NE(test::error_of([] { normalized(DualQuat<double>{Quat<double>{NAN, 0, 0, 0}, Quat<double>{}}); }).find("non-finite"),
            std::string::npos);
}

TEST(DualQuat, MatricesRoundTripAndBadOnesAreNamed) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100; ++i) {
    const Pose<double> a = random_pose(rng);
    const Mat4<double> m = to_matrix(a);
    EXPECT_EQ(m[15], 1.0);
    EXPECT_LE(pose_gap(pose_from_matrix(m), a), 1e-14);
  }
  Mat4<double> m = to_matrix(Pose<double>{});
  m[14] = 0.5;
  EXPECT_NE(test::error_of([&] { pose_from_matrix(m); }).find("last row"), std::string::npos);
  m = to_matrix(Pose<double>{});
  m[0] = -1;  // a reflection
  EXPECT_NE(test::error_of([&] { pose_from_matrix(m); }).find("3x3 block"), std::string::npos);
  m = to_matrix(Pose<double>{});
  m[7] = INFINITY;
  EXPECT_NE(test::error_of([&] { pose_from_matrix(m); }).find("(2, 4) is not finite"), std::string::npos);
}

TEST(DualQuat, ScrewParametersBothWays) {
  for (const Pose<double>& p : law_poses()) {
    const DualQuat<double> q = to_dual_quat(p);
    const Screw<double> s = to_screw(q);
    EXPECT_NEAR(norm(s.direction), 1.0, 1e-14);
    // The moment is the twist's dual part over the half angle: its rounding grows as |t|/θ.
    EXPECT_LE(std::abs(dot(s.direction, s.moment)), 1e-14 * (1 + norm(p.translation) / std::max(s.angle, 1e-300)));
    EXPECT_GE(s.angle, 0.0);
    EXPECT_LE(s.angle, kPi + 1e-12);
    const double scale = 1 + norm(p.translation);
    EXPECT_LE(dq_gap(from_screw(s), q), 1e-11 * scale) << to_string(p.rotation);
  }
  // A known screw: a quarter turn about the z axis through (1, 2, 0) with a slide of 0.5.
  const V3 z{{0, 0, 1}}, c{{1, 2, 0}};
  const Quat<double> r = from_axis_angle(z, kPi / 2);
  const Pose<double> p{r, c - rotate(r, c) + z * 0.5};
  const Screw<double> s = to_screw(to_dual_quat(p));
  EXPECT_LE(norm(s.direction - z), 1e-15);
  EXPECT_NEAR(s.angle, kPi / 2, 1e-15);
  EXPECT_NEAR(s.distance, 0.5, 1e-15);
  EXPECT_LE(norm(s.point() - c), 1e-14);
  // A pure translation is a slide along its own direction; the identity is no motion at all.
  const Screw<double> slide = to_screw(to_dual_quat(Pose<double>{{}, V3{{0, 3, 4}}}));
  EXPECT_LE(norm(slide.direction - V3{{0, 0.6, 0.8}}), 1e-15);
  EXPECT_EQ(slide.angle, 0.0);
  EXPECT_NEAR(slide.distance, 5.0, 1e-15);
  const Screw<double> none = to_screw(DualQuat<double>::identity());
  EXPECT_EQ(none.angle, 0.0);
  EXPECT_EQ(none.distance, 0.0);
}

// Sophus-style laws of exp and log on every law pose, float and double.
template <class T>
void expect_exp_log_laws(T tolerance) {
  for (const Pose<double>& pd : law_poses()) {
    const Pose<T> p{quat_cast<T>(pd.rotation), Vec3<T>{{T(pd.translation[0]), T(pd.translation[1]), T(pd.translation[2])}}};
    const DualQuat<T> q = to_dual_quat(p);
    const DualQuat<T> back = exp_map(log_map(q));
    const T scale = T(1) + norm(p.translation);
    const T gap = std::min(std::max(norm(back.real - q.real), norm(back.dual - q.dual)),
                           std::max(norm(back.real + q.real), norm(back.dual + q.dual)));
    EXPECT_LE(gap, tolerance * scale) << to_string(pd.rotation);
    // log(exp(ξ)) = ξ on the principal range; ξ = log(q̂) is there.
    const Twist<T> xi = log_map(q), again = log_map(exp_map(xi));
    if (norm(xi.rotation) < T(1.5)) {
      EXPECT_LE(norm(again.rotation - xi.rotation), tolerance * scale);
      EXPECT_LE(norm(again.translation - xi.translation), tolerance * scale);
    }
    // pow(q̂, 1) = q̂, pow(q̂, 0) = 1, pow(q̂, ½)² = q̂.
    const DualQuat<T> half = pow(q, T(0.5));
    const DualQuat<T> sq = half * half;
    EXPECT_LE(std::min(std::max(norm(sq.real - q.real), norm(sq.dual - q.dual)),
                       std::max(norm(sq.real + q.real), norm(sq.dual + q.dual))),
              T(4) * tolerance * scale);
  }
  // A pure translation's log is (0, t/2).
  const Twist<T> xi = log_map(to_dual_quat(Pose<T>{{}, Vec3<T>{{T(2), T(0), T(-4)}}}));
  EXPECT_EQ(norm(xi.rotation), T(0));
  EXPECT_LE(norm(xi.translation - Vec3<T>{{T(1), T(0), T(-2)}}), tolerance);
}

TEST(DualQuat, ExpAndLogLawsDouble) { expect_exp_log_laws<double>(1e-12); }
TEST(DualQuat, ExpAndLogLawsFloat) { expect_exp_log_laws<float>(2e-5f); }

// ScLERP is the screw motion: a (a* b)^u, whose relative part moves every point on a helix about
// the screw axis of a* b — constant distance from the axis, angle and slide linear in u.
TEST(DualQuat, ScrewInterpolationMovesPointsOnHelices) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 50; ++i) {
    const Pose<double> a = random_pose(rng), b = random_pose(rng);
    const DualQuat<double> qa = to_dual_quat(a), qb = to_dual_quat(b);
    EXPECT_LE(dq_gap(sclerp(qa, qb, 0.0), qa), 1e-13);
    EXPECT_LE(dq_gap(sclerp(qa, qb, 1.0), qb), 1e-11);
    DualQuat<double> delta = quaternion_conjugate(qa) * qb;
    if (delta.real.w < 0) delta = -delta;
    const Screw<double> s = to_screw(delta);
    const V3 x = random_vec(rng, 2);
    const V3 x0 = x - s.point();
    const double r0 = norm(x0 - s.direction * dot(x0, s.direction));
    for (double u = 0; u <= 1.0; u += 0.125) {
      // The relative motion at u, as ScLERP gives it (a⁻¹ applied to sclerp(a, b, u)).
      const Pose<double> rel = inverse(a) * to_pose(sclerp(qa, qb, u));
      const V3 y = transform_point(rel, x) - s.point();
      const double along = dot(y, s.direction) - dot(x0, s.direction);
      EXPECT_NEAR(along, u * s.distance, 1e-10) << u;
      EXPECT_NEAR(norm(y - s.direction * dot(y, s.direction)), r0, 1e-10) << u;
    }
  }
}

// DLB of two poses is a screw motion about ScLERP's axis (that of a* b), reparametrized: writing
// the blend as a dual angle, its rotation takes the fraction v = f(Ω)/Ω of the turn, as nlerp
// does against slerp, and its slide the fraction f'(Ω), with f(Ω) = atan2(u sin Ω, 1 − u + u cos Ω)
// and Ω half the turn (Kavan et al. 2008, section 4). The two fractions differ unless Ω = 0.
TEST(DualQuat, BlendingTwoPosesIsAScrewMotionReparametrized) {
  std::mt19937_64 rng(6);
  double largest_gap_from_sclerp = 0;
  for (int i = 0; i < 50; ++i) {
    const DualQuat<double> a = to_dual_quat(random_pose(rng)), b0 = to_dual_quat(random_pose(rng));
    const DualQuat<double> b = dot(a.real, b0.real) < 0 ? -b0 : b0;
    DualQuat<double> delta = quaternion_conjugate(a) * b;
    if (delta.real.w < 0) delta = -delta;
    const Screw<double> s = to_screw(delta);
    const double omega = s.angle / 2;
    const std::vector<DualQuat<double>> poses{a, b};
    for (double u = 0.1; u < 1.0; u += 0.2) {
      const std::vector<double> w{1 - u, u};
      const DualQuat<double> blend = dual_quaternion_blend<double>(poses, w);
      const double c = std::cos(omega);
      const double turn = std::atan2(u * std::sin(omega), 1 - u + u * c) / omega;
      const double slide = (u * u + u * (1 - u) * c) / ((1 - u) * (1 - u) + 2 * u * (1 - u) * c + u * u);
      Screw<double> part = s;
      part.angle = s.angle * turn;
      part.distance = s.distance * slide;
      EXPECT_LE(dq_gap(blend, a * from_screw(part)), 1e-10) << u;
      largest_gap_from_sclerp = std::max(largest_gap_from_sclerp, dq_gap(blend, sclerp(a, b, turn)));
    }
  }
  EXPECT_GT(largest_gap_from_sclerp, 1e-3);  // not ScLERP itself at any one parameter
}

TEST(DualQuat, BlendingIsSignBlindUnitAndChecked) {
  std::mt19937_64 rng(7);
  std::vector<DualQuat<double>> poses;
  for (int i = 0; i < 4; ++i) poses.push_back(to_dual_quat(random_pose(rng, 1)));
  const std::vector<double> w{0.1, 0.4, 0.3, 0.2};
  const DualQuat<double> blend = dual_quaternion_blend<double>(poses, w);
  EXPECT_NEAR(norm(blend.real), 1.0, 1e-15);
  EXPECT_NEAR(dot(blend.real, blend.dual), 0.0, 1e-14);
  auto flipped = poses;
  flipped[2] = -flipped[2];
  EXPECT_LE(dq_gap(dual_quaternion_blend<double>(flipped, w), blend), 1e-15);
  const std::vector<double> first{1, 0, 0, 0};
  EXPECT_LE(dq_gap(dual_quaternion_blend<double>(poses, first), poses[0]), 1e-15);
  const std::vector<double> three{0.5, 0.5, 0};
  EXPECT_NE(test::error_of([&] { dual_quaternion_blend<double>(poses, three); }).find("3 weights for 4 poses"), std::string::npos);
  const std::vector<DualQuat<double>> none;
  EXPECT_NE(test::error_of([&] { dual_quaternion_blend<double>(none, {}); }).find("no poses"), std::string::npos);
  const std::vector<DualQuat<double>> same{poses[0], poses[0]};
  const std::vector<double> cancel{1, -1};
  EXPECT_NE(test::error_of([&] { dual_quaternion_blend<double>(same, cancel); }).find("cancel"), std::string::npos);
}

TEST(DualQuat, DecoupledInterpolationSlerpsAndLerps) {
  std::mt19937_64 rng(8);
  const Pose<double> a = random_pose(rng), b = random_pose(rng);
  for (double u = 0; u <= 1; u += 0.25) {
    const Pose<double> p = decoupled_interpolate(a, b, u);
    EXPECT_LE(norm(p.translation - (a.translation * (1 - u) + b.translation * u)), 1e-15);
    EXPECT_LE(norm(p.rotation - slerp(a.rotation, b.rotation, u, QuatPath::kShortest)), 1e-15);
  }
}

}  // namespace
}  // namespace qv
