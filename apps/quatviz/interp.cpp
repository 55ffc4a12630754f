// quatviz interp: every interpolation scheme of the library on control points from a CSV file,
// sampled into a CSV file, in bounded memory: local schemes are evaluated in windows of
// --chunk-segments segments built from a sliding window of the input, read in a second pass.

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "quat_input.hpp"
#include "quatviz/core/quat_curve.hpp"

namespace qv::app {

namespace {

constexpr const char* kHelp = R"(usage: quatviz interp --in FILE --out FILE --scheme SCHEME [--space SPACE] [--ends ENDS]
                      --samples N [--keep-signs] [--times] [--velocity] [--acceleration]
                      [--scalar-last] [--tension T --continuity C --bias B] [--knots SPACING]
                      [--period P] [--strict] [--precision D] [--chunk-segments K]

Interpolates unit quaternions (columns w,x,y,z; t first with --times; x,y,z,w with
--scalar-last) and writes N samples: a header u,w,x,y,z (t,... with --times), rows at
u = S k/(N-1), k = 0..N-1, S the number of segments (with --times: at evenly spaced times over
the curve's span).

  SCHEME  slerp, bezier, catmull-rom, bspline, decasteljau, squad, kochanek-bartels, min-accel
  SPACE   sphere (Schlag's construction with slerp; the default), euclid (lerp on R^4, then
          normalized), expmap (the cumulative exponential form), expmap-base (log relative to the
          first point, a Euclidean spline in R^3)
  ENDS    open (default), extrapolate, clamp, closed
  --velocity      adds wx,wy,wz: the space-frame angular velocity per unit of u (or of t)
  --acceleration  adds ax,ay,az: its derivative
  --keep-signs    use the quaternions as given, as points of S^3 (default: unflip consecutive
                  ones so each dot with its predecessor is >= 0)
  --knots         catmull-rom knot spacing without times: uniform, centripetal, chordal
  --period        closed curves with --times: the duration of the whole loop
  --strict        any deviation from unit length is an error (default: a deviation up to 1e-2
                  is normalized with a warning)
  --precision     significant digits (default 17)
  --chunk-segments  segments per evaluation window (default 4096): the memory bound
'-' reads standard input or writes standard output.

example: quatviz interp --in keys.csv --out curve.csv --scheme catmull-rom --space expmap
         --ends extrapolate --samples 200 --velocity
)";

// A temporary copy of standard input, so that it can be read twice.
class Spool {
 public:
  explicit Spool(const std::string& path) : path_(path) {
    if (path != "-") return;
    std::string name = (std::filesystem::temp_directory_path() / "quatviz-stdin-XXXXXX").string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw Error("cannot spool standard input to a temporary file");
    temp_ = name;
    std::FILE* out = ::fdopen(fd, "wb");
    char buf[1 << 16];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0) std::fwrite(buf, 1, n, out);
    const bool failed = std::ferror(out) || std::ferror(stdin);
    std::fclose(out);
    if (failed) throw Error("cannot spool standard input to " + temp_);
    path_ = temp_;
  }
  ~Spool() {
    if (!temp_.empty()) std::remove(temp_.c_str());
  }
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_, temp_;
};

struct Settings {
  QuatCurveOptions<double> curve;
  bool times = false, keep_signs = false, strict = false, scalar_last = false;
  bool velocity = false, acceleration = false;
  std::size_t samples = 0, chunk = 4096;
};

// What the first pass learns: the count, the ends of the (unflipped) sequence, and the whole
// sequence when a global scheme needs it.
struct Survey {
  std::size_t n = 0;
  std::vector<QuatRow> head, tail;  // the first and last four rows
  std::vector<QuatRow> all;         // global schemes only
};

bool global_scheme(SplineScheme s) { return s == SplineScheme::kDeCasteljau || s == SplineScheme::kMinAccel; }

Survey survey(const std::string& path, const Settings& s) {
  QuatInput in(path, s.times, s.strict, s.scalar_last, !s.keep_signs);
  Survey v;
  const bool keep_all = global_scheme(s.curve.spline.scheme);
  while (auto r = in.next()) {
    if (v.head.size() < 4) v.head.push_back(*r);
    v.tail.push_back(*r);
    if (v.tail.size() > 4) v.tail.erase(v.tail.begin());
    if (keep_all) v.all.push_back(*r);
  }
  v.n = in.count();
  in.report_normalized();
  return v;
}

// The curve evaluated window by window. Segment k of the whole curve is segment k − offset of a
// small QuatCurve built on the window of points that segment k … k + K − 1 depend on, with the
// same options (closed curves: their unrolled points, as an open curve).
class WindowedCurve {
 public:
  WindowedCurve(const std::string& path, const Settings& s, const Survey& survey)
      : s_(s), survey_(survey), input_(path, s.times, s.strict, s.scalar_last, !s.keep_signs) {
    const SplineOptions<double>& so = s.curve.spline;
    n_ = survey.n;
    segments_ = spline_segment_count(so.scheme, so.ends, n_);
    closed_ = so.ends == SplineEnds::kClosed;
    negate_wrap_ = closed_ && !s.keep_signs && dot(survey.tail.back().q, survey.head.front().q) < 0;
    base_ = survey.head.front().q;
  }

  std::size_t segments() const noexcept { return segments_; }

  // Segment k's own construction at global parameter x (u, or t).
  CurveSample<double> evaluate(std::size_t k, double x, int order) {
    if (!mini_ || k < c0_ || k >= c1_) load(k);
    const std::size_t j = std::size_t(std::ptrdiff_t(k) - offset_);
    const double local = s_.times ? x : x - double(offset_);
    return mini_->evaluate_segment(j, local, order);
  }

  // The span of segment k in the global parameter.
  std::pair<double, double> span(std::size_t k) {
    if (!mini_ || k < c0_ || k >= c1_) load(k);
    const auto [a, b] = mini_->segment_span(std::size_t(std::ptrdiff_t(k) - offset_));
    return s_.times ? std::pair{a, b} : std::pair{a + double(offset_), b + double(offset_)};
  }

 private:
  // Point i of the extended sequence: unrolled past either end of a closed curve (negated past
  // a negated wrap, times shifted by the period).
  QuatRow point(std::ptrdiff_t i) {
    const auto sn = std::ptrdiff_t(n_);
    if (i < 0 || i >= sn) {
      const std::ptrdiff_t m = ((i % sn) + sn) % sn, wraps = (i - m) / sn;
      QuatRow r = m < 4 ? survey_.head[std::size_t(m)] : survey_.tail[std::size_t(m - (sn - std::ptrdiff_t(survey_.tail.size())))];
      if (negate_wrap_ && wraps % 2 != 0) r.q = -r.q;
      r.t += double(wraps) * s_.curve.spline.period;
      return r;
    }
    while (std::ptrdiff_t(read_) <= i) {
      auto r = input_.next();
      if (!r) throw Error(input_.path() + ": the input changed between the two passes");
      window_.push_back(*r);
      ++read_;
    }
    return window_[std::size_t(i - first_)];
  }

  void load(std::size_t k) {
    const SplineOptions<double>& so = s_.curve.spline;
    c0_ = (k / s_.chunk) * s_.chunk;
    c1_ = std::min(segments_, c0_ + s_.chunk);
    const bool bezier = so.scheme == SplineScheme::kBezier;
    // The points segments c0 … c1 − 1 use, with a margin of three on each side (their phantom
    // ends, tangents and B-spline knots reach two beyond).
    std::ptrdiff_t a = bezier ? std::ptrdiff_t(3 * c0_) : std::ptrdiff_t(c0_) - 3;
    std::ptrdiff_t b = bezier ? std::ptrdiff_t(3 * c1_) : std::ptrdiff_t(c1_) + 3;
    if (!closed_) {
      a = std::max<std::ptrdiff_t>(a, 0);
      b = std::min<std::ptrdiff_t>(b, std::ptrdiff_t(n_) - 1);
    }
    // Drop what no later window needs (windows only move forward).
    const std::ptrdiff_t keep_from = std::max<std::ptrdiff_t>(a, 0);
    while (first_ < keep_from && !window_.empty()) {
      window_.pop_front();
      ++first_;
    }
    std::vector<Quatd> qs;
    std::vector<double> ts;
    for (std::ptrdiff_t i = a; i <= b; ++i) {
      const QuatRow r = point(i);
      qs.push_back(r.q);
      ts.push_back(r.t);
    }
    QuatCurveOptions<double> o = s_.curve;
    o.keep_signs = true;  // the stream is unflipped already, across windows
    o.spline.negate_on_wrap = false;
    o.base_point = base_;
    const bool central_pair = so.scheme == SplineScheme::kCatmullRom || so.scheme == SplineScheme::kBSpline;
    if (closed_) {
      o.spline.ends = SplineEnds::kOpen;
      offset_ = a + (central_pair ? 1 : 0);
    } else {
      offset_ = bezier ? a / 3 : a;
    }
    mini_.emplace(std::span<const Quatd>(qs), o, s_.times ? std::span<const double>(ts) : std::span<const double>());
  }

  const Settings& s_;
  const Survey& survey_;
  QuatInput input_;
  std::size_t n_ = 0, segments_ = 0;
  bool closed_ = false, negate_wrap_ = false;
  Quatd base_{};
  std::deque<QuatRow> window_;
  std::ptrdiff_t first_ = 0;  // index of window_.front()
  std::size_t read_ = 0;
  std::size_t c0_ = 0, c1_ = 0;
  std::ptrdiff_t offset_ = 0;
  std::optional<QuatCurve<double>> mini_;
};

}  // namespace

int run_interp(std::span<const std::string_view> argv, bool parse_only) {
  if (!argv.empty() && (argv[0] == "--help" || argv[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const Args args("interp", argv,
                  {"--in", "--out", "--scheme", "--space", "--ends", "--samples", "--tension", "--continuity", "--bias",
                   "--knots", "--period", "--precision", "--chunk-segments"},
                  {"--keep-signs", "--times", "--velocity", "--acceleration", "--scalar-last", "--strict"});
  for (const char* required : {"--in", "--out", "--scheme", "--samples"})
    if (!args.has(required)) throw Error(std::string(required) + " is required (see 'quatviz interp --help')");
  Settings s;
  s.curve.spline.scheme = parse_spline_scheme(args.text("--scheme", ""));
  s.curve.spline.ends = parse_spline_ends(args.text("--ends", "open"));
  s.curve.spline.spacing = parse_knot_spacing(args.text("--knots", "uniform"));
  s.curve.spline.tension = args.number("--tension", 0);
  s.curve.spline.continuity = args.number("--continuity", 0);
  s.curve.spline.bias = args.number("--bias", 0);
  s.curve.space = parse_curve_space(args.text("--space", "sphere"));
  s.times = args.has("--times");
  s.keep_signs = args.has("--keep-signs");
  s.curve.keep_signs = s.keep_signs;
  s.strict = args.has("--strict");
  s.scalar_last = args.has("--scalar-last");
  s.velocity = args.has("--velocity");
  s.acceleration = args.has("--acceleration");
  s.samples = std::size_t(args.integer("--samples", 0, 1, 1L << 40));
  s.chunk = std::size_t(args.integer("--chunk-segments", 4096, 1, 1L << 30));
  const int precision = int(args.integer("--precision", 17, 1, 17));
  const bool closed = s.curve.spline.ends == SplineEnds::kClosed;
  if (args.has("--period")) {
    if (!s.times) throw Error("--period applies to closed curves with --times");
    s.curve.spline.period = args.number("--period", 0);
  } else if (s.times && closed) {
    throw Error("a closed curve with --times needs --period (the duration of the whole loop)");
  }
  if (s.curve.spline.spacing != KnotSpacing::kUniform && s.times)
    throw Error("--knots applies without --times (with times, the times are the knots)");

  if (parse_only) return 0;  // the arguments are valid; no file is touched
  const Spool spool(std::string(args.text("--in", "")));
  const Survey v = survey(spool.path(), s);
  try {
    check_spline_points(s.curve.spline.scheme, s.curve.spline.ends, v.n);
    if (s.times && closed && !(s.curve.spline.period > v.tail.back().t - v.head.front().t))
      throw Error("--period " + detail::format_number(s.curve.spline.period) + " must exceed the keys' span " +
                  detail::format_number(v.tail.back().t - v.head.front().t));
  } catch (const Error& e) {
    throw Error(spool.path() == "-" ? e.what() : std::string(args.text("--in", "")) + ": " + e.what());
  }

  std::vector<std::string> header{s.times ? "t" : "u"};
  static constexpr std::array<const char*, 4> kScalarFirst{"w", "x", "y", "z"}, kScalarLast{"x", "y", "z", "w"};
  for (const char* c : s.scalar_last ? kScalarLast : kScalarFirst) header.emplace_back(c);
  if (s.velocity) header.insert(header.end(), {"wx", "wy", "wz"});
  if (s.acceleration) header.insert(header.end(), {"ax", "ay", "az"});
  const int order = s.acceleration ? 2 : s.velocity ? 1 : 0;

  // Global schemes hold the whole curve; the others are evaluated window by window.
  std::optional<QuatCurve<double>> whole;
  std::optional<WindowedCurve> windows;
  std::size_t segments;
  if (global_scheme(s.curve.spline.scheme)) {
    std::vector<Quatd> qs;
    std::vector<double> ts;
    for (const QuatRow& r : v.all) {
      qs.push_back(r.q);
      ts.push_back(r.t);
    }
    QuatCurveOptions<double> o = s.curve;
    o.keep_signs = true;
    if (closed && !s.keep_signs && dot(qs.back(), qs.front()) < 0) o.spline.negate_on_wrap = true;
    whole.emplace(std::span<const Quatd>(qs), o, s.times ? std::span<const double>(ts) : std::span<const double>());
    segments = whole->segment_count();
  } else {
    windows.emplace(spool.path(), s, v);
    segments = windows->segments();
  }
  // The domain: [0, S], or the span of the times the segments cover.
  double begin = 0, end = double(segments);
  if (whole) {
    begin = whole->domain_begin();
    end = whole->domain_end();
  } else if (s.times) {
    begin = windows->span(0).first;
    end = windows->span(segments - 1).second;
  }

  CsvWriter out(std::string(args.text("--out", "")), header, precision);
  std::vector<double> row(header.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < s.samples; ++i) {
    const double x = s.samples == 1 ? begin : (i + 1 == s.samples ? end : begin + (end - begin) * double(i) / double(s.samples - 1));
    CurveSample<double> c;
    if (whole) {
      c = whole->evaluate(x, order);
    } else {
      if (s.times) {
        // A joint belongs to the segment after it, as in QuatCurve::locate.
        while (k + 1 < segments && x >= windows->span(k).second) ++k;
      } else {
        k = std::min(std::size_t(std::max(0.0, std::floor(x))), segments - 1);
      }
      c = windows->evaluate(k, x, order);
    }
    std::size_t f = 0;
    row[f++] = x;
    if (s.scalar_last) {
      for (double value : {c.q.x, c.q.y, c.q.z, c.q.w}) row[f++] = value;
    } else {
      for (double value : {c.q.w, c.q.x, c.q.y, c.q.z}) row[f++] = value;
    }
    if (s.velocity)
      for (double value : c.velocity) row[f++] = value;
    if (s.acceleration)
      for (double value : c.acceleration) row[f++] = value;
    out.row(row);
  }
  out.finish();
  return 0;
}

int run_interp(std::span<const std::string_view> argv) { return run_interp(argv, false); }

}  // namespace qv::app
