// sweep.hpp and mesh.hpp: tubes, ribbons, arrows and surfaces built from frames.

#include "quatviz/scene/sweep.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "quatviz/core/rotation.hpp"
#include "quatviz/core/space_curve.hpp"

namespace qv {
namespace {

FrameFamily<double> helix_frames(FrameKind kind = FrameKind::kParallelTransport, std::size_t n = 50) {
  return compute_frames(sample_curve(*make_helix<double>(1.0, 1.0, 1.0), n), kind);
}

// Every triangle's winding agrees with its vertices' normals (front faces face outward).
void expect_consistent_winding(const Mesh& m, const char* what) {
  std::size_t agree = 0;
  for (const auto& t : m.triangles) {
    const Vec3<float> face = cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    const Vec3<float> n = m.normals[t[0]] + m.normals[t[1]] + m.normals[t[2]];
    if (dot(face, n) > 0) ++agree;
  }
  EXPECT_EQ(agree, m.triangles.size()) << what;
}

TEST(Sweep, TubeRingsLieInTheFramePlanesAtTheRadius) {
  const auto f = helix_frames();
  TubeStyle style;
  style.radius = 0.1f;
  style.sides = 8;
  const Mesh m = sweep_tube(f, style);
  validate(m);
  ASSERT_EQ(m.vertex_count(), f.frames.size() * 8);
  EXPECT_EQ(m.triangles.size(), (f.frames.size() - 1) * 8 * 2);
  for (std::size_t i = 0; i < f.frames.size(); ++i) {
    const Mat3<double> frame = to_matrix(f.frames[i].q);
    for (std::size_t k = 0; k < 8; ++k) {
      const Vec3<float>& p = m.positions[i * 8 + k];
      const Vec3<double> d{{p[0] - f.frames[i].position[0], p[1] - f.frames[i].position[1], p[2] - f.frames[i].position[2]}};
      EXPECT_NEAR(norm(d), 0.1, 1e-6);
      EXPECT_NEAR(dot(d, frame.column(0)), 0.0, 1e-6);  // in the plane normal to T
    }
    // The stripe sits on the U side.
    EXPECT_EQ(m.colors[i * 8], style.stripe_color);
    EXPECT_EQ(m.colors[i * 8 + 4], style.color);
  }
  expect_consistent_winding(m, "tube");
  TubeStyle bad;
  bad.sides = 2;
  EXPECT_THROW(sweep_tube(f, bad), Error);
}

// A closed curve's tube ends with a ring in the carried frame, so the holonomy shows: the
// stripe's last ring is turned from its first by the holonomy angle.
TEST(Sweep, ClosedTubeShowsItsHolonomy) {
  const auto samples = sample_curve(*make_trefoil<double>(), 200);
  const auto open = compute_frames(samples, FrameKind::kParallelTransport);
  const Mesh m = sweep_tube(open, TubeStyle{0.05f, 12});
  ASSERT_EQ(m.vertex_count(), (samples.position.size() + 1) * 12);
  const Vec3<float> first = m.positions[0] - m.positions[6];  // a diameter along U at the start
  const std::size_t last = samples.position.size() * 12;
  const Vec3<float> end = m.positions[last] - m.positions[last + 6];
  const float angle = std::atan2(norm(cross(first, end)), dot(first, end));
  EXPECT_NEAR(angle, std::abs(open.holonomy), 1e-4);
}

TEST(Sweep, RibbonIsTwoSidedAndFlatInTheFramePlane) {
  const auto f = helix_frames(FrameKind::kFrenet);
  const Mesh m = sweep_ribbon(f, 0.2f);
  validate(m);
  EXPECT_EQ(m.vertex_count(), f.frames.size() * 4);
  expect_consistent_winding(m, "ribbon");
  for (std::size_t i = 0; i < f.frames.size(); ++i) {
    const Vec3<float> across = m.positions[2 * i + 1] - m.positions[2 * i];
    EXPECT_NEAR(norm(across), 0.4f, 1e-5f);
    EXPECT_NEAR(dot(across, m.normals[2 * i]), 0.0f, 1e-5f);
  }
}

TEST(Sweep, ArrowsAndGlyphs) {
  const Mesh a = arrow_mesh(Vec3<float>{{1, 2, 3}}, Vec3<float>{{0, 0, 2}}, 0.05f, Rgba{{1, 0, 0, 1}});
  validate(a);
  expect_consistent_winding(a, "arrow");
  float top = -1e9f;
  for (const auto& p : a.positions) top = std::max(top, p[2]);
  EXPECT_FLOAT_EQ(top, 5.0f);  // the tip is at origin + direction
  EXPECT_THROW(arrow_mesh(Vec3<float>{}, Vec3<float>{}, 0.1f, Rgba{}), Error);
  const auto f = helix_frames();
  const std::size_t picks[] = {0, 10, 49};
  const Mesh g = frame_glyphs(f, picks);
  EXPECT_EQ(g.vertex_count(), 9 * a.vertex_count());
  const std::size_t bad[] = {50};
  EXPECT_THROW(frame_glyphs(f, bad), Error);
}

// The joint surface in the ball: every vertex is the vector part of a grid quaternion, inside the
// unit ball, coloured by hemisphere.
TEST(Sweep, JointSurfaceMesh) {
  const auto grid = joint_surface(-2.5, 2.5, 11, -2.5, 2.5, 13, JointOrder::kXThenY);
  const Mesh m = quaternion_surface_mesh(grid);
  validate(m);
  ASSERT_EQ(m.vertex_count(), 11u * 13u);
  EXPECT_EQ(m.triangles.size(), 10u * 12u * 2u);
  for (std::size_t i = 0; i < grid.q.size(); ++i) {
    EXPECT_LE(norm(m.positions[i]), 1.0f + 1e-6f);
    EXPECT_NEAR(m.positions[i][2], float(grid.q[i].z), 1e-7f);
  }
  const Mesh s = quaternion_surface_mesh(grid, SurfaceProjection::kStereographic);
  validate(s);
}

TEST(Mesh, ValidateNamesTheProblem) {
  Mesh m;
  m.add_vertex(Vec3<float>{{0, 0, 0}}, Vec3<float>{{0, 0, 1}}, Rgba{{1, 1, 1, 1}});
  m.triangles.push_back({0, 0, 3});
  try {
    validate(m);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "mesh: triangle 0 uses vertex 3 of 1");
  }
  m.triangles.clear();
  m.normals[0] = Vec3<float>{{0, 0, 2}};
  EXPECT_THROW(validate(m), Error);
}

}  // namespace
}  // namespace qv
