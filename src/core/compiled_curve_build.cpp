// The compiled track's construction: each segment of a QuatCurve reduced to the fused kernels'
// constants (the sphere space's cubic pyramids of slerps, the exponential-map spaces) and, for
// float tracks, fitted polynomials checked by the kernel itself. The sampling is
// compiled_curve.cpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/exp_log.hpp"
#include "compiled_track.hpp"

namespace qv {

namespace {

// Reduces a batched segment to the fused kernel's constants (batch.hpp); not usable where the
// kernel's polynomials do not reach: a level-1 arc longer than π/2 (a raw path), or level-1
// nodes that extrapolate beyond one step (usable false).
template <class T>
kernels::CubicSegmentConstants<T> fused_constants(const std::array<Quat<T>, 3>& start, const std::array<Quat<T>, 3>& end,
                                                 T x_begin, const std::array<T, 6>& scale,
                                                 const std::array<T, 6>& shift, bool usable, QuatPath path, T x_lo,
                                                 T x_hi) {
  kernels::CubicSegmentConstants<T> c;
  if (!usable) return c;
  constexpr double kQuarterTurn = 1.57079632679489661923;
  for (std::size_t j = 0; j < 3; ++j) {
    const Quat<double> s = quat_cast<double>(start[j]);
    Quat<double> e = quat_cast<double>(end[j]);
    if (path == QuatPath::kShortest && dot(s, e) < 0) e = -e;
    const Quat<double> sum = s + e, diff = e - s;
    const double sum_norm = norm(sum), diff_norm = norm(diff);
    // The angle from the chord and its complement: accurate at both ends.
    const double angle = 2 * std::atan2(diff_norm, sum_norm);
    if (!(angle <= kQuarterTurn * (1 + 1e-12))) return c;
    const Quat<double> mid = sum * (1 / sum_norm);
    const Quat<double> perp = diff_norm > 0 ? diff * (1 / diff_norm) : Quat<double>{0, 0, 0, 0};
    const double m[4] = {mid.w, mid.x, mid.y, mid.z}, p[4] = {perp.w, perp.x, perp.y, perp.z};
    for (int i = 0; i < 4; ++i) c.mid[j][i] = T(m[i]), c.perp[j][i] = T(p[i]);
    c.angle[j] = T(angle);
  }
  for (std::size_t j = 0; j < 6; ++j) c.scale[j] = scale[j], c.shift[j] = shift[j];
  c.x_begin = x_begin;
  c.x_lo = x_lo;
  c.x_hi = x_hi;
  c.shortest = path == QuatPath::kShortest;
  c.usable = true;
  return c;
}

// The cubic a + bσ + cσ² + dσ³ through f at σ = 0, 1/3, 2/3, 1 (Newton's forward differences,
// then expanded).
std::array<double, 4> cubic_through(const std::array<double, 4>& f) {
  const double d1 = f[1] - f[0], d2 = f[2] - 2 * f[1] + f[0], d3 = f[3] - 3 * f[2] + 3 * f[1] - f[0];
  // f(σ) = f0 + d1·u + d2·u(u−1)/2 + d3·u(u−1)(u−2)/6 with u = 3σ.
  const double a = f[0];
  const double b = 3 * (d1 - d2 / 2 + d3 / 3);
  const double c = 9 * (d2 / 2 - d3 / 2);
  const double d = 27 * (d3 / 6);
  return {a, b, c, d};
}

double cubic_value(const std::array<double, 4>& p, double sigma) {
  return ((p[3] * sigma + p[2]) * sigma + p[1]) * sigma + p[0];
}

// A fused kernel's constants in double (the values as they are, no clamp): the reference the
// segment polynomials are fitted to, evaluated by the double kernels.
template <class T>
kernels::CubicSegmentConstants<double> widened(const kernels::CubicSegmentConstants<T>& c) {
  kernels::CubicSegmentConstants<double> d;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 4; ++i) d.mid[j][i] = c.mid[j][i], d.perp[j][i] = c.perp[j][i];
    d.angle[j] = c.angle[j];
  }
  for (int j = 0; j < 6; ++j) d.scale[j] = c.scale[j], d.shift[j] = c.shift[j];
  d.x_begin = c.x_begin;
  d.x_lo = -std::numeric_limits<double>::infinity(), d.x_hi = std::numeric_limits<double>::infinity();
  d.shortest = c.shortest;
  d.usable = c.usable;
  return d;
}

template <class T>
kernels::ExpSegmentConstants<double> widened(const kernels::ExpSegmentConstants<T>& c) {
  kernels::ExpSegmentConstants<double> d;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) d.poly[j][i] = c.poly[j][i];
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 4; ++i) d.k[j][i] = c.k[j][i];
  d.x_begin = c.x_begin, d.inv_span = c.inv_span;
  d.x_lo = -std::numeric_limits<double>::infinity(), d.x_hi = std::numeric_limits<double>::infinity();
  d.cumulative = c.cumulative;
  d.usable = c.usable;
  return d;
}

}  // namespace

template <class T>
kernels::ExpSegmentConstants<T> CompiledCurve<T>::Track::exp_segment_constants(std::size_t k, T x_lo, T x_hi) const {
  kernels::ExpSegmentConstants<T> c;
  const std::pair<T, T> span = curve.segment_span(k);
  const T x0 = span.first, x1 = span.second;
  if (!(x1 > x0)) return c;
  // The fitted polynomials must reproduce the construction (tolerance) and keep every angle
  // within the series' reach (batch_segment_kernels.inl: |u| ≤ 2; 1.9 leaves room for rounding).
  const double tolerance = sizeof(T) == 4 ? 1e-5 : 1e-11, reach = 1.9;
  c.x_begin = x0;
  c.inv_span = T(1) / (x1 - x0);
  c.x_lo = x_lo;
  c.x_hi = x_hi;
  // The fitted values are the construction evaluated in double, at the pyramid parameter computed
  // from σ in double: through a global x rounded to T they carried that x's rounding (4e-6 of a
  // segment at x ≈ 36 in float), and through the float pyramid its weights' (1e-4 at t ≈ 1000
  // on a timed track, which no fit passed), both of which the fits took in.
  auto s_of = [&](const auto& spline, double sigma) {
    const auto& segment = spline.segment(k);
    return double(segment.s_begin) + sigma * (double(x1) - double(x0)) * double(segment.s_per_x);
  };
  // values(σ) gives the three polynomials' target values at σ.
  auto fit = [&](auto values) {
    std::array<std::array<double, 4>, 3> f{};
    for (int i = 0; i < 4; ++i) {
      const std::array<double, 3> v = values(i / 3.0);
      for (int j = 0; j < 3; ++j) f[std::size_t(j)][std::size_t(i)] = v[std::size_t(j)];
    }
    std::array<std::array<double, 4>, 3> poly{};
    for (std::size_t j = 0; j < 3; ++j) poly[j] = cubic_through(f[j]);
    for (double sigma : {1.0 / 6, 0.5, 5.0 / 6}) {
      const std::array<double, 3> v = values(sigma);
      for (std::size_t j = 0; j < 3; ++j)
        if (!(std::abs(cubic_value(poly[j], sigma) - v[j]) <= tolerance * (1 + std::abs(v[j])))) return false;
    }
    for (int i = 0; i <= 32; ++i) {
      double squares = 0;
      for (std::size_t j = 0; j < 3; ++j) {
        const double p = cubic_value(poly[j], i / 32.0);
        squares += p * p;
        if (c.cumulative && !(std::abs(p) <= reach)) return false;
      }
      if (!c.cumulative && !(std::sqrt(squares) <= reach)) return false;
    }
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t i = 0; i < 4; ++i) c.poly[j][i] = T(poly[j][i]);
    return true;
  };
  auto store = [&](int index, const Quat<double>& q) {
    c.k[index][0] = T(q.w), c.k[index][1] = T(q.x), c.k[index][2] = T(q.y), c.k[index][3] = T(q.z);
  };
  if (cumulative()) {
    const auto& spline = *sphere();
    const auto& segment = spline.segment(k);
    const auto pts = spline.segment_points(k);
    if (pts.size() < 2 || pts.size() > 4) return c;
    c.cumulative = true;
    std::array<double, 3> theta{};
    std::array<Quat<double>, 3> axis{Quat<double>{0, 0, 0, 0}, Quat<double>{0, 0, 0, 0}, Quat<double>{0, 0, 0, 0}};
    for (std::size_t j = 1; j < pts.size(); ++j) {
      const Vec3<T>& w = Access::omegas(curve)[segment.first + j];
      const double t = std::sqrt(double(w[0]) * w[0] + double(w[1]) * w[1] + double(w[2]) * w[2]);
      theta[j - 1] = t;
      if (t > 0) axis[j - 1] = Quat<double>{0, w[0] / t, w[1] / t, w[2] / t};
    }
    const Pyramid<double> pyramid = segment.pyramid.template cast<double>();
    std::array<Jet<double>, 4> weights{};
    const auto angles = [&](double sigma) {
      pyramid_weights(pyramid, s_of(spline, sigma), std::span<Jet<double>>(weights.data(), pts.size()));
      std::array<double, 3> u{};
      double tail = 0;
      for (std::size_t j = pts.size(); j-- > 1;) {
        tail += weights[j].v;
        u[j - 1] = theta[j - 1] * tail;
      }
      return u;
    };
    if (!fit(angles)) return c;
    const Quat<double> x_first = quat_cast<double>(pts[0]);
    for (int abc = 0; abc < 8; ++abc) {
      Quat<double> q = x_first;
      for (int j = 0; j < 3; ++j)
        if (abc & (4 >> j)) q = q * axis[std::size_t(j)];
      store(abc, q);
    }
  } else {
    c.cumulative = false;
    const Pyramid<double> pyramid = base()->segment(k).pyramid.template cast<double>();
    std::vector<Vec3<double>> pts;
    for (const Vec3<T>& p : base()->segment_points(k)) pts.push_back(Vec3<double>{{double(p[0]), double(p[1]), double(p[2])}});
    const auto logs = [&](double sigma) {
      const Vec3<double> v =
          evaluate_pyramid(pyramid, std::span<const Vec3<double>>(pts), s_of(*base(), sigma), Lerp<Vec3<double>>{});
      return std::array<double, 3>{v[0], v[1], v[2]};
    };
    if (!fit(logs)) return c;
    store(0, quat_cast<double>(Access::base_point(curve)));
  }
  c.usable = true;
  return c;
}

template <class T>
kernels::PolySegmentConstants<T> CompiledCurve<T>::Track::fit_piece(std::size_t k, T x0, T x1, T x_lo, T x_hi) const {
  kernels::PolySegmentConstants<T> c;
  const bool sphere_fused = !cubic_segments.empty();
  // The sphere space's pyramids have a reference whether their fused kernel takes every
  // parameter or not (the construction in double, below); the exponential-map spaces need theirs.
  if (!sphere_fused && !exp_segments[k].usable) return c;
  if (!(x1 > x0)) return c;
  const T scale = T(2) / (x1 - x0);
  if (!std::isfinite(scale)) return c;
  // The reference: the fused kernel's constants evaluated in double, at kNodes Chebyshev nodes
  // (to fit) and kChecks float parameters evenly across the segment (to check), in one call.
  constexpr int kNodes = kernels::kPolyMaxDegree + 1, kChecks = 33;
  static_assert(kNodes + kChecks <= 64, "one word of fallback marks");
  constexpr double kPi = 3.14159265358979323846;
  // The largest distance |p − q| on R^4 a fit may keep: with the reference's own 1e-7 or so
  // from the construction, inside the batched sampling's 1e-6 rad.
  constexpr double kTolerance = 2.5e-7;
  // cosines[n][j] = cos(π j (n + ½)/kNodes) = T_j at node n: the nodes (j = 1) and the transform.
  static const auto cosines = [] {
    std::array<std::array<double, kNodes>, kNodes> table{};
    for (int n = 0; n < kNodes; ++n)
      for (int j = 0; j < kNodes; ++j) table[std::size_t(n)][std::size_t(j)] = std::cos(kPi * j * (n + 0.5) / kNodes);
    return table;
  }();
  // powers[j][m]: the coefficient of t^m in T_j (T_{j+1} = 2t T_j − T_{j−1}).
  static const auto powers = [] {
    std::array<std::array<double, kNodes>, kNodes> p{};
    p[0][0] = 1, p[1][1] = 1;
    for (std::size_t j = 2; j < kNodes; ++j)
      for (std::size_t m = 0; m <= j; ++m) p[j][m] = (m > 0 ? 2 * p[j - 1][m - 1] : 0.0) - p[j - 2][m];
    return p;
  }();
  std::array<double, kNodes + kChecks> xr{};
  std::array<T, kChecks> xc{};
  for (int i = 0; i < kNodes; ++i) xr[std::size_t(i)] = double(x0) + (cosines[std::size_t(i)][1] + 1) / double(scale);
  for (int i = 0; i < kChecks; ++i) {
    xc[std::size_t(i)] = i == kChecks - 1 ? x1 : T(double(x0) + (double(x1) - double(x0)) * i / (kChecks - 1));
    xr[std::size_t(kNodes + i)] = double(xc[std::size_t(i)]);
  }
  std::array<double, 4 * (kNodes + kChecks)> ref{};
  std::uint64_t marks[1] = {0};
  if (sphere_fused && cubic_segments[k].usable)
    kernels::sample_cubic_segment(widened(cubic_segments[k]), xr.data(), ref.data(), xr.size(), SlerpMode::kExact, marks);
  else if (sphere_fused)
    marks[0] = ~std::uint64_t(0);
  else
    kernels::sample_exp_segment(widened(exp_segments[k]), xr.data(), ref.data(), xr.size(), marks);
  // A node parameter may round outside [0, 1] at the segment's very ends (timed knots), where
  // the double kernel marks the sample: those two checks are left out (the truncation estimate
  // below covers the ends). A sphere-space pyramid the fused kernel does not take everywhere (a
  // node's arc over a quarter turn: large steps between keys) takes its reference from the
  // construction itself in double; elsewhere a mark refuses the fit.
  const std::uint64_t ends = std::uint64_t(1) << kNodes | std::uint64_t(1) << (kNodes + kChecks - 1);
  if ((marks[0] & ~ends) != 0) {
    if (!sphere_fused) return c;
    construction_in_double(k, xr, ref);
    marks[0] = 0;
  }
  for (std::size_t i = 0; i < ref.size(); ++i)
    if (!(marks[0] >> (i / 4) & 1u) && !std::isfinite(ref[i])) return c;
  // Chebyshev coefficients of each component through the nodes.
  std::array<std::array<double, kNodes>, 4> cheb{};
  for (int i = 0; i < 4; ++i) {
    // Node by node, all coefficients at once (independent sums).
    for (int n = 0; n < kNodes; ++n)
      for (int j = 0; j < kNodes; ++j)
        cheb[std::size_t(i)][std::size_t(j)] += ref[std::size_t(4 * n + i)] * cosines[std::size_t(n)][std::size_t(j)];
    for (int j = 0; j < kNodes; ++j) cheb[std::size_t(i)][std::size_t(j)] *= (j == 0 ? 1.0 : 2.0) / kNodes;
  }
  // tail[d]: the sum of the coefficient norms above degree d, an estimate of its truncation.
  std::array<double, kNodes + 1> tail{};
  for (int j = kNodes; j-- > 0;) {
    double sq = 0;
    for (int i = 0; i < 4; ++i) sq += cheb[std::size_t(i)][std::size_t(j)] * cheb[std::size_t(i)][std::size_t(j)];
    tail[std::size_t(j)] = tail[std::size_t(j + 1)] + std::sqrt(sq);
  }
  for (int degree = 3; degree <= kernels::kPolyMaxDegree; ++degree) {
    if (!(tail[std::size_t(degree + 1)] <= 0.4 * kTolerance)) continue;
    // The truncated series in powers of t, rounded to T.
    for (int i = 0; i < 4; ++i)
      for (int m = 0; m <= kernels::kPolyMaxDegree; ++m) {
        double sum = 0;
        for (int j = m; j <= degree; ++j) sum += cheb[std::size_t(i)][std::size_t(j)] * powers[std::size_t(j)][std::size_t(m)];
        c.coef[i][m] = T(sum);
      }
    // The check, by the kernel itself on the active instruction set (its own rounding).
    c.degree = degree;
    c.x_begin = x0, c.scale = scale;
    c.x_lo = -std::numeric_limits<T>::infinity(), c.x_hi = std::numeric_limits<T>::infinity();
    std::array<T, 4 * kChecks> fitted{};
    std::uint64_t outside[1] = {0};
    if constexpr (std::is_same_v<T, float>) {
      // (No check point lies outside the segment; a mark would be a NaN from the fit itself.)
      if (kernels::sample_poly_segment(c, xc.data(), fitted.data(), kChecks, outside)) return kernels::PolySegmentConstants<T>{};
    } else {
      return kernels::PolySegmentConstants<T>{};  // float curves only (the constructor's choice)
    }
    bool good = true;
    for (int n = 0; n < kChecks && good; ++n) {
      if (marks[0] >> (kNodes + n) & 1u) continue;
      double sq = 0;
      for (int i = 0; i < 4; ++i) {
        const double e = double(fitted[std::size_t(4 * n + i)]) - ref[std::size_t(4 * (kNodes + n) + i)];
        sq += e * e;
      }
      good = std::sqrt(sq) <= kTolerance;
    }
    if (!good) continue;
    c.x_lo = x_lo, c.x_hi = x_hi;
    return c;
  }
  return kernels::PolySegmentConstants<T>{};
}

template <class T>
template <std::size_t N>
void CompiledCurve<T>::Track::construction_in_double(std::size_t k, const std::array<double, N>& xs,
                                                     std::array<double, 4 * N>& out) const {
  for (std::size_t i = 0; i < N; ++i) {
    const Quat<double> q = construction_double(k, xs[i]);
    out[4 * i] = q.w, out[4 * i + 1] = q.x, out[4 * i + 2] = q.y, out[4 * i + 3] = q.z;
  }
}

template <class T>
Quat<double> CompiledCurve<T>::Track::construction_double(std::size_t k, double x) const {
  const auto& spline = *sphere();
  const auto& segment = spline.segment(k);
  const auto keys = spline.segment_points(k);
  std::array<Quat<double>, 4> points;
  if (keys.size() > points.size()) return quat_cast<double>(curve(T(x)));
  for (std::size_t i = 0; i < keys.size(); ++i) points[i] = quat_cast<double>(keys[i]);
  const double s = double(segment.s_begin) + (x - double(segment.x_begin)) * double(segment.s_per_x);
  return evaluate_pyramid(segment.pyramid.template cast<double>(), std::span<const Quat<double>>(points.data(), keys.size()),
                          s, Slerp<Quat<double>>{spline.interpolator().path});
}

template <class T>
Quat<T> CompiledCurve<T>::Track::construction_value(std::size_t k, double x) const {
  return quat_cast<T>(construction_double(k, x));
}

template <class T>
void CompiledCurve<T>::Track::fit_segment(std::size_t k, T x_lo, T x_hi) {
  const auto [x0, x1] = curve.segment_span(k);
  const auto [run_lo, run_hi] = run_bounds(k);
  // Pieces of equal length in x, as few as fit: 1, 2, 4, … kMaxPieces (a segment between keys
  // 90°–180° apart needs more than degree 11 over its whole span, and a fraction of it far less).
  std::vector<kernels::PolySegmentConstants<T>> fits;
  for (std::size_t count = 1; count <= kMaxPieces; count *= 2) {
    fits.clear();
    for (std::size_t j = 0; j < count; ++j) {
      const T p0 = j == 0 ? x0 : T(double(x0) + (double(x1) - double(x0)) * double(j) / double(count));
      const T p1 = j + 1 == count ? x1 : T(double(x0) + (double(x1) - double(x0)) * double(j + 1) / double(count));
      kernels::PolySegmentConstants<T> c = fit_piece(k, p0, p1, x_lo, x_hi);
      if (c.degree == 0) break;
      c.run_lo = j == 0 ? run_lo : p0;
      c.run_hi = j + 1 == count ? run_hi : p1;
      fits.push_back(c);
    }
    if (fits.size() == count) break;
    fits.clear();
  }
  if (fits.empty()) {
    // No fit: one piece with the segment's run bounds, which the evenly spaced sweep finds its
    // samples from.
    kernels::PolySegmentConstants<T> unfitted;
    unfitted.run_lo = run_lo, unfitted.run_hi = run_hi;
    fits.push_back(unfitted);
  }
  for (const auto& f : fits) {
    pieces.push_back(f);
    piece_segment.push_back(std::uint32_t(k));
  }
  piece_first.push_back(std::uint32_t(pieces.size()));
}

template <class T>
CompiledCurve<T>::Track::Track(QuatCurve<T> compiled, const CompileOptions& compile_options)
    : curve(std::move(compiled)), options(compile_options) {
  const SplineOptions<T>& so =
      Access::with_spline(curve, [](const auto& spline) -> const SplineOptions<T>& { return spline.options(); });
  const bool pyramid_of_slerps = sphere() && !cumulative() &&
             (so.scheme == SplineScheme::kBezier || so.scheme == SplineScheme::kCatmullRom ||
              so.scheme == SplineScheme::kBSpline || so.scheme == SplineScheme::kKochanekBartels);
  // The fused kernels clamp x to the domain first, or (extrapolating) not at all.
  const bool clamp = curve.options().outside == OutsideRange::kClamp;
  const T inf = std::numeric_limits<T>::infinity();
  const T x_lo = clamp ? curve.domain_begin() : -inf, x_hi = clamp ? curve.domain_end() : inf;
  if (pyramid_of_slerps) {
    const QuatPath path = sphere()->interpolator().path;
    cubic_segments.reserve(sphere()->segment_count());
    for (std::size_t k = 0; k < sphere()->segment_count(); ++k) {
      const BatchedSegment g = batched_segment(k);
      cubic_segments.push_back(fused_constants(g.start, g.end, g.x_begin, g.scale, g.shift, g.usable, path, x_lo, x_hi));
    }
  }
  if (cumulative() || base()) {
    const std::size_t segments = curve.segment_count();
    exp_segments.reserve(segments);
    for (std::size_t k = 0; k < segments; ++k) exp_segments.push_back(exp_segment_constants(k, x_lo, x_hi));
  }
  if (std::is_same_v<T, float> && options.fit_polynomials && (!cubic_segments.empty() || !exp_segments.empty())) {
    const std::size_t segments = curve.segment_count();
    pieces.reserve(segments);
    piece_first.reserve(segments + 1);
    piece_first.push_back(0);
    for (std::size_t k = 0; k < segments; ++k) fit_segment(k, x_lo, x_hi);
  }
}

template <class T>
std::pair<T, T> CompiledCurve<T>::Track::run_bounds(std::size_t k) const noexcept {
  const auto [x0, x1] = curve.segment_span(k);
  const bool clamp = curve.options().outside == OutsideRange::kClamp;
  const T inf = std::numeric_limits<T>::infinity();
  return {clamp && x0 <= curve.domain_begin() ? -inf : x0, clamp && x1 >= curve.domain_end() ? inf : x1};
}

template <class T>
SegmentPath CompiledCurve<T>::Track::segment_path(std::size_t k) const noexcept {
  if (k >= curve.segment_count()) return SegmentPath::kEvaluate;
  if (fitted_degree(k) != 0) return SegmentPath::kFitted;
  if (!cubic_segments.empty()) {
    if (cubic_segments[k].usable) return SegmentPath::kFused;
    return batched_segment(k).usable ? SegmentPath::kSlerpBatches : SegmentPath::kEvaluate;
  }
  if (!exp_segments.empty() && exp_segments[k].usable) return SegmentPath::kFused;
  return SegmentPath::kEvaluate;
}

template <class T>
typename CompiledCurve<T>::Track::BatchedSegment CompiledCurve<T>::Track::batched_segment(std::size_t k) const {
  const auto& spline = *sphere();
  const auto& g = spline.segment(k);
  const auto& pyr = g.pyramid;
  const auto pts = spline.segment_points(k);
  BatchedSegment b;
  b.usable = true;
  b.x_begin = g.x_begin;
  const int levels[6][2] = {{1, 0}, {1, 1}, {1, 2}, {2, 0}, {2, 1}, {3, 0}};
  for (std::size_t j = 0; j < 6; ++j) {
    // f = (s − a)/(b − a) with s = s_begin + (x − x_begin)·s_per_x, as x·scale + shift.
    const auto n = pyr.node(levels[j][0], levels[j][1]);
    const T inv = T(1) / (n.b - n.a);
    b.scale[j] = g.s_per_x * inv;
    b.shift[j] = (g.s_begin - n.a) * inv;
    if (j < 3) {
      // A level-1 node whose f stays in [m, m + 1] over the segment is the slerp between its
      // points at f = m and m + 1 (Catmull-Rom's t ± 1 become interpolations). One whose f
      // spans more (non-uniform knots) is the slerp between its points at the ends of that
      // span, the parameter rescaled; usable while that arc is within a quarter turn on S^3,
      // where the shortest path between its ends is the arc itself — which takes the arc's own
      // angle, (hi − lo) times the key arc's, not the angle between its ends: a span of 5 over
      // keys 1 rad apart on S^3 (knot intervals 0.15 and 0.75) is an arc of 5 rad whose ends are
      // 1.28 rad apart the other way round, and was taken that other way (up to 1.6 rad off).
      const T f_a = (pyr.lo() - n.a) * inv, f_b = (pyr.hi() - n.a) * inv;
      const T lo = std::min(f_a, f_b), hi = std::max(f_a, f_b);
      const T m = std::floor(lo + T(1e-9));
      const Slerp<Quat<T>>& L = spline.interpolator();
      if (hi <= m + T(1) + T(1e-9)) {
        b.start[j] = L(pts[j], pts[j + 1], m);
        b.end[j] = L(pts[j], pts[j + 1], m + T(1));
        b.shift[j] -= m;
      } else {
        b.start[j] = L(pts[j], pts[j + 1], lo);
        b.end[j] = L(pts[j], pts[j + 1], hi);
        const T rescale = T(1) / (hi - lo);
        b.scale[j] *= rescale;
        b.shift[j] = (b.shift[j] - lo) * rescale;
        // The key arc as the interpolator takes it: the short way (half the rotation angle) or
        // the raw one; within a quarter turn, the ends' dot is ≥ 0 as well.
        const T key_arc = L.path == QuatPath::kShortest ? rotation_angle(pts[j], pts[j + 1]) / T(2)
                                                         : geodesic_distance(pts[j], pts[j + 1]);
        if (!((hi - lo) * key_arc <= T(1.57079632679489661923))) b.usable = false;
      }
    }
  }
  return b;
}

#define QV_INSTANTIATE_TRACK_BUILD(T)                                                                            \
  template CompiledCurve<T>::Track::Track(QuatCurve<T>, const CompileOptions&);                                 \
  template kernels::ExpSegmentConstants<T> CompiledCurve<T>::Track::exp_segment_constants(std::size_t, T, T) const; \
  template kernels::PolySegmentConstants<T> CompiledCurve<T>::Track::fit_piece(std::size_t, T, T, T, T) const;      \
  template void CompiledCurve<T>::Track::fit_segment(std::size_t, T, T);                                        \
  template Quat<T> CompiledCurve<T>::Track::construction_value(std::size_t, double) const;                      \
  template Quat<double> CompiledCurve<T>::Track::construction_double(std::size_t, double) const;                \
  template std::pair<T, T> CompiledCurve<T>::Track::run_bounds(std::size_t) const noexcept;                     \
  template SegmentPath CompiledCurve<T>::Track::segment_path(std::size_t) const noexcept;                       \
  template typename CompiledCurve<T>::Track::BatchedSegment CompiledCurve<T>::Track::batched_segment(std::size_t) \
      const;
QV_INSTANTIATE_TRACK_BUILD(float)
QV_INSTANTIATE_TRACK_BUILD(double)
#undef QV_INSTANTIATE_TRACK_BUILD

}  // namespace qv
