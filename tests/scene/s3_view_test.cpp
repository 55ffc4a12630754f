// s3_view.hpp: quaternions drawn in the ball — the parallel projection is the vector part, the
// polar one q⃗/(1 + q0) clipped at the clip radius in its direction, colours by hemisphere,
// curves cut near the south pole, the ball panel and the polar view's widening.

#include "quatviz/scene/s3_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "quatviz/core/rotation.hpp"
#include "quatviz/scene/colormap.hpp"

namespace qv {
namespace {

TEST(S3View, ParallelAndPolarProjections) {
  const Quatd q = from_axis_angle(Vec3<double>{{0, 0, 1}}, 2.0);  // north: q0 = cos 1 > 0
  S3View parallel;
  const Vec3<float> p = project(q, parallel);
  EXPECT_FLOAT_EQ(p[2], float(std::sin(1.0)));
  EXPECT_EQ(p[0], 0.0f);
  S3View polar;
  polar.polar = true;
  EXPECT_FLOAT_EQ(project(q, polar)[2], float(std::sin(1.0) / (1 + std::cos(1.0))));
  EXPECT_NEAR(polar_radius(q), std::tan(0.5), 1e-15);  // tan θ/4
  // Near the south pole the image is clipped at the clip radius, direction kept.
  const Quatd south = from_axis_angle(Vec3<double>{{0, 1, 0}}, 2 * std::numbers::pi - 0.01);
  const Vec3<float> far = project(south, polar);
  EXPECT_NEAR(norm(far), polar.clip, 1e-5);
  EXPECT_GT(far[1], 0.0f);
  EXPECT_GT(polar_radius(south), polar.clip);
  EXPECT_TRUE(std::isinf(polar_radius(Quatd{-1, 0, 0, 0})));
}

TEST(S3View, ColoursByHemisphere) {
  S3View v;
  const Rgba mine{{0.1f, 0.2f, 0.3f, 1}};
  EXPECT_EQ(point_color(Quatd{0.5, 0.5, 0.5, 0.5}, v, mine), hemisphere_color(0.5));
  EXPECT_EQ(point_color(Quatd{-0.5, 0.5, 0.5, 0.5}, v, mine), hemisphere_color(-0.5));
  EXPECT_EQ(point_color(Quatd{0.5, 0.5, 0.5, 0.5}, v, mine, HemisphereStyle::kTint), mine);
  EXPECT_NE(point_color(Quatd{-0.5, 0.5, 0.5, 0.5}, v, mine, HemisphereStyle::kTint), mine);  // lighter
  v.hemisphere_colors = false;
  EXPECT_EQ(point_color(Quatd{-0.5, 0.5, 0.5, 0.5}, v, mine), mine);
}

TEST(S3View, CurvesAreCutWhereThePolarImagePassesNearInfinity) {
  std::vector<Quatd> loop;  // once round about x: through the south pole at θ = 2π
  for (int i = 0; i <= 200; ++i) loop.push_back(from_axis_angle(Vec3<double>{{1, 0, 0}}, 4 * std::numbers::pi * i / 200));
  Panel parallel_panel, polar_panel;
  S3View parallel, polar;
  polar.polar = true;
  add_quat_curve(parallel_panel, loop, parallel, palette::kInk, 2, "loop");
  add_quat_curve(polar_panel, loop, polar, palette::kInk, 2, "loop");
  ASSERT_EQ(parallel_panel.lines.size(), 1u);  // in the ball: one piece
  EXPECT_EQ(parallel_panel.lines[0].points.size(), loop.size());
  EXPECT_EQ(polar_panel.lines.size(), 2u);  // cut at the south pole
  for (const Polyline& l : polar_panel.lines)
    for (const Vec3<float>& p : l.points) EXPECT_LT(norm(p), polar.clip);
  Panel points;
  add_quat_points(points, loop, polar, palette::kInk, 0.03f, "pts");
  ASSERT_EQ(points.spheres.size(), 1u);
  EXPECT_EQ(points.spheres[0].centers.size(), loop.size());
}

TEST(S3View, BallPanelAndThePolarViewWidening) {
  S3View polar;
  polar.polar = true;
  Panel ball = ball_panel("S^3", polar);
  EXPECT_EQ(ball.title, "S^3");
  ASSERT_EQ(ball.references.size(), 1u);
  const float before = norm(ball.camera.eye - ball.camera.target);
  fit_polar_view(ball, polar, 1.0);  // inside the default view: unchanged
  EXPECT_EQ(norm(ball.camera.eye - ball.camera.target), before);
  fit_polar_view(ball, polar, 3.0);
  EXPECT_NEAR(norm(ball.camera.eye - ball.camera.target) / before, 1.15f * 3.0f / 2.1f, 1e-5);
  // A point beyond the clip radius gets its arrow and its distance.
  const Quatd far = from_axis_angle(Vec3<double>{{0, 0, 1}}, 6.2);
  mark_beyond_clip(ball, far, polar);
  bool labelled = false;
  for (const Label& l : ball.labels) labelled = labelled || (l.tag == "beyond-clip" && l.text.find("|p| = ") == 0);
  EXPECT_TRUE(labelled);
  S3View parallel;
  Panel plain = ball_panel("ball", parallel);
  mark_beyond_clip(plain, far, parallel);  // parallel views have nothing beyond the ball
  for (const Label& l : plain.labels) EXPECT_NE(l.tag, "beyond-clip");
}

}  // namespace
}  // namespace qv
