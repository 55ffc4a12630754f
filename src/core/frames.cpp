#include "quatviz/core/frames.hpp"

#include <array>
#include <cmath>
#include <optional>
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

// Index arithmetic of a curve's samples: closed curves wrap, open ones are only asked inside.
template <class T>
struct Samples {
  const FrameSource<T>& source;
  std::size_t n;
  CurvePoint<T> at(std::ptrdiff_t i) const {
    const auto sn = std::ptrdiff_t(n);
    return source.at(std::size_t(((i % sn) + sn) % sn));
  }
  Vec3<T> tangent(std::ptrdiff_t i) const { return at(i).tangent; }
};

template <class T>
Vec3<T> start_normal(const Samples<T>& c, const FrameOptions<T>& options) {
  const Vec3<T> t0 = c.tangent(0);
  if (options.initial_normal) {
    const Vec3<T>& u = *options.initial_normal;
    if (!std::isfinite(u[0]) || !std::isfinite(u[1]) || !std::isfinite(u[2]))
      throw Error("frames: the initial normal is not finite");
    const Vec3<T> p = perpendicular_part(u, t0);
    if (norm(p) == T(0)) throw Error("frames: the initial normal is parallel to the first tangent (or zero)");
    return p;
  }
  for (std::size_t i = 0; i < c.n; ++i) {
    const Vec3<T> normal = c.at(std::ptrdiff_t(i)).normal;
    if (norm(normal) > T(0)) {
      const Vec3<T> p = perpendicular_part(normal, t0);
      if (norm(p) > T(0)) return p;
      break;
    }
  }
  return least_aligned_axis(t0);
}

// The tangent halfway from sample i to sample j = i + 1 (wrapping on closed curves), from the
// cubic through the neighbouring tangents (quadratic at the ends of open curves), normalized.
template <class T>
Vec3<T> midpoint_tangent(const Samples<T>& c, std::ptrdiff_t i) {
  const auto n = std::ptrdiff_t(c.n);
  const std::ptrdiff_t j = i + 1;
  const bool closed = c.source.closed;
  const bool has_before = closed || i > 0, has_after = closed || j + 1 < n;
  const Vec3<T> a = c.tangent(i), b = c.tangent(j);
  Vec3<T> m;
  if (has_before && has_after) m = (a + b) * T(9) - c.tangent(i - 1) - c.tangent(j + 1);
  else if (has_after) m = a * T(3) + b * T(6) - c.tangent(j + 1);
  else if (has_before) m = a * T(6) + b * T(3) - c.tangent(i - 1);
  else m = a + b;
  const T len = norm(m);
  return len > T(0) ? m / len : a;
}

// One transport step of frame q from sample i to sample j = i + 1. Hanson and Ma's step is the
// minimal rotation r₁ taking T_i to T_j; its error is the area between the tangent indicatrix'
// arc and its great-circle chord, ≈ τκ²h³/12. Going through the midpoint tangent (r₂) quarters
// that error, so Richardson's extrapolation r = R(T_j, 4δ/3) r₁, δ the turn about T_j from r₁ to
// r₂, makes the step fourth order. `refine` = false gives the plain Hanson–Ma step.
template <class T>
Quat<T> transport(const Samples<T>& c, std::ptrdiff_t i, const Quat<T>& q, bool refine) {
  const Vec3<T> a = c.tangent(i), b = c.tangent(i + 1);
  const Vec3<T> u = column(q, 1);
  const Quat<T> r1 = minimal_rotation(a, b, u);
  if (!refine) return normalized(r1 * q);
  const Vec3<T> m = midpoint_tangent(c, i);
  const Quat<T> half = minimal_rotation(a, m, u);
  const Quat<T> r2 = minimal_rotation(m, b, rotate(half, u)) * half;
  const Vec3<T> u1 = rotate(r1, u), u2 = rotate(r2, u);
  const T delta = std::atan2(dot(cross(u1, u2), b), dot(u1, u2));
  const Quat<T> twist = Quat<T>::from_scalar_vector(std::cos(T(2) / T(3) * delta), b * std::sin(T(2) / T(3) * delta));
  return normalized(twist * r1 * q);
}

// The double reflection (Wang, Jüttler, Zheng and Liu 2008, Algorithm 1) of normal r from
// sample i to sample i + 1: reflect in the bisector plane of the chord, then in the plane that
// takes the reflected tangent to the next one.
template <class T>
Vec3<T> double_reflection(const Samples<T>& c, std::ptrdiff_t i, const Vec3<T>& r) {
  const CurvePoint<T> a = c.at(i), b = c.at(i + 1);
  // The reflections are invariant under scaling the chord: scaled to unit range where its square
  // would underflow or overflow.
  Vec3<T> v1 = b.position - a.position;
  if (const int e = detail::unit_range_exponent(v1, v1); e != 0) v1 = detail::scaled_by_power_of_two(v1, -e);
  const T c1 = dot(v1, v1);
  const Vec3<T> r_l = r - v1 * (T(2) / c1 * dot(v1, r));
  const Vec3<T> t_l = a.tangent - v1 * (T(2) / c1 * dot(v1, a.tangent));
  const Vec3<T> v2 = b.tangent - t_l;
  const T c2 = dot(v2, v2);
  const Vec3<T> next = c2 > T(0) ? r_l - v2 * (T(2) / c2 * dot(v2, r_l)) : r_l;
  return perpendicular_part(next, b.tangent);
}

// Computes the frames in order, calling emit(i, frame) for each (after the sign continuity).
// The summary's end frame is the frame carried once around (closed curves).
template <class T>
FrameSummary<T> run_frames(const Samples<T>& c, FrameKind kind, const FrameOptions<T>& options, std::optional<T> spread,
                           const std::function<void(std::size_t, const FrameSample<T>&)>& emit) {
  FrameSummary<T> s;
  const std::size_t n = c.n;
  Quat<T> previous{};
  Vec3<T> carried{}, last_defined{}, r{};
  if (kind == FrameKind::kFrenet) {
    // Before the first defined normal, carry the first one backwards (or any perpendicular).
    for (std::size_t i = 0; i < n && norm(carried) == T(0); ++i) {
      const Vec3<T> normal = c.at(std::ptrdiff_t(i)).normal;
      if (norm(normal) > T(0)) carried = normal;
    }
  } else {
    r = start_normal(c, options);
  }
  Quat<T> q = kind == FrameKind::kFrenet ? Quat<T>{} : frame_quaternion(c.tangent(0), r);
  for (std::size_t i = 0; i < n; ++i) {
    const auto si = std::ptrdiff_t(i);
    const CurvePoint<T> p = c.at(si);
    FrameSample<T> f;
    f.position = p.position;
    if (kind == FrameKind::kFrenet) {
      Vec3<T> u;
      if (norm(p.normal) > T(0)) {
        u = p.normal;
        if (norm(last_defined) > T(0) && dot(last_defined, u) < T(0)) ++s.normal_flips;
        last_defined = u;
      } else {
        f.defined = false;
        ++s.undefined_count;
        u = perpendicular_part(carried, p.tangent);
        if (norm(u) == T(0)) u = least_aligned_axis(p.tangent);
      }
      carried = u;
      q = frame_quaternion(p.tangent, u);
    } else if (i > 0) {
      if (kind == FrameKind::kParallelTransport) {
        q = transport(c, si - 1, q, options.refine);
      } else {
        r = double_reflection(c, si - 1, r);
        q = frame_quaternion(p.tangent, r);
      }
    }
    if (i > 0 && dot(previous, q) < T(0)) q = -q;
    if (i == 0) s.first_frame = q;
    previous = q;
    f.q = q;
    // Spreading the holonomy: a turn about the frame's own T (its body x axis) of −holonomy·i/n.
    if (spread) f.q = f.q * exp_map(Vec3<T>{{-*spread * T(i) / T(n) / T(2), T(0), T(0)}});
    emit(i, f);
  }
  if (!c.source.closed) return s;
  const auto last = std::ptrdiff_t(n - 1);
  Quat<T> end;
  if (kind == FrameKind::kFrenet) {
    const CurvePoint<T> p0 = c.at(0);
    end = frame_quaternion(p0.tangent, norm(p0.normal) > T(0) ? p0.normal : column(s.first_frame, 1));
  } else if (kind == FrameKind::kParallelTransport) {
    end = transport(c, last, q, options.refine);
  } else {
    end = frame_quaternion(c.tangent(0), double_reflection(c, last, r));
  }
  if (dot(previous, end) < T(0)) end = -end;
  s.end_frame = end;
  if (kind != FrameKind::kFrenet) {
    const Vec3<T> t0 = c.tangent(0), u0 = column(s.first_frame, 1), u_end = column(end, 1);
    s.holonomy = std::atan2(dot(cross(u0, u_end), t0), dot(u0, u_end));
  }
  return s;
}

// Fills in the closure of a closed curve's summary from its first and end frames.
template <class T>
void classify_closure(FrameSummary<T>& s) {
  const T back = rotation_angle(s.first_frame, s.end_frame);
  const T tolerance = std::sqrt(std::numeric_limits<T>::epsilon()) * T(16);
  if (back <= tolerance)
    s.closure = dot(s.first_frame, s.end_frame) >= T(0) ? QuaternionClosure::kCloses : QuaternionClosure::kEndsAtAntipode;
}

// A FrameSource over samples held in memory.
template <class T>
FrameSource<T> memory_source(const CurveSamples<T>& c) {
  FrameSource<T> s;
  s.count = c.position.size();
  s.closed = c.closed;
  s.at = [&c](std::size_t i) { return CurvePoint<T>{c.position[i], c.tangent[i], c.normal[i], c.curvature[i]}; };
  return s;
}

}  // namespace

std::string_view to_string(FrameKind kind) noexcept { return kFrameNames[std::size_t(kind)]; }

FrameKind parse_frame_kind(std::string_view name) { return FrameKind(detail::parse_name(kFrameNames, name, "frame")); }

std::string_view to_string(QuaternionClosure closure) noexcept {
  switch (closure) {
    case QuaternionClosure::kCloses: return "closes";
    case QuaternionClosure::kEndsAtAntipode: return "ends at -q0";
    case QuaternionClosure::kOpen: break;
  }
  return "open";
}

template <class T>
FrameSummary<T> stream_frames(const FrameSource<T>& source, FrameKind kind, const FrameOptions<T>& options,
                              const std::function<void(std::size_t, const FrameSample<T>&)>& emit) {
  if (source.count < 2) throw Error("frames: need at least 2 samples, got " + std::to_string(source.count));
  const Samples<T> c{source, source.count};
  const bool correct = source.closed && options.close && kind != FrameKind::kFrenet;
  FrameSummary<T> s;
  if (!correct) {
    s = run_frames<T>(c, kind, options, std::nullopt, emit);
  } else {
    // The correction needs the holonomy, known only once around: a first pass measures it, a
    // second emits the frames with the twist spread over them.
    s = run_frames<T>(c, kind, options, std::nullopt, [](std::size_t, const FrameSample<T>&) {});
    run_frames<T>(c, kind, options, s.holonomy, emit);
    s.end_frame = s.end_frame * exp_map(Vec3<T>{{-s.holonomy / T(2), T(0), T(0)}});
    s.holonomy_corrected = true;
  }
  if (source.closed) classify_closure(s);
  return s;
}

template <class T>
FrameFamily<T> compute_frames(const CurveSamples<T>& curve, FrameKind kind, const FrameOptions<T>& options) {
  FrameFamily<T> f;
  f.kind = kind;
  f.closed_curve = curve.closed;
  f.frames.reserve(curve.position.size());
  const FrameSummary<T> s =
      stream_frames<T>(memory_source(curve), kind, options, [&f](std::size_t, const FrameSample<T>& frame) { f.frames.push_back(frame); });
  f.end_frame = s.end_frame;
  f.holonomy = s.holonomy;
  f.holonomy_corrected = s.holonomy_corrected;
  f.closure = s.closure;
  f.undefined_count = s.undefined_count;
  f.normal_flips = s.normal_flips;
  return f;
}

template <class T>
FrameMeasures<T> measure_frames(const FrameFamily<T>& family, const CurveSamples<T>& curve) {
  FrameMeasures<T> m;
  const std::size_t n = family.frames.size();
  if (n != curve.position.size()) throw Error("measure_frames: the family and the curve have different sample counts");
  const FrameSource<T> source = memory_source(curve);
  const Samples<T> c{source, n};
  const std::size_t steps = family.closed_curve ? n : n - 1;
  for (std::size_t i = 0; i < steps; ++i) {
    const std::size_t j = (i + 1) % n;
    const Quat<T>& a = family.frames[i].q;
    const Quat<T>& b = i + 1 < n ? family.frames[j].q : family.end_frame;
    // Twist: the turn about T_j from the parallel transport of frame i to frame j.
    const Quat<T> carried = transport(c, std::ptrdiff_t(i), a, true);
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

#define QV_INSTANTIATE_FRAMES(T)                                                                          \
  template FrameSummary<T> stream_frames(const FrameSource<T>&, FrameKind, const FrameOptions<T>&,        \
                                         const std::function<void(std::size_t, const FrameSample<T>&)>&); \
  template FrameFamily<T> compute_frames(const CurveSamples<T>&, FrameKind, const FrameOptions<T>&);      \
  template FrameMeasures<T> measure_frames(const FrameFamily<T>&, const CurveSamples<T>&);
QV_INSTANTIATE_FRAMES(float)
QV_INSTANTIATE_FRAMES(double)

}  // namespace qv
