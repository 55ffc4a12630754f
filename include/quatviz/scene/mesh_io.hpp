#pragma once
/// @file
/// Mesh files that Blender and MeshLab open: Wavefront OBJ (positions, normals, and per-vertex
/// colours as the common "v x y z r g b" extension) and PLY (ASCII or binary little-endian, with
/// normals and 8-bit RGBA colours). Writers validate the mesh first, write to a temporary file
/// beside the target and rename it on success, so a failed write never leaves a partial file.

#include <filesystem>
#include <vector>

#include "quatviz/scene/mesh.hpp"

namespace qv {

/// Writes an OBJ file. Errors (qv::Error): an invalid mesh (see validate), or a file that cannot
/// be written (naming the path and the system's reason).
void write_obj(const Mesh& mesh, const std::filesystem::path& path);

/// PLY's two encodings.
enum class PlyEncoding { kAscii, kBinaryLittleEndian };

/// Writes a PLY file: x y z nx ny nz (float) and red green blue alpha (uchar, when the mesh has
/// colours), faces as uchar-counted int lists. Errors as write_obj.
void write_ply(const Mesh& mesh, const std::filesystem::path& path, PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian);

/// Polylines (curves as chains of edges): OBJ "v" and "l" records, or an ASCII PLY with vertex
/// and edge elements; Blender imports both as edges (a curve object after "Convert to Curve").
/// By the path's extension, as write_mesh. Errors (qv::Error): no polyline, one of fewer than 2
/// points, a point that is not finite, another extension, a file that cannot be written.
void write_polylines(const std::vector<std::vector<Vec3<float>>>& lines, const std::filesystem::path& path);

/// Writes OBJ or PLY by the path's extension (".obj", ".ply"); any other is an error naming it.
void write_mesh(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace qv
