// QuatCurve, the model: control points prepared, the splines of each space built on the keys read
// by index (the whole list, or a window of one for stream_curve), and evaluation with angular
// velocity and acceleration. The compiled track that samples it fast is compiled_curve.cpp, the
// measured analyses (continuity report, energy) curve_analysis.cpp.

#include "quatviz/core/quat_curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <type_traits>

#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/min_accel.hpp"
#include "curve_differences.hpp"
#include "curve_window.hpp"
#include "rotation_spline.hpp"

namespace qv {

namespace {
constexpr std::array<std::string_view, 4> kSpaceNames{"sphere", "euclid", "expmap", "expmap-base"};
}  // namespace

std::string_view to_string(CurveSpace space) noexcept { return kSpaceNames[std::size_t(space)]; }

CurveSpace parse_curve_space(std::string_view name) { return CurveSpace(detail::parse_name(kSpaceNames, name, "space")); }



namespace detail {

template <class T>
Quat<T> prepare_control_point(const Quat<T>& q, std::size_t index) {
  const bool finite = std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
  if (!finite || (q.w == T(0) && q.x == T(0) && q.y == T(0) && q.z == T(0)))
    throw Error("control point " + std::to_string(index) + " " + to_string(quat_cast<double>(q)) + " is zero or not finite");
  return normalized(q);
}

template <class T>
Vec3<T> negated_log_branch(const Vec3<T>& v, const Vec3<T>& reference) {
  constexpr T kPi = std::numbers::pi_v<T>;
  const T length = stable_norm(v);
  if (length == T(0)) {
    const T r = stable_norm(reference);
    return r > T(0) ? reference * (kPi / r) : Vec3<T>{{kPi, T(0), T(0)}};
  }
  const Vec3<T> axis = v * (T(1) / length);
  const Vec3<T> below = axis * (length - kPi), above = axis * (length + kPi);
  return norm(below - reference) <= norm(above - reference) ? below : above;
}

template <class T>
QuatCurve<T> build_curve_window(const CurveWindow<T>& window) {
  return QuatCurve<T>(window);
}

}  // namespace detail

template <class T>
QuatCurve<T>::QuatCurve(std::span<const Quat<T>> points, const QuatCurveOptions<T>& options, std::span<const T> times)
    : options_(options), timed_(!times.empty()) {
  points_.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) points_.push_back(detail::prepare_control_point(points[i], i));
  if (!options_.keep_signs) unflip(std::span<Quat<T>>(points_));
  // A loop of rotations whose unflipped quaternions end on the far side of −q_0 closes on S^3
  // only through −q_0: wrap around negated, so the closing segment also takes the short way.
  if (!options_.keep_signs && options_.spline.ends == SplineEnds::kClosed && points_.size() > 1 &&
      dot(points_.back(), points_.front()) < T(0))
    options_.spline.negate_on_wrap = true;
  const SplineOptions<T>& so = options_.spline;

  if (so.scheme == SplineScheme::kRotationSpline) {
    check_spline_points(so.scheme, so.ends, points_.size());
    const std::size_t n = points_.size();
    std::vector<T> knots(times.begin(), times.end());
    if (timed_) {
      if (times.size() != n)
        throw Error(std::to_string(times.size()) + " times for " + std::to_string(n) +
                    " control points: give one time per point");
      for (std::size_t i = 0; i < n; ++i) check_key_time(i, times[i], i ? times[i - 1] : T(0));
    } else {
      for (std::size_t i = 0; i < n; ++i) knots.push_back(T(i));
    }
    SplineOptions<T> structure;
    structure.scheme = SplineScheme::kSlerp;
    const std::vector<Vec3<T>> zeros(n);
    rotvec_knots_.emplace(std::span<const Vec3<T>>(zeros), structure, Lerp<Vec3<T>>{},
                          timed_ ? std::span<const T>(knots) : std::span<const T>());
    rotvec_keys_ = points_;
    rotvec_cubics_ = detail::rotation_spline_cubics<T>(rotvec_keys_, knots);
  } else if (so.scheme == SplineScheme::kMinAccel) {
    check_spline_points(so.scheme, so.ends, points_.size());
    const bool closed = so.ends == SplineEnds::kClosed;
    MinAccelOptions<T> mo;
    mo.samples_per_segment = options_.min_accel_samples_per_segment;
    mo.max_iterations = options_.min_accel_max_iterations;
    const T period = timed_ ? so.period : T(points_.size());
    const MinAccelResult<T> r = min_accel_spline(std::span<const Quat<T>>(points_), times, closed, period, mo);
    timed_ = !times.empty();
    if (!closed) {
      // Open curves are evaluated through the C2 rotation spline on the optimized samples, so
      // the angular acceleration is continuous at their joints too.
      const std::vector<Vec3<T>> zeros(r.samples.size());
      SplineOptions<T> structure;
      structure.scheme = SplineScheme::kSlerp;
      rotvec_knots_.emplace(std::span<const Vec3<T>>(zeros), structure, Lerp<Vec3<T>>{}, std::span<const T>(r.params));
      rotvec_keys_ = r.samples;
      try {
        rotvec_cubics_ = detail::rotation_spline_cubics<T>(rotvec_keys_, r.params);
      } catch (const Error& e) {
        throw Error(std::string("min-accel, through its optimized samples: ") + e.what());
      }
    } else {
      SplineOptions<T> inner = so;
      inner.scheme = SplineScheme::kCatmullRom;
      inner.ends = SplineEnds::kClosed;
      inner.spacing = KnotSpacing::kUniform;
      inner.period = period;
      sphere_.emplace(std::span<const Quat<T>>(r.samples), inner, Slerp<Quat<T>>{}, std::span<const T>(r.params));
      analytic_ = true;
      build_model_omegas();
    }
  } else {
    const std::size_t n = points_.size();
    check_spline_points(so.scheme, so.ends, n);
    if (timed_) {
      if (times.size() != n)
        throw Error(std::to_string(times.size()) + " times for " + std::to_string(n) +
                    " control points: give one time per point");
      for (std::size_t i = 0; i < n; ++i) check_key_time(i, times[i], i ? times[i - 1] : T(0));
      if (n >= 2) check_time_span(so.ends, times[0], times[1], times[n - 2], times[n - 1], so.period);
    }
    const bool closed = so.ends == SplineEnds::kClosed;
    detail::CurveWindow<T> w;
    w.options = options_;
    w.count = n;
    w.point = [&](std::ptrdiff_t i) -> Quat<T> {
      if (!closed) return points_[std::size_t(i)];
      const auto [key, wraps] = detail::wrap_index(i, n);
      return so.negate_on_wrap && wraps % 2 != 0 ? -points_[key] : points_[key];
    };
    if (timed_)
      w.time = [&](std::ptrdiff_t i) -> T {
        if (!closed) return times[std::size_t(i)];
        const auto [key, wraps] = detail::wrap_index(i, n);
        return times[key] + T(wraps) * so.period;
      };
    w.first = 0;
    w.segments = spline_segment_count(so.scheme, so.ends, n);
    w.base_point = options_.base_point ? normalized(*options_.base_point) : points_.front();
    build_model(w);
  }
}

template <class T>
QuatCurve<T>::QuatCurve(const detail::CurveWindow<T>& window) : options_(window.options), timed_(static_cast<bool>(window.time)) {
  build_model(window);
}

template <class T>
void QuatCurve<T>::build_model(const detail::CurveWindow<T>& w) {
  const SplineOptions<T>& so = options_.spline;
  const CurveSpace space = options_.space;
  if (space == CurveSpace::kSphere || space == CurveSpace::kExpMap) {
    typename Spline<Quat<T>, Slerp<Quat<T>>>::KeyAccess a{w.count, w.point, w.time};
    sphere_.emplace(a, w.first, w.segments, so, Slerp<Quat<T>>{});
  } else if (space == CurveSpace::kEuclid) {
    typename Spline<Quat<T>, Lerp<Quat<T>>>::KeyAccess a{w.count, w.point, w.time};
    euclid_.emplace(a, w.first, w.segments, so, Lerp<Quat<T>>{});
  } else {
    base_point_ = w.base_point;
    const Quat<T> to_base = conjugate(base_point_);
    const auto sn = std::ptrdiff_t(w.count);
    const bool negated_wraps = so.ends == SplineEnds::kClosed && so.negate_on_wrap;
    typename Spline<Vec3<T>, Lerp<Vec3<T>>>::KeyAccess a;
    a.count = w.count;
    a.time = w.time;
    a.point = [&](std::ptrdiff_t i) -> Vec3<T> {
      if (!negated_wraps || (i >= 0 && i < sn)) return log_map(to_base * w.point(i));
      // A key reached through a negated wrap: the branch continuing the loop across the seam
      // (the last key's log going forward, the first's going back).
      const auto [key, wraps] = detail::wrap_index(i, w.count);
      const Vec3<T> v = log_map(to_base * w.point(std::ptrdiff_t(key)));
      if (wraps % 2 == 0) return v;
      const Vec3<T> reference = log_map(to_base * w.point(i >= sn ? sn - 1 : 0));
      return detail::negated_log_branch(v, reference);
    };
    base_.emplace(a, w.first, w.segments, so, Lerp<Vec3<T>>{});
  }
  analytic_ = space == CurveSpace::kExpMap || (space == CurveSpace::kSphere && so.scheme == SplineScheme::kSlerp);
  if (analytic_) build_model_omegas();
}

template <class T>
void QuatCurve<T>::build_model_omegas() {
  const auto& s = *sphere_;
  const auto& last = s.segment(s.segment_count() - 1);
  omegas_.resize(last.first + last.count);
  for (std::size_t k = 0; k < s.segment_count(); ++k) {
    const auto pts = s.segment_points(k);
    for (std::size_t j = 1; j < pts.size(); ++j) omegas_[s.segment(k).first + j] = log_map(conjugate(pts[j - 1]) * pts[j]);
  }
}

template <class T>
std::size_t QuatCurve<T>::segment_count() const noexcept {
  return with_spline([](const auto& s) { return s.segment_count(); });
}

template <class T>
T QuatCurve<T>::domain_begin() const noexcept {
  return with_spline([](const auto& s) { return s.domain_begin(); });
}

template <class T>
T QuatCurve<T>::domain_end() const noexcept {
  return with_spline([](const auto& s) { return s.domain_end(); });
}

template <class T>
std::pair<T, T> QuatCurve<T>::segment_span(std::size_t k) const noexcept {
  return with_spline([k](const auto& s) { return std::pair<T, T>{s.segment(k).x_begin, s.segment(k).x_end}; });
}

template <class T>
Quat<T> QuatCurve<T>::segment_value(std::size_t k, T x) const {
  if (rotvec_knots_) {
    const T tau = x - rotvec_knots_->segment(k).x_begin;
    const auto& c = rotvec_cubics_[k];
    const Vec3<T> theta = ((c[0] * tau + c[1]) * tau + c[2]) * tau;
    return rotvec_keys_[k] * exp_map(theta * T(0.5));
  }
  if (analytic_) return cumulative(k, x, 0).q;
  if (sphere_) return sphere_->evaluate_segment(k, sphere_->s_at(k, x));
  if (euclid_) {
    const T s = euclid_->s_at(k, x);
    const Quat<T> v = euclid_->evaluate_segment(k, s);
    // Where the Euclidean construction passes through the origin (antipodal keys met halfway,
    // or a cubic that crosses it) its direction is undefined: the slerp pyramid on the same points
    // gives the value there, as nlerp falls back to slerp's circle.
    constexpr T kTiny = T(16) * std::numeric_limits<T>::epsilon();
    if (squared_norm(v) > kTiny * kTiny) return normalized(v);
    // The slerp pyramid needs points of S^3: inner control points (Bezier handles, tangents'
    // offsets) lie off it in R^4, so they are normalized first; a zero one leaves the segment's
    // first point as the value.
    std::vector<Quat<T>> pts(euclid_->segment_points(k).begin(), euclid_->segment_points(k).end());
    for (Quat<T>& q : pts) {
      if (!(norm(q) > T(0))) return normalized(pts.front());
      q = normalized(q);
    }
    const Quat<T> r = evaluate_pyramid(euclid_->segment(k).pyramid, std::span<const Quat<T>>(pts), s, Slerp<Quat<T>>{});
    const T rn = norm(r);
    return std::isfinite(rn) && rn > T(0) ? r * (T(1) / rn) : pts.front();
  }
  return base_point_ * exp_map(base_->evaluate_segment(k, base_->s_at(k, x)));
}

template <class T>
template <class S>
CurveSample<T> QuatCurve<T>::numeric(const S& value_at, T x, T span, int order) const {
  const detail::DifferenceSteps<T> h(span);
  detail::DifferenceValues<T> v;
  v.at = value_at(x);
  if (order >= 1) v.ahead1 = value_at(x + h.h1), v.behind1 = value_at(x - h.h1);
  if (order >= 2) v.ahead2 = value_at(x + h.h2), v.behind2 = value_at(x - h.h2);
  return detail::from_differences(v, h, order);
}

template <class T>
CurveSample<T> QuatCurve<T>::cumulative(std::size_t k, T x, int order) const {
  const auto& spline = *sphere_;
  const auto& segment = spline.segment(k);
  const auto pts = spline.segment_points(k);
  const T s = spline.s_at(k, x), ds = segment.s_per_x;
  // A slerp segment's value alone: its one cumulative weight is its level-1 node's fraction.
  if (order == 0 && pts.size() == 2 && segment.pyramid.degree() == 1) {
    const auto n = segment.pyramid.node(1, 0);
    return CurveSample<T>{pts[0] * exp_map(omegas_[segment.first + 1] * ((s - n.a) / (n.b - n.a))), {}, {}};
  }
  std::array<Jet<T>, 4> small;
  std::vector<Jet<T>> large;
  std::span<Jet<T>> w;
  if (pts.size() <= small.size()) {
    w = std::span<Jet<T>>(small.data(), pts.size());
  } else {
    large.resize(pts.size());
    w = std::span<Jet<T>>(large);
  }
  pyramid_weights(segment.pyramid, s, w);
  CurveSample<T> r;
  Quat<T> q = pts[0];
  Jet<T> tail{};  // the cumulative basis B̃_j = Σ_{i ≥ j} w_i, built from the end
  std::array<Jet<T>, 4> cum_small;
  std::vector<Jet<T>> cum_large(pts.size() > 4 ? pts.size() : 0);
  Jet<T>* cum = pts.size() <= 4 ? cum_small.data() : cum_large.data();
  for (std::size_t j = pts.size(); j-- > 1;) {
    tail.v += w[j].v;
    tail.d1 += w[j].d1;
    tail.d2 += w[j].d2;
    cum[j] = tail;
  }
  Vec3<T> omega{}, alpha{};
  for (std::size_t j = 1; j < pts.size(); ++j) {
    const Vec3<T>& wj = omegas_[segment.first + j];
    if (order >= 1) {
      // rotate(P_{j−1}, ω_j) = rotate(P_j, ω_j): the factor exp(ω_j B̃_j) turns about ω_j itself.
      const Vec3<T> axis = rotate(q, wj);
      const Vec3<T> v = axis * (T(2) * cum[j].d1 * ds);
      if (order >= 2) alpha = alpha + axis * (T(2) * cum[j].d2 * ds * ds) + cross(omega, v);
      omega = omega + v;
    }
    q = q * exp_map(wj * cum[j].v);
  }
  r.q = q;
  r.velocity = omega;
  r.acceleration = alpha;
  return r;
}

template <class T>
CurveSample<T> QuatCurve<T>::evaluate_segment(std::size_t k, T x, int order) const {
  if (analytic_) return cumulative(k, x, order);
  if (order == 0) return CurveSample<T>{segment_value(k, x), {}, {}};
  const auto [x0, x1] = segment_span(k);
  return numeric([this, k](T at) { return segment_value(k, at); }, x, x1 - x0, order);
}

template <class T>
CurveSample<T> QuatCurve<T>::evaluate(T x, int order) const {
  const T a = domain_begin(), b = domain_end();
  if (options_.outside == OutsideRange::kClamp && (x < a || x > b)) {
    CurveSample<T> r;
    r.q = evaluate(x < a ? a : b, 0).q;
    return r;
  }
  const std::size_t k = with_spline([x](const auto& s) { return s.locate(x).segment; });
  return evaluate_segment(k, x, order);
}

template <class T>
Quat<T> QuatCurve<T>::operator()(T x) const {
  return evaluate(x, 0).q;
}

template <class T>
void QuatCurve<T>::sample(std::span<const T> xs, std::span<Quat<T>> out) const {
  if (xs.size() != out.size())
    throw Error("QuatCurve::sample: " + std::to_string(xs.size()) + " parameters but room for " +
                std::to_string(out.size()) + " samples");
  if (!rotvec_knots_ && !analytic_ && sphere_) {
    // The sphere-space spline two samples at a time (Spline::sample_at), clamped as evaluate
    // clamps.
    const T a = domain_begin(), b = domain_end();
    const bool clamp = options_.outside == OutsideRange::kClamp;
    sphere_->sample_at(xs, out, [&](T x) { return clamp ? std::clamp(x, a, b) : x; });
    return;
  }
  for (std::size_t i = 0; i < xs.size(); ++i) out[i] = (*this)(xs[i]);
}

template <class T>
void QuatCurve<T>::sample(std::span<const T> xs, std::span<CurveSample<T>> out, int order) const {
  if (xs.size() != out.size())
    throw Error("QuatCurve::sample: " + std::to_string(xs.size()) + " parameters but room for " +
                std::to_string(out.size()) + " samples");
  for (std::size_t i = 0; i < xs.size(); ++i) out[i] = evaluate(xs[i], order);
}

template <class T>
void QuatCurve<T>::sample_uniform(T begin, T end, std::span<Quat<T>> out) const {
  if (!std::isfinite(begin) || !std::isfinite(end))
    throw Error("QuatCurve::sample_uniform: the range [" + detail::format_number(begin) + ", " +
                detail::format_number(end) + "] is not finite");
  const std::size_t n = out.size();
  // x_k in double, as CompiledCurve::sample_uniform takes it, rounded to T once.
  const double a = begin, width = double(end) - a;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = n == 1 ? a : (i + 1 == n ? double(end) : a + width * double(i) / double(n - 1));
    out[i] = (*this)(T(x));
  }
}


template <class T>
QuatCurve<T> make_track(std::span<const Key<T>> keys, QuatCurveOptions<T> options, OutsideRange outside) {
  std::vector<T> times;
  std::vector<Quat<T>> qs;
  times.reserve(keys.size());
  qs.reserve(keys.size());
  for (const Key<T>& k : keys) {
    times.push_back(k.time);
    qs.push_back(k.q);
  }
  options.outside = outside;
  return QuatCurve<T>(std::span<const Quat<T>>(qs), options, std::span<const T>(times));
}


template class QuatCurve<float>;
template class QuatCurve<double>;
template QuatCurve<float> make_track(std::span<const Key<float>>, QuatCurveOptions<float>, OutsideRange);
template QuatCurve<double> make_track(std::span<const Key<double>>, QuatCurveOptions<double>, OutsideRange);
namespace detail {
template Quat<float> prepare_control_point(const Quat<float>&, std::size_t);
template Quat<double> prepare_control_point(const Quat<double>&, std::size_t);
template Vec3<float> negated_log_branch(const Vec3<float>&, const Vec3<float>&);
template Vec3<double> negated_log_branch(const Vec3<double>&, const Vec3<double>&);
template QuatCurve<float> build_curve_window(const CurveWindow<float>&);
template QuatCurve<double> build_curve_window(const CurveWindow<double>&);
}  // namespace detail

}  // namespace qv
