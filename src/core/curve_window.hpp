#pragma once
// The keys a QuatCurve's model is built from, read by index on the extended sequence: the whole
// list (QuatCurve's public constructor) or a window of a longer one (stream_curve). Both build
// through the same function, so a window's segments are the whole curve's, bit for bit.

#include <cstddef>
#include <functional>

#include "quatviz/core/quat.hpp"
#include "quatviz/core/quat_curve.hpp"

namespace qv::detail {

template <class T>
struct CurveWindow {
  /// The curve's options with negate_on_wrap resolved (the keys below are unflipped already).
  QuatCurveOptions<T> options;
  /// The number of keys of the whole curve.
  std::size_t count = 0;
  /// Prepared key i (normalized, unflipped): i in [0, count), or any i on a closed curve
  /// (wrapped, negated past a negated wrap).
  std::function<Quat<T>(std::ptrdiff_t)> point;
  /// Key i's time (closed: shifted by the period per wrap); empty when untimed.
  std::function<T(std::ptrdiff_t)> time;
  /// The global segments to build: [first, first + segments).
  std::size_t first = 0, segments = 0;
  /// expmap-base: the base point p0 of v_i = log(p0⁻¹ p_i).
  Quat<T> base_point{};
};

/// Key i normalized (normalized(), so any finite non-zero key), or qv::Error naming the index
/// and the value.
template <class T>
Quat<T> prepare_control_point(const Quat<T>& q, std::size_t index);

/// The branch of log(p0⁻¹ q) that a closed expmap-base loop uses at a key reached through a
/// negated wrap (q = −p_j): v̂(|v| ± π) for v = log_map(p0⁻¹ p_j), whichever lies nearer
/// `reference` (the log of the key across the seam), so the loop continues through −p_j instead
/// of turning back; where v = 0, π along the reference (x̂ when that is zero too).
template <class T>
Vec3<T> negated_log_branch(const Vec3<T>& v, const Vec3<T>& reference);

}  // namespace qv::detail
