#pragma once
/// @file
/// Scenes: what a figure of the notes is made of, with no GL in it. A Figure is one or more
/// Panels side by side (the notes' multi-panel figures); a Panel has a camera and drawables:
/// triangle meshes (opaque or translucent), polylines with per-vertex colour and width, points
/// drawn as spheres, translucent reference spheres and balls, text labels, and optionally a 2D
/// chart instead of a 3D view. The renderer (quatviz::gl) draws exactly this; tests read it.
/// Every drawable may carry a `tag` so tests and tools can find it.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quatviz/scene/camera.hpp"
#include "quatviz/scene/colormap.hpp"
#include "quatviz/scene/mesh.hpp"

namespace qv {

/// A triangle mesh with its material.
struct MeshItem {
  Mesh mesh;
  Rgba color{{0.8f, 0.8f, 0.82f, 1.0f}};  ///< used where the mesh has no per-vertex colours
  float opacity = 1.0f;                   ///< < 1: drawn translucent, sorted back to front
  bool lit = true;                        ///< false: flat colour (discs, glyph faces)
  std::string tag;
};

/// A polyline: widths in pixels, colours and widths either one for all or one per point.
struct Polyline {
  std::vector<Vec3<float>> points;
  std::vector<Rgba> colors{palette::kInk};
  std::vector<float> widths{2.0f};
  bool closed = false;
  bool dashed = false;
  /// The figure draws it past its panel's edge by design (the image of a projection's pole,
  /// running to ∞): layout checks let it leave the panel.
  bool unbounded = false;
  std::string tag;
};

/// Points drawn as lit spheres; radii (world units) and colours one for all or one per point.
struct Spheres {
  std::vector<Vec3<float>> centers;
  std::vector<float> radii{0.04f};
  std::vector<Rgba> colors{palette::kHighlight};
  bool unbounded = false;  ///< as Polyline::unbounded
  std::string tag;
};

/// A translucent reference sphere or ball (S^2, or the ball holding S^3's projection), drawn
/// after everything opaque with its back half first so what is inside shows through, and
/// optionally its equator and meridian circles.
struct ReferenceSphere {
  Vec3<float> center{};
  float radius = 1.0f;
  Rgba color = palette::kReference;
  bool great_circles = true;
  std::string tag;
};

/// Where a label's anchor sits relative to its text.
enum class Anchor { kCenter, kLeft, kRight, kAbove, kBelow };

/// Text: at a world point (projected, drawn on top), or at a pixel offset in the panel.
struct Label {
  std::string text;  ///< UTF-8
  Vec3<float> position{};
  bool screen_space = false;  ///< true: position.x, .y are pixels from the top-left of the panel's
                              ///< content (below its title, if it has one)
  Anchor anchor = Anchor::kCenter;
  float size = 18.0f;  ///< pixel height
  Rgba color = palette::kInk;
  std::string tag;
};

/// A 2D plot: series against a shared x axis, with optional vertical markers (the current time).
struct Chart {
  struct Series {
    std::string name;
    std::vector<float> x, y;  ///< equal lengths
    Rgba color = palette::kSeries[0];
    float width = 2.0f;
  };
  std::string x_label, y_label;
  std::vector<Series> series;
  std::vector<float> x_markers;
  std::optional<std::array<float, 2>> x_range, y_range;  ///< unset: from the data (y padded)
};

/// A rectangle of the figure in [0, 1]², origin top-left.
struct Rect {
  float x = 0, y = 0, width = 1, height = 1;
};

/// One view of a figure.
struct Panel {
  Rect viewport;
  std::string title;
  Camera camera;
  std::vector<MeshItem> meshes;
  std::vector<Polyline> lines;
  std::vector<Spheres> spheres;
  std::vector<ReferenceSphere> references;
  std::vector<Label> labels;
  std::optional<Chart> chart;  ///< set: the panel is a 2D chart and its 3D content is ignored
};

/// A figure: panels on one background, with a caption below the panels.
struct Figure {
  std::vector<Panel> panels;
  Rgba background = palette::kBackground;
  std::string caption;
};

/// Throws qv::Error naming the first problem and where it is ("panel 2 'ball', polyline 3
/// 'orbit': point 17 is not finite"): a non-finite point, radius, width or chart value, a
/// colour or width list that is neither one long nor one per point, a negative size, an empty
/// or out-of-[0, 1] viewport, a chart series of unequal lengths, or a mesh that fails validate.
void validate(const Figure& figure);

/// The figure's panels laid out in a row (equal widths, full height), in order.
void layout_row(Figure& figure);
/// A grid of `columns` columns, filled row by row.
void layout_grid(Figure& figure, int columns);

/// Finders for tests and tools: the first drawable with this tag in the panel, or nullptr.
const Polyline* find_line(const Panel& panel, std::string_view tag) noexcept;
const Spheres* find_spheres(const Panel& panel, std::string_view tag) noexcept;
const MeshItem* find_mesh(const Panel& panel, std::string_view tag) noexcept;
const Label* find_label(const Panel& panel, std::string_view tag) noexcept;

}  // namespace qv
