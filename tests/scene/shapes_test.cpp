#include "quatviz/scene/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quatviz/core/error.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

TEST(Shapes, SphereVerticesLieOnTheSphereWithOutwardNormals) {
  const Vec3<float> c{{0.5f, -1, 2}};
  const Mesh m = sphere_mesh(c, 0.7f, 24, 12);
  EXPECT_NO_THROW(validate(m));
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(norm(m.positions[i] - c), 0.7f, 1e-5);
    EXPECT_GT(dot(m.normals[i], m.positions[i] - c), 0.69f);
  }
  // Counter-clockwise seen from outside: each face normal points away from the centre.
  for (const auto& t : m.triangles) {
    const auto& a = m.positions[t[0]];
    const Vec3<float> n = cross(m.positions[t[1]] - a, m.positions[t[2]] - a);
    EXPECT_GT(dot(n, a - c), 0);
  }
  EXPECT_THROW(sphere_mesh(c, 0, 8, 4), Error);
}

TEST(Shapes, DiskAndCircleLieInTheirPlane) {
  const Vec3<float> n = normalized(Vec3<float>{{1, 2, 3}});
  const Mesh d = disk_mesh({}, n, 2.0f, palette::kInk, 32);
  for (const auto& p : d.positions) {
    EXPECT_NEAR(dot(p, n), 0, 1e-5);
    EXPECT_LE(norm(p), 2.0f + 1e-5f);
  }
  const Polyline c = circle_line({{1, 0, 0}}, n, 0.5f, palette::kInk);
  EXPECT_TRUE(c.closed);
  for (const auto& p : c.points) {
    EXPECT_NEAR(norm(p - Vec3<float>{{1, 0, 0}}), 0.5f, 1e-5);
    EXPECT_NEAR(dot(p - Vec3<float>{{1, 0, 0}}, n), 0, 1e-5);
  }
  EXPECT_THROW(circle_line({}, {}, 1.0f, palette::kInk), Error);
}

TEST(Shapes, RingPointsAreATubeRadiusFromTheCircle) {
  const Mesh r = ring_mesh({}, {{0, 0, 1}}, 1.0f, 0.1f, palette::kInk, 32, 8);
  EXPECT_NO_THROW(validate(r));
  for (const auto& p : r.positions) {
    const float radial = std::hypot(p[0], p[1]);
    EXPECT_NEAR(std::hypot(radial - 1.0f, p[2]), 0.1f, 1e-5);
  }
}

TEST(Shapes, TheAircraftsNoseIsPlusXAndItsFinIsPlusZ) {
  const Mesh a = aircraft_mesh(2.0f);
  EXPECT_NO_THROW(validate(a));
  float max_x = -1e9f, max_z = -1e9f;
  Vec3<float> nose{}, fin{};
  for (const auto& p : a.positions) {
    if (p[0] > max_x) max_x = p[0], nose = p;
    if (p[2] > max_z) max_z = p[2], fin = p;
  }
  EXPECT_NEAR(max_x, 1.0f, 1e-6);
  EXPECT_NEAR(nose[1], 0, 1e-6);
  EXPECT_LT(fin[0], 0);  // the fin is at the tail
  // Turned a quarter about z, the nose points along +y.
  const Mesh t = transformed(a, from_axis_angle(Vec3<double>{{0, 0, 1}}, std::numbers::pi / 2), {{0, 0, 5}});
  float max_y = -1e9f;
  for (const auto& p : t.positions) max_y = std::max(max_y, p[1]);
  EXPECT_NEAR(max_y, 1.0f, 1e-5);
  for (const auto& p : t.positions) EXPECT_GT(p[2], 4.0f);
}

TEST(Shapes, FrameArrowsPointAlongTheRotatedAxes) {
  const Quat<double> q = from_axis_angle(normalized(Vec3<double>{{1, 1, 0}}), 1.0);
  const auto arrows = frame_arrows(q, {}, 1.0f);
  ASSERT_EQ(arrows.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    Vec3<double> e{};
    e[k] = 1;
    const Vec3<double> d = rotate(q, e);
    // The arrow's farthest vertex from the origin is its tip, at the rotated axis.
    Vec3<float> tip{};
    for (const auto& p : arrows[std::size_t(k)].mesh.positions)
      if (norm(p) > norm(tip)) tip = p;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(tip[i], d[i], 1e-5) << k;
  }
}

TEST(Shapes, ColoredLineChecksItsValues) {
  const std::vector<Vec3<float>> pts{{{0, 0, 0}}, {{1, 0, 0}}};
  const std::vector<double> values{0, 1};
  const Polyline l = colored_line(pts, values, 0, 1, Colormap::kViridis);
  EXPECT_EQ(l.colors.front(), colormap(Colormap::kViridis, 0));
  EXPECT_EQ(l.colors.back(), colormap(Colormap::kViridis, 1));
  EXPECT_THROW(colored_line(pts, std::vector<double>{1}, 0, 1, Colormap::kViridis), Error);
}

}  // namespace
}  // namespace qv
