#include "quatviz/scene/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace qv {
namespace {

TEST(Camera, ViewMatrixPutsTheEyeAtTheOriginLookingDownMinusZ) {
  Camera c;
  c.eye = {{1, -3, 2}};
  c.target = {{0.5f, 0.5f, 0}};
  const Mat4f v = c.view_matrix();
  const Vec4<float> eye = v.transform(c.eye), target = v.transform(c.target);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(eye[k], 0, 1e-5);
  EXPECT_NEAR(target[0], 0, 1e-5);
  EXPECT_NEAR(target[1], 0, 1e-5);
  EXPECT_NEAR(target[2], -norm(c.target - c.eye), 1e-5);
}

TEST(Camera, UpParallelToTheViewStillGivesAFiniteMatrix) {
  Camera c;
  c.eye = {{0, 0, 5}};
  c.target = {{0, 0, 0}};
  c.up = {{0, 0, 1}};
  for (float x : c.view_matrix().m) EXPECT_TRUE(std::isfinite(x));
  EXPECT_TRUE(project_to_screen(c, {{0.3f, 0.2f, 0}}, 100, 100).visible);
}

TEST(Camera, TargetProjectsToTheViewportCentreAndRightGoesRight) {
  for (Lens lens : {Lens::kPerspective, Lens::kOrthographic}) {
    OrbitCamera o;
    o.lens = lens;
    o.azimuth = 0;  // looking along +y: world +x is screen right, +z is up
    o.elevation = 0;
    const Camera c = o.to_camera();
    const ScreenPoint centre = project_to_screen(c, c.target, 640, 480);
    EXPECT_NEAR(centre.pixel[0], 320, 1e-3);
    EXPECT_NEAR(centre.pixel[1], 240, 1e-3);
    EXPECT_GT(project_to_screen(c, {{0.5f, 0, 0}}, 640, 480).pixel[0], 320);
    EXPECT_LT(project_to_screen(c, {{0, 0, 0.5f}}, 640, 480).pixel[1], 240);  // y down
  }
}

TEST(Camera, SwitchingLensKeepsTheSizeAtTheTarget) {
  OrbitCamera o;
  o.azimuth = 0;
  o.elevation = 0;
  const float half = o.distance * std::tan(o.fov_y / 2);
  for (Lens lens : {Lens::kPerspective, Lens::kOrthographic}) {
    o.lens = lens;
    // A point half the view's height above the target lands on the top edge in either lens.
    EXPECT_NEAR(project_to_screen(o.to_camera(), {{0, 0, half}}, 400, 400).pixel[1], 0, 0.5) << int(lens);
  }
}

TEST(Camera, ATallViewportShowsAsMuchAcrossAsASquareOne) {
  Camera c = plane_camera({}, 1.0f);
  // 200 wide, 400 tall: x = ±1 reaches the sides.
  EXPECT_NEAR(project_to_screen(c, {{1, 0, 0}}, 200, 400).pixel[0], 200, 0.5);
  EXPECT_NEAR(project_to_screen(c, {{-1, 0, 0}}, 200, 400).pixel[0], 0, 0.5);
  // 400 wide, 200 tall: y = ±1 reaches the top and bottom.
  EXPECT_NEAR(project_to_screen(c, {{0, 1, 0}}, 400, 200).pixel[1], 0, 0.5);
}

TEST(Camera, PointsBehindThePerspectiveEyeAreNotVisible) {
  OrbitCamera o;
  const Camera c = o.to_camera();
  const Vec3<float> behind = c.eye + (c.eye - c.target);
  EXPECT_FALSE(project_to_screen(c, behind, 100, 100).visible);
}

TEST(Camera, AlongAxisLooksAlongThatAxis) {
  for (int axis = 0; axis < 3; ++axis) {
    const Camera c = camera_along_axis(axis);
    Vec3<float> e{};
    e[axis] = 1;
    // The axis points at the viewer: its image is the centre, nearer than the origin.
    const ScreenPoint p = project_to_screen(c, e * 0.5f, 100, 100), o = project_to_screen(c, {}, 100, 100);
    EXPECT_NEAR(p.pixel[0], 50, 1e-3);
    EXPECT_NEAR(p.pixel[1], 50, 1e-3);
    EXPECT_LT(p.depth, o.depth);
  }
}

}  // namespace
}  // namespace qv
