#pragma once
/// @file
/// Colour maps and the project's named colours. Colours are display (sRGB-encoded) RGBA in
/// [0, 1], the values a PNG stores; the renderer shades and blends them as given.

#include <string_view>

#include "quatviz/scene/mesh.hpp"

namespace qv {

/// The colour maps a drawable can be coloured by.
enum class Colormap {
  kViridis,   ///< perceptually uniform, dark blue → green → yellow (van der Walt & Smith)
  kCoolwarm,  ///< diverging blue → grey → red (Moreland), for signed quantities such as q0
  kRainbow,   ///< hue wheel, for a periodic parameter
};

/// The map's colour at t ∈ [0, 1] (t outside is clamped; a NaN t gives the map's start), opaque.
Rgba colormap(Colormap map, double t) noexcept;

/// "viridis", "coolwarm", "rainbow".
std::string_view to_string(Colormap map) noexcept;
/// The inverse of to_string; throws qv::Error listing the names.
Colormap parse_colormap(std::string_view name);

/// The colour of a point of S^n by the sign of its first coordinate q0, the notes' hemisphere
/// colouring: north (q0 ≥ 0, +0.0 included) warm, south (q0 < 0, and −0.0) cool.
Rgba hemisphere_color(double q0) noexcept;

/// Colours shared by every demo, so a figure reads the same everywhere.
namespace palette {
inline constexpr Rgba kNorth{{0.93f, 0.45f, 0.13f, 1.0f}};       ///< q0 ≥ 0
inline constexpr Rgba kSouth{{0.16f, 0.42f, 0.86f, 1.0f}};       ///< q0 < 0
inline constexpr Rgba kAxisX{{0.86f, 0.16f, 0.14f, 1.0f}};       ///< x, T
inline constexpr Rgba kAxisY{{0.18f, 0.66f, 0.22f, 1.0f}};       ///< y, N or U
inline constexpr Rgba kAxisZ{{0.16f, 0.34f, 0.90f, 1.0f}};       ///< z, B or V
inline constexpr Rgba kInk{{0.12f, 0.12f, 0.14f, 1.0f}};         ///< text and guide lines
inline constexpr Rgba kGuide{{0.55f, 0.55f, 0.60f, 1.0f}};       ///< construction lines
inline constexpr Rgba kReference{{0.62f, 0.70f, 0.85f, 0.22f}};  ///< translucent spheres and balls
inline constexpr Rgba kBackground{{1.0f, 1.0f, 1.0f, 1.0f}};
inline constexpr Rgba kHighlight{{0.85f, 0.10f, 0.55f, 1.0f}};  ///< the current point
inline constexpr Rgba kSeries[] = {
    {{0.86f, 0.24f, 0.16f, 1.0f}}, {{0.13f, 0.47f, 0.71f, 1.0f}}, {{0.17f, 0.63f, 0.17f, 1.0f}},
    {{0.58f, 0.40f, 0.74f, 1.0f}}, {{0.90f, 0.60f, 0.05f, 1.0f}}, {{0.09f, 0.75f, 0.81f, 1.0f}},
    {{0.55f, 0.34f, 0.29f, 1.0f}}};  ///< distinct colours for several curves in one figure
}  // namespace palette

}  // namespace qv
