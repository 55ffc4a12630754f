// quat_surface.hpp: the two-degree-of-freedom joint surface and the general sampler.

#include "quatviz/core/quat_surface.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "../support/generators.hpp"
#include "quatviz/core/exp_log.hpp"

namespace qv {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(QuatSurface, JointIsTheProductOfTheTwoAxisRotations) {
  for (double a = -kPi; a <= kPi; a += 0.3) {
    for (double b = -kPi; b <= kPi; b += 0.3) {
      const Quatd qx = exp_map(Vec3<double>{{a / 2, 0, 0}}), qy = exp_map(Vec3<double>{{0, b / 2, 0}});
      EXPECT_LE(test::max_abs_diff(joint_quaternion(a, b, JointOrder::kXThenY), qx * qy), 1e-15);
      EXPECT_LE(test::max_abs_diff(joint_quaternion(a, b, JointOrder::kYThenX), qy * qx), 1e-15);
    }
  }
}

// The notes' remark: x and y rotations combine to give some z rotation. The z component is
// sin(α/2) sin(β/2): zero on the axes of the (α, β) plane, non-zero everywhere off them, with
// opposite signs for the two orders.
TEST(QuatSurface, XAndYRotationsCombineToGiveSomeZRotation) {
  const QuatGrid<double> g = joint_surface(-kPi / 2, kPi / 2, 21, -kPi / 2, kPi / 2, 21, JointOrder::kXThenY);
  const QuatGrid<double> h = joint_surface(-kPi / 2, kPi / 2, 21, -kPi / 2, kPi / 2, 21, JointOrder::kYThenX);
  for (std::size_t i = 0; i < g.rows; ++i) {
    for (std::size_t j = 0; j < g.cols; ++j) {
      const double expected = std::sin(g.u[i] / 2) * std::sin(g.v[j] / 2);
      EXPECT_NEAR(g.at(i, j).z, expected, 1e-15);
      EXPECT_NEAR(h.at(i, j).z, -expected, 1e-15);
      const bool on_axis = std::abs(g.u[i]) < 1e-12 || std::abs(g.v[j]) < 1e-12;
      if (!on_axis) {
        EXPECT_GT(std::abs(g.at(i, j).z), 1e-3);
      }
    }
  }
}

// The sampler keeps signs continuous along the grid even when the family itself flips.
TEST(QuatSurface, SamplerIsSignContinuousAndNamesBadValues) {
  const std::function<Quatd(double, double)> flipping = [](double u, double v) {
    const Quatd q = joint_quaternion(u, v, JointOrder::kXThenY);
    return (int(std::floor(u * 10)) + int(std::floor(v * 10))) % 2 ? -q : q;
  };
  const QuatGrid<double> g = sample_quaternion_surface(flipping, 0.0, 2.0, 15, 0.0, 2.0, 17);
  for (std::size_t i = 0; i < g.rows; ++i)
    for (std::size_t j = 0; j < g.cols; ++j) {
      if (j > 0) {
        EXPECT_GE(dot(g.at(i, j - 1), g.at(i, j)), 0.0);
      }
      if (i > 0) {
        EXPECT_GE(dot(g.at(i - 1, j), g.at(i, j)), 0.0);
      }
    }
  const std::function<Quatd(double, double)> zero = [](double u, double) { return u > 0.5 ? Quatd{0, 0, 0, 0} : Quatd{}; };
  try {
    (void)sample_quaternion_surface(zero, 0.0, 1.0, 3, 0.0, 1.0, 3);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "quaternion surface: the family is zero or not finite at u = 1, v = 0");
  }
  EXPECT_THROW(joint_surface(0.0, 1.0, 1, 0.0, 1.0, 5, JointOrder::kXThenY), Error);
}

// The grid's parameters are evenly spaced with exact ends for any finite ranges, also where the
// span (or a step times its index) overflows: [−1e308, 1e308] in 41 samples is −1e308, −9.5e307,
// ..., 1e308, and every quaternion is finite and unit. A range that is not finite is named.
TEST(QuatSurface, AnyFiniteRangesAreSampledEvenly) {
  for (const double a : {1e308, 1e300, 3.0}) {
    const QuatGrid<double> g = joint_surface(-a, a, 41, -a, a, 41, JointOrder::kXThenY);
    ASSERT_EQ(g.u.size(), 41u);
    EXPECT_EQ(g.u.front(), -a);
    EXPECT_EQ(g.u.back(), a);
    EXPECT_EQ(g.v[20], 0.0) << a;
    for (std::size_t i = 0; i < 41; ++i) EXPECT_NEAR(g.u[i] / a, -1 + 2 * double(i) / 40, 1e-15) << a << " " << i;
    for (const Quatd& q : g.q) {
      ASSERT_TRUE(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)) << a;
      EXPECT_NEAR(norm(q), 1.0, 1e-15);
    }
  }
  const QuatGrid<float> f = joint_surface(-3e38f, 3e38f, 5, 0.0f, 1.0f, 2, JointOrder::kYThenX);
  EXPECT_EQ(f.u[2], 0.0f);
  EXPECT_FLOAT_EQ(f.u[1], -1.5e38f);
  try {
    (void)joint_surface(0.0, std::numeric_limits<double>::infinity(), 3, 0.0, 1.0, 3, JointOrder::kXThenY);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "quaternion surface: the ranges [0, inf] x [0, 1] are not finite");
  }
}

}  // namespace
}  // namespace qv
