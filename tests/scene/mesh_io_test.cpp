// mesh_io.hpp: OBJ and PLY files that read back to the same mesh, and no partial files on error.

#include "quatviz/scene/mesh_io.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <unistd.h>
#include <fstream>
#include <sstream>
#include <string>

#include "quatviz/scene/sweep.hpp"

namespace qv {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("quatviz_mesh_io_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

Mesh sample_mesh() { return arrow_mesh(Vec3<float>{{0, 0, 0}}, Vec3<float>{{0, 1, 0}}, 0.1f, Rgba{{0.2f, 0.4f, 0.6f, 1}}, 6); }

// Reads the OBJ back with a parser written here: counts, positions, normals, colours, faces.
TEST(MeshIo, ObjReadsBack) {
  const Mesh m = sample_mesh();
  const auto path = scratch("arrow.obj");
  write_obj(m, path);
  std::ifstream in(path);
  std::string line;
  std::size_t v = 0, vn = 0, f = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      float x, y, z, r, g, b;
      s >> x >> y >> z >> r >> g >> b;
      EXPECT_NEAR(x, m.positions[v][0], 1e-6f);
      EXPECT_NEAR(z, m.positions[v][2], 1e-6f);
      EXPECT_NEAR(g, 0.4f, 1e-6f);
      ++v;
    } else if (tag == "vn") {
      float x, y, z;
      s >> x >> y >> z;
      EXPECT_NEAR(y, m.normals[vn][1], 1e-6f);
      ++vn;
    } else if (tag == "f") {
      std::string a;
      s >> a;
      EXPECT_EQ(std::stoul(a.substr(0, a.find('/'))), m.triangles[f][0] + 1);
      ++f;
    }
  }
  EXPECT_EQ(v, m.vertex_count());
  EXPECT_EQ(vn, m.vertex_count());
  EXPECT_EQ(f, m.triangles.size());
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".partial"));
}

TEST(MeshIo, PlyAsciiAndBinaryAgree) {
  const Mesh m = sample_mesh();
  const auto ascii = scratch("arrow_ascii.ply"), binary = scratch("arrow.ply");
  write_ply(m, ascii, PlyEncoding::kAscii);
  write_mesh(m, binary);
  std::ifstream a(ascii);
  std::string line;
  std::getline(a, line);
  EXPECT_EQ(line, "ply");
  std::getline(a, line);
  EXPECT_EQ(line, "format ascii 1.0");
  while (std::getline(a, line) && line != "end_header") {
  }
  float x, y, z, nx, ny, nz;
  unsigned r, g, b, al;
  a >> x >> y >> z >> nx >> ny >> nz >> r >> g >> b >> al;
  EXPECT_NEAR(x, m.positions[0][0], 1e-6f);
  EXPECT_EQ(g, 102u);  // 0.4 · 255 rounded
  // The binary body: vertices of 6 floats + 4 bytes, faces of 1 + 3·4 bytes.
  std::ifstream bin(binary, std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(bin)), std::istreambuf_iterator<char>());
  const auto body = all.size() - (all.find("end_header\n") + 11);
  EXPECT_EQ(body, m.vertex_count() * (6 * 4 + 4) + m.triangles.size() * 13);
  float first;
  std::memcpy(&first, all.data() + all.find("end_header\n") + 11, 4);
  EXPECT_EQ(first, m.positions[0][0]);
}

TEST(MeshIo, ErrorsLeaveNoFile) {
  Mesh broken = sample_mesh();
  broken.positions[3][1] = std::numeric_limits<float>::quiet_NaN();
  const auto path = scratch("broken.obj");
  EXPECT_THROW(write_obj(broken, path), Error);
  EXPECT_FALSE(std::filesystem::exists(path));
  try {
    write_mesh(sample_mesh(), scratch("arrow.stl"));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown mesh format '.stl'"), std::string::npos);
  }
  EXPECT_THROW(write_obj(sample_mesh(), "/nonexistent-dir/x.obj"), Error);
  std::filesystem::remove_all(path.parent_path());
}

}  // namespace
}  // namespace qv
