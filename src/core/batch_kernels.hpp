#pragma once
// The curve kernels behind CompiledCurve (compiled_curve.cpp), compiled for each instruction set
// in batch.cpp: a segment's constants, reduced from the curve's construction, and the kernels
// and sweeps that sample them. Private to the library (not installed); their unit tests are
// tests/core/internal/batch_kernels_test.cpp.

#include <cstddef>
#include <cstdint>
#include <span>

#include "quatviz/core/batch.hpp"

namespace qv::kernels {


/// One segment of Schlag's cubic pyramid of slerps, reduced to constants: its three level-1 nodes
/// are slerps between fixed end points, written as arcs about their midpoints,
/// l1_j(f) = cos(u) mid_j + sin(u) perp_j with u = (f − ½)·angle_j (angle_j ≤ π/2, so |u| ≤ π/4
/// and a short Taylor polynomial gives sin and cos to rounding); every node's parameter is an
/// affine function of the global parameter x, f_j = (x − x_begin)·scale_j + shift_j (nodes
/// (1,0), (1,1), (1,2), (2,0), (2,1), (3,0)); levels 2 and 3 are the batched slerp's polynomial
/// (batch_slerp_kernels.inl). A vector of samples runs the whole pyramid in registers. (Used by
/// CompiledCurve.)
template <class T>
struct CubicSegmentConstants {
  T mid[3][4]{}, perp[3][4]{};  // w, x, y, z
  T angle[3]{};
  T x_begin{};
  T scale[6]{}, shift[6]{};
  T x_lo{}, x_hi{};  // x is clamped to [x_lo, x_hi] first (±infinity: not at all)
  bool shortest = true;
  bool usable = false;  // false: the polynomials do not reach (an arc over π/2, extreme knots)
};

/// The number of samples the fused kernel can take in one call (its fallback buffer's reach).
inline constexpr std::size_t kCubicChunk = 1024;

/// out (n quaternions as 4 scalars each) = the segment's curve at x[0 … n); n ≤ kCubicChunk
/// (qv::Error otherwise). Returns whether any sample is marked, for the caller to evaluate
/// otherwise — one the polynomials cannot do (a node parameter outside [0, 1]: extrapolation;
/// a NaN) — and only then writes the marks: bit i % 64 of fallback[i / 64] (n bits) set marks
/// sample i.
bool sample_cubic_segment(const CubicSegmentConstants<float>& seg, const float* x, float* out, std::size_t n,
                          SlerpMode mode, std::uint64_t* fallback);
/// The double overload.
bool sample_cubic_segment(const CubicSegmentConstants<double>& seg, const double* x, double* out, std::size_t n,
                          SlerpMode mode, std::uint64_t* fallback);

/// One segment of an exponential-map curve (quat_curve.hpp), reduced to constants. With σ =
/// (x − x_begin)·inv_span ∈ [0, 1] the segment's local parameter and p_i(σ) = Σ_k poly[i][k] σ^k:
///  - cumulative (Kim, Kim and Shin): u_j = p_j(σ) = |ω_j| B̃_j, the angle of the factor
///    exp(ω_j B̃_j) = cos u_j + sin u_j (0, ω̂_j), and q = x_0 ∏_j (cos u_j + sin u_j N_j) expanded:
///    q = Σ_{abc} w_a(u_1) w_b(u_2) w_c(u_3) K_{abc}, w_0 = cos, w_1 = sin, K_{abc} = x_0 N_1^a N_2^b N_3^c;
///  - base: v = (p_0, p_1, p_2)(σ) the Euclidean spline of logs, q = K_000 exp(v).
/// The cubic basis within a segment is a cubic polynomial in σ (each level of the pyramid is
/// affine in it), fitted from four evaluations and checked at three more; |u_j|, |v| ≤ 1.9 on
/// the segment, where cos and sin come from one short series (batch_segment_kernels.inl).
template <class T>
struct ExpSegmentConstants {
  T poly[3][4]{};
  T k[8][4]{};  // K_abc at index 4a + 2b + c; w, x, y, z
  T x_begin{}, inv_span{};
  T x_lo{}, x_hi{};
  bool cumulative = true;
  bool usable = false;
};

/// out = the exponential-map segment's curve at x[0 … n); n ≤ kCubicChunk; returns and marks as
/// sample_cubic_segment does (samples outside the segment, NaN).
bool sample_exp_segment(const ExpSegmentConstants<float>& seg, const float* x, float* out, std::size_t n,
                        std::uint64_t* fallback);
/// The double overload.
bool sample_exp_segment(const ExpSegmentConstants<double>& seg, const double* x, double* out, std::size_t n,
                        std::uint64_t* fallback);

/// The largest degree of a fitted segment polynomial (PolySegmentConstants).
inline constexpr int kPolyMaxDegree = 11;

/// The levels Estrin's scheme takes to evaluate n terms, ⌈log₂ n⌉ (the fitted kernel's:
/// t, t², t⁴, … one power a level).
constexpr int estrin_levels(int n) { return n <= 1 ? 0 : 1 + estrin_levels((n + 1) / 2); }

/// One segment of a float curve as four polynomials in t ∈ [−1, 1], its quaternion's components:
/// q(x) ≈ Σ_k coef[i][k] t^k (i = w, x, y, z), t = (x − x_begin)·scale − 1 (x first clamped to
/// [x_lo, x_hi]). Fitted when the track is compiled (CompiledCurve: Chebyshev interpolation of the
/// segment's construction evaluated in double, truncated where its tail is small, and checked
/// at 33 points in the kernel's own float arithmetic), so a sample costs 4·degree fused
/// multiply-adds.
template <class T>
struct PolySegmentConstants {
  T coef[4][kPolyMaxDegree + 1]{};  // w, x, y, z; coefficient k of t^k
  int degree = 0;                   // 0: no fit of degree ≤ kPolyMaxDegree met the tolerance
  T x_begin{}, scale{};
  T x_lo{}, x_hi{};  // ±infinity: no clamp
  T run_lo{}, run_hi{};  // the samples a sweep takes in this segment: its span, ±infinity past a clamped end (set with or without a fit)
};

/// out (n quaternions as 4 scalars each) = the fitted segment at x[0 … n); n ≤ kCubicChunk
/// (qv::Error otherwise, or for a segment with no fit: degree 0). Returns whether any sample is
/// marked — a NaN, or t beyond [−1, 1] by more than rounding (outside the segment:
/// extrapolation) — and only then writes the marks, as sample_cubic_segment does.
bool sample_poly_segment(const PolySegmentConstants<float>& seg, const float* x, float* out, std::size_t n,
                         std::uint64_t* fallback);

/// One past the last of the evenly spaced samples x_j = a + h·j (h ≠ 0) that have not passed
/// `bound` (x_j ≤ bound ascending, ≥ descending), clamped to [i, last]. By the reciprocal of h,
/// which a loop over runs keeps out of it (no division a run).
inline std::size_t uniform_samples_through(double a, double h, double bound, std::size_t i, std::size_t last) {
  const double steps = (bound - a) * (1.0 / h);
  if (!(steps >= double(i))) return i;
  return steps >= double(last - 1) ? last : std::size_t(steps) + 1;
}

/// One past the last of the evenly spaced samples x_i = a + h·i (h ≠ 0), from sample i on,
/// that lie in segment k of the n segments, by arithmetic: those up to the segment's run bound
/// (run_hi ascending, run_lo descending), or all up to `last` in the last segment the sweep
/// reaches (k = n − 1 ascending, 0 descending), clamped to [i, last]. With no search and no
/// check: where the rounding of the bound's index could go either way, the sample is within
/// about 1e-12 of the bound (a joint, where either segment's polynomial is good, or a domain end).
inline std::size_t uniform_run_end(std::span<const PolySegmentConstants<float>> segments, std::size_t k, double a,
                                   double h, std::size_t i, std::size_t last) {
  if (h > 0 ? k + 1 == segments.size() : k == 0) return last;
  return uniform_samples_through(a, h, h > 0 ? segments[k].run_hi : segments[k].run_lo, i, last);
}

/// Evenly spaced samples x_i = a + h·i (h ≠ 0), i = first … last − 1, all within the curve's
/// domain and sample `first` in segment k, through the fitted polynomials segment after
/// segment (k + 1 for h > 0, k − 1 for h < 0), each segment's samples as uniform_run_end gives
/// them: t_i = t_first + (i − first)·dt, t_first and dt from x_i in double, then one fused
/// multiply-add of the index a sample — no parameter read, searched for or checked
/// (CompiledCurve::sample_uniform). Each run's bounds and t are worked out during the run
/// before it, so they are ready when its loop ends (not after its mispredicted loop exit).
/// Writes sample i at out + 4i. Stops at a segment
/// with no fit that holds samples, k left there; returns where it stopped (last when done).
/// qv::Error for a step that is zero or not finite, a start that is not finite or a segment
/// past the span.
std::size_t sample_poly_uniform_sweep(std::span<const PolySegmentConstants<float>> segments, std::size_t& k, double a,
                                      double h, std::size_t first, std::size_t last, float* out);

/// Samples x[0 … n) into out (n quaternions as 4 scalars each) through the fitted polynomials
/// of a float curve's segments while they come in runs: from segment k (the caller's guess for
/// x[0]), the leading samples within its [run_lo, run_hi] are one run; after it the next sample
/// is looked for in segment k + 1, then k − 1 (ascending or descending sweeps). Stops at a
/// segment with no fit (degree 0), at a run shorter than min_run, or at a sample in neither
/// neighbour (or NaN), and leaves k at the segment it stopped in; returns the samples done.
/// A run's samples lie within its segment (or past a clamped end, where x is clamped onto
/// [x_lo, x_hi] as in sample_poly_segment), so none is marked (no fallback).
std::size_t sample_poly_sweep(std::span<const PolySegmentConstants<float>> segments, std::size_t& k, const float* x,
                              float* out, std::size_t n, std::size_t min_run);

/// The number of leading elements of x[0 … n) that lie within [lo, hi] (a NaN does not), on the
/// widest vectors: CompiledCurve::sample finds its runs of samples in one segment with it.
std::size_t run_length_within(const float* x, std::size_t n, float lo, float hi) noexcept;
/// The double overload.
std::size_t run_length_within(const double* x, std::size_t n, double lo, double hi) noexcept;

}  // namespace qv::kernels
