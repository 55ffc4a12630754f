#include "quatviz/scene/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "quatviz/core/error.hpp"
#include "quatviz/core/projection.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {

namespace {

Vec3<float> to_float(const Vec3<double>& v) { return {{float(v[0]), float(v[1]), float(v[2])}}; }

// The frames to sweep: the family's, plus the carried end frame back at the start of a loop.
struct SweepFrame {
  Vec3<float> position, t, u, v;
};

std::vector<SweepFrame> sweep_frames(const FrameFamily<double>& family) {
  if (family.frames.size() < 2)
    throw Error("sweep: needs at least 2 frames, got " + std::to_string(family.frames.size()));
  std::vector<SweepFrame> out;
  auto add = [&](const Vec3<double>& p, const Quatd& q) {
    const Mat3<double> m = to_matrix(q);
    out.push_back({to_float(p), to_float(m.column(0)), to_float(m.column(1)), to_float(m.column(2))});
  };
  for (const auto& f : family.frames) add(f.position, f.q);
  if (family.closed_curve) add(family.frames.front().position, family.end_frame);
  return out;
}

void grid_triangles(Mesh& m, std::uint32_t first, std::size_t rings, std::size_t ring_size, bool wrap_ring) {
  const std::size_t cols = wrap_ring ? ring_size : ring_size - 1;
  for (std::size_t i = 0; i + 1 < rings; ++i)
    for (std::size_t k = 0; k < cols; ++k) {
      const auto a = std::uint32_t(first + i * ring_size + k), b = std::uint32_t(first + i * ring_size + (k + 1) % ring_size);
      const auto c = std::uint32_t(a + ring_size), d = std::uint32_t(b + ring_size);
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
}

}  // namespace

Mesh sweep_tube(const FrameFamily<double>& family, const TubeStyle& style) {
  if (style.sides < 3) throw Error("sweep_tube: needs at least 3 sides, got " + std::to_string(style.sides));
  if (!(style.radius > 0)) throw Error("sweep_tube: the radius must be positive, got " + detail::format_number(style.radius));
  const std::vector<SweepFrame> frames = sweep_frames(family);
  Mesh m;
  const auto sides = std::size_t(style.sides);
  for (const SweepFrame& f : frames) {
    for (std::size_t k = 0; k < sides; ++k) {
      const float a = 2.0f * std::numbers::pi_v<float> * float(k) / float(sides);
      const Vec3<float> radial = f.u * std::cos(a) + f.v * std::sin(a);
      // Striped faces straddle U: the vertices within stripe_sides / 2 steps of angle 0.
      const std::size_t from_u = std::min(k, sides - k);
      const bool stripe = style.stripe_sides > 0 && 2 * from_u < std::size_t(style.stripe_sides) + 1;
      m.add_vertex(f.position + radial * style.radius, radial, stripe ? style.stripe_color : style.color);
    }
  }
  // With the tube's rings ordered along T and vertices counter-clockwise about T, (a, b, d)
  // winds counter-clockwise seen from outside.
  grid_triangles(m, 0, frames.size(), sides, true);
  return m;
}

Mesh sweep_ribbon(const FrameFamily<double>& family, float half_width, Rgba front, Rgba back) {
  if (!(half_width > 0)) throw Error("sweep_ribbon: the half width must be positive, got " + detail::format_number(half_width));
  const std::vector<SweepFrame> frames = sweep_frames(family);
  Mesh m;
  for (const SweepFrame& f : frames) {
    m.add_vertex(f.position - f.u * half_width, f.v, front);
    m.add_vertex(f.position + f.u * half_width, f.v, front);
  }
  const auto back_first = std::uint32_t(m.positions.size());
  for (const SweepFrame& f : frames) {
    m.add_vertex(f.position - f.u * half_width, -f.v, back);
    m.add_vertex(f.position + f.u * half_width, -f.v, back);
  }
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    const auto a = std::uint32_t(2 * i), b = a + 1, c = a + 2, d = a + 3;
    // Front (+V): from −U to +U then along T is counter-clockwise seen from +V (T × U = V).
    m.triangles.push_back({a, c, d});
    m.triangles.push_back({a, d, b});
    m.triangles.push_back({back_first + a, back_first + d, back_first + c});
    m.triangles.push_back({back_first + a, back_first + b, back_first + d});
  }
  return m;
}

Mesh arrow_mesh(const Vec3<float>& origin, const Vec3<float>& direction, float radius, Rgba color, int sides) {
  const float length = norm(direction);
  if (!(length > 0)) throw Error("arrow: the direction is the zero vector");
  if (!(radius > 0)) throw Error("arrow: the radius must be positive, got " + detail::format_number(radius));
  if (sides < 3) throw Error("arrow: needs at least 3 sides, got " + std::to_string(sides));
  const Vec3<float> axis = direction / length;
  // Two unit vectors completing the axis to a right-handed frame.
  Vec3<float> helper{{1, 0, 0}};
  if (std::abs(axis[0]) > 0.9f) helper = Vec3<float>{{0, 1, 0}};
  const Vec3<float> u = normalized(cross(axis, helper)), v = cross(axis, u);
  const float head = 0.2f * length, head_radius = 2.5f * radius;
  const Vec3<float> neck = origin + axis * (length - head), tip = origin + direction;
  Mesh m;
  const auto n = std::size_t(sides);
  auto ring = [&](const Vec3<float>& centre, float r, const Vec3<float>& normal_axis, float normal_tilt) {
    for (std::size_t k = 0; k < n; ++k) {
      const float a = 2.0f * std::numbers::pi_v<float> * float(k) / float(n);
      const Vec3<float> radial = u * std::cos(a) + v * std::sin(a);
      m.add_vertex(centre + radial * r, normalized(radial + normal_axis * normal_tilt), color);
    }
  };
  ring(origin, radius, axis, 0);  // shaft
  ring(neck, radius, axis, 0);
  grid_triangles(m, 0, 2, n, true);
  const auto cone = std::uint32_t(m.positions.size());
  const float tilt = head_radius / head;  // the cone's normal leans toward the tip
  ring(neck, head_radius, axis, tilt);
  const std::uint32_t apex = m.add_vertex(tip, axis, color);
  for (std::uint32_t k = 0; k < n; ++k) m.triangles.push_back({cone + k, cone + std::uint32_t((k + 1) % n), apex});
  // Discs closing the shaft's base and the cone's base, facing back along the axis.
  for (const auto& [centre, r] : {std::pair{origin, radius}, std::pair{neck, head_radius}}) {
    const auto first = std::uint32_t(m.positions.size());
    ring(centre, r, axis, 0);
    for (std::uint32_t k = 0; k < n; ++k) m.normals[first + k] = -axis;
    const std::uint32_t middle = m.add_vertex(centre, -axis, color);
    for (std::uint32_t k = 0; k < n; ++k) m.triangles.push_back({first + std::uint32_t((k + 1) % n), first + k, middle});
  }
  return m;
}

Mesh frame_glyphs(const FrameFamily<double>& family, std::span<const std::size_t> indices, float length,
                  float radius, int sides) {
  const Rgba colors[3] = {Rgba{{0.9f, 0.15f, 0.1f, 1}}, Rgba{{0.1f, 0.75f, 0.2f, 1}}, Rgba{{0.15f, 0.35f, 0.95f, 1}}};
  Mesh m;
  for (std::size_t i : indices) {
    if (i >= family.frames.size())
      throw Error("frame_glyphs: frame " + std::to_string(i) + " of " + std::to_string(family.frames.size()));
    const Mat3<double> f = to_matrix(family.frames[i].q);
    for (std::size_t c = 0; c < 3; ++c)
      m.append(arrow_mesh(to_float(family.frames[i].position), to_float(f.column(c)) * length, radius, colors[c], sides));
  }
  return m;
}

Mesh quaternion_surface_mesh(const QuatGrid<double>& grid, SurfaceProjection projection, Rgba north, Rgba south) {
  if (grid.rows < 2 || grid.cols < 2) throw Error("quaternion_surface_mesh: the grid needs at least 2 x 2 samples");
  Mesh m;
  constexpr float kClip = 100.0f;
  for (const Quatd& q : grid.q) {
    Vec3<double> p;
    if (projection == SurfaceProjection::kParallel) {
      p = parallel_project(q).vector;
    } else {
      const auto s = stereographic_project(q);
      p = s.point;
      const double r = norm(p);
      if (s.at_infinity || !(r <= kClip)) p = r > 0 && std::isfinite(r) ? p * (kClip / r) : Vec3<double>{{kClip, 0, 0}};
    }
    m.add_vertex(to_float(p), Vec3<float>{{0, 0, 1}}, q.w >= 0 ? north : south);
  }
  grid_triangles(m, 0, grid.rows, grid.cols, false);
  compute_normals(m);
  return m;
}

}  // namespace qv
