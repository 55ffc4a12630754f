#pragma once
/// @file
/// The compiled track: a QuatCurve reduced once to per-segment constants that the batched
/// kernels (batch.hpp's instruction sets) sample fast. QuatCurve is the math — construction,
/// evaluation, derivatives; CompiledCurve is the runtime a player samples every frame (the
/// offline/runtime split of ozz-animation). Compiling costs about as much as a few hundred
/// samples a segment (bench/kernels_bench.cpp, `compile/…` rows; docs/performance.md), so compile
/// once and sample many times.
///
/// Each segment takes one of these paths (segment_path):
///  - kFitted (float tracks with fit_polynomials): four polynomials in the segment's parameter,
///    degree 3 to 11, the lowest within 2.5e-7 of the construction on R^4 (Chebyshev interpolation
///    of the construction in double, checked at 33 points in the kernel's own float arithmetic),
///    over the whole segment or, where its arc needs more (keys 90°–180° apart), over 2, 4, … 32
///    equal pieces of it; a sample is 4·degree fused multiply-adds;
///  - kFused: the construction's own fused kernel, a vector of samples in registers through the
///    whole construction — the sphere space's cubic pyramids of slerps (Bezier, Catmull-Rom,
///    B-spline, Kochanek–Bartels, any knots, uniform or timed), the expmap space's cumulative form
///    (any scheme, the optimizing spline included) and expmap-base;
///  - kSlerpBatches: a sphere-space cubic pyramid the fused kernel cannot take (a level-1 arc over
///    a quarter turn on S^3: raw paths, extreme knots) as six batched slerps;
///  - kEvaluate: everything else (euclid space, slerp and de Casteljau schemes, segments no kernel
///    reaches) by QuatCurve's own evaluation.
/// Samples outside the domain follow the curve's outside-range policy; extrapolated ones go
/// through the construction.
///
/// Accuracy, against QuatCurve::operator() at the same parameter (tests/core/compiled_curve_test.cpp):
/// float within 1e-6 rad with CompileOptions::mode kExact, double within 1e-13 rad; kFast's
/// slerps within their bound (batch.hpp). A sample's last bits may depend on its neighbours in
/// the batch (which kernel path a run takes), always within the bound.

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>

#include "quatviz/core/batch.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/quat_curve.hpp"

namespace qv {

/// How a compiled track samples a segment (see the file comment).
enum class SegmentPath { kFitted, kFused, kSlerpBatches, kEvaluate };

/// "fitted", "fused", "slerp-batches", "evaluate".
std::string_view to_string(SegmentPath path) noexcept;

/// How a curve is compiled.
struct CompileOptions {
  /// The slerps' mode in the sphere space's fused kernel and slerp batches (kFast: within
  /// batch.hpp's fast bound); fitted segments and the expmap spaces are the same in both.
  SlerpMode mode = SlerpMode::kExact;
  /// Float tracks: fit each segment a fused kernel takes with polynomials (kFitted); false keeps
  /// the fused kernels (a cheaper compile).
  bool fit_polynomials = true;
};

template <class T>
class CompiledCurve;

/// Working memory for sampling parameters in no order (they are grouped by segment first). One
/// per thread; it keeps its buffers between calls, so a call allocates nothing once they have
/// grown (its first call allocates them).
template <class T>
class CurveSampleScratch {
 public:
  CurveSampleScratch() noexcept;
  ~CurveSampleScratch();
  CurveSampleScratch(CurveSampleScratch&&) noexcept;
  CurveSampleScratch& operator=(CurveSampleScratch&&) noexcept;
  CurveSampleScratch(const CurveSampleScratch&) = delete;
  CurveSampleScratch& operator=(const CurveSampleScratch&) = delete;

 private:
  friend class CompiledCurve<T>;
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;  // made by the first call that uses it
};

/// A QuatCurve compiled for fast sampling. Immutable once built: copies share the compiled
/// constants, and any number of threads may sample one track at once (each with its own scratch).
template <class T>
class CompiledCurve {
 public:
  /// Compiles `curve` (taken by value: move it in to avoid the copy). Never throws for a valid
  /// curve; a segment no kernel reaches falls back to kEvaluate.
  explicit CompiledCurve(QuatCurve<T> curve, const CompileOptions& options = {});

  /// The curve this track samples (for evaluate, derivatives and its domain).
  const QuatCurve<T>& curve() const noexcept;
  const CompileOptions& options() const noexcept;

  /// The curve at each x of xs into out (the same size; qv::Error otherwise). Any order: sorted
  /// runs go through their segment's kernel as they come; samples in no order are grouped by
  /// segment in blocks of 16384 through `scratch`. NaN parameters give what the curve gives.
  void sample(std::span<const T> xs, std::span<Quat<T>> out, CurveSampleScratch<T>& scratch) const;
  /// The same with a scratch of its own (allocated for the call: pass one to sample often).
  void sample(std::span<const T> xs, std::span<Quat<T>> out) const;

  /// N = out.size() evenly spaced samples, x_i = begin + (end − begin)·i/(N − 1) computed in
  /// double (N = 1: begin; begin > end sweeps backwards), the values of sample at x_i (tests:
  /// float within 1e-6 rad of the double curve at x_i). Requires finite begin and end (qv::Error
  /// otherwise). On a float track's fitted segments no parameter is formed, searched for or
  /// checked: each segment's samples are found from its span by arithmetic on x_i in double and
  /// each sample's polynomial parameter is one fused multiply-add of its index, so a sample costs
  /// the polynomials and little else (the fixed-rate case: a curve drawn every frame, a track
  /// exported at a frame rate).
  void sample_uniform(T begin, T end, std::span<Quat<T>> out) const;
  /// The same over the curve's whole domain.
  void sample_uniform(std::span<Quat<T>> out) const;
  /// The same evenly spaced samples with their angular velocity and acceleration up to `order`
  /// (0, 1 or 2; qv::Error otherwise), as QuatCurve::evaluate gives them at x_i (rounded to T).
  /// Double tracks' fused sphere-space segments take the curve's own central differences
  /// (quat_curve.hpp) of the exact fused kernel's values — the five values a sample needs in one
  /// batch per segment, steps past a segment's ends on that segment's own construction, as
  /// evaluate takes them; tests: ω within 1e-7 and α within 1e-4 of evaluate's, relative to the
  /// curve's largest |ω| and |α|. Every other segment, and float tracks (whose kernel values over
  /// the steps would cost ω and α digits evaluate keeps), are evaluate itself.
  void sample_uniform(T begin, T end, std::span<CurveSample<T>> out, int order) const;

  /// The path segment k's samples take (kEvaluate for k past the last segment).
  SegmentPath segment_path(std::size_t k) const noexcept;
  /// The degree of segment k's fitted polynomials (the highest over its pieces), 0 where it has none.
  int fitted_degree(std::size_t k) const noexcept;
  /// How many pieces segment k's fits take (1, 2, 4, … 32), 0 where it has none.
  std::size_t fitted_pieces(std::size_t k) const noexcept;

 private:
  struct Track;
  std::shared_ptr<const Track> track_;
};

extern template class CurveSampleScratch<float>;
extern template class CurveSampleScratch<double>;
extern template class CompiledCurve<float>;
extern template class CompiledCurve<double>;

}  // namespace qv
