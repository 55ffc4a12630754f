#include "quatviz/core/frames.hpp"

#include <array>
#include <cmath>
#include <string>

#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/mat3.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {

namespace {

constexpr std::array<std::string_view, 3> kFrameNames{"frenet", "parallel", "rmf"};

// The frame (t, u, t × u) as a quaternion; t and u orthonormal to round-off.
template <class T>
Quat<T> frame_quaternion(const Vec3<T>& t, const Vec3<T>& u) {
  return from_matrix(Mat3<T>::from_columns(t, u, cross(t, u)), MatrixRepair::kNearestRotation);
}

// u made perpendicular to t and unit; zero when u is (nearly) parallel to t.
template <class T>
Vec3<T> perpendicular_part(const Vec3<T>& u, const Vec3<T>& t) {
  const Vec3<T> p = u - t * dot(u, t);
  const T n = norm(p);
  return n > T(1e-6) * norm(u) ? p / n : Vec3<T>{};
}

template <class T>
Vec3<T> least_aligned_axis(const Vec3<T>& t) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(t[i]) < std::abs(t[k])) k = i;
  Vec3<T> e{};
  e[k] = T(1);
  return perpendicular_part(e, t);
}

// The minimal rotation taking unit a to unit b: Hanson's half-angle form (1 + a·b, a × b)/|…|.
// For antiparallel a, b (1 + a·b ≈ 0) the axis is the given perpendicular.
template <class T>
Quat<T> minimal_rotation(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& perpendicular) {
  const T c = dot(a, b);
  const Vec3<T> axis = cross(a, b);
  Quat<T> r = Quat<T>::from_scalar_vector(T(1) + c, axis);
  const T n = norm(r);
  if (!(n > T(16) * std::numeric_limits<T>::epsilon())) return Quat<T>::pure(perpendicular);
  return r * (T(1) / n);
}

template <class T>
Vec3<T> column(const Quat<T>& q, std::size_t c) {
  Vec3<T> e{};
  e[c] = T(1);
  return rotate(q, e);
}

template <class T>
Vec3<T> start_normal(const CurveSamples<T>& curve, const FrameOptions<T>& options) {
  const Vec3<T>& t0 = curve.tangent.front();
  if (options.initial_normal) {
    const Vec3<T>& u = *options.initial_normal;
    if (!std::isfinite(u[0]) || !std::isfinite(u[1]) || !std::isfinite(u[2]))
      throw Error("frames: the initial normal is not finite");
    const Vec3<T> p = perpendicular_part(u, t0);
    if (norm(p) == T(0)) throw Error("frames: the initial normal is parallel to the first tangent (or zero)");
    return p;
  }
  for (std::size_t i = 0; i < curve.normal.size(); ++i) {
    if (norm(curve.normal[i]) > T(0)) {
      const Vec3<T> p = perpendicular_part(curve.normal[i], t0);
      if (norm(p) > T(0)) return p;
      break;
    }
  }
  return least_aligned_axis(t0);
}

template <class T>
void frenet(const CurveSamples<T>& curve, FrameFamily<T>& f) {
  const std::size_t n = curve.position.size();
  Vec3<T> carried{};
  // Before the first defined normal, carry the first one backwards (or any perpendicular).
  for (std::size_t i = 0; i < n && norm(carried) == T(0); ++i)
    if (norm(curve.normal[i]) > T(0)) carried = curve.normal[i];
  Vec3<T> last_defined{};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3<T>& t = curve.tangent[i];
    FrameSample<T> s;
    s.position = curve.position[i];
    Vec3<T> u;
    if (norm(curve.normal[i]) > T(0)) {
      u = curve.normal[i];
      if (norm(last_defined) > T(0) && dot(last_defined, u) < T(0)) ++f.normal_flips;
      last_defined = u;
    } else {
      s.defined = false;
      ++f.undefined_count;
      u = perpendicular_part(carried, t);
      if (norm(u) == T(0)) u = least_aligned_axis(t);
    }
    carried = u;
    s.q = frame_quaternion(t, u);
    f.frames.push_back(s);
  }
  if (curve.closed) {
    const Vec3<T> u0 = norm(curve.normal[0]) > T(0) ? curve.normal[0] : column(f.frames[0].q, 1);
    f.end_frame = frame_quaternion(curve.tangent[0], u0);
  }
}

// The tangent halfway from sample i to sample j = i + 1 (wrapping on closed curves), from the
// cubic through the neighbouring tangents (quadratic at the ends of open curves), normalized.
template <class T>
Vec3<T> midpoint_tangent(const CurveSamples<T>& c, std::size_t i) {
  const std::size_t n = c.tangent.size();
  const std::size_t j = (i + 1) % n;
  const bool has_before = c.closed || i > 0, has_after = c.closed || j + 1 < n;
  const Vec3<T>& a = c.tangent[i];
  const Vec3<T>& b = c.tangent[j];
  Vec3<T> m;
  if (has_before && has_after) {
    m = (a + b) * T(9) - c.tangent[(i + n - 1) % n] - c.tangent[(j + 1) % n];
  } else if (has_after) {
    m = a * T(3) + b * T(6) - c.tangent[(j + 1) % n];
  } else if (has_before) {
    m = a * T(6) + b * T(3) - c.tangent[(i + n - 1) % n];
  } else {
    m = a + b;
  }
  const T len = norm(m);
  return len > T(0) ? m / len : a;
}

// One transport step of frame q from sample i to sample j = i + 1. Hanson and Ma's step is the
// minimal rotation r₁ taking T_i to T_j; its error is the area between the tangent indicatrix'
// arc and its great-circle chord, ≈ τκ²h³/12. Going through the midpoint tangent (r₂) quarters
// that error, so Richardson's extrapolation r = R(T_j, 4δ/3) r₁, δ the turn about T_j from r₁ to
// r₂, makes the step fourth order. `refine` = false gives the plain Hanson–Ma step.
template <class T>
Quat<T> transport(const CurveSamples<T>& c, std::size_t i, const Quat<T>& q, bool refine) {
  const std::size_t j = (i + 1) % c.tangent.size();
  const Vec3<T>& a = c.tangent[i];
  const Vec3<T>& b = c.tangent[j];
  const Vec3<T> u = column(q, 1);
  const Quat<T> r1 = minimal_rotation(a, b, u);
  if (!refine) return normalized(r1 * q);
  const Vec3<T> m = midpoint_tangent(c, i);
  const Quat<T> r2 = minimal_rotation(m, b, rotate(minimal_rotation(a, m, u), u)) * minimal_rotation(a, m, u);
  const Vec3<T> u1 = rotate(r1, u), u2 = rotate(r2, u);
  const T delta = std::atan2(dot(cross(u1, u2), b), dot(u1, u2));
  const Quat<T> twist = Quat<T>::from_scalar_vector(std::cos(T(2) / T(3) * delta), b * std::sin(T(2) / T(3) * delta));
  return normalized(twist * r1 * q);
}

template <class T>
void parallel_transport(const CurveSamples<T>& curve, const FrameOptions<T>& options, FrameFamily<T>& f) {
  const std::size_t n = curve.position.size();
  Quat<T> q = frame_quaternion(curve.tangent[0], start_normal(curve, options));
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) q = transport(curve, i - 1, q, options.refine);
    f.frames.push_back(FrameSample<T>{curve.position[i], q, true});
  }
  if (curve.closed) f.end_frame = transport(curve, n - 1, q, options.refine);
}

template <class T>
void double_reflection(const CurveSamples<T>& curve, const FrameOptions<T>& options, FrameFamily<T>& f) {
  const std::size_t n = curve.position.size();
  Vec3<T> r = start_normal(curve, options);
  auto step = [&](std::size_t i, std::size_t j) {
    // Wang, Jüttler, Zheng and Liu 2008, Algorithm 1: reflect in the bisector plane of the chord,
    // then in the plane that takes the reflected tangent to the next one.
    const Vec3<T> v1 = curve.position[j] - curve.position[i];
    const T c1 = dot(v1, v1);
    const Vec3<T> r_l = r - v1 * (T(2) / c1 * dot(v1, r));
    const Vec3<T> t_l = curve.tangent[i] - v1 * (T(2) / c1 * dot(v1, curve.tangent[i]));
    const Vec3<T> v2 = curve.tangent[j] - t_l;
    const T c2 = dot(v2, v2);
    Vec3<T> next = c2 > T(0) ? r_l - v2 * (T(2) / c2 * dot(v2, r_l)) : r_l;
    return perpendicular_part(next, curve.tangent[j]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) r = step(i - 1, i);
    f.frames.push_back(FrameSample<T>{curve.position[i], frame_quaternion(curve.tangent[i], r), true});
  }
  if (curve.closed) f.end_frame = frame_quaternion(curve.tangent[0], step(n - 1, 0));
}

}  // namespace

std::string_view to_string(FrameKind kind) noexcept { return kFrameNames[std::size_t(kind)]; }

FrameKind parse_frame_kind(std::string_view name) {
  for (std::size_t i = 0; i < kFrameNames.size(); ++i)
    if (kFrameNames[i] == name) return FrameKind(i);
  throw Error("unknown frame '" + std::string(name) + "' (use one of frenet, parallel, rmf)");
}

std::string_view to_string(QuaternionClosure closure) noexcept {
  switch (closure) {
    case QuaternionClosure::kCloses: return "closes";
    case QuaternionClosure::kEndsAtAntipode: return "ends at -q0";
    case QuaternionClosure::kOpen: break;
  }
  return "open";
}

template <class T>
FrameFamily<T> compute_frames(const CurveSamples<T>& curve, FrameKind kind, const FrameOptions<T>& options) {
  if (curve.position.size() < 2) throw Error("frames: need at least 2 samples, got " + std::to_string(curve.position.size()));
  FrameFamily<T> f;
  f.kind = kind;
  f.closed_curve = curve.closed;
  switch (kind) {
    case FrameKind::kFrenet: frenet(curve, f); break;
    case FrameKind::kParallelTransport: parallel_transport(curve, options, f); break;
    case FrameKind::kRotationMinimizing: double_reflection(curve, options, f); break;
  }
  const std::size_t n = f.frames.size();
  // Sign continuity: each quaternion on the side of its predecessor.
  for (std::size_t i = 1; i < n; ++i)
    if (dot(f.frames[i - 1].q, f.frames[i].q) < T(0)) f.frames[i].q = -f.frames[i].q;
  if (!curve.closed) return f;
  if (dot(f.frames[n - 1].q, f.end_frame) < T(0)) f.end_frame = -f.end_frame;
  if (kind != FrameKind::kFrenet) {
    const Vec3<T> t0 = curve.tangent[0], u0 = column(f.frames[0].q, 1), u_end = column(f.end_frame, 1);
    f.holonomy = std::atan2(dot(cross(u0, u_end), t0), dot(u0, u_end));
    if (options.close) {
      // A turn about the frame's own T (its body x axis) of −holonomy·i/n at sample i.
      for (std::size_t i = 0; i < n; ++i)
        f.frames[i].q = f.frames[i].q * exp_map(Vec3<T>{{-f.holonomy * T(i) / T(n) / T(2), T(0), T(0)}});
      f.end_frame = f.end_frame * exp_map(Vec3<T>{{-f.holonomy / T(2), T(0), T(0)}});
      f.holonomy_corrected = true;
    }
  }
  // The frame comes back when the end frame is q_0 or −q_0 as a rotation.
  const T back = rotation_angle(f.frames[0].q, f.end_frame);
  const T tolerance = std::sqrt(std::numeric_limits<T>::epsilon()) * T(16);
  if (back <= tolerance) f.closure = dot(f.frames[0].q, f.end_frame) >= T(0) ? QuaternionClosure::kCloses : QuaternionClosure::kEndsAtAntipode;
  return f;
}

template <class T>
FrameMeasures<T> measure_frames(const FrameFamily<T>& family, const CurveSamples<T>& curve) {
  FrameMeasures<T> m;
  const std::size_t n = family.frames.size();
  if (n != curve.position.size()) throw Error("measure_frames: the family and the curve have different sample counts");
  const std::size_t steps = family.closed_curve ? n : n - 1;
  for (std::size_t i = 0; i < steps; ++i) {
    const std::size_t j = (i + 1) % n;
    const Quat<T>& a = family.frames[i].q;
    const Quat<T>& b = i + 1 < n ? family.frames[j].q : family.end_frame;
    // Twist: the turn about T_j from the parallel transport of frame i to frame j.
    const Quat<T> carried = transport(curve, i, a, true);
    const Vec3<T> u_carried = column(carried, 1), u = column(b, 1);
    m.total_twist += std::atan2(dot(cross(u_carried, u), curve.tangent[j]), dot(u_carried, u));
    const Vec3<T> w = log_map(b * conjugate(a)) * T(2);
    const T chord = norm(curve.position[j] - curve.position[i]);
    const T speed = chord > T(0) ? norm(w) / chord : T(0);
    m.mean_angular_speed += speed / T(steps);
    m.max_angular_speed = std::max(m.max_angular_speed, speed);
    m.quaternion_length += geodesic_distance(a, b);
  }
  return m;
}

template FrameFamily<float> compute_frames(const CurveSamples<float>&, FrameKind, const FrameOptions<float>&);
template FrameFamily<double> compute_frames(const CurveSamples<double>&, FrameKind, const FrameOptions<double>&);
template FrameMeasures<float> measure_frames(const FrameFamily<float>&, const CurveSamples<float>&);
template FrameMeasures<double> measure_frames(const FrameFamily<double>&, const CurveSamples<double>&);

}  // namespace qv
