#pragma once
/// @file
/// Geometry that shows frames: tubes and ribbons swept along a curve by any frame family (a
/// stripe on the tube and the ribbon's flat side make the twist visible), frame glyphs (three
/// coloured arrows: T or x red, N/U or y green, B/V or z blue), arrows, and quaternion surfaces
/// such as the joint surface, projected to R^3 as meshes. Built from quatviz::core's frames.

#include <cstddef>
#include <span>

#include "quatviz/core/frames.hpp"
#include "quatviz/core/quat_surface.hpp"
#include "quatviz/scene/mesh.hpp"

namespace qv {

/// The look of a swept tube.
struct TubeStyle {
  float radius = 0.05f;
  int sides = 16;                            ///< ≥ 3
  Rgba color{{0.75f, 0.75f, 0.8f, 1.0f}};
  Rgba stripe_color{{0.9f, 0.3f, 0.1f, 1.0f}};  ///< the faces around the frame's U direction
  int stripe_sides = 2;                      ///< how many of the sides are striped (0: none)
};

/// A tube around the family's positions whose cross-section circles lie in each frame's (U, V)
/// (N, B for Frenet) plane, ring vertex k at angle 2πk/sides from U. A closed curve's tube ends
/// with a ring at the start point in the frame carried once around (`end_frame`), so uncorrected
/// holonomy shows as the stripe failing to meet itself. Errors: fewer than 2 frames, sides < 3,
/// radius ≤ 0.
Mesh sweep_tube(const FrameFamily<double>& family, const TubeStyle& style = {});

/// A flat ribbon spanning ±half_width along each frame's U (N) direction, two-sided (front along
/// +V, back along −V, each with its colour). Closed curves end as sweep_tube does.
Mesh sweep_ribbon(const FrameFamily<double>& family, float half_width = 0.1f,
                  Rgba front = Rgba{{0.2f, 0.5f, 0.9f, 1.0f}}, Rgba back = Rgba{{0.9f, 0.8f, 0.2f, 1.0f}});

/// An arrow from `origin` along `direction` (its length is the arrow's): a cylinder shaft and a
/// cone head a fifth of the length. Errors: a zero direction, radius ≤ 0.
Mesh arrow_mesh(const Vec3<float>& origin, const Vec3<float>& direction, float radius, Rgba color, int sides = 12);

/// Three arrows of `length` along the columns of each chosen frame (red, green, blue), at the
/// frame's position, each with `sides` faces around. Errors: an index out of range (naming it).
Mesh frame_glyphs(const FrameFamily<double>& family, std::span<const std::size_t> indices, float length = 0.2f,
                  float radius = 0.01f, int sides = 12);

/// How a quaternion surface is carried into R^3 (core/projection.hpp).
enum class SurfaceProjection {
  kParallel,       ///< the vector part q⃗ (the notes' usual picture; inside the unit ball)
  kStereographic,  ///< q⃗ / (1 + q0), from the south pole (points near it are clipped to radius 100)
};

/// A quaternion grid as a triangle mesh in R^3, normals from the faces, coloured by the
/// hemisphere of each point (q0 ≥ 0: north, else south).
Mesh quaternion_surface_mesh(const QuatGrid<double>& grid, SurfaceProjection projection = SurfaceProjection::kParallel,
                             Rgba north = Rgba{{0.95f, 0.55f, 0.2f, 1.0f}}, Rgba south = Rgba{{0.25f, 0.45f, 0.95f, 1.0f}});

}  // namespace qv
