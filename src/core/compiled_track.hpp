#pragma once
// The compiled track's implementation (compiled_curve.hpp): the per-segment constants it holds
// and the functions that build them (compiled_curve_build.cpp) and sample them
// (compiled_curve.cpp). Private to the library.

#include <array>
#include <cstddef>
#include <span>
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
  int fitted_degree(std::size_t k) const noexcept { return k < fitted_segments.size() ? fitted_segments[k].degree : 0; }
  SegmentPath segment_path(std::size_t k) const noexcept;

  kernels::ExpSegmentConstants<T> exp_segment_constants(std::size_t k, T x_lo, T x_hi) const;
  kernels::PolySegmentConstants<T> poly_segment_constants(std::size_t k, T x_lo, T x_hi) const;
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
  std::vector<kernels::PolySegmentConstants<T>> fitted_segments;
};

}  // namespace qv
