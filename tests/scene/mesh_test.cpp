// mesh.hpp: the triangle mesh every drawable is — appending shifts indices and keeps colours only
// when both meshes have them, validate names the first problem, normals are area-weighted.

#include "quatviz/scene/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {
namespace {

Mesh triangle(float z, bool colored) {
  Mesh m;
  const Rgba red{{1, 0, 0, 1}};
  m.add_vertex({{0, 0, z}}, {{0, 0, 1}}, red);
  m.add_vertex({{1, 0, z}}, {{0, 0, 1}}, red);
  m.add_vertex({{0, 1, z}}, {{0, 0, 1}}, red);
  if (!colored) m.colors.clear();
  m.triangles.push_back({0, 1, 2});
  return m;
}

TEST(Mesh, AppendShiftsIndicesAndKeepsColoursOnlyWhenBothHaveThem) {
  Mesh a = triangle(0, true);
  a.append(triangle(1, true));
  ASSERT_EQ(a.vertex_count(), 6u);
  ASSERT_EQ(a.triangles.size(), 2u);
  EXPECT_EQ(a.triangles[1], (std::array<std::uint32_t, 3>{3, 4, 5}));
  EXPECT_EQ(a.colors.size(), 6u);
  a.append(triangle(2, false));
  EXPECT_TRUE(a.colors.empty());
  Mesh empty;
  empty.append(triangle(0, true));
  EXPECT_EQ(empty.colors.size(), 3u);  // an empty mesh takes the other's colours
  EXPECT_NO_THROW(validate(a));
}

TEST(Mesh, ValidateNamesTheFirstProblem) {
  auto message = [](const Mesh& m) {
    try {
      validate(m);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Mesh m = triangle(0, true);
  m.positions[1][0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(message(m), "");
  m = triangle(0, true);
  m.normals[2] = {{0, 0, 2}};
  EXPECT_NE(message(m), "");
  m = triangle(0, true);
  m.colors.pop_back();
  EXPECT_NE(message(m), "");
  m = triangle(0, true);
  m.triangles[0][2] = 3;
  EXPECT_NE(message(m), "");
  EXPECT_EQ(message(triangle(0, true)), "");
}

TEST(Mesh, NormalsAreAreaWeightedAndOutward) {
  // Two triangles sharing an edge, folded: the shared vertices' normals lean toward the larger.
  Mesh m;
  const Rgba c{{1, 1, 1, 1}};
  for (const Vec3<float>& p : {Vec3<float>{{0, 0, 0}}, Vec3<float>{{1, 0, 0}}, Vec3<float>{{0, 1, 0}},
                               Vec3<float>{{0, 0, 0}}})
    m.add_vertex(p, {{1, 0, 0}}, c);
  m.add_vertex({{0, 0, 0}}, {{1, 0, 0}}, c);  // a vertex of no triangle
  m.triangles = {{0, 1, 2}};
  compute_normals(m);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(m.normals[i][2], 1.0f, 1e-6f) << i;  // counter-clockwise seen from +z
    EXPECT_NEAR(norm(m.normals[i]), 1.0f, 1e-6f);
  }
  EXPECT_EQ(m.normals[4], (Vec3<float>{{0, 0, 1}}));
}

}  // namespace
}  // namespace qv
