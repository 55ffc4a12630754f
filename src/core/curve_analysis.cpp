// The measured analyses of a quaternion curve: the continuity report (both sides of every joint,
// each segment's own construction) and the integrated squared angular acceleration.

#include <algorithm>
#include <cmath>
#include <string>

#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/quat_curve.hpp"

namespace qv {

template <class T>
ContinuityReport<T> continuity_report(const QuatCurve<T>& curve, int samples_per_segment) {
  ContinuityReport<T> r;
  const std::size_t segments = curve.segment_count();
  const bool closed = curve.options().spline.ends == SplineEnds::kClosed;
  auto joint = [&](std::size_t left, std::size_t right) {
    const T x_left = curve.segment_span(left).second, x_right = curve.segment_span(right).first;
    const CurveSample<T> a = curve.evaluate_segment(left, x_left), b = curve.evaluate_segment(right, x_right);
    JointContinuity<T> j;
    j.left_segment = left;
    j.x = x_left;
    // A loop that wraps negated meets its start at −q_0 (ω and α do not see the sign).
    const bool negated = right == 0 && curve.options().spline.negate_on_wrap;
    j.value_jump = geodesic_distance(a.q, negated ? -b.q : b.q);
    j.velocity_jump = norm(a.velocity - b.velocity);
    j.acceleration_jump = norm(a.acceleration - b.acceleration);
    r.max_value_jump = std::max(r.max_value_jump, j.value_jump);
    r.max_velocity_jump = std::max(r.max_velocity_jump, j.velocity_jump);
    r.max_acceleration_jump = std::max(r.max_acceleration_jump, j.acceleration_jump);
    r.joints.push_back(j);
  };
  for (std::size_t k = 0; k + 1 < segments; ++k) joint(k, k + 1);
  if (closed && segments > 1) joint(segments - 1, 0);
  for (std::size_t k = 0; k < segments; ++k) {
    const auto [x0, x1] = curve.segment_span(k);
    for (int i = 0; i <= samples_per_segment; ++i) {
      const CurveSample<T> s = curve.evaluate_segment(k, x0 + (x1 - x0) * T(i) / T(samples_per_segment));
      r.max_speed = std::max(r.max_speed, norm(s.velocity));
      r.max_acceleration = std::max(r.max_acceleration, norm(s.acceleration));
    }
  }
  return r;
}

template <class T>
T integrated_squared_acceleration(const QuatCurve<T>& curve, int samples_per_segment) {
  if (samples_per_segment < 2 || samples_per_segment % 2 != 0)
    throw Error("integrated_squared_acceleration: samples_per_segment must be even and >= 2, got " +
                std::to_string(samples_per_segment));
  T total = 0;
  for (std::size_t k = 0; k < curve.segment_count(); ++k) {
    const auto [x0, x1] = curve.segment_span(k);
    const T h = (x1 - x0) / T(samples_per_segment);
    T sum = 0;
    for (int i = 0; i <= samples_per_segment; ++i) {
      const T a2 = squared_norm(curve.evaluate_segment(k, x0 + h * T(i)).acceleration);
      sum += a2 * (i == 0 || i == samples_per_segment ? T(1) : (i % 2 ? T(4) : T(2)));
    }
    total += sum * h / T(3);
  }
  return total;
}

template ContinuityReport<float> continuity_report(const QuatCurve<float>&, int);
template ContinuityReport<double> continuity_report(const QuatCurve<double>&, int);
template float integrated_squared_acceleration(const QuatCurve<float>&, int);
template double integrated_squared_acceleration(const QuatCurve<double>&, int);

}  // namespace qv
