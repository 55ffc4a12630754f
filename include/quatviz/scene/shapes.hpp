#pragma once
/// @file
/// Builders of common drawables: sphere and disk meshes, circles and great circles, grids, axes
/// with labels, frame arrows for one rotation, gimbal rings, and the demo object (an aircraft
/// with a clear nose, top and wings, so its orientation reads at a glance).

#include <span>

#include "quatviz/core/quat.hpp"
#include "quatviz/scene/scene.hpp"

namespace qv {

/// A UV sphere of `radius` about `center` (slices ≥ 3 around z, stacks ≥ 2 pole to pole).
Mesh sphere_mesh(Vec3<float> center, float radius, int slices = 32, int stacks = 16, Rgba color = palette::kReference);

/// A flat disk of `radius` about `center` with normal `normal`, two triangles' worth per segment.
Mesh disk_mesh(Vec3<float> center, Vec3<float> normal, float radius, Rgba color, int segments = 64);

/// A torus ring about `center`: the circle of `radius` in the plane ⟂ `axis`, tube radius `tube`.
Mesh ring_mesh(Vec3<float> center, Vec3<float> axis, float radius, float tube, Rgba color, int segments = 64,
               int sides = 12);

/// The circle of `radius` about `center` in the plane ⟂ `normal`, as a closed polyline.
Polyline circle_line(Vec3<float> center, Vec3<float> normal, float radius, Rgba color, float width = 1.5f,
                     int segments = 128);

/// A square grid in the plane z = `z` spanning ±extent with `divisions` cells a side.
std::vector<Polyline> grid_lines(float extent, int divisions, float z = 0.0f, Rgba color = palette::kGuide);

/// The three coordinate axes from −length to +length (x red, y green, z blue) with labels at
/// their positive ends (`names`, e.g. {"q1", "q2", "q3"}); appended to the panel.
void add_axes(Panel& panel, float length, std::array<const char*, 3> names = {"x", "y", "z"}, float width = 1.5f);

/// The frame of the rotation q at `origin`: three arrows of `length` along q's images of x, y, z.
std::vector<MeshItem> frame_arrows(const Quat<double>& q, Vec3<float> origin, float length, float radius = 0.025f);

/// The demo object: an aircraft about the origin, nose along +x, top (tail fin) along +z, left
/// wing along +y, of overall length `size`; nose red, fin yellow, body grey, wings blue (left)
/// and green (right), so every axis of its frame is visible.
Mesh aircraft_mesh(float size = 1.0f);

/// The mesh rotated by q and moved by `offset` (normals rotated too).
Mesh transformed(const Mesh& mesh, const Quat<double>& q, Vec3<float> offset = {});

/// A polyline through points with colours from per-point values mapped through `map` over
/// [lo, hi].
Polyline colored_line(std::span<const Vec3<float>> points, std::span<const double> values, double lo, double hi,
                      Colormap map, float width = 3.0f);

}  // namespace qv
