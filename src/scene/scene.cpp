#include "quatviz/scene/scene.hpp"

#include <cmath>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {

namespace {

bool finite(const Vec3<float>& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

std::string where(std::size_t panel, const Panel& p, const char* kind, std::size_t index, const std::string& tag) {
  std::string s = "panel " + std::to_string(panel + 1);
  if (!p.title.empty()) s += " '" + p.title + "'";
  s += std::string(", ") + kind + " " + std::to_string(index + 1);
  if (!tag.empty()) s += " '" + tag + "'";
  return s;
}

template <class V>
void check_per_point(const V& values, std::size_t points, const std::string& at, const char* what) {
  if (values.size() != 1 && values.size() != points)
    throw Error(at + ": " + std::to_string(values.size()) + " " + what + " for " + std::to_string(points) +
                " points (give 1, or one per point)");
}

void check_points(const std::vector<Vec3<float>>& points, const std::string& at) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!finite(points[i])) throw Error(at + ": point " + std::to_string(i + 1) + " is not finite");
}

template <class T>
const T* find_tagged(const std::vector<T>& items, std::string_view tag) noexcept {
  for (const T& item : items)
    if (item.tag == tag) return &item;
  return nullptr;
}

}  // namespace

void validate(const Figure& figure) {
  if (figure.panels.empty()) throw Error("figure: no panels");
  for (std::size_t pi = 0; pi < figure.panels.size(); ++pi) {
    const Panel& p = figure.panels[pi];
    const Rect& r = p.viewport;
    const std::string at_panel = "panel " + std::to_string(pi + 1) + (p.title.empty() ? "" : " '" + p.title + "'");
    if (!(r.width > 0 && r.height > 0 && r.x >= 0 && r.y >= 0 && r.x + r.width <= 1.0001f && r.y + r.height <= 1.0001f))
      throw Error(at_panel + ": viewport (" + detail::format_number(r.x) + ", " + detail::format_number(r.y) + ", " +
                  detail::format_number(r.width) + ", " + detail::format_number(r.height) + ") is not inside [0, 1]^2");
    for (std::size_t i = 0; i < p.meshes.size(); ++i) {
      const MeshItem& m = p.meshes[i];
      const std::string at = where(pi, p, "mesh", i, m.tag);
      try {
        validate(m.mesh);
      } catch (const Error& e) {
        throw Error(at + ": " + e.what());
      }
      if (!(m.opacity >= 0 && m.opacity <= 1))
        throw Error(at + ": opacity " + detail::format_number(m.opacity) + " is outside [0, 1]");
    }
    for (std::size_t i = 0; i < p.lines.size(); ++i) {
      const Polyline& l = p.lines[i];
      const std::string at = where(pi, p, "polyline", i, l.tag);
      check_points(l.points, at);
      if (l.points.empty()) continue;
      check_per_point(l.colors, l.points.size(), at, "colours");
      check_per_point(l.widths, l.points.size(), at, "widths");
      for (float w : l.widths)
        if (!(w >= 0 && std::isfinite(w))) throw Error(at + ": width " + detail::format_number(w) + " is not a size");
    }
    for (std::size_t i = 0; i < p.spheres.size(); ++i) {
      const Spheres& s = p.spheres[i];
      const std::string at = where(pi, p, "spheres", i, s.tag);
      check_points(s.centers, at);
      if (s.centers.empty()) continue;
      check_per_point(s.colors, s.centers.size(), at, "colours");
      check_per_point(s.radii, s.centers.size(), at, "radii");
      for (float rr : s.radii)
        if (!(rr >= 0 && std::isfinite(rr)))
          throw Error(at + ": radius " + detail::format_number(rr) + " is not a size");
    }
    for (std::size_t i = 0; i < p.references.size(); ++i) {
      const ReferenceSphere& s = p.references[i];
      if (!finite(s.center) || !(s.radius > 0 && std::isfinite(s.radius)))
        throw Error(where(pi, p, "reference sphere", i, s.tag) + ": needs a finite centre and a radius > 0");
    }
    for (std::size_t i = 0; i < p.labels.size(); ++i) {
      const Label& l = p.labels[i];
      if (!finite(l.position) || !(l.size > 0 && std::isfinite(l.size)))
        throw Error(where(pi, p, "label", i, l.tag) + ": needs a finite position and a size > 0");
    }
    if (p.chart) {
      for (std::size_t i = 0; i < p.chart->series.size(); ++i) {
        const Chart::Series& s = p.chart->series[i];
        const std::string at = at_panel + ", chart series " + std::to_string(i + 1) + " '" + s.name + "'";
        if (s.x.size() != s.y.size())
          throw Error(at + ": " + std::to_string(s.x.size()) + " x values but " + std::to_string(s.y.size()) +
                      " y values");
        for (std::size_t k = 0; k < s.x.size(); ++k)
          if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k]))
            throw Error(at + ": value " + std::to_string(k + 1) + " is not finite");
      }
    }
  }
}

void layout_row(Figure& figure) { layout_grid(figure, int(figure.panels.size())); }

void layout_grid(Figure& figure, int columns) {
  const int n = int(figure.panels.size());
  if (n == 0) return;
  columns = std::max(1, std::min(columns, n));
  const int rows = (n + columns - 1) / columns;
  for (int i = 0; i < n; ++i)
    figure.panels[i].viewport = {float(i % columns) / float(columns), float(i / columns) / float(rows),
                                 1.0f / float(columns), 1.0f / float(rows)};
}

const Polyline* find_line(const Panel& panel, std::string_view tag) noexcept { return find_tagged(panel.lines, tag); }
const Spheres* find_spheres(const Panel& panel, std::string_view tag) noexcept {
  return find_tagged(panel.spheres, tag);
}
const MeshItem* find_mesh(const Panel& panel, std::string_view tag) noexcept { return find_tagged(panel.meshes, tag); }
const Label* find_label(const Panel& panel, std::string_view tag) noexcept { return find_tagged(panel.labels, tag); }

}  // namespace qv
