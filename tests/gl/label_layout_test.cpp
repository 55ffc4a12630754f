// Figures a teacher can project (issue: readable figures): at 640×480, 1280×960 and 3840×2160,
// every demo's titles and labels, placed as the renderer places them (Renderer::text_boxes),
// stay inside their panel, clear of one another and off the panel's points (spheres). Demos that still break this are listed with
// what breaks; the list may only shrink: a listed demo that lays out cleanly fails the test too,
// so that it is taken off.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "quatviz/demos/demo.hpp"
#include "quatviz/gl/renderer.hpp"
#include "quatviz/platform/headless_context.hpp"
#include "quatviz/scene/camera.hpp"

namespace qv {
namespace {

// Each text's box against its panel and the other texts of the panel, at one size: a line for
// every problem seen.
std::vector<std::string> layout_problems(const std::vector<gl::TextBox>& boxes) {
  std::vector<std::string> out;
  constexpr float kSlack = 1.0f;  // a pixel of anti-aliased edge
  for (const gl::TextBox& b : boxes) {
    const auto& p = b.panel_box;
    if (b.x0 < p[0] - kSlack || b.y0 < p[1] - kSlack || b.x1 > p[2] + kSlack || b.y1 > p[3] + kSlack)
      out.push_back("'" + b.text + "' leaves panel " + std::to_string(b.panel + 1));
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const gl::TextBox &a = boxes[i], &b = boxes[j];
      if (a.panel != b.panel) continue;
      const float w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
      if (w > kSlack && h > kSlack) out.push_back("'" + a.text + "' overlaps '" + b.text + "'");
    }
  return out;
}

// The demos whose texts do not yet lay out cleanly at every size, and why.
const std::set<std::string> kStillToFix{};

// The discs the panel's spheres cover, in image pixels (centre x, y and radius).
std::vector<std::array<float, 4>> sphere_discs(const Figure& f, int width, int height) {
  std::vector<std::array<float, 4>> out;
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const Panel& p = f.panels[i];
    if (p.chart) continue;
    const float x = std::round(p.viewport.x * float(width)), top = std::round(p.viewport.y * float(height));
    const float w = std::max(1.0f, std::round((p.viewport.x + p.viewport.width) * float(width)) - x);
    const float h = std::max(1.0f, std::round((p.viewport.y + p.viewport.height) * float(height)) - top);
    const Vec3<float> forward = normalized(p.camera.target - p.camera.eye);
    const Vec3<float> across = normalized(cross(forward, p.camera.up));
    for (const Spheres& s : p.spheres)
      for (std::size_t k = 0; k < s.centers.size(); ++k) {
        const float r = s.radii.size() == 1 ? s.radii[0] : s.radii[k];
        const ScreenPoint c = project_to_screen(p.camera, s.centers[k], w, h);
        const ScreenPoint e = project_to_screen(p.camera, s.centers[k] + across * r, w, h);
        if (c.visible) out.push_back({float(i), x + c.pixel[0], top + c.pixel[1], std::hypot(e.pixel[0] - c.pixel[0], e.pixel[1] - c.pixel[1])});
      }
  }
  return out;
}

TEST(LabelLayout, TextsStayInTheirPanelsAndClearOfEachOther) {
  platform::HeadlessContext context;
  gl::Renderer renderer;
  for (const demos::Demo& d : demos::all_demos()) {
    std::vector<std::string> problems;
    for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1280, 960}, std::pair{3840, 2160}}) {
      const Figure f = demos::build_scene(d, d.default_params(), d.gallery_time);
      const std::vector<gl::TextBox> boxes = renderer.text_boxes(f, w, h);
      for (const std::string& p : layout_problems(boxes))
        problems.push_back(std::to_string(w) + "x" + std::to_string(h) + ": " + p);
      // A label over a point hides it: the text's box must miss every sphere's disc but by a pixel.
      for (const auto& disc : sphere_discs(f, w, h))
        for (const gl::TextBox& b : boxes) {
          if (b.title || float(b.panel) != disc[0]) continue;
          const float nx = std::clamp(disc[1], b.x0, b.x1), ny = std::clamp(disc[2], b.y0, b.y1);
          if (std::hypot(nx - disc[1], ny - disc[2]) < disc[3] - 1.0f)
            problems.push_back(std::to_string(w) + "x" + std::to_string(h) + ": '" + b.text + "' lies over a point");
        }
    }
    std::string all;
    for (const std::string& p : problems) all += "\n  " + p;
    if (kStillToFix.count(d.name)) {
      EXPECT_FALSE(problems.empty()) << d.name << " lays out cleanly now: take it off kStillToFix";
    } else {
      EXPECT_TRUE(problems.empty()) << d.name << ":" << all;
    }
  }
}

}  // namespace
}  // namespace qv
