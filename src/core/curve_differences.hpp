#pragma once
// The central differences by which a curve's angular velocity and acceleration are found where
// they are not analytic (quat_curve.hpp's file comment: steps h₁ = eps^(1/3)·span for ω and
// h₂ = eps^(1/4)·span for α, span the segment's length in x). One rule for QuatCurve::evaluate
// and for the compiled track's evenly spaced samples with derivatives (compiled_curve.cpp), which
// take the same five values from the kernels.

#include <cmath>
#include <limits>

#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/quat_curve.hpp"

namespace qv::detail {

/// The two steps for a segment `span` long.
template <class T>
struct DifferenceSteps {
  T h1, h2;
  explicit DifferenceSteps(T span)
      : h1(std::cbrt(std::numeric_limits<T>::epsilon()) * span),
        h2(std::sqrt(std::sqrt(std::numeric_limits<T>::epsilon())) * span) {}
};

/// The curve's values at x and at x ± h₁, x ± h₂ (those an order needs; the rest unread).
template <class T>
struct DifferenceValues {
  Quat<T> at, ahead1, behind1, ahead2, behind2;
};

/// q, ω and α (up to `order`) from the values around x.
template <class T>
CurveSample<T> from_differences(const DifferenceValues<T>& v, const DifferenceSteps<T>& h, int order) {
  CurveSample<T> r;
  r.q = v.at;
  if (order >= 1) r.velocity = log_map(v.ahead1 * conjugate(v.behind1)) * (T(1) / h.h1);
  if (order >= 2) {
    const Vec3<T> ahead = log_map(v.ahead2 * conjugate(v.at)) * (T(2) / h.h2);
    const Vec3<T> behind = log_map(v.at * conjugate(v.behind2)) * (T(2) / h.h2);
    r.acceleration = (ahead - behind) * (T(1) / h.h2);
  }
  return r;
}

}  // namespace qv::detail
