#pragma once
/// @file
/// A quaternion curve over keys too many to hold: evaluated window by window from a key source
/// read twice (a survey, then the evaluation), in memory bounded by the window, with the values
/// of the whole QuatCurve on the same keys, bit for bit. Each window is a QuatCurve built on the
/// segments it covers by the whole curve's own construction (Spline::KeyAccess), so there is one
/// set of segment rules; the global schemes (decasteljau, min-accel) hold every key.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "quatviz/core/quat_curve.hpp"

namespace qv {

/// Keys read one at a time, in order.
template <class T>
struct KeySource {
  /// Starts a pass from the first key; stream_curve makes two passes (one for the global
  /// schemes), which must give the same keys.
  std::function<void()> rewind;
  /// The next key of the pass, or nullopt after the last. Its time is read on timed curves only.
  std::function<std::optional<Key<T>>()> next;
  /// Optional: where the key last returned came from ("keys.csv:12"), to prefix errors about it.
  std::function<std::string()> where;
};

/// What stream_curve saw.
template <class T>
struct CurveStreamSummary {
  std::size_t keys = 0, segments = 0;
  T domain_begin = 0, domain_end = 0;
};

/// The fewest samples a segment at which stream_curve samples through compiled tracks: a
/// track's construction is repaid after 10 to 77 samples a segment (docs/performance.md).
inline constexpr std::size_t kCompiledSamplesPerSegment = 32;

/// The settings of stream_curve.
template <class T>
struct CurveStreamOptions {
  QuatCurveOptions<T> curve{};
  bool timed = false;            ///< keys carry times (the parameter is time)
  std::size_t samples = 0;       ///< N evenly spaced samples over the domain
  int order = 0;                 ///< derivatives to evaluate (0, 1, 2), as QuatCurve::evaluate
  std::size_t window_segments = 4096;  ///< segments a window holds: the memory bound (≥ 1)
  /// order 0 only: sample each window through its compiled track (compiled_curve.hpp) in blocks,
  /// the values within 1e-13 rad (double) of evaluate's rather than bit for bit, where there are
  /// at least kCompiledSamplesPerSegment samples a segment (fewer do not repay a track's
  /// construction: docs/performance.md's break-even); the global schemes and orders 1 and 2
  /// evaluate whatever this says.
  bool compiled = false;
  /// Optional: called once the keys are surveyed (counted and checked), before the first sample.
  std::function<void(const CurveStreamSummary<T>&)> on_survey;
};

/// Evaluates the curve that QuatCurve(keys, options.curve, times) would be at N evenly spaced
/// parameters x_i = begin + (end − begin)·i/(N − 1) of its domain (x_{N−1} = end; N = 1: begin),
/// handing emit(i, x_i, sample) each in order, with QuatCurve::evaluate's values bit for bit
/// (within the compiled track's bound with options.compiled).
/// Memory: O(window_segments) keys and segments for every scheme but decasteljau and min-accel,
/// which are global (every key moves every sample) and hold all keys. Errors (qv::Error, prefixed
/// with source.where() where the key is known): those of QuatCurve's constructor on the same
/// keys, and a second pass that differs from the first.
template <class T>
CurveStreamSummary<T> stream_curve(const KeySource<T>& source, const CurveStreamOptions<T>& options,
                                   const std::function<void(std::size_t, T, const CurveSample<T>&)>& emit);

/// Whether a scheme is global: every key moves every sample (decasteljau, min-accel), so a
/// stream of its keys is held whole.
bool is_global_scheme(SplineScheme scheme) noexcept;

extern template CurveStreamSummary<float> stream_curve(const KeySource<float>&, const CurveStreamOptions<float>&,
                                                       const std::function<void(std::size_t, float, const CurveSample<float>&)>&);
extern template CurveStreamSummary<double> stream_curve(
    const KeySource<double>&, const CurveStreamOptions<double>&,
    const std::function<void(std::size_t, double, const CurveSample<double>&)>&);

}  // namespace qv
