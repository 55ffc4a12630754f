#include "quatviz/scene/s3_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "quatviz/core/error.hpp"
#include "quatviz/scene/camera.hpp"
#include "quatviz/scene/colormap.hpp"
#include "quatviz/scene/shapes.hpp"
#include "quatviz/scene/sweep.hpp"

namespace qv {

namespace {
Vec3<float> to_f(const Vec3<double>& v) { return {{float(v[0]), float(v[1]), float(v[2])}}; }
}  // namespace

Vec3<float> project(const Quatd& q, const S3View& view) {
  if (!view.polar) return to_f(q.vec());
  const double d = 1.0 + q.w;
  Vec3<double> v = q.vec();
  const double n = norm(v);
  // Near the south pole the image runs to infinity: keep the direction, clip the radius.
  if (d <= n / view.clip || d <= 1e-12) return n > 0 ? to_f(v / n) * view.clip : Vec3<float>{{view.clip, 0, 0}};
  return to_f(v / d);
}

Rgba point_color(const Quatd& q, const S3View& view, const Rgba& color, HemisphereStyle style) {
  if (!view.hemisphere_colors) return color;
  if (style == HemisphereStyle::kNorthSouth) return hemisphere_color(q.w);
  if (!std::signbit(q.w)) return color;
  Rgba light = color;
  for (int k = 0; k < 3; ++k) light[k] = color[k] * 0.45f + 0.55f;
  return light;
}

void add_quat_curve(Panel& panel, std::span<const Quatd> qs, const S3View& view, const Rgba& color, float width,
                    const std::string& tag, HemisphereStyle style) {
  Polyline line;
  line.tag = tag;
  line.widths = {width};
  line.colors.clear();
  auto flush = [&] {
    if (line.points.size() >= 2) panel.lines.push_back(line);
    line.points.clear();
    line.colors.clear();
  };
  for (const Quatd& q : qs) {
    const Vec3<float> p = project(q, view);
    const bool clipped = view.polar && norm(p) >= view.clip * 0.999f;
    if (clipped) {
      flush();
      continue;
    }
    line.points.push_back(p);
    line.colors.push_back(point_color(q, view, color, style));
  }
  flush();
}

void add_quat_curve(Panel& panel, const CompiledCurve<double>& track, double begin, double end, std::size_t samples,
                    const S3View& view, const Rgba& color, float width, const std::string& tag, HemisphereStyle style) {
  if (samples < 2)
    throw Error("add_quat_curve: " + std::to_string(samples) + " samples draw no curve (at least 2, tag '" + tag + "')");
  std::vector<Quatd> qs(samples);
  track.sample_uniform(begin, end, qs);
  add_quat_curve(panel, qs, view, color, width, tag, style);
}

void add_quat_points(Panel& panel, std::span<const Quatd> qs, const S3View& view, const Rgba& color, float radius,
                     const std::string& tag) {
  Spheres s;
  s.tag = tag;
  s.radii = {radius};
  s.colors.clear();
  for (const Quatd& q : qs) {
    s.centers.push_back(project(q, view));
    s.colors.push_back(point_color(q, view, color));
  }
  if (!s.centers.empty()) panel.spheres.push_back(std::move(s));
}

Panel orbit_panel(const std::string& title, float half, float azimuth, float elevation) {
  Panel p;
  p.title = title;
  OrbitCamera orbit;
  orbit.azimuth = azimuth;
  orbit.elevation = elevation;
  orbit.fov_y = 0.55f;
  orbit.distance = half / std::tan(orbit.fov_y / 2);
  p.camera = orbit.to_camera();
  return p;
}

Panel ball_panel(const std::string& title, const S3View& view, float azimuth) {
  Panel p = orbit_panel(title, view.polar ? 2.1f : 1.3f, azimuth);
  if (view.show_ball) {
    ReferenceSphere ball;
    ball.tag = view.polar ? "equator-sphere" : "ball";
    p.references.push_back(ball);
  }
  add_axes(p, view.polar ? 1.6f : 1.05f, {"q1", "q2", "q3"}, 1.2f);
  return p;
}

double polar_radius(const Quatd& q) {
  const double d = 1.0 + q.w, n = std::hypot(q.x, q.y, q.z);
  return d > 0 ? n / d : std::numeric_limits<double>::infinity();
}

void fit_polar_view(Panel& ball, const S3View& view, double radius) {
  if (!view.polar) return;
  constexpr float kPolarHalf = 2.1f;  // ball_panel's polar view
  const float wanted = 1.15f * float(std::min(radius, double(view.clip)));
  if (!(wanted > kPolarHalf)) return;
  Camera& c = ball.camera;
  c.eye = c.target + (c.eye - c.target) * (wanted / kPolarHalf);
  c.far_plane *= wanted / kPolarHalf;
}

void mark_beyond_clip(Panel& ball, const Quatd& q, const S3View& view) {
  if (!view.polar) return;
  const double r = polar_radius(q);
  if (r <= double(view.clip)) return;
  const Vec3<float> edge = project(q, view);
  const Vec3<float> dir = edge * (1.0f / std::max(norm(edge), 1e-6f));
  ball.meshes.push_back({arrow_mesh(edge, dir * 0.35f, 0.02f, palette::kHighlight), {}, 1.0f, true, "beyond-clip"});
  char text[64];
  if (std::isinf(r))
    std::snprintf(text, sizeof text, "at infinity (the south pole)");
  else
    std::snprintf(text, sizeof text, "|p| = %.3g", r);
  Label l;
  l.text = text;
  l.position = edge + dir * 0.45f;
  l.anchor = Anchor::kAbove;
  l.color = palette::kHighlight;
  l.size = 15;
  l.tag = "beyond-clip";
  ball.labels.push_back(std::move(l));
}

}  // namespace qv
