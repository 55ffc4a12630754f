#pragma once
// What the compiled track (compiled_curve.cpp) reads of a QuatCurve's model to reduce it to
// kernel constants: its splines, the expmap space's ω_j, the expmap-base point. Private to the
// library; QuatCurve names it a friend.

#include <optional>
#include <vector>

#include "quatviz/core/quat_curve.hpp"

namespace qv::detail {

template <class T>
struct CurveModelAccess {
  static const auto& sphere(const QuatCurve<T>& c) noexcept { return c.sphere_; }
  static const auto& base(const QuatCurve<T>& c) noexcept { return c.base_; }
  /// The expmap space's cumulative form (ω_j on the sphere spline's segments).
  static bool cumulative(const QuatCurve<T>& c) noexcept { return c.analytic_; }
  static const std::vector<Vec3<T>>& omegas(const QuatCurve<T>& c) noexcept { return c.omegas_; }
  static const Quat<T>& base_point(const QuatCurve<T>& c) noexcept { return c.base_point_; }
  template <class F>
  static decltype(auto) with_spline(const QuatCurve<T>& c, F&& f) {
    return c.with_spline(std::forward<F>(f));
  }
};

}  // namespace qv::detail
