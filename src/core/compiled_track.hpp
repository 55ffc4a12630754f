#pragma once
// The compiled track's implementation (compiled_curve.hpp): the per-segment constants it holds
// and the functions that build them (compiled_curve_build.cpp) and sample them
// (compiled_curve.cpp). Private to the library.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstddef>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "quatviz/core/compiled_curve.hpp"
#include "batch_kernels.hpp"
#include "curve_model_access.hpp"

namespace qv {

template <class T>
struct CurveSampleScratch<T>::Buffers {
  std::vector<std::size_t> index, segment, order, count, rest;
  std::vector<T> x;
  std::vector<Quat<T>> out;
};

template <class T>
struct CompiledCurve<T>::Track {
  using Access = detail::CurveModelAccess<T>;
  using Buffers = typename CurveSampleScratch<T>::Buffers;

  Track(QuatCurve<T> compiled, const CompileOptions& compile_options);

  // A segment of a cubic pyramid of slerps with its three level-1 nodes as slerps between fixed
  // end points, and every node's parameter as an affine function of the global parameter x
  // (f = (x − x_begin)·scale + shift, the level-1 ones already reduced to [0, 1]; measured from
  // the segment's start so that late times keep their digits).
  struct BatchedSegment {
    std::array<Quat<T>, 3> start{}, end{};
    T x_begin{};
    std::array<T, 6> scale{}, shift{};  // nodes (1,0), (1,1), (1,2), (2,0), (2,1), (3,0)
    bool usable = false;                // false: a level-1 arc over a quarter turn on S^3
  };

  const auto& sphere() const noexcept { return Access::sphere(curve); }
  const auto& base() const noexcept { return Access::base(curve); }
  bool cumulative() const noexcept { return Access::cumulative(curve); }
  // Segment k's pieces: [piece_first[k], piece_first[k + 1]) (float tracks with fits).
  std::size_t pieces_of(std::size_t k) const noexcept {
    return k + 1 < piece_first.size() ? piece_first[k + 1] - piece_first[k] : 0;
  }
  // The highest degree of segment k's fitted pieces, 0 where it has none.
  int fitted_degree(std::size_t k) const noexcept {
    int degree = 0;
    for (std::size_t p = 0; p < pieces_of(k); ++p) degree = std::max(degree, pieces[piece_first[k] + p].degree);
    return degree;
  }
  // The sampling bins: the pieces where the track has fits, else the segments.
  std::size_t bin_count() const noexcept { return pieces.empty() ? curve.segment_count() : pieces.size(); }
  std::size_t segment_of_bin(std::size_t b) const noexcept { return pieces.empty() ? b : piece_segment[b]; }
  // The bin of parameter x in segment k (its piece by the pieces' equal lengths, then their bounds).
  std::size_t bin_of(std::size_t k, T x) const noexcept {
    if (pieces.empty()) return k;
    const std::size_t first = piece_first[k], count = piece_first[k + 1] - first;
    if (count == 1) return first;
    const auto [x0, x1] = curve.segment_span(k);
    const double f = (double(x) - double(x0)) / (double(x1) - double(x0)) * double(count);
    std::size_t j = f > 0 ? std::min(count - 1, std::size_t(f)) : 0;
    while (j > 0 && x < pieces[first + j].run_lo) --j;
    while (j + 1 < count && x > pieces[first + j].run_hi) ++j;
    return first + j;
  }
  SegmentPath segment_path(std::size_t k) const noexcept;

  kernels::ExpSegmentConstants<T> exp_segment_constants(std::size_t k, T x_lo, T x_hi) const;
  // The fitted polynomials of segment k over [x0, x1] (degree 0: none within the tolerance).
  kernels::PolySegmentConstants<T> fit_piece(std::size_t k, T x0, T x1, T x_lo, T x_hi) const;
  // Appends segment k's pieces: as few equal ones as all fit, or one unfitted.
  void fit_segment(std::size_t k, T x_lo, T x_hi);
  // The sphere-space segment k's construction evaluated in double at xs (w, x, y, z each).
  template <std::size_t N>
  void construction_in_double(std::size_t k, const std::array<double, N>& xs, std::array<double, 4 * N>& out) const;
  // Sphere-space segment k's construction in double at x, rounded to T: a float track's value
  // where no kernel takes the sample (the float evaluation would carry x's rounding and its
  // own, up to 1e-4 rad on segments that extrapolate their level-1 arcs far).
  Quat<T> construction_value(std::size_t k, double x) const;
  Quat<double> construction_double(std::size_t k, double x) const;
  // The value of a sample in segment k that a kernel marked: within the domain, on float
  // sphere-space tracks, the construction in double; else (extrapolated, clamped, NaN) the curve.
  Quat<T> marked_value(std::size_t k, T x) const {
    if constexpr (std::is_same_v<T, float>) {
      if (!cubic_segments.empty() && x >= curve.domain_begin() && x <= curve.domain_end())
        return construction_value(k, double(x));
    }
    return curve(x);
  }
  static constexpr std::size_t kMaxPieces = 32;
  // The parameters a run of samples takes in segment k: its span, open past an end of the
  // domain the curve clamps to (all that clamps onto it).
  std::pair<T, T> run_bounds(std::size_t k) const noexcept;
  // Built on demand for the segments the slerp batches' samples fall in.
  BatchedSegment batched_segment(std::size_t k) const;
  // `scratch` is made when samples out of order need it.
  void sample(std::span<const T> xs, std::span<Quat<T>> out, CurveSampleScratch<T>& scratch) const;
  // The six batched slerps for the samples at `indices` (those outside long runs).
  void sample_pyramid_batches(std::span<const T> xs, std::span<const std::size_t> indices,
                              std::span<Quat<T>> out) const;
  void sample_uniform(T begin, T end, std::span<Quat<T>> out, CurveSampleScratch<T>& scratch) const;
  // Evenly spaced samples i0 … i1 in segment k through its fused kernel at x_at(i) − x_begin:
  // false (nothing written) where it has none.
  template <class X>
  bool fused_from_segment_start(std::size_t k, const X& x_at, std::size_t i0, std::size_t i1,
                                std::span<Quat<T>> out) const;
  void sample_uniform(T begin, T end, std::span<CurveSample<T>> out, int order) const;

  QuatCurve<T> curve;
  CompileOptions options;
  // The fused kernel's constants for every segment where the curve is a cubic pyramid of
  // slerps (the sphere space; empty otherwise).
  std::vector<kernels::CubicSegmentConstants<T>> cubic_segments;
  // The same for the exponential-map spaces (expmap's cumulative form, expmap-base).
  std::vector<kernels::ExpSegmentConstants<T>> exp_segments;
  // The fitted polynomials of every segment (float tracks with fit_polynomials and a fused
  // kernel; empty otherwise).
  std::vector<kernels::PolySegmentConstants<T>> pieces;
  std::vector<std::uint32_t> piece_first, piece_segment;
};

}  // namespace qv
