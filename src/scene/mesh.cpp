#include "quatviz/scene/mesh.hpp"

#include <cmath>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {

void Mesh::append(const Mesh& other) {
  const auto offset = std::uint32_t(positions.size());
  const bool keep_colors = (colors.size() == positions.size()) && (other.colors.size() == other.positions.size());
  const bool was_empty = positions.empty();
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  if (was_empty) colors = other.colors;
  else if (keep_colors) colors.insert(colors.end(), other.colors.begin(), other.colors.end());
  else colors.clear();
  for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

std::uint32_t Mesh::add_vertex(const Vec3<float>& position, const Vec3<float>& normal, const Rgba& color) {
  positions.push_back(position);
  normals.push_back(normal);
  colors.push_back(color);
  return std::uint32_t(positions.size() - 1);
}

void validate(const Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  if (mesh.normals.size() != n)
    throw Error("mesh: " + std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) + " vertices");
  if (!mesh.colors.empty() && mesh.colors.size() != n)
    throw Error("mesh: " + std::to_string(mesh.colors.size()) + " colours for " + std::to_string(n) + " vertices");
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (!std::isfinite(mesh.positions[i][k])) throw Error("mesh: vertex " + std::to_string(i) + " has a non-finite position");
      if (!std::isfinite(mesh.normals[i][k])) throw Error("mesh: vertex " + std::to_string(i) + " has a non-finite normal");
    }
    if (std::abs(norm(mesh.normals[i]) - 1.0f) > 1e-3f)
      throw Error("mesh: vertex " + std::to_string(i) + " has a normal of length " +
                  detail::format_number(double(norm(mesh.normals[i]))));
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t v : mesh.triangles[t])
      if (v >= n)
        throw Error("mesh: triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) + " of " + std::to_string(n));
}

void compute_normals(Mesh& mesh) {
  std::vector<Vec3<float>> sum(mesh.positions.size());
  for (const auto& t : mesh.triangles) {
    const Vec3<float>& a = mesh.positions[t[0]];
    const Vec3<float> face = cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a);  // |face| = 2 · area
    for (std::uint32_t v : t) sum[v] = sum[v] + face;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const float len = norm(sum[i]);
    mesh.normals[i] = len > 0 ? sum[i] / len : Vec3<float>{{0, 0, 1}};
  }
}

}  // namespace qv
