// The batched kernels, written once over a vector struct S of batch_simd.hpp. batch.cpp includes
// this file once per instruction set, inside that set's namespace and a region compiled for it,
// after `using F = <its float struct>; using D = <its double struct>;` — so there is no include
// guard, and nothing here may be used from outside the region but the Entry struct at the end.
// The kernels themselves are in two parts: the slerp and rotate kernels, and the segment kernels
// of the compiled curves, which build on the first.

#include "batch_slerp_kernels.inl"
#include "batch_segment_kernels.inl"

// The series the entry points take (SlerpSeries: cuts, sine terms, cosine terms, direct terms;
// their errors in series_mu): exact float no cut and 6 + 5 terms, exact double no cut and 15 + 13,
// fast no cut and 4 + 2. The cubic's slerps (levels 2 and 3 of its pyramid) cut arcs wider than
// π/4, then 3 + 2 terms (exact float) or 2 + 1 (fast), and a vector of nearer arcs takes Eberly's
// series on the whole arc, 5 terms (7e-8) or 3 (6e-6): with the rounding of the three levels the
// exact one stays inside the curve's 1e-6 rad (tests). The double cubic's exact slerps are the
// exact double slerp's.
using ExactFloatSeries = SlerpSeries<0, 6, 5>;
using ExactDoubleSeries = SlerpSeries<0, 15, 13>;
using FastSeries = SlerpSeries<0, 4, 2>;
using CubicFloatSeries = SlerpSeries<1, 3, 2, 5>;
using CubicFastSeries = SlerpSeries<1, 2, 1, 3>;

// The number of leading elements of x[0 … n) within [lo, hi] (NaN is not): a vector at a time,
// the first failing lane from the mask.
template <class S>
QV_SIMD_INLINE std::size_t run_length_within(const typename S::T* x, std::size_t n, typename S::T lo,
                                             typename S::T hi) {
  constexpr std::size_t L = S::kLanes;
  const typename S::V vlo = S::set1(lo), vhi = S::set1(hi);
  auto outside = [&](std::size_t at) {
    if constexpr (requires { S::lanes_outside(x, vlo, vhi); }) {
      return S::lanes_outside(x + at, vlo, vhi);
    } else {
      const typename S::V v = S::load(x + at);
      return S::bits(S::lor(S::unordered(v, v), S::lor(S::lt(v, vlo), S::gt(v, vhi))));
    }
  };
  std::size_t i = 0;
  // Two vectors a test: a sorted run is long, and its end is found once.
  for (; i + 2 * L <= n; i += 2 * L) {
    const unsigned a = outside(i), b = outside(i + L);
    if ((a | b) != 0) return i + std::size_t(a != 0 ? __builtin_ctz(a) : L + std::size_t(__builtin_ctz(b)));
  }
  for (; i + L <= n; i += L) {
    const unsigned out = outside(i);
    if (out != 0) return i + std::size_t(__builtin_ctz(out));
  }
  while (i < n && x[i] >= lo && x[i] <= hi) ++i;
  return i;
}

// The sorted sweep of sample_poly_sweep (batch.hpp): from segment k, runs of samples within a
// segment's run bounds, each through its fitted polynomial with no marks (the scan has found
// them within the segment, or past a clamped end, and not NaN); after
// a run the next sample is looked for in the neighbouring segments. Stops at a segment with no
// fit, a run shorter than min_run, or a sample in neither neighbour; returns the samples done.
template <class S>
QV_SIMD_INLINE std::size_t poly_sweep_runs(std::span<const kernels::PolySegmentConstants<typename S::T>> segments,
                                           std::size_t& k, const typename S::T* xs, typename S::T* out, std::size_t n,
                                           std::size_t min_run) {
  using T = typename S::T;
  auto holds = [&](std::size_t s, T x) { return x >= segments[s].run_lo && x <= segments[s].run_hi; };
  std::size_t i = 0;
  while (i < n && k < segments.size() && segments[k].degree != 0) {
    if (!holds(k, xs[i])) {
      if (k + 1 < segments.size() && holds(k + 1, xs[i])) {
        ++k;
      } else if (k > 0 && holds(k - 1, xs[i])) {
        --k;
      } else {
        break;
      }
      continue;
    }
    const kernels::PolySegmentConstants<T>& g = segments[k];
    const std::size_t m = 1 + run_length_within<S>(xs + i + 1, n - i - 1, g.run_lo, g.run_hi);
    if (m < min_run) break;
    poly_span_any<S>(g, xs + i, out + 4 * i, m);
    i += m;
  }
  return i;
}

struct Entry {
  static void slerp(const float* a, const float* b, const float* t, float* out, std::size_t n, bool shortest,
                    SlerpMode mode, bool stream, std::uint64_t* fallback) {
    if (mode == SlerpMode::kExact) {
      if (stream)
        slerp_span<F, ExactFloatSeries, true, false>(a, b, t, out, n, shortest, fallback);
      else
        slerp_span<F, ExactFloatSeries, false>(a, b, t, out, n, shortest, fallback);
    } else {
      if (stream)
        slerp_span<F, FastSeries, true, false>(a, b, t, out, n, shortest, fallback);
      else
        slerp_span<F, FastSeries, false>(a, b, t, out, n, shortest, fallback);
    }
  }
  static void slerp(const double* a, const double* b, const double* t, double* out, std::size_t n, bool shortest,
                    SlerpMode mode, bool stream, std::uint64_t* fallback) {
    if (mode == SlerpMode::kExact) {
      if (stream)
        slerp_span<D, ExactDoubleSeries, true>(a, b, t, out, n, shortest, fallback);
      else
        slerp_span<D, ExactDoubleSeries, false>(a, b, t, out, n, shortest, fallback);
    } else {
      if (stream)
        slerp_span<D, FastSeries, true>(a, b, t, out, n, shortest, fallback);
      else
        slerp_span<D, FastSeries, false>(a, b, t, out, n, shortest, fallback);
    }
  }
  static void rotate(const float* q, const float* v, float* out, std::size_t n) { rotate_span<F>(q, v, out, n); }
  static bool cubic(const kernels::CubicSegmentConstants<float>& g, const float* x, float* out, std::size_t n,
                    SlerpMode mode, std::uint64_t* fallback) {
    return mode == SlerpMode::kExact ? cubic_span<F, CubicFloatSeries>(g, x, out, n, fallback)
                                     : cubic_span<F, CubicFastSeries>(g, x, out, n, fallback);
  }
  static bool cubic(const kernels::CubicSegmentConstants<double>& g, const double* x, double* out, std::size_t n,
                    SlerpMode mode, std::uint64_t* fallback) {
    return mode == SlerpMode::kExact ? cubic_span<D, ExactDoubleSeries>(g, x, out, n, fallback)
                                     : cubic_span<D, CubicFastSeries>(g, x, out, n, fallback);
  }
  static bool poly(const kernels::PolySegmentConstants<float>& g, const float* x, float* out, std::size_t n,
                   std::uint64_t* fallback) {
    poly_span_any<F>(g, x, out, n);
    return poly_marks<F>(g, x, n, fallback);
  }
  static std::size_t poly_sweep(std::span<const kernels::PolySegmentConstants<float>> segments, std::size_t& k,
                                const float* x, float* out, std::size_t n, std::size_t min_run) {
    return poly_sweep_runs<F>(segments, k, x, out, n, min_run);
  }
  static std::size_t poly_uniform_sweep(std::span<const kernels::PolySegmentConstants<float>> segments, std::size_t& k,
                                        double a, double h, std::size_t first, std::size_t last, float* out) {
    return poly_uniform_sweep_runs<F>(segments, k, a, h, first, last, out);
  }
  static std::size_t run_length(const float* x, std::size_t n, float lo, float hi) {
    return run_length_within<F>(x, n, lo, hi);
  }
  static std::size_t run_length(const double* x, std::size_t n, double lo, double hi) {
    return run_length_within<D>(x, n, lo, hi);
  }
  static bool exp(const kernels::ExpSegmentConstants<float>& g, const float* x, float* out, std::size_t n,
                  std::uint64_t* fallback) {
    return g.cumulative ? exp_span<F, true>(g, x, out, n, fallback) : exp_span<F, false>(g, x, out, n, fallback);
  }
  static bool exp(const kernels::ExpSegmentConstants<double>& g, const double* x, double* out, std::size_t n,
                  std::uint64_t* fallback) {
    return g.cumulative ? exp_span<D, true>(g, x, out, n, fallback) : exp_span<D, false>(g, x, out, n, fallback);
  }
};
