#pragma once
/// @file
/// Piecewise curves through (or near) n control points, in any space the interpolator L gives:
/// the notes' plane (Lerp on R^2), sphere (Slerp on S^2) and quaternion (Slerp on S^3) splines
/// are one class. The global parameter x runs over [0, S] with S segments (segment k over
/// [k, k + 1], local t = x − k, the last sample x = S belonging to the last segment at t = 1), or
/// over the key times when the spline is built with times (segment k over its own time span).
///
/// | scheme       | segment k uses                 | ends and S                                       |
/// | ------------ | ------------------------------ | ------------------------------------------------ |
/// | slerp        | p_k → p_{k+1}                  | open S = n−1; closed S = n                       |
/// | bezier       | p_{3k} … p_{3k+3}              | open only; n = 3m + 1, S = m                     |
/// | catmull-rom  | 4 points, runs middle two      | open S = n−3 (p_k…p_{k+3}); extrapolate, clamp   |
/// |              |                                | S = n−1 (p_{k−1}…p_{k+2}, phantom ends); closed S = n |
/// | bspline      | 4 points                       | open S = n−3; closed S = n                        |
/// | decasteljau  | all n points                   | open only; S = 1                                  |
/// | squad, kochanek-bartels | keys p_k → p_{k+1} with inner points from tangents | open = extrapolate S = n−1; clamp S = n−1; closed S = n |
///
/// Phantom end points: "extrapolate" continues p_1 → p_0 along the interpolator's path to
/// L(p_0, p_1, −1) (the great circle on spheres), "clamp" repeats the end point.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "quatviz/core/error.hpp"
#include "quatviz/core/interpolators.hpp"
#include "quatviz/core/pyramid.hpp"

namespace qv {

/// The curve constructions. kMinAccel (the optimizing spline of Barr et al.) and
/// kRotationSpline (the C2 interpolating cubic in rotation vectors, scipy's RotationSpline) are
/// built by QuatCurve (quat_curve.hpp), on quaternions only.
enum class SplineScheme {
  kSlerp,
  kBezier,
  kCatmullRom,
  kBSpline,
  kDeCasteljau,
  kSquad,
  kKochanekBartels,
  kMinAccel,
  kRotationSpline,
};

/// What happens at the first and last control points (see the table above).
enum class SplineEnds { kOpen, kExtrapolate, kClamp, kClosed };

/// Catmull-Rom knot spacing t_{j+1} − t_j = d(p_j, p_{j+1})^α: uniform α = 0, centripetal
/// α = ½, chordal α = 1, d the interpolator's distance (chord on R^n, great-circle angle on S^n).
enum class KnotSpacing { kUniform, kCentripetal, kChordal };

/// The name the command line uses: "slerp", "bezier", "catmull-rom", "bspline", "decasteljau",
/// "squad", "kochanek-bartels", "min-accel", "rotation-spline".
std::string_view to_string(SplineScheme scheme) noexcept;
/// "open", "extrapolate", "clamp", "closed".
std::string_view to_string(SplineEnds ends) noexcept;
/// "uniform", "centripetal", "chordal".
std::string_view to_string(KnotSpacing spacing) noexcept;
/// Parses a scheme name; throws qv::Error naming the string and listing the valid ones.
SplineScheme parse_spline_scheme(std::string_view name);
/// Parses an ends name; throws qv::Error naming the string and listing the valid ones.
SplineEnds parse_spline_ends(std::string_view name);
/// Parses a spacing name; throws qv::Error naming the string and listing the valid ones.
KnotSpacing parse_knot_spacing(std::string_view name);

/// Throws qv::Error, saying what is needed, when n control points cannot make this scheme with
/// these ends (too few points, Bezier's n ≠ 3m + 1, an end condition the scheme does not have).
void check_spline_points(SplineScheme scheme, SplineEnds ends, std::size_t n);

/// The number of segments S of a scheme with these ends over n (valid) control points.
std::size_t spline_segment_count(SplineScheme scheme, SplineEnds ends, std::size_t n) noexcept;

/// The options of a spline.
/// How Kochanek–Bartels and squad tangents follow uneven key times (SplineOptions::uneven_tangents).
enum class UnevenTangents { kKochanekBartels, kCatmullRom };

template <class T>
struct SplineOptions {
  SplineScheme scheme = SplineScheme::kCatmullRom;
  SplineEnds ends = SplineEnds::kOpen;
  KnotSpacing spacing = KnotSpacing::kUniform;  ///< Catmull-Rom without times only
  /// Catmull-Rom without times: any knot exponent α ∈ [0, 1] (the `splines` package's alpha),
  /// t_{j+1} − t_j = d(p_j, p_{j+1})^α; when set it takes the place of `spacing`.
  std::optional<T> alpha;
  T tension = 0, continuity = 0, bias = 0;      ///< Kochanek–Bartels only
  /// Kochanek–Bartels: per-key tension, continuity and bias (the `splines` package's tcb list),
  /// one triple per key, in place of the three above; empty for the same at every key.
  std::vector<std::array<T, 3>> key_tcb;
  /// Kochanek–Bartels and squad built with times: how a key's tangents follow uneven spacing.
  /// Both agree on even keys. kKochanekBartels (the default) scales the even-key tangents by
  /// 2h_k/(h_{k−1}+h_k) out and 2h_{k−1}/(h_{k−1}+h_k) in (their 1984 paper, section 4);
  /// kCatmullRom weights each chord by the other interval, (h_k² c_in + h_{k−1}² c_out) /
  /// (h_{k−1} h_k (h_{k−1}+h_k)) per unit time, the non-uniform Catmull-Rom velocity that the
  /// `splines` package's KochanekBartels uses, so that tension = continuity = bias = 0 gives the
  /// timed Catmull-Rom curve.
  UnevenTangents uneven_tangents = UnevenTangents::kKochanekBartels;
  /// Closed curves built with times: the duration of the whole loop, so the last key's segment
  /// back to the first ends at times[0] + period. Must exceed times.back() − times.front().
  T period = 0;
  /// Closed curves: each time the indices wrap around, the points come back negated. A loop of
  /// rotations whose sign-continuous quaternions end at −q_0 closes this way on S^3 (QuatCurve
  /// sets it when it unflips such a loop).
  bool negate_on_wrap = false;
};

namespace detail {
[[noreturn]] void throw_bad_times(std::size_t key, double time, double previous);
[[noreturn]] void throw_times_too_close(std::size_t key, double time, double previous);
[[noreturn]] void throw_time_overflow(const char* what, double a, double b);
[[noreturn]] void throw_spline_needs_tangents(SplineScheme scheme);

/// Index i of a closed curve's extended sequence as (key, wraps): i = key + wraps·n with key in
/// [0, n); a key reached through an odd number of wraps comes back negated on a negated wrap,
/// and its time is shifted by wraps periods.
struct WrappedIndex {
  std::size_t key;
  std::ptrdiff_t wraps;
};
inline WrappedIndex wrap_index(std::ptrdiff_t i, std::size_t n) noexcept {
  const auto sn = std::ptrdiff_t(n);
  const std::ptrdiff_t key = ((i % sn) + sn) % sn;
  return {std::size_t(key), (i - key) / sn};
}
}  // namespace detail

/// Checks key `key`'s time against the one before it (pass key = 0 for the first, `previous`
/// unused): finite, strictly after it, their difference finite (no overflow in T) with a finite
/// reciprocal (so every segment's parameter map is finite). Throws qv::Error naming the keys.
template <class T>
void check_key_time(std::size_t key, T time, T previous) {
  if (!std::isfinite(time)) detail::throw_bad_times(key, double(time), double(previous));
  if (key == 0) return;
  if (!(time > previous)) detail::throw_bad_times(key, double(time), double(previous));
  const T d = time - previous;
  if (!std::isfinite(d)) detail::throw_time_overflow("the interval between neighbouring keys", double(previous), double(time));
  if (!std::isfinite(T(1) / d)) detail::throw_times_too_close(key, double(time), double(previous));
}

/// Checks what a timed spline derives from its first two and last two key times (t0, t1,
/// t_{n−2}, t_{n−1}) under these ends: the whole span t_{n−1} − t0, the phantom key times one
/// interval beyond each end, and a closed curve's period (longer than the span, and the times
/// it shifts keys to finite). Every one must be finite in T; throws qv::Error naming them.
template <class T>
void check_time_span(SplineEnds ends, T t0, T t1, T t_before_last, T t_last, T period) {
  if (!std::isfinite(t_last - t0)) detail::throw_time_overflow("the span of the key times", double(t0), double(t_last));
  if (ends == SplineEnds::kClosed) {
    if (!(period > t_last - t0))
      throw Error("a closed curve with times needs a period (the loop's duration) longer than the keys' span " +
                  detail::format_number(double(t_last - t0)) + ", got " + detail::format_number(double(period)));
    if (!std::isfinite(period) || !std::isfinite(t0 - T(2) * period) || !std::isfinite(t_last + T(2) * period))
      detail::throw_time_overflow("the period shifted onto the key times", double(t0), double(period));
    if (!std::isfinite(T(1) / (t0 + period - t_last)))
      detail::throw_time_overflow("the closing interval (the period less the keys' span)", double(t_last),
                                  double(t0 + period));
    return;
  }
  if (!std::isfinite(t0 - (t1 - t0)) || !std::isfinite(t_last + (t_last - t_before_last)))
    detail::throw_time_overflow("the phantom key times one interval beyond the ends", double(t0), double(t_last));
}

/// A piecewise curve over control points, with interpolator L (Lerp, Slerp, Nlerp).
template <class P, class L>
class Spline {
 public:
  using T = typename L::Scalar;

  /// One segment: its control points (`count` of them from `first` in the flat point list), its
  /// pyramid, and the affine map from the global parameter x ∈ [x_begin, x_end] to the pyramid's s.
  struct Segment {
    std::size_t first = 0, count = 0;
    Pyramid<T> pyramid = Pyramid<T>::bernstein(1);
    T x_begin = 0, x_end = 1;
    T s_begin = 0, s_per_x = 1;
  };

  /// Where a global parameter falls: the segment and the pyramid parameter s there.
  struct Location {
    std::size_t segment = 0;
    T s = 0;
  };

  /// Builds the spline. `times` (empty, or one per control point, strictly increasing and
  /// finite) make x a time: each scheme then uses them as its knots (Catmull-Rom's Barry–Goldman
  /// knots, B-spline's de Boor knots, the local span of every other segment), so non-uniform
  /// keys are handled as such. Errors (qv::Error, naming the problem): see check_spline_points;
  /// times of the wrong count, not finite or not increasing (naming the key); a closed timed
  /// curve without a long enough period; Squad or Kochanek–Bartels with an interpolator that
  /// has no tangents (Slerp on S^n); kMinAccel and kRotationSpline (use QuatCurve).
  Spline(std::span<const P> points, const SplineOptions<T>& options, L interp = {}, std::span<const T> times = {})
      : interp_(interp), options_(options), timed_(!times.empty()) {
    build(points, times);
  }

  /// The keys of a spline read by index, for building part of a long one (a window, as
  /// stream_curve does): `count` keys in all; point(i) and time(i) are asked only for the
  /// indices the built segments use, i in [0, count), or any i for a closed curve (the keys
  /// wrapped, negated past a negated wrap, times shifted by the period, as the whole spline
  /// extends them). time empty: untimed.
  struct KeyAccess {
    std::size_t count = 0;
    std::function<P(std::ptrdiff_t)> point;
    std::function<T(std::ptrdiff_t)> time;
  };

  /// Builds segments [first, first + count) of the spline over `keys`, with the values, spans
  /// and parameters those segments have in the whole spline, bit for bit (the same segment
  /// rules run on the same keys). segment(j) is then global segment first + j. The caller has
  /// checked the keys (check_spline_points, check_key_time, check_time_span); a range outside
  /// [0, S) is an error.
  Spline(const KeyAccess& keys, std::size_t first, std::size_t count, const SplineOptions<T>& options, L interp = {})
      : interp_(interp), options_(options), timed_(static_cast<bool>(keys.time)) {
    const std::size_t total = spline_segment_count(options.scheme, options.ends, keys.count);
    if (count == 0 || first > total || count > total - first)
      throw Error("Spline: segments [" + std::to_string(first) + ", " + std::to_string(first + count) +
                  ") are not among the " + std::to_string(total) + " of the spline");
    if ((options.scheme == SplineScheme::kSquad || options.scheme == SplineScheme::kKochanekBartels) && !L::kHasTangents)
      detail::throw_spline_needs_tangents(options.scheme);
    auto time = [&keys](std::ptrdiff_t i) { return keys.time(i); };
    build_segments(keys.point, time, keys.count, first, first + count);
  }

  std::size_t segment_count() const noexcept { return segments_.size(); }
  /// The first value of the global parameter: 0, or the time where the curve starts.
  T domain_begin() const noexcept { return segments_.front().x_begin; }
  /// The last value of the global parameter: S, or the time where the curve ends.
  T domain_end() const noexcept { return segments_.back().x_end; }
  bool timed() const noexcept { return timed_; }
  const SplineOptions<T>& options() const noexcept { return options_; }
  const L& interpolator() const noexcept { return interp_; }
  const Segment& segment(std::size_t k) const noexcept { return segments_[k]; }
  /// The control points segment k is built on (phantom and inner points included).
  std::span<const P> segment_points(std::size_t k) const noexcept {
    return std::span<const P>(points_).subspan(segments_[k].first, segments_[k].count);
  }

  /// The segment holding x and the pyramid parameter there. Outside the domain the first or
  /// last segment is used, so evaluation extrapolates; a joint belongs to the segment after it,
  /// except domain_end, which belongs to the last.
  Location locate(T x) const noexcept {
    std::size_t k;
    if (uniform_) {
      // Compared before the cast (a NaN or a far x would overflow it); between 0 and `last` the
      // cast truncates, which is the floor there (std::floor is a library call in a default
      // x86-64 build: a fifth of the time of sampling in no order).
      const T d = x - segments_.front().x_begin;
      const std::size_t last = segments_.size() - 1;
      k = !(d > T(0)) ? 0 : d >= T(last) ? last : std::size_t(d);
    } else {
      auto it = std::upper_bound(starts_.begin(), starts_.end(), x);
      k = it == starts_.begin() ? 0 : std::size_t(it - starts_.begin()) - 1;
      k = std::min(k, segments_.size() - 1);
    }
    return Location{k, s_at(k, x)};
  }

  /// The pyramid parameter of segment k at global parameter x (extrapolating past its span).
  T s_at(std::size_t k, T x) const noexcept {
    const Segment& g = segments_[k];
    return g.s_begin + (x - g.x_begin) * g.s_per_x;
  }

  /// Segment k's own construction at pyramid parameter s.
  P evaluate_segment(std::size_t k, T s) const { return evaluate_pyramid(segments_[k].pyramid, segment_points(k), s, interp_); }

  /// evaluate_segment at two places at once (evaluate_pyramid_pair: the same values, sooner where
  /// the interpolator interleaves them).
  void evaluate_segment_pair(std::size_t k0, T s0, std::size_t k1, T s1, P& out0, P& out1) const {
    evaluate_pyramid_pair(segments_[k0].pyramid, segment_points(k0), s0, segments_[k1].pyramid, segment_points(k1), s1,
                          interp_, out0, out1);
  }

  /// The curve at global parameter x (extrapolating outside the domain).
  P operator()(T x) const {
    const Location at = locate(x);
    return evaluate_segment(at.segment, at.s);
  }

  /// N samples at x = begin + (end − begin) k / (N − 1), k = 0 … N − 1 (one sample: begin).
  void sample_uniform(std::span<P> out) const {
    const T a = domain_begin(), b = domain_end();
    const std::size_t n = out.size();
    for (std::size_t i = 0; i < n; ++i) {
      const T x = n == 1 ? a : (i + 1 == n ? b : a + (b - a) * T(i) / T(n - 1));
      out[i] = (*this)(x);
    }
  }

  /// The curve at each x of xs, into out (same size; throws qv::Error otherwise).
  void sample(std::span<const T> xs, std::span<P> out) const {
    if (xs.size() != out.size()) throw Error("Spline::sample: " + std::to_string(xs.size()) + " parameters but room for " +
                                             std::to_string(out.size()) + " samples");
    sample_at(xs, out, [](T x) { return x; });
  }

  /// The curve at parameter(x) for each x of xs, into out (same size, unchecked), two samples
  /// at a time through evaluate_segment_pair. For callers that map parameters first (a curve
  /// that clamps to its domain).
  template <class F>
  void sample_at(std::span<const T> xs, std::span<P> out, const F& parameter) const {
    std::size_t i = 0;
    for (; i + 1 < xs.size(); i += 2) {
      const Location l0 = locate(parameter(xs[i])), l1 = locate(parameter(xs[i + 1]));
      evaluate_segment_pair(l0.segment, l0.s, l1.segment, l1.s, out[i], out[i + 1]);
    }
    if (i < xs.size()) {
      const Location l = locate(parameter(xs[i]));
      out[i] = evaluate_segment(l.segment, l.s);
    }
  }

 private:
  void build(std::span<const P> points, std::span<const T> times);
  // Segments [k0, k1) from point(i) and time(i) on the extended sequence (see KeyAccess).
  template <class PointAt, class TimeAt>
  void build_segments(const PointAt& point, const TimeAt& time, std::size_t n, std::size_t k0, std::size_t k1);
  void add_segment(std::initializer_list<P> pts, const Pyramid<T>& pyramid, T x_begin, T x_end);
  template <class Range>
  void add_segment_range(const Range& pts, const Pyramid<T>& pyramid, T x_begin, T x_end);

  L interp_;
  SplineOptions<T> options_;
  bool timed_;
  bool uniform_ = false;
  std::vector<P> points_;
  std::vector<Segment> segments_;
  std::vector<T> starts_;
};

template <class P, class L>
template <class Range>
void Spline<P, L>::add_segment_range(const Range& pts, const Pyramid<T>& pyramid, T x_begin, T x_end) {
  Segment g;
  g.first = points_.size();
  for (const P& p : pts) points_.push_back(p);
  g.count = points_.size() - g.first;
  g.pyramid = pyramid;
  g.x_begin = x_begin;
  g.x_end = x_end;
  g.s_begin = pyramid.lo();
  g.s_per_x = (pyramid.hi() - pyramid.lo()) / (x_end - x_begin);
  segments_.push_back(g);
  starts_.push_back(x_begin);
}

template <class P, class L>
void Spline<P, L>::add_segment(std::initializer_list<P> pts, const Pyramid<T>& pyramid, T x_begin, T x_end) {
  add_segment_range(pts, pyramid, x_begin, x_end);
}

template <class P, class L>
void Spline<P, L>::build(std::span<const P> points, std::span<const T> times) {
  const SplineScheme scheme = options_.scheme;
  const SplineEnds ends = options_.ends;
  if (scheme == SplineScheme::kMinAccel)
    throw Error("the min-accel scheme optimizes quaternion curves: build it with QuatCurve");
  if (scheme == SplineScheme::kRotationSpline)
    throw Error("the rotation-spline scheme interpolates rotations: build it with QuatCurve");
  check_spline_points(scheme, ends, points.size());
  const std::size_t n = points.size();
  if (timed_) {
    if (times.size() != n)
      throw Error(std::to_string(times.size()) + " times for " + std::to_string(n) + " control points: give one time per point");
    for (std::size_t i = 0; i < n; ++i) check_key_time(i, times[i], i ? times[i - 1] : T(0));
    if (n >= 2) check_time_span(ends, times[0], times[1], times[n - 2], times[n - 1], options_.period);
  }
  if ((scheme == SplineScheme::kSquad || scheme == SplineScheme::kKochanekBartels) && !L::kHasTangents)
    detail::throw_spline_needs_tangents(scheme);
  // The keys on the extended sequence: closed curves wrap (negated past a negated wrap, times
  // shifted by the period); open ones are asked only for i in [0, n).
  const bool closed = ends == SplineEnds::kClosed;
  auto point = [&](std::ptrdiff_t i) -> P {
    if (!closed) return points[std::size_t(i)];
    const auto [key, wraps] = detail::wrap_index(i, n);
    return options_.negate_on_wrap && wraps % 2 != 0 ? -points[key] : points[key];
  };
  auto time = [&](std::ptrdiff_t i) -> T {
    if (!closed) return times[std::size_t(i)];
    const auto [key, wraps] = detail::wrap_index(i, n);
    return times[key] + T(wraps) * options_.period;
  };
  build_segments(point, time, n, 0, spline_segment_count(scheme, ends, n));
}

template <class P, class L>
template <class PointAt, class TimeAt>
void Spline<P, L>::build_segments(const PointAt& point, const TimeAt& time, std::size_t n, std::size_t k0,
                                  std::size_t k1) {
  const SplineScheme scheme = options_.scheme;
  const SplineEnds ends = options_.ends;
  const auto sn = std::ptrdiff_t(n);
  // Extended points p(i): the keys, wrapped on closed curves, and the phantom ends of the
  // other end conditions for i in [−1, n].
  auto ext = [&](std::ptrdiff_t i) -> P {
    if ((i >= 0 && i < sn) || ends == SplineEnds::kClosed) return point(i);
    if (ends == SplineEnds::kClamp) return i < 0 ? point(0) : point(sn - 1);
    return i < 0 ? interp_(point(0), point(1), T(-1)) : interp_(point(sn - 2), point(sn - 1), T(2));
  };
  // Extended key times: the period wraps closed curves; the end interval continues open ones.
  auto ext_time = [&](std::ptrdiff_t i) -> T {
    if ((i >= 0 && i < sn) || ends == SplineEnds::kClosed) return time(i);
    return i < 0 ? time(0) + T(i) * (time(1) - time(0)) : time(sn - 1) + T(i - sn + 1) * (time(sn - 1) - time(sn - 2));
  };
  // The global span of a segment: [k, k + 1], or the given times.
  auto span_of = [&](std::size_t k, std::ptrdiff_t i0, std::ptrdiff_t i1) {
    return timed_ ? std::pair<T, T>{ext_time(i0), ext_time(i1)} : std::pair<T, T>{T(k), T(k + 1)};
  };
  segments_.reserve(k1 - k0);
  uniform_ = !timed_;

  switch (scheme) {
    case SplineScheme::kSlerp:
      for (std::size_t k = k0; k < k1; ++k) {
        const auto [x0, x1] = span_of(k, std::ptrdiff_t(k), std::ptrdiff_t(k) + 1);
        add_segment({point(std::ptrdiff_t(k)), ext(std::ptrdiff_t(k) + 1)}, Pyramid<T>::bernstein(1, x0, x1), x0, x1);
      }
      break;
    case SplineScheme::kBezier:
      for (std::size_t k = k0; k < k1; ++k) {
        const auto i = std::ptrdiff_t(3 * k);
        const auto [x0, x1] = span_of(k, i, i + 3);
        add_segment({point(i), point(i + 1), point(i + 2), point(i + 3)},
                    Pyramid<T>::bernstein(3, x0, x1), x0, x1);
      }
      break;
    case SplineScheme::kDeCasteljau: {
      const auto [x0, x1] = span_of(0, 0, sn - 1);
      std::vector<P> all;
      all.reserve(n);
      for (std::ptrdiff_t i = 0; i < sn; ++i) all.push_back(point(i));
      add_segment_range(all, Pyramid<T>::bernstein(int(n) - 1, x0, x1), x0, x1);
      break;
    }
    case SplineScheme::kCatmullRom:
      for (std::size_t k = k0; k < k1; ++k) {
        // Open curves start at p_1 with segment 0 on p_0 … p_3; the others start at p_0.
        const std::ptrdiff_t i = ends == SplineEnds::kOpen ? std::ptrdiff_t(k) : std::ptrdiff_t(k) - 1;
        const P p0 = ext(i), p1 = ext(i + 1), p2 = ext(i + 2), p3 = ext(i + 3);
        std::array<T, 4> knots{T(-1), T(0), T(1), T(2)};
        if (timed_) {
          knots = {ext_time(i), ext_time(i + 1), ext_time(i + 2), ext_time(i + 3)};
        } else if (options_.spacing != KnotSpacing::kUniform || options_.alpha) {
          const T alpha = options_.alpha ? *options_.alpha : options_.spacing == KnotSpacing::kCentripetal ? T(0.5) : T(1);
          std::array<T, 3> d{std::pow(interp_.distance(p0, p1), alpha), std::pow(interp_.distance(p1, p2), alpha),
                             std::pow(interp_.distance(p2, p3), alpha)};
          // A zero interval (a repeated point, clamp's repeated end) takes the mean of the others.
          T sum = 0;
          int nonzero = 0;
          for (T v : d)
            if (v > T(0)) sum += v, ++nonzero;
          for (T& v : d)
            if (!(v > T(0))) v = nonzero ? sum / T(nonzero) : T(1);
          knots = {-d[0], T(0), d[1], d[1] + d[2]};
        }
        const T x0 = timed_ ? knots[1] : T(k), x1 = timed_ ? knots[2] : T(k + 1);
        add_segment({p0, p1, p2, p3}, Pyramid<T>::barry_goldman(knots[0], knots[1], knots[2], knots[3]), x0, x1);
      }
      break;
    case SplineScheme::kBSpline:
      for (std::size_t k = k0; k < k1; ++k) {
        const std::ptrdiff_t i = ends == SplineEnds::kOpen ? std::ptrdiff_t(k) : std::ptrdiff_t(k) - 1;
        std::array<T, 6> knots{T(-2), T(-1), T(0), T(1), T(2), T(3)};
        if (timed_)
          knots = {ext_time(i - 1), ext_time(i), ext_time(i + 1), ext_time(i + 2), ext_time(i + 3), ext_time(i + 4)};
        const T x0 = timed_ ? knots[2] : T(k), x1 = timed_ ? knots[3] : T(k + 1);
        add_segment({ext(i), ext(i + 1), ext(i + 2), ext(i + 3)}, Pyramid<T>::de_boor(knots), x0, x1);
      }
      break;
    case SplineScheme::kSquad:
    case SplineScheme::kKochanekBartels:
      if constexpr (L::kHasTangents) {
        using V = typename L::Tangent;
        const bool kb = scheme == SplineScheme::kKochanekBartels;
        if (kb && !options_.key_tcb.empty() && options_.key_tcb.size() != n)
          throw Error(std::to_string(options_.key_tcb.size()) + " tension/continuity/bias triples for " + std::to_string(n) +
                      " keys: give one per key");
        // Key i's tension, continuity and bias (i wrapped on closed curves).
        auto tcb_of = [&](std::ptrdiff_t i) -> std::array<T, 3> {
          if (!kb) return {T(0), T(0), T(0)};
          if (options_.key_tcb.empty()) return {options_.tension, options_.continuity, options_.bias};
          const std::size_t key = ends == SplineEnds::kClosed ? detail::wrap_index(i, n).key
                                                              : std::size_t(std::clamp<std::ptrdiff_t>(i, 0, sn - 1));
          return options_.key_tcb[key];
        };
        struct KeyTangents {
          V out, in, d_out, d_in;
        };
        // The tangents at key q with neighbours `before` and `after` (both chords as vectors at q),
        // by Kochanek and Bartels (SIGGRAPH 1984) with their adjustment for uneven key spacing.
        auto tangents_at = [&](const P& q, const P& before, const P& after, T h_before, T h_after,
                               const std::array<T, 3>& tcb) {
          const T te = tcb[0], co = tcb[1], bi = tcb[2];
          KeyTangents k{};
          k.d_out = interp_.tangent(q, after);
          k.d_in = interp_.tangent(q, before) * T(-1);
          // The four weights of the chords in the out and in tangents (per unit segment parameter).
          const T a = (1 - te) * (1 + co) * (1 + bi), b = (1 - te) * (1 - co) * (1 - bi);
          const T c = (1 - te) * (1 - co) * (1 + bi), d = (1 - te) * (1 + co) * (1 - bi);
          const T sum = h_before + h_after;
          if (options_.uneven_tangents == UnevenTangents::kCatmullRom) {
            k.out = k.d_in * (a * h_after * h_after / (h_before * sum)) + k.d_out * (b * h_before / sum);
            k.in = k.d_in * (c * h_after / sum) + k.d_out * (d * h_before * h_before / (h_after * sum));
          } else {
            k.out = (k.d_in * a + k.d_out * b) * (h_after / sum);
            k.in = (k.d_in * c + k.d_out * d) * (h_before / sum);
          }
          return k;
        };
        auto h = [&](std::ptrdiff_t i) { return timed_ ? ext_time(i + 1) - ext_time(i) : T(1); };
        for (std::size_t k = k0; k < k1; ++k) {
          const auto sk = std::ptrdiff_t(k);
          const auto [x0, x1] = span_of(k, sk, sk + 1);
          // Every point as the extended sequence has it (negated past a negated wrap).
          const P before = ext(sk - 1), a = ext(sk), b = ext(sk + 1), after = ext(sk + 2);
          const KeyTangents ta = tangents_at(a, before, b, h(sk - 1), h(sk), tcb_of(sk));
          const KeyTangents tb = tangents_at(b, a, after, h(sk), h(sk + 1), tcb_of(sk + 1));
          if (kb) {
            // The Hermite segment as a cubic Bezier: handles a third of each tangent away.
            add_segment({a, interp_.offset(a, ta.out * (T(1) / 3)), interp_.offset(b, tb.in * (T(-1) / 3)), b},
                        Pyramid<T>::bernstein(3, x0, x1), x0, x1);
          } else {
            // Squad's inner points: its derivative at a key is d_out + 2 log(q⁻¹ s) (Shoemake),
            // so s is placed to make that the tangent; even keys give Shoemake's
            // s_i = q_i exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1}))/4).
            add_segment({a, interp_.offset(a, (ta.out - ta.d_out) * T(0.5)), interp_.offset(b, (tb.d_in - tb.in) * T(0.5)), b},
                        Pyramid<T>::squad(x0, x1), x0, x1);
          }
        }
      }
      break;
    case SplineScheme::kMinAccel:
    case SplineScheme::kRotationSpline:
      break;
  }
  if (timed_) uniform_ = false;
}

}  // namespace qv
