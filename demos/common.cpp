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

Label point_label(const Panel& panel, std::string text, Vec3<float> at, float radius, Anchor anchor, Rgba color,
                  float size) {
  const Camera& c = panel.camera;
  const Vec3<float> forward = normalized(c.target - c.eye);
  const Vec3<float> right = normalized(cross(forward, c.up)), up = cross(right, forward);
  Vec3<float> away{};
  switch (anchor) {
    case Anchor::kRight: away = right; break;
    case Anchor::kLeft: away = right * -1.0f; break;
    case Anchor::kAbove: away = up; break;
    case Anchor::kBelow: away = up * -1.0f; break;
    case Anchor::kCenter: break;
  }
  return label(std::move(text), at + away * (radius * 1.2f), anchor, color, size);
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

Polyline polyline(std::vector<Vec3<float>> pts, Rgba color, float width, std::string tag, bool dashed) {
  Polyline l;
  l.points = std::move(pts);
  l.colors = {color};
  l.widths = {width};
  l.tag = std::move(tag);
  l.dashed = dashed;
  return l;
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
