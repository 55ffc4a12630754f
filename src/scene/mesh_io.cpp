#include "quatviz/scene/mesh_io.hpp"
#include "quatviz/scene/output_file.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "quatviz/core/error.hpp"

namespace qv {

namespace {

unsigned char to_byte(float c) { return static_cast<unsigned char>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }

template <class V>
void put_le(std::FILE* f, V value) {
  static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big);
  unsigned char bytes[sizeof(V)];
  std::memcpy(bytes, &value, sizeof(V));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + sizeof(V));
  std::fwrite(bytes, 1, sizeof(V), f);
}

}  // namespace

void write_obj(const Mesh& mesh, const std::filesystem::path& path) {
  validate(mesh);
  OutputFile file(path.string());
  std::FILE* f = file.get();
  const bool colors = !mesh.colors.empty();
  std::fprintf(f, "# QuatViz mesh: %zu vertices, %zu triangles\n", mesh.positions.size(), mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    if (colors)
      std::fprintf(f, "v %.9g %.9g %.9g %.6g %.6g %.6g\n", p[0], p[1], p[2], mesh.colors[i][0], mesh.colors[i][1],
                   mesh.colors[i][2]);
    else
      std::fprintf(f, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
  }
  for (const auto& n : mesh.normals) std::fprintf(f, "vn %.7g %.7g %.7g\n", n[0], n[1], n[2]);
  for (const auto& t : mesh.triangles)
    std::fprintf(f, "f %u//%u %u//%u %u//%u\n", t[0] + 1, t[0] + 1, t[1] + 1, t[1] + 1, t[2] + 1, t[2] + 1);
  file.commit();
}

void write_polylines(const std::vector<std::vector<Vec3<float>>>& lines, const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext != ".obj" && ext != ".ply") throw Error(path.string() + ": polylines are written as .obj or .ply");
  if (lines.empty()) throw Error("write_polylines: no polyline to write");
  std::size_t points = 0, edges = 0;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    if (lines[l].size() < 2)
      throw Error("write_polylines: polyline " + std::to_string(l + 1) + " has " + std::to_string(lines[l].size()) +
                  " point" + (lines[l].size() == 1 ? "" : "s") + ", fewer than 2");
    for (const auto& p : lines[l])
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        throw Error("write_polylines: polyline " + std::to_string(l + 1) + " has a point that is not finite");
    points += lines[l].size();
    edges += lines[l].size() - 1;
  }
  OutputFile file(path.string());
  std::FILE* f = file.get();
  if (ext == ".obj") {
    std::fprintf(f, "# QuatViz polylines: %zu, %zu points\n", lines.size(), points);
    for (const auto& line : lines)
      for (const auto& p : line) std::fprintf(f, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
    std::size_t first = 1;
    for (const auto& line : lines) {
      std::fprintf(f, "l");
      for (std::size_t i = 0; i < line.size(); ++i) std::fprintf(f, " %zu", first + i);
      std::fprintf(f, "\n");
      first += line.size();
    }
  } else {
    std::fprintf(f, "ply\nformat ascii 1.0\ncomment QuatViz polylines\nelement vertex %zu\n", points);
    std::fprintf(f, "property float x\nproperty float y\nproperty float z\nelement edge %zu\n", edges);
    std::fprintf(f, "property int vertex1\nproperty int vertex2\nend_header\n");
    for (const auto& line : lines)
      for (const auto& p : line) std::fprintf(f, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
    std::size_t first = 0;
    for (const auto& line : lines) {
      for (std::size_t i = 0; i + 1 < line.size(); ++i) std::fprintf(f, "%zu %zu\n", first + i, first + i + 1);
      first += line.size();
    }
  }
  file.commit();
}

void write_ply(const Mesh& mesh, const std::filesystem::path& path, PlyEncoding encoding) {
  validate(mesh);
  const bool binary = encoding == PlyEncoding::kBinaryLittleEndian;
  OutputFile file(path.string());
  std::FILE* f = file.get();
  const bool colors = !mesh.colors.empty();
  std::fprintf(f, "ply\nformat %s 1.0\ncomment QuatViz mesh\nelement vertex %zu\n", binary ? "binary_little_endian" : "ascii",
               mesh.positions.size());
  std::fprintf(f, "property float x\nproperty float y\nproperty float z\n");
  std::fprintf(f, "property float nx\nproperty float ny\nproperty float nz\n");
  if (colors) std::fprintf(f, "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n");
  std::fprintf(f, "element face %zu\nproperty list uchar int vertex_indices\nend_header\n", mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    const auto& n = mesh.normals[i];
    if (binary) {
      for (float v : {p[0], p[1], p[2], n[0], n[1], n[2]}) put_le(f, v);
      if (colors)
        for (float c : mesh.colors[i].c) put_le(f, to_byte(c));
    } else {
      std::fprintf(f, "%.9g %.9g %.9g %.7g %.7g %.7g", p[0], p[1], p[2], n[0], n[1], n[2]);
      if (colors)
        std::fprintf(f, " %u %u %u %u", to_byte(mesh.colors[i][0]), to_byte(mesh.colors[i][1]), to_byte(mesh.colors[i][2]),
                     to_byte(mesh.colors[i][3]));
      std::fputc('\n', f);
    }
  }
  for (const auto& t : mesh.triangles) {
    if (binary) {
      put_le(f, static_cast<unsigned char>(3));
      for (std::uint32_t v : t) put_le(f, static_cast<std::int32_t>(v));
    } else {
      std::fprintf(f, "3 %u %u %u\n", t[0], t[1], t[2]);
    }
  }
  file.commit();
}

void write_mesh(const Mesh& mesh, const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".obj") return write_obj(mesh, path);
  if (ext == ".ply") return write_ply(mesh, path);
  throw Error("cannot write " + path.string() + ": unknown mesh format '" + ext + "' (use .obj or .ply)");
}

}  // namespace qv
