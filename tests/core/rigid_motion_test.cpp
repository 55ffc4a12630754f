// rigid_motion.hpp: Jüttler's rational spline motions — they pass through the keys, their
// rotation is orthogonal without normalization, the point trajectories are the rational Bezier
// curves given, the analytic velocities agree with differences, and the joints are C1 or C2 as
// asked; keys near and far apart, uniform and timed. And pose tracks of a curve's frames.

#include "quatviz/core/rigid_motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../support/errors.hpp"
#include "../support/generators.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/space_curve.hpp"

namespace qv {
namespace {

using V3 = Vec3<double>;

V3 random_vec(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> g;
  return V3{{g(rng) * scale, g(rng) * scale, g(rng) * scale}};
}

// A walk of key poses: each turned by `step` radians about a random axis from the last and moved
// by about `move`; step ≥ 2 gives keys far apart (independent-looking rotations).
std::vector<Pose<double>> walk(std::size_t n, double step, double move, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Pose<double>> k{{test::random_unit<double>(rng), random_vec(rng, move)}};
  while (k.size() < n) {
    const Quat<double> r = k.back().rotation * from_axis_angle(normalized(random_vec(rng, 1)), step);
    k.push_back({r, k.back().translation + random_vec(rng, move)});
  }
  for (std::size_t i = 2; i < n; i += 3) k[i].rotation = -k[i].rotation;  // signs as they come
  return k;
}

std::vector<double> uneven_times(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> h(0.3, 2.5);
  std::vector<double> t{-1.0};
  while (t.size() < n) t.push_back(t.back() + h(rng));
  return t;
}

struct MotionCase {
  double step;
  bool timed;
  MotionContinuity continuity;
};

const MotionCase kCases[] = {
    {0.4, false, MotionContinuity::kC2}, {0.4, true, MotionContinuity::kC2}, {0.4, false, MotionContinuity::kC1},
    {0.4, true, MotionContinuity::kC1},  {2.2, false, MotionContinuity::kC2}, {2.2, true, MotionContinuity::kC1},
};

RationalMotion<double> make(const MotionCase& c, std::vector<Pose<double>>& keys, std::vector<double>& times) {
  keys = walk(9, c.step, 1.0, 11);
  times = c.timed ? uneven_times(9, 12) : std::vector<double>{};
  return RationalMotion<double>(keys, times, c.continuity);
}

TEST(RationalMotion, PassesThroughEveryKey) {
  for (const MotionCase& c : kCases) {
    std::vector<Pose<double>> keys;
    std::vector<double> times;
    const RationalMotion<double> m = make(c, keys, times);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const double t = times.empty() ? double(i) : times[i];
      const Pose<double> p = m.pose(t);
      EXPECT_LE(std::min(norm(p.rotation - keys[i].rotation), norm(p.rotation + keys[i].rotation)), 1e-14) << i;
      EXPECT_LE(norm(p.translation - keys[i].translation), 1e-13) << i;
    }
  }
}

TEST(RationalMotion, TheRotationIsOrthogonalWithoutNormalizing) {
  for (const MotionCase& c : kCases) {
    std::vector<Pose<double>> keys;
    std::vector<double> times;
    const RationalMotion<double> m = make(c, keys, times);
    double worst = 0, det_gap = 0;
    for (double t = m.domain_begin(); t <= m.domain_end(); t += 0.0173) {
      const Mat3<double> r = m.rotation_matrix(t);
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) {
          double s = 0;
          for (std::size_t k = 0; k < 3; ++k) s += r(k, i) * r(k, j);
          worst = std::max(worst, std::abs(s - (i == j ? 1.0 : 0.0)));
        }
      const double det = r(0, 0) * (r(1, 1) * r(2, 2) - r(1, 2) * r(2, 1)) - r(0, 1) * (r(1, 0) * r(2, 2) - r(1, 2) * r(2, 0)) +
                         r(0, 2) * (r(1, 0) * r(2, 1) - r(1, 1) * r(2, 0));
      det_gap = std::max(det_gap, std::abs(det - 1));
    }
    EXPECT_LE(worst, 1e-15 * 8) << c.step;
    EXPECT_LE(det_gap, 1e-15 * 8) << c.step;
  }
  // Between keys |A| < 1 (the cubic cuts inside S^3): the orthogonality above is not the unit
  // quaternion's.
  std::vector<Pose<double>> keys;
  std::vector<double> times;
  const RationalMotion<double> m = make(kCases[4], keys, times);
  const DualQuat<double> mid = m.controls(3)[1];
  EXPECT_GT(std::abs(norm(mid.real) - 1.0), 1e-3);
}

TEST(RationalMotion, TrajectoriesAreTheRationalBezierCurves) {
  std::mt19937_64 rng(13);
  for (const MotionCase& c : kCases) {
    std::vector<Pose<double>> keys;
    std::vector<double> times;
    const RationalMotion<double> m = make(c, keys, times);
    for (int trial = 0; trial < 4; ++trial) {
      const V3 x = random_vec(rng, 1.5);
      const auto curves = m.trajectory(x);
      ASSERT_EQ(curves.size(), m.segment_count());
      for (std::size_t k = 0; k < curves.size(); ++k) {
        EXPECT_EQ(curves[k].degree(), 6u);
        if (c.step < 1) {
          for (double w : curves[k].weights) EXPECT_GT(w, 0.0);  // smooth keys: positive weights
        }
        for (double u = 0; u <= 1.0; u += 0.0625) {
          const double t = curves[k].begin + (curves[k].end - curves[k].begin) * u;
          const V3 moved = m.transform_point(t, x), rational = curves[k].evaluate(t);
          EXPECT_LE(norm(moved - rational), 1e-12 * (1 + norm(moved))) << k << " u=" << u;
        }
      }
    }
  }
}

TEST(RationalMotion, VelocitiesAreTheDerivatives) {
  std::mt19937_64 rng(14);
  for (const MotionCase& c : kCases) {
    std::vector<Pose<double>> keys;
    std::vector<double> times;
    const RationalMotion<double> m = make(c, keys, times);
    const double h = 1e-6;
    for (double t = m.domain_begin() + 0.05; t < m.domain_end() - 0.05; t += 0.137) {
      const V3 x = random_vec(rng, 1);
      const V3 fd = (m.transform_point(t + h, x) - m.transform_point(t - h, x)) * (0.5 / h);
      const V3 v = m.point_velocity(t, x);
      EXPECT_LE(norm(v - fd), 1e-6 * (1 + norm(v))) << t;
      // ω from the rotation's difference: Ṙ Rᵀ = [ω]×.
      const Mat3<double> a = m.rotation_matrix(t + h), b = m.rotation_matrix(t - h), r = m.rotation_matrix(t);
      Mat3<double> w{};
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
          for (std::size_t k = 0; k < 3; ++k) w(i, j) += (a(i, k) - b(i, k)) * (0.5 / h) * r(j, k);
      const V3 omega{{w(2, 1), w(0, 2), w(1, 0)}};
      EXPECT_LE(norm(m.velocity(t).angular - omega), 1e-6 * (1 + norm(omega))) << t;
    }
  }
}

// The continuity at the joints, measured on a body point's path: the velocity agrees from both
// sides for C1 and C2; the acceleration (a one-sided difference of the analytic velocity) agrees
// for C2 and jumps for C1.
TEST(RationalMotion, JointsAreAsSmoothAsAsked) {
  const V3 x{{0.7, -0.4, 0.3}};
  for (bool timed : {false, true}) {
    double c2_jump = 0, c1_jump = 0;
    for (MotionContinuity continuity : {MotionContinuity::kC2, MotionContinuity::kC1}) {
      const auto keys = walk(9, 0.6, 1.0, 21);
      const auto times = timed ? uneven_times(9, 22) : std::vector<double>{};
      const RationalMotion<double> m(keys, times, continuity);
      const double h = 1e-5, tiny = 1e-11;
      for (std::size_t j = 1; j + 1 < keys.size(); ++j) {
        const double t = m.times()[j];
        const V3 left = m.point_velocity(t - tiny, x), right = m.point_velocity(t + tiny, x);
        EXPECT_LE(norm(left - right), 1e-7 * (1 + norm(left))) << j;
        const V3 acc_left = (m.point_velocity(t - tiny, x) - m.point_velocity(t - h, x)) * (1 / h);
        const V3 acc_right = (m.point_velocity(t + h, x) - m.point_velocity(t + tiny, x)) * (1 / h);
        const double jump = norm(acc_left - acc_right) / (1 + norm(acc_left));
        (continuity == MotionContinuity::kC2 ? c2_jump : c1_jump) = std::max(continuity == MotionContinuity::kC2 ? c2_jump : c1_jump, jump);
      }
    }
    EXPECT_LE(c2_jump, 1e-3) << "timed " << timed;
    EXPECT_GT(c1_jump, 2e-2) << "timed " << timed;
  }
}

TEST(RationalMotion, BadKeysAreNamed) {
  const auto keys = walk(4, 0.5, 1, 3);
  EXPECT_NE(test::error_of([&] { RationalMotion<double> m(std::span<const Pose<double>>(keys.data(), 1)); }).find("at least 2"),
            std::string::npos);
  const std::vector<double> three{0, 1, 2};
  EXPECT_NE(test::error_of([&] { RationalMotion<double> m(keys, three); }).find("3 times for 4 keys"), std::string::npos);
  const std::vector<double> back{0, 1, 0.5, 2};
  EXPECT_NE(test::error_of([&] { RationalMotion<double> m(keys, back); }).find("key 3's time 0.5 is not after"), std::string::npos);
  auto scaled = keys;
  scaled[1].rotation = scaled[1].rotation * 1.1;
  EXPECT_NE(test::error_of([&] { RationalMotion<double> m(scaled); }).find("key 2's rotation has length 1.1"), std::string::npos);
  auto lost = keys;
  lost[3].translation[1] = NAN;
  EXPECT_NE(test::error_of([&] { RationalMotion<double> m(lost); }).find("key 4's translation is not finite"), std::string::npos);
  // Finite keys whose difference is not: the motion between them would move by it.
  auto far = keys;
  far[1].translation[2] = -1e308;
  far[2].translation[2] = 1e308;
  for (const std::string& e : {test::error_of([&] { RationalMotion<double> m(far); }),
                               test::error_of([&] { ScrewMotion<double> m(far); })})
    EXPECT_NE(e.find("key 3's translation is so far from key 2's that their difference overflows (component 2: -1e+308 to "
                     "1e+308)"),
              std::string::npos)
        << e;
  const std::vector<double> wide{-1e308, 1e308, 1.2e308, 1.5e308};
  EXPECT_NE(test::error_of([&] { ScrewMotion<double> m(keys, wide); }).find("key 2's time 1e+308 is so far"),
            std::string::npos);
}

// ScrewMotion is ScLERP between consecutive keys, with its constant body twist as velocity.
TEST(ScrewMotion, IsScrewInterpolationBetweenKeys) {
  const auto keys = walk(7, 1.3, 1.0, 51);
  const auto times = uneven_times(7, 52);
  const ScrewMotion<double> m(keys, times);
  for (double t = times.front(); t <= times.back(); t += 0.0731) {
    const std::size_t k = std::min<std::size_t>(std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1, 5);
    const Pose<double> want = sclerp(keys[k], keys[k + 1], (t - times[k]) / (times[k + 1] - times[k]));
    const Pose<double> got = m.pose(t);
    EXPECT_LE(std::min(norm(got.rotation - want.rotation), norm(got.rotation + want.rotation)), 1e-13) << t;
    EXPECT_LE(norm(got.translation - want.translation), 1e-12) << t;
    if (std::abs(t - times[k]) > 1e-4 && std::abs(t - times[k + 1]) > 1e-4) {
      const double h = 1e-6;
      const V3 x{{0.3, -0.2, 0.5}};
      const V3 fd = (transform_point(m.pose(t + h), x) - transform_point(m.pose(t - h), x)) * (0.5 / h);
      const MotionVelocity<double> v = m.velocity(t);
      const V3 analytic = cross(v.angular, rotate(got.rotation, x)) + v.origin;
      EXPECT_LE(norm(analytic - fd), 1e-6 * (1 + norm(fd))) << t;
    }
  }
  EXPECT_NE(test::error_of([&] { ScrewMotion<double> s(std::span<const Pose<double>>(keys.data(), 1)); }).find("ScrewMotion: 1 key pose"),
            std::string::npos);
}

TEST(PoseTrack, FramesBecomePoses) {
  const auto curve = make_torus_knot<double>(2, 3, 1.0, 0.4);
  const CurveSamples<double> s = sample_curve(*curve, 50);
  const FrameFamily<double> f = compute_frames(s, FrameKind::kParallelTransport);
  const std::vector<Pose<double>> poses = pose_track(f);
  ASSERT_EQ(poses.size(), f.frames.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(poses[i].translation, s.position[i]);
    // The pose's rotation turns x̂ onto the curve's tangent.
    EXPECT_LE(norm(rotate(poses[i].rotation, V3{{1, 0, 0}}) - s.tangent[i]), 1e-12) << i;
  }
}

}  // namespace
}  // namespace qv
