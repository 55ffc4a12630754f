#include "quatviz/scene/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quatviz/core/error.hpp"
#include "quatviz/scene/sweep.hpp"

namespace qv {

namespace {

constexpr float kTwoPi = 2 * std::numbers::pi_v<float>;

// Two unit vectors completing n (unit) to a right-handed orthonormal basis.
void basis_perpendicular(const Vec3<float>& n, Vec3<float>& a, Vec3<float>& b) {
  const Vec3<float> helper = std::abs(n[2]) < 0.9f ? Vec3<float>{{0, 0, 1}} : Vec3<float>{{1, 0, 0}};
  a = normalized(cross(helper, n));
  b = cross(n, a);
}

Vec3<float> unit_or(const Vec3<float>& v, const char* what) {
  const float l = norm(v);
  if (!(l > 0) || !std::isfinite(l)) throw Error(std::string(what) + " must be a non-zero finite vector");
  return v / l;
}

// One flat triangle with its own vertices and face normal (the aircraft's facets).
void flat_triangle(Mesh& m, Vec3<float> a, Vec3<float> b, Vec3<float> c, Rgba color) {
  Vec3<float> n = cross(b - a, c - a);
  const float l = norm(n);
  n = l > 0 ? n / l : Vec3<float>{{0, 0, 1}};
  const auto i = m.add_vertex(a, n, color), j = m.add_vertex(b, n, color), k = m.add_vertex(c, n, color);
  m.triangles.push_back({i, j, k});
}

void flat_quad(Mesh& m, Vec3<float> a, Vec3<float> b, Vec3<float> c, Vec3<float> d, Rgba color) {
  flat_triangle(m, a, b, c, color);
  flat_triangle(m, a, c, d, color);
}

// An axis-aligned box, faces outward.
void box(Mesh& m, Vec3<float> lo, Vec3<float> hi, Rgba color) {
  auto p = [&](int x, int y, int z) { return Vec3<float>{{x ? hi[0] : lo[0], y ? hi[1] : lo[1], z ? hi[2] : lo[2]}}; };
  flat_quad(m, p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0), color);  // bottom
  flat_quad(m, p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1), color);  // top
  flat_quad(m, p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1), color);  // −y
  flat_quad(m, p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0), color);  // +y
  flat_quad(m, p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0), color);  // −x
  flat_quad(m, p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1), color);  // +x
}

}  // namespace

Mesh sphere_mesh(Vec3<float> center, float radius, int slices, int stacks, Rgba color) {
  if (!(radius > 0) || slices < 3 || stacks < 2) throw Error("sphere_mesh: needs radius > 0, slices >= 3, stacks >= 2");
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    const float phi = std::numbers::pi_v<float> * float(i) / float(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float th = kTwoPi * float(j) / float(slices);
      const Vec3<float> n{{std::sin(phi) * std::cos(th), std::sin(phi) * std::sin(th), std::cos(phi)}};
      m.add_vertex(center + n * radius, n, color);
    }
  }
  const auto row = std::uint32_t(slices + 1);
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = std::uint32_t(i) * row + std::uint32_t(j), b = a + row;
      if (i > 0) m.triangles.push_back({a, b, a + 1});
      if (i + 1 < stacks) m.triangles.push_back({a + 1, b, b + 1});
    }
  return m;
}

Mesh disk_mesh(Vec3<float> center, Vec3<float> normal, float radius, Rgba color, int segments) {
  const Vec3<float> n = unit_or(normal, "disk_mesh: the normal");
  Vec3<float> a, b;
  basis_perpendicular(n, a, b);
  Mesh m;
  const auto c = m.add_vertex(center, n, color);
  for (int k = 0; k <= segments; ++k) {
    const float th = kTwoPi * float(k) / float(segments);
    m.add_vertex(center + (a * std::cos(th) + b * std::sin(th)) * radius, n, color);
  }
  for (int k = 0; k < segments; ++k) m.triangles.push_back({c, c + 1 + std::uint32_t(k), c + 2 + std::uint32_t(k)});
  return m;
}

Mesh ring_mesh(Vec3<float> center, Vec3<float> axis, float radius, float tube, Rgba color, int segments, int sides) {
  const Vec3<float> n = unit_or(axis, "ring_mesh: the axis");
  Vec3<float> a, b;
  basis_perpendicular(n, a, b);
  Mesh m;
  for (int i = 0; i <= segments; ++i) {
    const float th = kTwoPi * float(i) / float(segments);
    const Vec3<float> radial = a * std::cos(th) + b * std::sin(th);
    for (int j = 0; j <= sides; ++j) {
      const float ph = kTwoPi * float(j) / float(sides);
      const Vec3<float> dir = radial * std::cos(ph) + n * std::sin(ph);
      m.add_vertex(center + radial * radius + dir * tube, dir, color);
    }
  }
  const auto row = std::uint32_t(sides + 1);
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      const std::uint32_t p = std::uint32_t(i) * row + std::uint32_t(j), q = p + row;
      m.triangles.push_back({p, q, p + 1});
      m.triangles.push_back({p + 1, q, q + 1});
    }
  return m;
}

Polyline circle_line(Vec3<float> center, Vec3<float> normal, float radius, Rgba color, float width, int segments) {
  const Vec3<float> n = unit_or(normal, "circle_line: the normal");
  Vec3<float> a, b;
  basis_perpendicular(n, a, b);
  Polyline l;
  for (int k = 0; k < segments; ++k) {
    const float th = kTwoPi * float(k) / float(segments);
    l.points.push_back(center + (a * std::cos(th) + b * std::sin(th)) * radius);
  }
  l.closed = true;
  l.colors = {color};
  l.widths = {width};
  return l;
}

std::vector<Polyline> grid_lines(float extent, int divisions, float z, Rgba color) {
  std::vector<Polyline> out;
  divisions = std::max(1, divisions);
  for (int i = 0; i <= divisions; ++i) {
    const float u = -extent + 2 * extent * float(i) / float(divisions);
    Polyline a, b;
    a.points = {{{u, -extent, z}}, {{u, extent, z}}};
    b.points = {{{-extent, u, z}}, {{extent, u, z}}};
    a.colors = b.colors = {color};
    a.widths = b.widths = {1.0f};
    out.push_back(std::move(a));
    out.push_back(std::move(b));
  }
  return out;
}

void add_axes(Panel& panel, float length, std::array<const char*, 3> names, float width) {
  const Rgba colors[3] = {palette::kAxisX, palette::kAxisY, palette::kAxisZ};
  for (int k = 0; k < 3; ++k) {
    Vec3<float> e{};
    e[k] = length;
    Polyline l;
    l.points = {-e, e};
    l.colors = {colors[k]};
    l.widths = {width};
    l.tag = std::string("axis-") + names[k];
    panel.lines.push_back(std::move(l));
    Label t;
    t.text = names[k];
    // The vertical axis is named beside its tip, not above it, where a panel's title is.
    t.position = k == 2 ? e : e * 1.08f;
    t.anchor = k == 2 ? Anchor::kRight : Anchor::kCenter;
    t.color = colors[k];
    t.size = 16;
    panel.labels.push_back(std::move(t));
  }
}

std::vector<MeshItem> frame_arrows(const Quat<double>& q, Vec3<float> origin, float length, float radius) {
  const Rgba colors[3] = {palette::kAxisX, palette::kAxisY, palette::kAxisZ};
  std::vector<MeshItem> out;
  for (int k = 0; k < 3; ++k) {
    Vec3<double> e{};
    e[k] = 1;
    const Vec3<double> d = rotate(q, e);
    MeshItem item;
    item.mesh = arrow_mesh(origin, Vec3<float>{{float(d[0]), float(d[1]), float(d[2])}} * length, radius, colors[k]);
    item.color = colors[k];
    item.tag = std::string("frame-") + "xyz"[k];
    out.push_back(std::move(item));
  }
  return out;
}

Mesh aircraft_mesh(float size) {
  const float s = size / 2.0f;  // the body runs from −s to +s along x
  const Rgba body{{0.78f, 0.78f, 0.80f, 1.0f}}, nose{{0.86f, 0.16f, 0.14f, 1.0f}}, fin{{0.98f, 0.80f, 0.10f, 1.0f}},
      left{{0.16f, 0.34f, 0.90f, 1.0f}}, right{{0.18f, 0.66f, 0.22f, 1.0f}};
  Mesh m;
  const float w = 0.09f * size, h = 0.08f * size;
  box(m, {{-s, -w, -h}}, {{0.55f * s, w, h}}, body);
  // Nose: a pyramid from the body's front face to a point on +x.
  const Vec3<float> tip{{s, 0, 0}};
  const Vec3<float> c00{{0.55f * s, -w, -h}}, c10{{0.55f * s, w, -h}}, c11{{0.55f * s, w, h}}, c01{{0.55f * s, -w, h}};
  flat_triangle(m, c00, c10, tip, nose);
  flat_triangle(m, c10, c11, tip, nose);
  flat_triangle(m, c11, c01, tip, nose);
  flat_triangle(m, c01, c00, tip, nose);
  // Wings: thin slabs along ±y, swept back a little.
  const float t = 0.018f * size;
  box(m, {{-0.25f * s, w, -t}}, {{0.2f * s, 0.95f * s, t}}, left);
  box(m, {{-0.25f * s, -0.95f * s, -t}}, {{0.2f * s, -w, t}}, right);
  // Tail: a fin up +z and a small tailplane.
  box(m, {{-s, -t, h}}, {{-0.7f * s, t, 0.5f * s}}, fin);
  box(m, {{-s, -0.35f * s, -t}}, {{-0.78f * s, 0.35f * s, t}}, body);
  return m;
}

Mesh transformed(const Mesh& mesh, const Quat<double>& q, Vec3<float> offset) {
  const Quat<float> qf{float(q.w), float(q.x), float(q.y), float(q.z)};
  Mesh out = mesh;
  for (auto& p : out.positions) p = rotate(qf, p) + offset;
  for (auto& n : out.normals) n = normalized(rotate(qf, n));
  return out;
}

Polyline colored_line(std::span<const Vec3<float>> points, std::span<const double> values, double lo, double hi,
                      Colormap map, float width) {
  if (points.size() != values.size())
    throw Error("colored_line: " + std::to_string(points.size()) + " points but " + std::to_string(values.size()) +
                " values");
  Polyline l;
  l.points.assign(points.begin(), points.end());
  l.colors.clear();
  const double span = hi > lo ? hi - lo : 1.0;
  for (double v : values) l.colors.push_back(colormap(map, (v - lo) / span));
  l.widths = {width};
  return l;
}

}  // namespace qv
