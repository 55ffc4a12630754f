// core.hpp: the one include of quatviz::core brings every module — each is used here once, on
// the README's example (a quarter turn about z takes x̂ to ŷ, along every path that says so).

#include "quatviz/core/core.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

namespace qv {
namespace {

TEST(Core, TheUmbrellaHeaderBringsEveryModule) {
  const Quatd q = from_axis_angle(Vec3<double>{{0, 0, 1}}, std::numbers::pi / 2);          // rotation
  const Vec3<double> y = rotate(q, Vec3<double>{{1, 0, 0}});                               // quat
  EXPECT_NEAR(y[1], 1.0, 1e-15);
  EXPECT_NEAR((to_matrix(q) * Vec3<double>{{1, 0, 0}})[1], 1.0, 1e-15);                    // mat3
  EXPECT_NEAR(norm(log_map(q)), std::numbers::pi / 4, 1e-15);                              // exp_log
  EXPECT_NEAR(geodesic_distance(slerp(Quatd::identity(), q, 0.5, QuatPath::kShortest),     // sphere, double_cover
                                from_axis_angle(Vec3<double>{{0, 0, 1}}, std::numbers::pi / 4)), 0.0, 1e-15);
  EXPECT_EQ(parallel_project(q).hemisphere, Hemisphere::kNorth);                           // projection
  const std::vector<Quatd> keys{Quatd::identity(), q, q * q};
  QuatCurveOptions<double> o;                                                              // quat_curve, spline
  o.spline.scheme = SplineScheme::kSlerp;
  const QuatCurve<double> curve(std::span<const Quatd>(keys), o);
  EXPECT_LT(rotation_angle(curve(1.0), q), 1e-15);
  EXPECT_EQ(to_string(BatchIsa::kBaseline), "baseline");                                    // batch
  EXPECT_TRUE(is_global_scheme(SplineScheme::kMinAccel));                                  // quat_curve_stream
  EXPECT_THROW(normalized(Quatd{0, 0, 0, 0}), Error);                                      // error
}

}  // namespace
}  // namespace qv
