#include "quatviz/core/quat_curve_stream.hpp"

#include "quatviz/core/compiled_curve.hpp"

#include <algorithm>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

#include "curve_window.hpp"
#include "quatviz/core/error.hpp"

namespace qv {

bool is_global_scheme(SplineScheme scheme) noexcept {
  return scheme == SplineScheme::kDeCasteljau || scheme == SplineScheme::kMinAccel ||
         scheme == SplineScheme::kRotationSpline;
}

namespace {

// Keys kept from the survey at each end: enough for every segment rule's reach past a window
// (two keys back, four ahead) and for the phantom ends and wraps of the end segments.
constexpr std::size_t kEndKeys = 8;
// How far a segment's keys reach from its index k: [k − 2, k + 4] (B-spline knots, timed);
// Bezier's segment k uses keys 3k … 3k + 3.
constexpr std::ptrdiff_t kReachBack = 2, kReachAhead = 4;

template <class T>
struct PreparedKey {
  Quat<T> q{};
  T t = 0;
};

// Reads the source's keys as the whole curve prepares them: normalized, unflipped unless
// keep_signs, times checked against their predecessors; errors prefixed with where().
template <class T>
class PreparedReader {
 public:
  PreparedReader(const KeySource<T>& source, const CurveStreamOptions<T>& options)
      : source_(source), options_(options) {}

  void rewind() {
    source_.rewind();
    index_ = 0;
  }

  std::optional<PreparedKey<T>> next() {
    const std::optional<Key<T>> key = source_.next();
    if (!key) return std::nullopt;
    PreparedKey<T> p;
    try {
      p.q = detail::prepare_control_point(key->q, index_);
      if (!options_.curve.keep_signs && index_ > 0 && dot(previous_.q, p.q) < T(0)) p.q = -p.q;
      if (options_.timed) {
        p.t = key->time;
        check_key_time(index_, p.t, previous_.t);
      }
    } catch (const Error& e) {
      throw Error(source_.where ? source_.where() + ": " + e.what() : std::string(e.what()));
    }
    previous_ = p;
    ++index_;
    return p;
  }

  std::size_t index() const noexcept { return index_; }

 private:
  const KeySource<T>& source_;
  const CurveStreamOptions<T>& options_;
  std::size_t index_ = 0;
  PreparedKey<T> previous_{};
};

// The keys of the extended sequence that windows read: the first and last kEndKeys from the
// survey, and a sliding run of the second pass.
template <class T>
class KeyWindow {
 public:
  KeyWindow(PreparedReader<T>& reader, std::size_t n, std::vector<PreparedKey<T>> head,
            std::vector<PreparedKey<T>> tail, const SplineOptions<T>& spline)
      : reader_(reader), n_(n), head_(std::move(head)), tail_(std::move(tail)), spline_(spline) {}

  // Holds keys [a, b] (clipped to the keys there are), read forward; keys before a are dropped.
  void hold(std::ptrdiff_t a, std::ptrdiff_t b) {
    a = std::max<std::ptrdiff_t>(a, 0);
    b = std::min<std::ptrdiff_t>(b, std::ptrdiff_t(n_) - 1);
    while (!run_.empty() && first_ < a) run_.pop_front(), ++first_;
    if (run_.empty()) first_ = std::max(first_, a);
    while (std::ptrdiff_t(reader_.index()) < first_) read();  // skip keys no window needs
    while (first_ + std::ptrdiff_t(run_.size()) <= b) run_.push_back(read());
  }

  // Key i on the extended sequence (wrapped and negated on closed curves), as CurveWindow asks.
  Quat<T> point(std::ptrdiff_t i) const {
    const auto [j, wraps] = detail::wrap_index(i, n_);
    const Quat<T>& q = key(std::ptrdiff_t(j)).q;
    return spline_.negate_on_wrap && wraps % 2 != 0 ? -q : q;
  }
  T time(std::ptrdiff_t i) const {
    const auto [j, wraps] = detail::wrap_index(i, n_);
    return key(std::ptrdiff_t(j)).t + T(wraps) * spline_.period;
  }

 private:
  PreparedKey<T> read() {
    std::optional<PreparedKey<T>> k = reader_.next();
    if (!k) throw Error("the key source ended after " + std::to_string(reader_.index()) + " keys on its second pass, not " +
                        std::to_string(n_) + " as on its first: the input changed between the two passes");
    // The ends were seen in the survey: a second pass that differs there has changed.
    const std::size_t at = reader_.index() - 1;
    const PreparedKey<T>* seen = at < head_.size() ? &head_[at] : at + tail_.size() >= n_ ? &tail_[at + tail_.size() - n_] : nullptr;
    if (seen && (!(seen->q == k->q) || !(seen->t == k->t)))
      throw Error("key " + std::to_string(at) + " differs between the key source's two passes: the input changed");
    return *k;
  }

  const PreparedKey<T>& key(std::ptrdiff_t j) const {
    if (j >= first_ && j < first_ + std::ptrdiff_t(run_.size())) return run_[std::size_t(j - first_)];
    if (j < std::ptrdiff_t(head_.size())) return head_[std::size_t(j)];
    if (j >= std::ptrdiff_t(n_ - tail_.size())) return tail_[std::size_t(j - std::ptrdiff_t(n_ - tail_.size()))];
    // The segment rules reach no further than kReachBack / kReachAhead: a key outside is a bug.
    throw std::logic_error("stream_curve: key " + std::to_string(j) + " is outside the window [" + std::to_string(first_) +
                           ", " + std::to_string(first_ + std::ptrdiff_t(run_.size())) + ")");
  }

  PreparedReader<T>& reader_;
  std::size_t n_;
  std::vector<PreparedKey<T>> head_, tail_;
  const SplineOptions<T>& spline_;
  std::deque<PreparedKey<T>> run_;
  std::ptrdiff_t first_ = 0;
};

// The parameter of sample i of N over [begin, end], as the command line has always placed them.
template <class T>
T sample_parameter(std::size_t i, std::size_t samples, T begin, T end) {
  if (samples == 1) return begin;
  if (i + 1 == samples) return end;
  return begin + (end - begin) * T(i) / T(samples - 1);
}

// The global schemes: the whole curve on every key.
template <class T>
CurveStreamSummary<T> stream_global(const KeySource<T>& source, const CurveStreamOptions<T>& options,
                                    const std::function<void(std::size_t, T, const CurveSample<T>&)>& emit) {
  std::vector<Quat<T>> qs;
  std::vector<T> ts;
  source.rewind();
  while (std::optional<Key<T>> k = source.next()) {
    qs.push_back(k->q);
    if (options.timed) ts.push_back(k->time);
  }
  const QuatCurve<T> curve(std::span<const Quat<T>>(qs), options.curve, std::span<const T>(ts));
  CurveStreamSummary<T> summary{qs.size(), curve.segment_count(), curve.domain_begin(), curve.domain_end()};
  if (options.on_survey) options.on_survey(summary);
  for (std::size_t i = 0; i < options.samples; ++i) {
    const T x = sample_parameter(i, options.samples, summary.domain_begin, summary.domain_end);
    emit(i, x, curve.evaluate(x, options.order));
  }
  return summary;
}

}  // namespace

template <class T>
CurveStreamSummary<T> stream_curve(const KeySource<T>& source, const CurveStreamOptions<T>& options,
                                   const std::function<void(std::size_t, T, const CurveSample<T>&)>& emit) {
  if (options.window_segments == 0) throw Error("stream_curve: a window must hold at least one segment");
  if (!source.rewind || !source.next) throw Error("stream_curve: the key source needs rewind and next");
  if (is_global_scheme(options.curve.spline.scheme)) return stream_global(source, options, emit);

  // The survey: the count, the ends, every key checked as the whole curve checks it.
  PreparedReader<T> reader(source, options);
  reader.rewind();
  std::vector<PreparedKey<T>> head, tail;
  while (std::optional<PreparedKey<T>> k = reader.next()) {
    if (head.size() < kEndKeys) head.push_back(*k);
    tail.push_back(*k);
    if (tail.size() > 2 * kEndKeys) tail.erase(tail.begin(), tail.begin() + std::ptrdiff_t(kEndKeys));
  }
  const std::size_t n = reader.index();
  if (tail.size() > kEndKeys) tail.erase(tail.begin(), tail.end() - std::ptrdiff_t(kEndKeys));
  QuatCurveOptions<T> curve = options.curve;
  SplineOptions<T>& so = curve.spline;
  check_spline_points(so.scheme, so.ends, n);
  const bool closed = so.ends == SplineEnds::kClosed;
  if (options.timed) {
    auto t = [&](std::size_t i) { return i < head.size() ? head[i].t : tail[i + tail.size() - n].t; };
    check_time_span(so.ends, t(0), t(1), t(n - 2), t(n - 1), so.period);
  }
  if (!curve.keep_signs && closed && n > 1 && dot(tail.back().q, head.front().q) < T(0)) so.negate_on_wrap = true;

  const std::size_t segments = spline_segment_count(so.scheme, so.ends, n);
  KeyWindow<T> keys(reader, n, head, tail, so);
  detail::CurveWindow<T> w;
  w.options = curve;
  w.count = n;
  w.point = [&keys](std::ptrdiff_t i) { return keys.point(i); };
  if (options.timed) w.time = [&keys](std::ptrdiff_t i) { return keys.time(i); };
  w.base_point = curve.base_point ? normalized(*curve.base_point) : head.front().q;
  auto window_of = [&](std::size_t first, std::size_t count) {
    w.first = first;
    w.segments = count;
    return detail::build_curve_window(w);
  };
  // The domain, from the end segments (the survey's keys reach them).
  CurveStreamSummary<T> summary;
  summary.keys = n;
  summary.segments = segments;
  summary.domain_begin = window_of(0, 1).segment_span(0).first;
  summary.domain_end = window_of(segments - 1, 1).segment_span(0).second;
  if (options.on_survey) options.on_survey(summary);

  const bool bezier = so.scheme == SplineScheme::kBezier;
  const bool clamp = curve.outside == OutsideRange::kClamp;
  const std::size_t width = options.window_segments;
  reader.rewind();
  std::optional<QuatCurve<T>> window;
  // options.compiled: the window's compiled track, and the samples waiting for it (sample i0 on).
  const bool compiled = options.compiled && options.order == 0 &&
                        options.samples >= kCompiledSamplesPerSegment * summary.segments;
  std::optional<CompiledCurve<T>> track;
  constexpr std::size_t kBlock = 1024;
  std::vector<T> block_x, block_at;
  std::vector<Quat<T>> block_q;
  std::size_t block_first = 0;
  auto flush = [&] {
    if (block_at.empty()) return;
    block_q.resize(block_at.size());
    track->sample(block_at, block_q);
    for (std::size_t j = 0; j < block_at.size(); ++j) emit(block_first + j, block_x[j], CurveSample<T>{block_q[j], {}, {}});
    block_x.clear(), block_at.clear();
  };
  std::size_t c0 = 0, c1 = 0, k = 0;
  for (std::size_t i = 0; i < options.samples; ++i) {
    const T x = sample_parameter(i, options.samples, summary.domain_begin, summary.domain_end);
    // As QuatCurve::evaluate: outside the domain a clamped curve gives its end value alone.
    T at = x;
    int order = options.order;
    if (clamp && (x < summary.domain_begin || x > summary.domain_end)) {
      at = x < summary.domain_begin ? summary.domain_begin : summary.domain_end;
      order = 0;
    }
    // As Spline::locate: uniform segments by the truncated offset, timed ones by their starts
    // (a joint belongs to the segment after it; samples come in increasing order).
    if (!options.timed) {
      const T d = at - summary.domain_begin;
      const std::size_t last = segments - 1;
      k = !(d > T(0)) ? 0 : d >= T(last) ? last : std::size_t(d);
    }
    for (;;) {
      if (!window || k < c0 || k >= c1) {
        if (window && k < c0) throw std::logic_error("stream_curve: samples went back to an earlier window");
        c0 = (k / width) * width;
        c1 = std::min(segments, c0 + width);
        const auto a = std::ptrdiff_t(bezier ? 3 * c0 : c0) - kReachBack;
        const auto b = std::ptrdiff_t(bezier ? 3 * c1 : c1 - 1) + kReachAhead;
        keys.hold(a, b);
        if (compiled) flush();
        track.reset();
        window.reset();
        window.emplace(window_of(c0, c1 - c0));
        if (compiled) track.emplace(*window);
      }
      if (!options.timed || k + 1 >= segments || at < window->segment_span(k - c0).second) break;
      ++k;
    }
    if (compiled) {
      if (block_at.empty()) block_first = i;
      block_x.push_back(x), block_at.push_back(at);
      if (block_at.size() == kBlock) flush();
      continue;
    }
    CurveSample<T> sample = window->evaluate_segment(k - c0, at, order);
    if (order < options.order) sample.velocity = {}, sample.acceleration = {};
    emit(i, x, sample);
  }
  if (compiled) flush();
  return summary;
}

template CurveStreamSummary<float> stream_curve(const KeySource<float>&, const CurveStreamOptions<float>&,
                                                const std::function<void(std::size_t, float, const CurveSample<float>&)>&);
template CurveStreamSummary<double> stream_curve(const KeySource<double>&, const CurveStreamOptions<double>&,
                                                 const std::function<void(std::size_t, double, const CurveSample<double>&)>&);

}  // namespace qv
