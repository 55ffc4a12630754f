// The compiled track's sampling (compiled_curve.hpp): runs of samples sent through the kernels of
// batch_kernels.hpp segment by segment, samples in no order grouped by segment first, evenly
// spaced samples swept without their parameters, and samples with derivatives from the curve's
// own differences. Its construction is compiled_curve_build.cpp.

#include "quatviz/core/compiled_curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "quatviz/core/error.hpp"
#include "compiled_track.hpp"
#include "curve_differences.hpp"

namespace qv {

std::string_view to_string(SegmentPath path) noexcept {
  switch (path) {
    case SegmentPath::kFitted: return "fitted";
    case SegmentPath::kFused: return "fused";
    case SegmentPath::kSlerpBatches: return "slerp-batches";
    case SegmentPath::kEvaluate: return "evaluate";
  }
  return "?";
}


template <class T>
CurveSampleScratch<T>::CurveSampleScratch() noexcept = default;
template <class T>
CurveSampleScratch<T>::~CurveSampleScratch() = default;
template <class T>
CurveSampleScratch<T>::CurveSampleScratch(CurveSampleScratch&&) noexcept = default;
template <class T>
CurveSampleScratch<T>& CurveSampleScratch<T>::operator=(CurveSampleScratch&&) noexcept = default;


template <class T>
void CompiledCurve<T>::Track::sample(std::span<const T> xs, std::span<Quat<T>> out,
                                     CurveSampleScratch<T>& scratch) const {
  if (xs.size() != out.size())
    throw Error("CompiledCurve::sample: " + std::to_string(xs.size()) + " parameters but room for " +
                std::to_string(out.size()) + " samples");
  const SlerpMode mode = options.mode;
  const bool sphere_fused = !cubic_segments.empty(), exp_fused = !exp_segments.empty();
  if (!sphere_fused && !exp_fused) {
    for (std::size_t i = 0; i < xs.size(); ++i) out[i] = curve(xs[i]);
    return;
  }
  const bool clamp = curve.options().outside == OutsideRange::kClamp;
  const T a = curve.domain_begin(), b = curve.domain_end();
  auto clamped = [&](T x) { return clamp ? std::clamp(x, a, b) : x; };
  // Shorter runs would leave most of a vector's lanes idle.
  constexpr std::size_t kMinRun = 8;
  std::uint64_t fallback[kernels::kCubicChunk / 64];
  // Samples go by bins: the fitted pieces of a float track's segments (several to a segment
  // where its arc needs them), else the segments. Bin b's kernel over m parameters xk into outk
  // — its fitted polynomials where it has them, else its segment's fused kernel: whether it
  // marked samples (and wrote the marks).
  auto fitted = [&](std::size_t bin) { return !pieces.empty() && pieces[bin].degree != 0; };
  auto bin_kernel = [&](std::size_t bin, const T* xk, T* outk, std::size_t m) {
    if constexpr (std::is_same_v<T, float>) {
      if (fitted(bin)) return kernels::sample_poly_segment(pieces[bin], xk, outk, m, fallback);
    }
    const std::size_t k = segment_of_bin(bin);
    return sphere_fused ? kernels::sample_cubic_segment(cubic_segments[k], xk, outk, m, mode, fallback)
                        : kernels::sample_exp_segment(exp_segments[k], xk, outk, m, fallback);
  };
  // Bin b's kernel over n parameters xk into outk; the samples it marks are evaluated
  // directly (at xk[i], written to outk[i]).
  auto run_fused = [&](std::size_t bin, const T* xk, Quat<T>* outk, std::size_t n) {
    for (std::size_t s = 0; s < n; s += kernels::kCubicChunk) {
      const std::size_t m = std::min(kernels::kCubicChunk, n - s);
      if (!bin_kernel(bin, xk + s, &outk[s].w, m)) continue;
      for (std::size_t w = 0; w < (m + 63) / 64; ++w)
        for (std::uint64_t bits = fallback[w]; bits != 0; bits &= bits - 1) {
          const std::size_t at = s + w * 64 + std::size_t(__builtin_ctzll(bits));
          outk[at] = marked_value(segment_of_bin(bin), xk[at]);
        }
    }
  };
  auto fusable = [&](std::size_t bin) {
    if (fitted(bin)) return true;
    const std::size_t k = segment_of_bin(bin);
    return sphere_fused ? cubic_segments[k].usable : exp_segments[k].usable;
  };
  // The parameters a run in bin b takes (open past a clamped end of the domain).
  auto bin_bounds = [&](std::size_t bin) {
    return pieces.empty() ? run_bounds(bin) : std::pair<T, T>{pieces[bin].run_lo, pieces[bin].run_hi};
  };
  // Samples in no order (look-ups at arbitrary times) are collected, grouped by segment with a
  // counting sort, so that each segment's share runs through its fused kernel like a sorted
  // run, and put back; in blocks, with the caller's scratch (kept from call to call: allocating it
  // afresh each call costs more than the kernels, in page faults).
  constexpr std::size_t kScatterBlock = std::size_t(1) << 14;
  if (!scratch.buffers_) scratch.buffers_ = std::make_unique<Buffers>();
  Buffers& sc = *scratch.buffers_;
  sc.index.clear(), sc.segment.clear();
  const std::size_t segments = bin_count();
  auto flush_scattered = [&] {
    const std::size_t m = sc.index.size();
    if (m == 0) return;
    sc.count.assign(segments + 1, 0);
    for (std::size_t k : sc.segment) ++sc.count[k + 1];
    for (std::size_t k = 0; k < segments; ++k) sc.count[k + 1] += sc.count[k];
    sc.order.resize(m), sc.x.resize(m), sc.out.resize(m);
    // sc.rest holds the next free slot of each segment while the order is built.
    sc.rest.assign(sc.count.begin(), sc.count.end() - 1);
    for (std::size_t i = 0; i < m; ++i) sc.order[sc.rest[sc.segment[i]]++] = sc.index[i];
    for (std::size_t i = 0; i < m; ++i) sc.x[i] = xs[sc.order[i]];
    sc.rest.clear();
    for (std::size_t k = 0; k < segments; ++k) {
      const std::size_t b0 = sc.count[k], b1 = sc.count[k + 1];
      if (b1 > b0 && fusable(k)) {
        run_fused(k, sc.x.data() + b0, sc.out.data() + b0, b1 - b0);
        for (std::size_t i = b0; i < b1; ++i) out[sc.order[i]] = sc.out[i];
      } else {
        for (std::size_t i = b0; i < b1; ++i) sc.rest.push_back(sc.order[i]);
      }
    }
    if (sphere_fused) {
      if (!sc.rest.empty()) sample_pyramid_batches(xs, sc.rest, out);
    } else {
      for (std::size_t at : sc.rest) out[at] = curve(xs[at]);
    }
    sc.index.clear(), sc.segment.clear();
  };
  // Sample i, in bin k, waits for the grouping.
  auto collect = [&](std::size_t i, std::size_t k) {
    sc.index.push_back(i), sc.segment.push_back(k);
    if (sc.index.size() == kScatterBlock) flush_scattered();
  };
  const std::size_t n = xs.size();
  // After this many short runs in a row the samples are taken to be in no order: the rest are
  // only located and collected (runs that turn up later are grouped all the same), without the
  // run search's span look-up and scan.
  constexpr std::size_t kShortRunsToScatter = 8;
  std::size_t short_runs = 0;
  for (std::size_t i = 0; i < n;) {
    if (short_runs == kShortRunsToScatter) {
      Access::with_spline(curve, [&](const auto& spline) {
        for (; i < n; ++i) {
          const T x = clamped(xs[i]);
          collect(i, bin_of(spline.locate(x).segment, x));
        }
      });
      break;
    }
    const T first = clamped(xs[i]);
    const std::size_t k = bin_of(Access::with_spline(curve, [first](const auto& s) { return s.locate(first).segment; }), first);
    if constexpr (std::is_same_v<T, float>) {
      // Fitted pieces take sorted runs in one sweep, piece after piece, without coming back here
      // for each: one look-up, scan call and kernel dispatch a sweep rather than a run.
      if (fitted(k)) {
        std::size_t at = k;
        const std::size_t done = kernels::sample_poly_sweep(pieces, at, xs.data() + i, &out[i].w, n - i, kMinRun);
        if (done > 0) {
          i += done, short_runs = 0;
          continue;
        }
      }
    }
    // The run's end, with the clamp folded into the bounds (run_bounds), on the widest vectors
    // (a scan one sample at a time would cost more than the expmap kernels it feeds) once the
    // next sample is in (samples in no order rarely are: their runs of one cost no call).
    const auto [lo, hi] = bin_bounds(k);
    std::size_t j = i + 1;
    if (j < n && xs[j] >= lo && xs[j] <= hi) j += 1 + kernels::run_length_within(xs.data() + j + 1, n - j - 1, lo, hi);
    short_runs = j - i < kMinRun ? short_runs + 1 : 0;
    if (j - i >= kMinRun && fusable(k)) {
      run_fused(k, xs.data() + i, out.data() + i, j - i);
    } else {
      for (std::size_t s = i; s < j; ++s) collect(s, k);
    }
    i = j;
  }
  flush_scattered();
}

template <class T>
void CompiledCurve<T>::Track::sample_pyramid_batches(std::span<const T> xs, std::span<const std::size_t> indices,
                                                     std::span<Quat<T>> out) const {
  const SlerpMode mode = options.mode;
  const auto& spline = *sphere();
  const QuatPath path = spline.interpolator().path;
  constexpr std::size_t kBlock = 512;
  // On the heap: for double the block's arrays are about 140 KB, too much for small thread stacks.
  std::vector<std::vector<Quat<T>>> ends(2, std::vector<Quat<T>>(kBlock)), l1(3, std::vector<Quat<T>>(kBlock)),
      l2(2, std::vector<Quat<T>>(kBlock));
  std::vector<Quat<T>> result(kBlock);
  std::vector<std::vector<T>> f(6, std::vector<T>(kBlock));
  std::vector<std::size_t> seg(kBlock);
  // The segments the samples fall in, built as they are met (sorted samples build each once).
  std::vector<BatchedSegment> built;
  std::vector<std::size_t> built_index;
  const T a = curve.domain_begin(), b = curve.domain_end();
  auto span_of = [](auto& v, std::size_t m) { return std::span(v.data(), m); };
  auto cspan_of = [](const auto& v, std::size_t m) {
    return std::span<const typename std::decay_t<decltype(v)>::value_type>(v.data(), m);
  };
  for (std::size_t start = 0; start < indices.size(); start += kBlock) {
    const std::size_t m = std::min(kBlock, indices.size() - start);
    built.clear();
    built_index.clear();
    for (std::size_t i = 0; i < m; ++i) {
      T x = xs[indices[start + i]];
      if (curve.options().outside == OutsideRange::kClamp) x = std::clamp(x, a, b);
      const std::size_t k = spline.locate(x).segment;
      if (built_index.empty() || built_index.back() != k) {
        built.push_back(batched_segment(k));
        built_index.push_back(k);
      }
      seg[i] = built.size() - 1;
      const BatchedSegment& g = built.back();
      for (std::size_t j = 0; j < 6; ++j) f[j][i] = (x - g.x_begin) * g.scale[j] + g.shift[j];
    }
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t i = 0; i < m; ++i) {
        ends[0][i] = built[seg[i]].start[j];
        ends[1][i] = built[seg[i]].end[j];
      }
      slerp(cspan_of(ends[0], m), cspan_of(ends[1], m), cspan_of(f[j], m), span_of(l1[j], m), path, mode);
    }
    slerp(cspan_of(l1[0], m), cspan_of(l1[1], m), cspan_of(f[3], m), span_of(l2[0], m), path, mode);
    slerp(cspan_of(l1[1], m), cspan_of(l1[2], m), cspan_of(f[4], m), span_of(l2[1], m), path, mode);
    slerp(cspan_of(l2[0], m), cspan_of(l2[1], m), cspan_of(f[5], m), span_of(result, m), path, mode);
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t at = indices[start + i];
      // Segments whose level-1 nodes extrapolate beyond one step (extreme knots) are done directly:
      // float tracks by the construction in double.
      if (built[seg[i]].usable) {
        out[at] = result[i];
      } else {
        out[at] = marked_value(built_index[seg[i]], xs[at]);
      }
    }
  }
}

template <class T>
template <class X>
bool CompiledCurve<T>::Track::fused_from_segment_start(std::size_t k, const X& x_at, std::size_t i0, std::size_t i1,
                                                       std::span<Quat<T>> out) const {
  const bool cubic = !cubic_segments.empty();
  if (cubic ? !cubic_segments[k].usable : exp_segments.empty() || !exp_segments[k].usable) return false;
  // The constants with x measured from the segment's start, the clamp moved with it.
  auto shifted = [](auto c) {
    const double from = double(c.x_begin);
    c.x_lo = T(double(c.x_lo) - from), c.x_hi = T(double(c.x_hi) - from);
    c.x_begin = T(0);
    return std::pair{c, from};
  };
  constexpr std::size_t kBlock = 512;
  T xs[kBlock];
  std::uint64_t fallback[kBlock / 64];
  auto run = [&](const auto& shift) {
    const auto& [c, from] = shift;
    for (std::size_t s = i0; s < i1; s += kBlock) {
      const std::size_t m = std::min(kBlock, i1 - s);
      for (std::size_t j = 0; j < m; ++j) xs[j] = T(x_at(s + j) - from);
      bool marked;
      if constexpr (std::is_same_v<std::decay_t<decltype(c)>, kernels::CubicSegmentConstants<T>>)
        marked = kernels::sample_cubic_segment(c, xs, &out[s].w, m, options.mode, fallback);
      else
        marked = kernels::sample_exp_segment(c, xs, &out[s].w, m, fallback);
      if (!marked) continue;
      for (std::size_t w = 0; w < (m + 63) / 64; ++w)
        for (std::uint64_t bits = fallback[w]; bits != 0; bits &= bits - 1) {
          const std::size_t at = s + w * 64 + std::size_t(__builtin_ctzll(bits));
          out[at] = cubic ? construction_value(k, x_at(at)) : curve(T(x_at(at)));
        }
    }
  };
  if (cubic) run(shifted(cubic_segments[k]));
  else run(shifted(exp_segments[k]));
  return true;
}

template <class T>
void CompiledCurve<T>::Track::sample_uniform(T begin, T end, std::span<Quat<T>> out,
                                             CurveSampleScratch<T>& scratch) const {
  if (!std::isfinite(begin) || !std::isfinite(end))
    throw Error("CompiledCurve::sample_uniform: the range [" + detail::format_number(begin) + ", " +
                detail::format_number(end) + "] is not finite");
  const std::size_t n = out.size();
  if (n == 0) return;
  // x_i in double, as documented (a float curve's fitted runs take t from it without rounding
  // x to float); h, the step, only for the fitted runs' t and for estimates.
  const double a = double(begin), width = double(end) - a, h = n > 1 ? width / double(n - 1) : 0.0;
  auto x_at = [&](std::size_t i) { return n == 1 ? a : i + 1 == n ? double(end) : a + width * double(i) / double(n - 1); };
  // Samples i0 … i1 through sample, their parameters rounded to T.
  auto through_parameters = [&](std::size_t i0, std::size_t i1) {
    constexpr std::size_t kBlock = 512;
    T xs[kBlock];
    for (std::size_t s = i0; s < i1; s += kBlock) {
      const std::size_t m = std::min(kBlock, i1 - s);
      for (std::size_t j = 0; j < m; ++j) xs[j] = T(x_at(s + j));
      sample(std::span<const T>(xs, m), out.subspan(s, m), scratch);
    }
  };
  // Double curves, curves with no fits, and all samples at one point (begin = end, or N = 1:
  // sample takes them as one run).
  if constexpr (!std::is_same_v<T, float>) {
    through_parameters(0, n);
  } else {
    if (pieces.empty() || h == 0.0) return through_parameters(0, n);
    // The samples in the domain, first … last − 1, by arithmetic (x_i is monotonic): where the
    // rounding of an index could go either way, the sample is within about 1e-12 of the
    // domain's end, where either side gives the same value.
    const double lo = curve.domain_begin(), hi = curve.domain_end();
    const double before = ((h > 0 ? lo : hi) - a) / h;  // samples before x enters the domain
    const std::size_t first = before <= 0.0 ? 0 : before >= double(n) ? n : std::size_t(std::ceil(before));
    const std::size_t last = std::max(first, kernels::uniform_samples_through(a, h, h > 0 ? hi : lo, 0, n));
    through_parameters(0, first);
    through_parameters(last, n);
    if (first == last) return;
    const double x_first = a + h * double(first);
    const T x_round = T(x_first);
    std::size_t k = bin_of(Access::with_spline(curve, [&](const auto& s) { return s.locate(x_round).segment; }), x_round);
    // The float look-up can land in the neighbour of a sample next to a joint.
    if (x_first > double(pieces[k].run_hi) && k + 1 < pieces.size()) ++k;
    if (x_first < double(pieces[k].run_lo) && k > 0) --k;
    for (std::size_t i = first; i < last;) {
      i = kernels::sample_poly_uniform_sweep(pieces, k, a, h, i, last, &out[0].w);
      if (i == last) break;
      // Piece k has no fit: its samples through its segment's fused kernel at their parameters
      // measured from the segment's start (x_i − x_begin in double, then rounded: a float x_i
      // late on a long curve would carry its rounding into the curve), else by their parameters.
      const std::size_t j = kernels::uniform_run_end(pieces, k, a, h, i, last);
      const std::size_t segment = segment_of_bin(k);
      if (!fused_from_segment_start(segment, x_at, i, j, out)) {
        if (!cubic_segments.empty()) {
          for (std::size_t m = i; m < j; ++m) out[m] = construction_value(segment, x_at(m));
        } else {
          through_parameters(i, j);
        }
      }
      i = j;
      if (i < last) k = h > 0 ? k + 1 : k - 1;
    }
  }
}


template <class T>
void CompiledCurve<T>::Track::sample_uniform(T begin, T end, std::span<CurveSample<T>> out, int order) const {
  if (!std::isfinite(begin) || !std::isfinite(end))
    throw Error("CompiledCurve::sample_uniform: the range [" + detail::format_number(begin) + ", " +
                detail::format_number(end) + "] is not finite");
  if (order < 0 || order > 2)
    throw Error("CompiledCurve::sample_uniform: order " + std::to_string(order) + " is not 0, 1 or 2");
  const std::size_t n = out.size();
  if (n == 0) return;
  const double a = double(begin), width = double(end) - a;
  auto x_at = [&](std::size_t i) {
    return T(n == 1 ? a : i + 1 == n ? double(end) : a + width * double(i) / double(n - 1));
  };
  if (order == 0) {
    std::vector<Quat<T>> qs(n);
    CurveSampleScratch<T> scratch;
    sample_uniform(begin, end, qs, scratch);
    for (std::size_t i = 0; i < n; ++i) out[i] = CurveSample<T>{qs[i], {}, {}};
    return;
  }
  // Float kernel values over the steps h₁ (5e-3 of a segment) would lose ω and α digits that
  // evaluate keeps; the expmap spaces' derivatives are analytic, and other constructions have no
  // fused kernel: evaluate itself.
  if (!std::is_same_v<T, double> || cubic_segments.empty()) {
    for (std::size_t i = 0; i < n; ++i) out[i] = curve.evaluate(x_at(i), order);
    return;
  }
  const bool clamp = curve.options().outside == OutsideRange::kClamp;
  const T lo = curve.domain_begin(), hi = curve.domain_end();
  const auto& spline = *sphere();
  // Five values a sample (x, x ± h₁, x ± h₂), a kernel call's worth of samples a run.
  constexpr std::size_t kValues = 5, kRun = kernels::kCubicChunk / kValues;
  std::array<T, kValues * kRun> xs{};
  std::array<T, 4 * kValues * kRun> qs{};
  std::uint64_t fallback[kernels::kCubicChunk / 64];
  for (std::size_t i = 0; i < n;) {
    const T x = x_at(i);
    if (!(x >= lo && x <= hi) && (clamp || !std::isfinite(x))) {
      out[i++] = curve.evaluate(x, order);
      continue;
    }
    const std::size_t k = spline.locate(x).segment;
    if (!cubic_segments[k].usable) {
      out[i++] = curve.evaluate_segment(k, x, order);
      continue;
    }
    // The run: the samples that follow in segment k, as evaluate would locate them.
    std::size_t m = 1;
    while (i + m < n && m < kRun) {
      const T next = x_at(i + m);
      if (!(next >= lo && next <= hi) || spline.locate(next).segment != k) break;
      ++m;
    }
    const auto [x0, x1] = curve.segment_span(k);
    const detail::DifferenceSteps<T> h(x1 - x0);
    for (std::size_t j = 0; j < m; ++j) {
      const T xj = x_at(i + j);
      T* p = xs.data() + kValues * j;
      p[0] = xj, p[1] = xj + h.h1, p[2] = xj - h.h1, p[3] = xj + h.h2, p[4] = xj - h.h2;
    }
    // Unclamped: a step past the domain's end stays on the segment's construction, and one past
    // the segment's span is marked, for the segment's own evaluation below.
    kernels::CubicSegmentConstants<T> c = cubic_segments[k];
    c.x_lo = -std::numeric_limits<T>::infinity(), c.x_hi = std::numeric_limits<T>::infinity();
    const std::size_t count = kValues * m;
    const bool marked = kernels::sample_cubic_segment(c, xs.data(), qs.data(), count, SlerpMode::kExact, fallback);
    auto value = [&](std::size_t v) {
      if (marked && (fallback[v / 64] >> (v % 64) & 1u)) return curve.evaluate_segment(k, xs[v], 0).q;
      return Quat<T>{qs[4 * v], qs[4 * v + 1], qs[4 * v + 2], qs[4 * v + 3]};
    };
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t v = kValues * j;
      const detail::DifferenceValues<T> d{value(v), value(v + 1), value(v + 2), value(v + 3), value(v + 4)};
      out[i + j] = detail::from_differences(d, h, order);
    }
    i += m;
  }
}

template <class T>
CompiledCurve<T>::CompiledCurve(QuatCurve<T> curve, const CompileOptions& options)
    : track_(std::make_shared<const Track>(std::move(curve), options)) {}

template <class T>
const QuatCurve<T>& CompiledCurve<T>::curve() const noexcept {
  return track_->curve;
}

template <class T>
const CompileOptions& CompiledCurve<T>::options() const noexcept {
  return track_->options;
}

template <class T>
void CompiledCurve<T>::sample(std::span<const T> xs, std::span<Quat<T>> out, CurveSampleScratch<T>& scratch) const {
  track_->sample(xs, out, scratch);
}

template <class T>
void CompiledCurve<T>::sample(std::span<const T> xs, std::span<Quat<T>> out) const {
  CurveSampleScratch<T> scratch;
  track_->sample(xs, out, scratch);
}

template <class T>
void CompiledCurve<T>::sample_uniform(T begin, T end, std::span<Quat<T>> out) const {
  CurveSampleScratch<T> scratch;
  track_->sample_uniform(begin, end, out, scratch);
}

template <class T>
void CompiledCurve<T>::sample_uniform(T begin, T end, std::span<CurveSample<T>> out, int order) const {
  track_->sample_uniform(begin, end, out, order);
}

template <class T>
void CompiledCurve<T>::sample_uniform(std::span<Quat<T>> out) const {
  sample_uniform(track_->curve.domain_begin(), track_->curve.domain_end(), out);
}

template <class T>
SegmentPath CompiledCurve<T>::segment_path(std::size_t k) const noexcept {
  return track_->segment_path(k);
}

template <class T>
int CompiledCurve<T>::fitted_degree(std::size_t k) const noexcept {
  return track_->fitted_degree(k);
}

template <class T>
std::size_t CompiledCurve<T>::fitted_pieces(std::size_t k) const noexcept {
  return track_->fitted_degree(k) != 0 ? track_->pieces_of(k) : 0;
}

template class CurveSampleScratch<float>;
template class CurveSampleScratch<double>;
template class CompiledCurve<float>;
template class CompiledCurve<double>;

}  // namespace qv
