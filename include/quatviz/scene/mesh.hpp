#pragma once
/// @file
/// Triangle meshes for people to look at: positions, normals, optional per-vertex colours, and
/// counter-clockwise triangles (front faces wind counter-clockwise seen from outside, normals
/// point outward). Everything the scene layer builds (tubes, ribbons, arrows, surfaces) is one.

#include <array>
#include <cstdint>
#include <vector>

#include "quatviz/core/vec.hpp"

namespace qv {

/// A colour: display (sRGB-encoded) RGBA in [0, 1], as a PNG stores it.
using Rgba = Vec<float, 4>;

/// A triangle mesh.
struct Mesh {
  std::vector<Vec3<float>> positions;
  std::vector<Vec3<float>> normals;        ///< one per position, unit
  std::vector<Rgba> colors;                ///< empty, or one per position
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::size_t vertex_count() const noexcept { return positions.size(); }
  /// Appends another mesh (its indices shifted); colours are kept only if both have them
  /// (an empty mesh takes the other's).
  void append(const Mesh& other);
  /// Adds a vertex and returns its index.
  std::uint32_t add_vertex(const Vec3<float>& position, const Vec3<float>& normal, const Rgba& color);
};

/// Throws qv::Error naming the first problem: a position or normal that is not finite, a normal
/// that is not unit (±1e-3), a colour count that is neither 0 nor the vertex count, a triangle
/// index out of range. Writers call it, so no file is written from a broken mesh.
void validate(const Mesh& mesh);

/// The vertex normals as area-weighted averages of the adjacent triangles' normals (vertices of
/// no triangle, or only degenerate ones, get +z).
void compute_normals(Mesh& mesh);

}  // namespace qv
