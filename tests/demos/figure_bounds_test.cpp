// Figures a teacher can project: at 640×480, 1280×960 and 3840×2160 every drawable of every demo
// (meshes, lines, spheres, the reference balls), projected by its panel's camera, stays inside its
// panel, except what a demo marks unbounded (Polyline::unbounded: a projection's image running to ∞).
// Demos that still overflow are listed with what does; the list may only shrink.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "quatviz/demos/demo.hpp"
#include "quatviz/scene/camera.hpp"
#include "quatviz/scene/scene.hpp"

namespace qv {
namespace {

// A panel's pixel size in a width × height image, as the renderer rounds it.
std::pair<float, float> panel_size(const Panel& p, int width, int height) {
  const float x = std::round(p.viewport.x * float(width)), top = std::round(p.viewport.y * float(height));
  const float w = std::max(1.0f, std::round((p.viewport.x + p.viewport.width) * float(width)) - x);
  const float h = std::max(1.0f, std::round((p.viewport.y + p.viewport.height) * float(height)) - top);
  return {w, h};
}

std::vector<std::string> overflows(const Panel& p, std::size_t index, int width, int height) {
  std::vector<std::string> out;
  if (p.chart) return out;
  const auto [w, h] = panel_size(p, width, height);
  // A point is out when it projects (in front of the camera) more than a pixel past the edge;
  // `reach` pads it by a radius in pixels (spheres).
  auto outside = [&](const Vec3<float>& at, float radius) {
    const ScreenPoint s = project_to_screen(p.camera, at, w, h);
    if (!s.visible) return false;
    float r = 0;
    if (radius > 0) {
      // The radius in pixels: the projected distance to a point radius away across the view.
      const Vec3<float> forward = normalized(p.camera.target - p.camera.eye);
      const Vec3<float> across = normalized(cross(forward, p.camera.up));
      const ScreenPoint e = project_to_screen(p.camera, at + across * radius, w, h);
      r = std::hypot(e.pixel[0] - s.pixel[0], e.pixel[1] - s.pixel[1]);
    }
    return s.pixel[0] - r < -1 || s.pixel[1] - r < -1 || s.pixel[0] + r > w + 1 || s.pixel[1] + r > h + 1;
  };
  const std::string where = "panel " + std::to_string(index + 1) + " '" + p.title + "': ";
  for (const Polyline& l : p.lines) {
    if (l.unbounded) continue;
    for (const Vec3<float>& v : l.points)
      if (outside(v, 0)) {
        out.push_back(where + "line '" + l.tag + "'");
        break;
      }
  }
  for (const Spheres& s : p.spheres)
    for (std::size_t i = 0; !s.unbounded && i < s.centers.size(); ++i)
      if (outside(s.centers[i], s.radii.size() == 1 ? s.radii[0] : s.radii[i])) {
        out.push_back(where + "spheres '" + s.tag + "'");
        break;
      }
  for (const ReferenceSphere& r : p.references)
    if (outside(r.center, r.radius)) out.push_back(where + "reference '" + r.tag + "'");
  for (const MeshItem& m : p.meshes)
    for (const Vec3<float>& v : m.mesh.positions)
      if (outside(v, 0)) {
        out.push_back(where + "mesh '" + m.tag + "'");
        break;
      }
  return out;
}

const std::set<std::string> kStillToFix{};

TEST(FigureBounds, DrawablesStayInTheirPanels) {
  for (const demos::Demo& d : demos::all_demos()) {
    const Figure f = demos::build_scene(d, d.default_params(), d.gallery_time);
    std::vector<std::string> problems;
    for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1280, 960}, std::pair{3840, 2160}})
      for (std::size_t i = 0; i < f.panels.size(); ++i)
        for (const std::string& p : overflows(f.panels[i], i, w, h))
          problems.push_back(std::to_string(w) + "x" + std::to_string(h) + ": " + p);
    std::string all;
    for (const std::string& p : problems) all += "\n  " + p;
    if (kStillToFix.count(d.name)) {
      EXPECT_FALSE(problems.empty()) << d.name << " stays in its panels now: take it off kStillToFix";
    } else {
      EXPECT_TRUE(problems.empty()) << d.name << ":" << all;
    }
  }
}

}  // namespace
}  // namespace qv
