#pragma once
/// @file
/// Quaternion curves for animating objects and cameras: every scheme of spline.hpp in each of
/// the notes' spaces, with angular velocity and acceleration, timed keyframes, and a measured
/// continuity report.
///
/// Spaces ("Quaternion Interpolations", "Exponential Quaternion Map"):
///  - sphere: Schlag's construction with SLERP on S^3 (the notes' spherical splines);
///  - euclid: the same construction with lerp on R^4, then normalized; where it passes within
///    16 eps of the origin (antipodal keys met halfway with keep_signs), the slerp pyramid on
///    the same points gives the value, as nlerp falls back to slerp's circle;
///  - expmap: the cumulative exponential form of Kim, Kim and Shin (SIGGRAPH 1995): for a segment
///    on control points x_0 … x_m, ω_j = log(x_{j−1}⁻¹ x_j) and
///    q(t) = x_0 ∏_{j=1..m} exp(ω_j B̃_j(t)), B̃_j = Σ_{i≥j} B_i the cumulative basis of the family
///    (Bernstein, the Catmull-Rom cardinal basis, the B-spline basis, with any knots). Unit norm
///    holds without renormalizing; angular velocity and acceleration are analytic (product rule);
///  - expmap-base: the simpler variant: v_i = log(p_0⁻¹ p_i), a Euclidean spline of the v_i in
///    R^3, q = p_0 exp(v(t)).
///
/// Derivatives: ω(x) is the space-frame angular velocity, ω = 2 q̇ q* (radians per unit of the
/// global parameter x: u, or time for timed curves), α = dω/dx. Analytic for the expmap space
/// and for slerp in the sphere space (constant ω, α = 0); otherwise by central differences of
/// the segment's own construction (so joints are seen one-sided): ω from q(x ± h₁) with
/// h₁ = eps^(1/3) · span, α from q(x), q(x ± h₂) with h₂ = eps^(1/4) · span, span the segment's
/// length in x — about 1e-10 (ω) and 1e-8 (α) relative error in double, 1e-5 and 1e-4 in float.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "quatviz/core/interpolators.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/spline.hpp"
#include "quatviz/core/vec.hpp"

namespace qv {

/// Where the construction happens (see the file comment).
enum class CurveSpace { kSphere, kEuclid, kExpMap, kExpMapBase };

/// "sphere", "euclid", "expmap", "expmap-base".
std::string_view to_string(CurveSpace space) noexcept;
/// Parses a space name; throws qv::Error naming the string and listing the valid ones.
CurveSpace parse_curve_space(std::string_view name);

/// What a curve gives outside [domain_begin, domain_end].
enum class OutsideRange {
  kClamp,        ///< the end value (and zero velocity and acceleration)
  kExtrapolate,  ///< the first or last segment's own construction, continued
};

/// The options of a quaternion curve.
template <class T>
struct QuatCurveOptions {
  SplineOptions<T> spline{};              ///< scheme, ends, knot spacing, Kochanek–Bartels tcb, period
  CurveSpace space = CurveSpace::kSphere;
  /// false: control points are unflipped first (each dot with its predecessor ≥ 0), so
  /// neighbours take the short way; true: they are used as given, as points of S^3.
  bool keep_signs = false;
  OutsideRange outside = OutsideRange::kClamp;
  int min_accel_samples_per_segment = 16;  ///< the optimizing spline's discretisation
  /// expmap-base: the base point p_0 of v_i = log(p_0⁻¹ p_i); default the first control point.
  /// (A curve evaluated in windows passes the whole curve's first point.)
  std::optional<Quat<T>> base_point;
  int min_accel_max_iterations = 50;
};

/// A point of the curve with its space-frame angular velocity and acceleration.
template <class T>
struct CurveSample {
  Quat<T> q{};
  Vec3<T> velocity{};      ///< ω = 2 q̇ q*, per unit of the global parameter
  Vec3<T> acceleration{};  ///< dω/dx
};

template <class T>
class QuatCurve;

namespace detail {
template <class T>
struct CurveWindow;
/// Builds segments of a curve from a window of its keys (src/core/curve_window.hpp).
template <class T>
QuatCurve<T> build_curve_window(const CurveWindow<T>& window);
template <class T>
struct CurveModelAccess;
}  // namespace detail

/// A quaternion curve: any scheme, any space, uniform parameter or timed keys.
template <class T>
class QuatCurve {
 public:
  /// Builds the curve through (or near) `points`. Points are normalized (a zero or non-finite
  /// point is an error naming its index) and, unless keep_signs, unflipped. `times` as in Spline:
  /// empty for the uniform parameter, or one strictly increasing time per point. kMinAccel
  /// solves the optimizing spline (min_accel.hpp) on the keys and evaluates it through its
  /// samples by the C2 rotation spline (open ends; closed loops: an expmap Catmull-Rom, C1 at
  /// the samples). kRotationSpline (open ends, 2 or more keys) is scipy's
  /// RotationSpline: on segment k, q = q_k exp(θ(τ)/2) with θ a cubic rotation vector from 0 to
  /// r_k = 2 log(q_k⁻¹ q_{k+1}), through every key at its time with ω and α continuous at the
  /// inner keys (the end keys take their segment's mean rate r_k/h_k); the space is not used.
  /// Errors (qv::Error) as for Spline, with their messages.
  QuatCurve(std::span<const Quat<T>> points, const QuatCurveOptions<T>& options, std::span<const T> times = {});

  std::size_t segment_count() const noexcept;
  T domain_begin() const noexcept;
  T domain_end() const noexcept;
  bool timed() const noexcept { return timed_; }
  const QuatCurveOptions<T>& options() const noexcept { return options_; }
  /// The control points as used: normalized and (unless keep_signs) unflipped.
  std::span<const Quat<T>> control_points() const noexcept { return points_; }

  /// The curve at x, with the outside-range policy.
  Quat<T> operator()(T x) const;
  /// The curve at x with derivatives up to `order` (0, 1 or 2; higher ones are left zero).
  CurveSample<T> evaluate(T x, int order = 2) const;
  /// Segment k's own construction at x (extrapolated past the segment's span): one-sided values
  /// at joints, as the continuity report needs.
  CurveSample<T> evaluate_segment(std::size_t k, T x, int order = 2) const;
  /// The span [x_begin, x_end] of segment k.
  std::pair<T, T> segment_span(std::size_t k) const noexcept;

  /// The curve at each x of xs into out (same size; throws qv::Error otherwise).
  void sample(std::span<const T> xs, std::span<Quat<T>> out) const;
  /// The curve with derivatives at each x of xs into out (same size).
  void sample(std::span<const T> xs, std::span<CurveSample<T>> out, int order = 2) const;
  /// N = out.size() samples at x_k = begin + (end − begin)·k/(N − 1), k = 0 … N − 1 (N = 1:
  /// begin; begin > end sweeps backwards). Requires finite begin and end (qv::Error otherwise).
  void sample_uniform(T begin, T end, std::span<Quat<T>> out) const;
  /// The same over the whole domain, [domain_begin, domain_end].
  void sample_uniform(std::span<Quat<T>> out) const { sample_uniform(domain_begin(), domain_end(), out); }

 private:
  friend QuatCurve<T> detail::build_curve_window<T>(const detail::CurveWindow<T>& window);
  // The model (splines, the expmap's ω_j) of the window's segments: the one construction of
  // whole curves and of windows of them.
  explicit QuatCurve(const detail::CurveWindow<T>& window);
  void build_model(const detail::CurveWindow<T>& window);
  void build_model_omegas();
  // The compiled track (compiled_curve.hpp) reads the model it reduces to kernel constants.
  friend struct detail::CurveModelAccess<T>;

  // Calls f with whichever spline this curve evaluates through (they share segment structure).
  template <class F>
  decltype(auto) with_spline(F&& f) const {
    if (rotvec_knots_) return f(*rotvec_knots_);
    if (sphere_) return f(*sphere_);
    if (euclid_) return f(*euclid_);
    return f(*base_);
  }
  template <class S>
  CurveSample<T> numeric(const S& value_at, T x, T span, int order) const;
  CurveSample<T> cumulative(std::size_t k, T x, int order) const;
  Quat<T> segment_value(std::size_t k, T x) const;

  QuatCurveOptions<T> options_;
  bool timed_;
  std::vector<Quat<T>> points_;
  std::optional<Spline<Quat<T>, Slerp<Quat<T>>>> sphere_;  // sphere and expmap spaces
  std::optional<Spline<Quat<T>, Lerp<Quat<T>>>> euclid_;
  std::optional<Spline<Vec3<T>, Lerp<Vec3<T>>>> base_;     // expmap-base
  Quat<T> base_point_{};
  // kRotationSpline (and open kMinAccel, through its samples): the segments' knots (a
  // piecewise-linear spline of zero vectors, for its segment structure), the key starting each
  // segment and its rotation-vector cubic {c0, c1, c2}.
  std::optional<Spline<Vec3<T>, Lerp<Vec3<T>>>> rotvec_knots_;
  std::vector<Quat<T>> rotvec_keys_;
  std::vector<std::array<Vec3<T>, 3>> rotvec_cubics_;
  std::vector<Vec3<T>> omegas_;  // expmap: log(x_{j−1}⁻¹ x_j) at each segment point j ≥ 1
  bool analytic_ = false;
};

/// A keyframe: a time and an orientation.
template <class T>
struct Key {
  T time{};
  Quat<T> q{};
};

/// A timed keyframe track: QuatCurve over keys with their times; `outside` is chosen
/// explicitly (clamp or extrapolate before the first and after the last key).
template <class T>
QuatCurve<T> make_track(std::span<const Key<T>> keys, QuatCurveOptions<T> options, OutsideRange outside);

/// The jumps across one joint between segments: value (geodesic distance on S^3), angular
/// velocity and angular acceleration (Euclidean norms of the differences).
template <class T>
struct JointContinuity {
  std::size_t left_segment = 0;  ///< the joint between this segment and the next (or the first, closing a loop)
  T x = 0;
  T value_jump = 0, velocity_jump = 0, acceleration_jump = 0;
};

/// A measured continuity report of a curve.
template <class T>
struct ContinuityReport {
  std::vector<JointContinuity<T>> joints;
  T max_value_jump = 0, max_velocity_jump = 0, max_acceleration_jump = 0;
  T max_speed = 0, max_acceleration = 0;  ///< the largest |ω|, |α| seen, to read the jumps against
};

/// Evaluates both sides of every joint (each segment's own construction at the joint) and reports
/// the jumps; the scales come from `samples_per_segment` samples inside each segment.
template <class T>
ContinuityReport<T> continuity_report(const QuatCurve<T>& curve, int samples_per_segment = 8);

/// ∫ |α(x)|² dx over the domain, by composite Simpson's rule with `samples_per_segment` (even)
/// intervals in each segment, each segment evaluated on its own construction.
template <class T>
T integrated_squared_acceleration(const QuatCurve<T>& curve, int samples_per_segment = 64);

extern template class QuatCurve<float>;
extern template class QuatCurve<double>;
extern template QuatCurve<float> make_track(std::span<const Key<float>>, QuatCurveOptions<float>, OutsideRange);
extern template QuatCurve<double> make_track(std::span<const Key<double>>, QuatCurveOptions<double>, OutsideRange);
extern template ContinuityReport<float> continuity_report(const QuatCurve<float>&, int);
extern template ContinuityReport<double> continuity_report(const QuatCurve<double>&, int);
extern template float integrated_squared_acceleration(const QuatCurve<float>&, int);
extern template double integrated_squared_acceleration(const QuatCurve<double>&, int);

}  // namespace qv
