#include "common.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "quatviz/core/projection.hpp"

namespace qv::demos::detail {

std::vector<ParamSpec> s3_view_params() {
  return {ParamSpec::choice("projection", {"parallel", "polar"}, "parallel",
                            "parallel: the vector part q⃗ in the unit ball; polar: q⃗/(1+q0), north at 0, south at ∞"),
          ParamSpec::toggle("hemisphere-colors", true, "colour points by the sign of q0 (north warm, south cool)"),
          ParamSpec::toggle("show-ball", true, "draw the translucent reference ball")};
}

S3View read_s3_view(const Params& params) {
  S3View v;
  v.polar = params.choice("projection") == "polar";
  v.hemisphere_colors = params.toggle("hemisphere-colors");
  v.show_ball = params.toggle("show-ball");
  return v;
}

Vec3<float> project(const Quatd& q, const S3View& view) {
  if (!view.polar) return to_f(vector_part(q));
  const double d = 1.0 + q.w;
  Vec3<double> v = vector_part(q);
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
  ball.labels.push_back(label(text, edge + dir * 0.45f, Anchor::kAbove, palette::kHighlight, 15, "beyond-clip"));
}

Panel plane_panel(const std::string& title, Vec2<float> center, float half) {
  Panel p;
  p.title = title;
  p.camera = plane_camera(center, half);
  return p;
}

Polyline segment(Vec3<float> a, Vec3<float> b, Rgba color, float width, bool dashed, std::string tag) {
  Polyline l;
  l.points = {a, b};
  l.colors = {color};
  l.widths = {width};
  l.dashed = dashed;
  l.tag = std::move(tag);
  return l;
}

Label label(std::string text, Vec3<float> at, Anchor anchor, Rgba color, float size, std::string tag) {
  Label l;
  l.text = std::move(text);
  l.position = at;
  l.anchor = anchor;
  l.color = color;
  l.size = size;
  l.tag = std::move(tag);
  return l;
}

Label screen_label(std::string text, float x, float y, Rgba color, float size, std::string tag) {
  Label l = label(std::move(text), {{x, y, 0}}, Anchor::kRight, color, size, std::move(tag));
  l.screen_space = true;
  return l;
}

std::vector<ParamSpec> with_s3_view(std::vector<ParamSpec> own) {
  for (auto& s : s3_view_params()) own.push_back(std::move(s));
  return own;
}

Spheres points(std::vector<Vec3<float>> centers, Rgba color, float radius, std::string tag) {
  Spheres s;
  s.centers = std::move(centers);
  s.colors = {color};
  s.radii = {radius};
  s.tag = std::move(tag);
  return s;
}

double advance(double base, double rate, double time, double lo, double hi) {
  double v = base + rate * time;
  if (hi > lo && (v < lo || v >= hi)) v = lo + std::fmod(std::fmod(v - lo, hi - lo) + (hi - lo), hi - lo);
  return v;
}

Vec3<double> axis_from_angles(double azimuth, double elevation) {
  return {{std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)}};
}

std::string degrees(double radians, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f°", decimals, radians * 180.0 / std::numbers::pi);
  std::string s = buf;
  if (s[0] == '-') s.replace(0, 1, "\u2212");
  return s;
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0.00" || s == "-0.0" || s == "-0") s.erase(0, 1);
  if (s[0] == '-') s.replace(0, 1, "\u2212");
  return s;
}

}  // namespace qv::demos::detail
