// quatviz mesh through the real binary: every shape to OBJ and to PLY, the files read back
// (their counts against the joint grid's and against each other, every coordinate finite, the
// normals unit), and sizes a 32-bit mesh cannot hold refused by the option, writing nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_program.hpp"

namespace qv {
namespace {

namespace fs = std::filesystem;
using test::Outcome;
using test::quatviz;
using test::scratch;

struct MeshFile {
  std::size_t vertices = 0, triangles = 0;
  std::vector<std::vector<double>> vertex_rows;  // x y z (r g b) as written
  std::vector<std::vector<double>> normals;
};

std::vector<double> numbers_of(std::istringstream& in) {
  std::vector<double> v;
  std::string word;
  while (in >> word) v.push_back(std::strtod(word.c_str(), nullptr));
  return v;
}

// An OBJ's v, vn and f lines, or a binary little-endian PLY (as quatviz writes it: float x, y,
// z, nx, ny, nz, optionally four uchar colours, then faces of a uchar count and int indices),
// read by its header. Each face's indices must lie below the vertex count.
MeshFile read_mesh(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  MeshFile m;
  std::string line;
  if (path.extension() == ".obj") {
    while (std::getline(f, line)) {
      std::istringstream in(line);
      std::string tag;
      in >> tag;
      if (tag == "v") m.vertex_rows.push_back(numbers_of(in));
      if (tag == "vn") m.normals.push_back(numbers_of(in));
      if (tag == "f") ++m.triangles;
    }
    m.vertices = m.vertex_rows.size();
    return m;
  }
  std::size_t properties = 0, bytes = 0;
  bool binary = false;
  while (std::getline(f, line) && line != "end_header") {
    std::istringstream in(line);
    std::string a, b, c;
    in >> a >> b >> c;
    if (a == "format") binary = b == "binary_little_endian";
    if (a == "element" && b == "vertex") m.vertices = std::stoul(c);
    if (a == "element" && b == "face") m.triangles = std::stoul(c);
    if (a == "property" && b != "list") ++properties, bytes += b == "float" ? 4 : 1;
  }
  EXPECT_TRUE(binary) << path;
  EXPECT_GE(properties, 6u) << path;
  for (std::size_t i = 0; i < m.vertices; ++i) {
    float xyz[6];
    f.read(reinterpret_cast<char*>(xyz), sizeof xyz);
    f.ignore(std::streamsize(bytes - sizeof xyz));
    m.vertex_rows.push_back({xyz[0], xyz[1], xyz[2]});
    m.normals.push_back({xyz[3], xyz[4], xyz[5]});
  }
  for (std::size_t i = 0; i < m.triangles; ++i) {
    unsigned char count = 0;
    std::int32_t v[3] = {};
    f.read(reinterpret_cast<char*>(&count), 1);
    f.read(reinterpret_cast<char*>(v), sizeof v);
    EXPECT_EQ(count, 3) << path << " face " << i;
    for (std::int32_t k : v) EXPECT_TRUE(k >= 0 && std::size_t(k) < m.vertices) << path << " face " << i;
  }
  EXPECT_TRUE(bool(f)) << path << ": shorter than its header says";
  EXPECT_EQ(f.peek(), std::char_traits<char>::eof()) << path << ": longer than its header says";
  return m;
}

// "wrote FILE: N vertices, M triangles" on standard error.
std::pair<std::size_t, std::size_t> reported(const std::string& err) {
  const std::size_t at = err.find(": ", err.find("wrote "));
  std::size_t v = 0, t = 0;
  std::sscanf(err.c_str() + at + 2, "%zu vertices, %zu triangles", &v, &t);
  return {v, t};
}

TEST(MeshCommand, EveryShapeToObjAndPlyReadsBack) {
  struct Shape {
    std::vector<std::string> args;
    std::size_t vertices;  // 0: not known in advance
  };
  // The joint's grid is samples x samples vertices and 2 (samples - 1)^2 triangles.
  const std::vector<Shape> shapes{{{"--shape", "tube"}, 0},
                                  {{"--shape", "ribbon", "--frame", "rmf"}, 0},
                                  {{"--shape", "frames", "--curve", "torus-knot", "--frame", "frenet"}, 0},
                                  {{"--shape", "joint", "--samples", "17", "--order", "yx"}, 17 * 17}};
  for (const Shape& shape : shapes)
    for (const char* ext : {".obj", ".ply"}) {
      const fs::path out = scratch() / (std::string("mesh_") + shape.args[1] + ext);
      std::vector<std::string> args{"mesh", "--out", out.string()};
      args.insert(args.end(), shape.args.begin(), shape.args.end());
      const Outcome r = quatviz(args);
      ASSERT_EQ(r.status, 0) << shape.args[1] << ext << ": " << r.err;
      const MeshFile m = read_mesh(out);
      const auto [v, t] = reported(r.err);
      EXPECT_EQ(m.vertices, v) << shape.args[1] << ext;
      EXPECT_EQ(m.triangles, t) << shape.args[1] << ext;
      EXPECT_GT(m.triangles, 0u) << shape.args[1] << ext;
      if (shape.vertices) {
        EXPECT_EQ(m.vertices, shape.vertices) << ext;
        EXPECT_EQ(m.triangles, 2u * 16 * 16) << ext;
      }
      for (const auto& row : m.vertex_rows) {
        ASSERT_GE(row.size(), 3u);
        for (double c : row) ASSERT_TRUE(std::isfinite(c)) << shape.args[1] << ext;
      }
      ASSERT_EQ(m.normals.size(), m.vertices) << shape.args[1] << ext;
      for (const auto& n : m.normals) EXPECT_NEAR(std::hypot(n[0], n[1], n[2]), 1.0, 1e-5) << shape.args[1] << ext;
      // The joint surface is drawn in the unit ball by its vector part.
      if (shape.vertices) {
        for (const auto& row : m.vertex_rows) EXPECT_LE(std::hypot(row[0], row[1], row[2]), 1.0 + 1e-6);
      }
    }
}

TEST(MeshCommand, SizesA32BitMeshCannotHoldAreRefusedByTheirOption) {
  const fs::path out = scratch() / "never_mesh.obj";
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  const std::vector<Case> cases{
      {{"--thickness", "1e308"}, "--thickness: 1e+308 is outside [1e-30, 1e30]"},
      {{"--thickness", "1e-300"}, "--thickness: 1e-300 is outside [1e-30, 1e30]"},
      {{"--thickness", "0"}, "--thickness: 0 is outside"},
      {{"--curve", "circle", "--radius", "1e100"}, "reaches 1e+100 from the origin, beyond the 1e30"},
      {{"--curve", "helix", "--pitch", "1e50", "--turns", "1000"}, "beyond the 1e30"},
      {{"--shape", "joint", "--range", "0"}, "--range: 0 is not positive"},
      {{"--shape", "joint", "--order", "zx"}, "--order: 'zx' is not xy or yx"},
      {{"--shape", "cone"}, "--shape: 'cone' is not tube, ribbon, frames or joint"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"mesh", "--out", out.string()};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Outcome r = quatviz(args);
    EXPECT_EQ(r.status, 1) << c.message << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.message;
  }
  // A joint over a range whose span overflows is still a finite mesh in the ball.
  const fs::path wide = scratch() / "wide_joint.obj";
  const Outcome r = quatviz({"mesh", "--out", wide.string(), "--shape", "joint", "--range", "1e308", "--samples", "5"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& row : read_mesh(wide).vertex_rows)
    for (double c : row) EXPECT_TRUE(std::isfinite(c));
}

}  // namespace
}  // namespace qv
