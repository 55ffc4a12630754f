// quatviz interp: every interpolation scheme of the library on control points from a CSV file,
// sampled into a CSV file, in bounded memory through qv::stream_curve (local schemes window by
// window, with the whole curve's values bit for bit).

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "pose_interp.hpp"
#include "quat_input.hpp"
#include "quatviz/core/quat_curve.hpp"
#include "quatviz/core/quat_curve_stream.hpp"
#include "quatviz/scene/output_file.hpp"

namespace qv::app {

namespace {

constexpr const char* kDescription = R"(Interpolates unit quaternions (columns w,x,y,z; t first with --times; x,y,z,w with
--scalar-last) and writes N samples: a header u,w,x,y,z (t,... with --times), rows at
u = S k/(N-1), k = 0..N-1, S the number of segments (with --times: at evenly spaced times over
the curve's span). '-' reads standard input or writes standard output. The output appears
whole or not at all (written beside it and renamed; removed on an error, Ctrl-C or SIGTERM); a
device such as /dev/null is written in place.

Long key lists: slerp, bezier, catmull-rom, bspline, squad and kochanek-bartels cost O(1) a
sample and stream in bounded memory; decasteljau (O(n^2) a sample: warned above 200 keys) and
min-accel (a global optimization, about 14 KB a key) hold every key.)";
constexpr const char* kExample = R"(example: quatviz interp --in keys.csv --out curve.csv --scheme catmull-rom --space expmap
         --ends extrapolate --samples 200 --velocity)";

struct InterpOptions {
  std::string in, out, scheme, ends = "open", at;
  std::optional<std::string> space, knots, uneven_tangents, motion, smoothness;
  std::optional<long> samples;  // this or --at
  long precision = 17, chunk_segments = 4096;
  std::optional<double> tension, continuity, bias, alpha;
  std::optional<double> period;
  bool keep_signs = false, times = false, velocity = false, acceleration = false, scalar_last = false, strict = false,
       normalize = false, force = false, unit_speed = false;
  TableOptions table;
};

// Options that only some schemes read are errors elsewhere, saying which scheme reads them.
void check_scheme_options(const InterpOptions& o, SplineScheme scheme) {
  const std::string name(to_string(scheme));
  for (const auto& [option, given] : {std::pair<const char*, bool>{"--tension", o.tension.has_value()},
                                      {"--continuity", o.continuity.has_value()},
                                      {"--bias", o.bias.has_value()}})
    if (given && scheme != SplineScheme::kKochanekBartels)
      throw Error(std::string(option) + " shapes kochanek-bartels tangents; " + name + " has no such parameter");
  if (o.uneven_tangents && scheme != SplineScheme::kKochanekBartels && scheme != SplineScheme::kSquad)
    throw Error("--uneven-tangents chooses kochanek-bartels' and squad's tangents on uneven times; " + name + " has no such tangents");
  if (o.uneven_tangents && !o.times)
    throw Error("--uneven-tangents applies with --times: on evenly spaced keys both rules give the same tangents");
  if (o.knots && scheme != SplineScheme::kCatmullRom)
    throw Error("--knots spaces catmull-rom's knots; " + name + " has none to space");
  if (o.alpha && scheme != SplineScheme::kCatmullRom)
    throw Error("--alpha spaces catmull-rom's knots; " + name + " has none to space");
  if (o.alpha && o.knots) throw Error("--alpha and --knots both space the knots: give one (--alpha 0.5 is centripetal)");
  if ((o.alpha || o.knots) && o.times) throw Error(std::string(o.alpha ? "--alpha" : "--knots") + " applies without --times (with times, the times are the knots)");
  if (o.space && *o.space != "sphere" && scheme == SplineScheme::kMinAccel)
    throw Error("--space " + *o.space + " does not apply to min-accel: it optimizes on S^3 itself (the sphere space)");
  if (o.space && scheme == SplineScheme::kRotationSpline)
    throw Error("--space does not apply to rotation-spline: it is a cubic in rotation vectors from each key");
}

// Per-key tension, continuity and bias from the keys' columns of those names (any of them; the
// others 0), for kochanek-bartels: 24 bytes a key held. Other schemes do not read them (a
// warning says so); --tension, --continuity or --bias beside such columns is an error.
void read_key_tcb(const InterpOptions& o, SplineOptions<double>& spline, const InputSpool& keys) {
  CsvReader probe(keys.path(), keys.name(), o.table);
  const std::string_view names[] = {"tension", "continuity", "bias"};
  probe.select(names, names, OtherColumns::kIgnore);
  if (!probe.has(0) && !probe.has(1) && !probe.has(2)) return;
  if (spline.scheme != SplineScheme::kKochanekBartels) {
    std::fprintf(stderr, "quatviz: warning: %s has tension/continuity/bias columns, which only kochanek-bartels reads\n",
                 keys.name().c_str());
    return;
  }
  if (o.tension || o.continuity || o.bias)
    throw Error("--tension, --continuity and --bias set every key, but " + keys.name() +
                " gives them per key in its columns: use one or the other");
  double v[3] = {0, 0, 0};
  while (probe.next(std::span<double>(v, 3))) {
    spline.key_tcb.push_back({probe.has(0) ? v[0] : 0, probe.has(1) ? v[1] : 0, probe.has(2) ? v[2] : 0});
    v[0] = v[1] = v[2] = 0;
  }
}

// The whole curve from the keys file, read at once (--at and --unit-speed sample it anywhere).
QuatCurve<double> whole_curve(const InterpOptions& o, const QuatCurveOptions<double>& curve_options, const InputSpool& keys) {
  QuatInputOptions q;
  q.times = o.times, q.strict = o.strict, q.normalize = o.normalize, q.scalar_last = o.scalar_last;
  q.table = o.table, q.others = OtherColumns::kIgnore;
  QuatInput input(keys.path(), keys.name(), q);
  std::vector<Quatd> qs;
  std::vector<double> ts;
  while (const auto r = input.next()) {
    qs.push_back(r->q);
    if (o.times) ts.push_back(r->t);
  }
  input.report_normalized();
  try {
    return QuatCurve<double>(std::span<const Quatd>(qs), curve_options, std::span<const double>(ts));
  } catch (const Error& e) {
    throw Error(keys.name() + ": " + e.what());
  }
}

// The header of a sample row: the parameter, the quaternion, ω and α as the order asks.
std::vector<std::string> sample_header(const InterpOptions& o, int order) {
  std::vector<std::string> header{o.times ? "t" : "u"};
  static constexpr std::array<const char*, 4> kScalarFirst{"w", "x", "y", "z"}, kScalarLast{"x", "y", "z", "w"};
  for (const char* c : o.scalar_last ? kScalarLast : kScalarFirst) header.emplace_back(c);
  if (order >= 1) header.insert(header.end(), {"wx", "wy", "wz"});
  if (order >= 2) header.insert(header.end(), {"ax", "ay", "az"});
  return header;
}

void fill_sample_row(const InterpOptions& o, int order, double x, const CurveSample<double>& c, std::vector<double>& row) {
  std::size_t f = 0;
  row[f++] = x;
  if (o.scalar_last) {
    for (double value : {c.q.x, c.q.y, c.q.z, c.q.w}) row[f++] = value;
  } else {
    for (double value : {c.q.w, c.q.x, c.q.y, c.q.z}) row[f++] = value;
  }
  if (order >= 1)
    for (double value : c.velocity) row[f++] = value;
  if (order >= 2)
    for (double value : c.acceleration) row[f++] = value;
}

// --unit-speed: N samples at equal arc length on S^3 (the angle travelled, a half of the
// rotation's), like the splines package's UnitSpeedAdapter. The length is tabulated on a fine
// polyline of the curve (kSteps geodesic chords a segment), each sample placed by inverting the
// table linearly and correcting once by the length measured to it, and a last column s (the arc length from the start) written; the spacing's
// largest relative deviation, measured between the written samples on a polyline of 16 chords
// of its own, is reported on stderr.
void interp_unit_speed(const InterpOptions& o, const QuatCurveOptions<double>& curve_options, int order, int precision,
                       const InputSpool& keys) {
  const QuatCurve<double> curve = whole_curve(o, curve_options, keys);
  // At least 64 chords a segment, and 4 a sample where the samples are denser (up to 1024).
  const std::size_t kSteps = std::clamp<std::size_t>(4 * std::size_t(*o.samples) / curve.segment_count(), 64, 1024);
  std::vector<double> xs{curve.domain_begin()}, lengths{0};
  Quatd previous = curve(xs.front());
  for (std::size_t k = 0; k < curve.segment_count(); ++k) {
    const auto [x0, x1] = curve.segment_span(k);
    for (std::size_t j = 1; j <= kSteps; ++j) {
      const double x = j == kSteps ? x1 : x0 + (x1 - x0) * double(j) / kSteps;
      const Quatd q = curve.evaluate_segment(k, x, 0).q;
      xs.push_back(x);
      lengths.push_back(lengths.back() + geodesic_distance(previous, q));
      previous = q;
    }
  }
  std::vector<double> joints;
  for (std::size_t k = 1; k < curve.segment_count(); ++k) joints.push_back(curve.segment_span(k).first);
  const double total = lengths.back();
  if (!(total > 0)) throw Error(keys.name() + ": the curve does not move (its length on S^3 is 0), so it has no unit-speed form");
  const std::size_t n = std::size_t(*o.samples);
  std::vector<std::string> header = sample_header(o, order);
  header.emplace_back("s");
  CsvWriter out(o.out, header, precision);
  std::vector<double> row(header.size());
  std::size_t j = 1;
  double last_x = 0, worst = 0;
  const double spacing = n > 1 ? total / double(n - 1) : 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double target = n > 1 ? total * double(i) / double(n - 1) : 0;
    while (j + 1 < lengths.size() && lengths[j] < target) ++j;
    const double l0 = lengths[j - 1], l1 = lengths[j];
    const double f = l1 > l0 ? std::clamp((target - l0) / (l1 - l0), 0.0, 1.0) : 0.0;
    double x = i + 1 == n ? curve.domain_end() : xs[j - 1] + f * (xs[j] - xs[j - 1]);
    if (i + 1 < n && f > 0 && f < 1) {
      // One secant correction: the length from the table's point to the guess, on 8 chords.
      double length = l0;
      Quatd p = curve(xs[j - 1]);
      for (int m = 1; m <= 8; ++m) {
        const Quatd q = curve(xs[j - 1] + (x - xs[j - 1]) * m / 8.0);
        length += geodesic_distance(p, q);
        p = q;
      }
      const double speed = (l1 - l0) / (xs[j] - xs[j - 1]);
      x = std::clamp(x + (target - length) / speed, xs[j - 1], xs[j]);
    }
    const CurveSample<double> c = curve.evaluate(x, order);
    if (i > 0) {
      // The length from the previous sample on a polyline of its own (not the table's): 16 chords
      // on each piece between the joints it crosses (a C0 scheme turns a corner there).
      std::vector<double> cuts{last_x};
      for (auto it = std::upper_bound(joints.begin(), joints.end(), last_x); it != joints.end() && *it < x; ++it)
        cuts.push_back(*it);
      cuts.push_back(x);
      double length = 0;
      for (std::size_t piece = 0; piece + 1 < cuts.size(); ++piece) {
        Quatd p = curve(cuts[piece]);
        for (int m = 1; m <= 16; ++m) {
          const Quatd q = curve(cuts[piece] + (cuts[piece + 1] - cuts[piece]) * m / 16.0);
          length += geodesic_distance(p, q);
          p = q;
        }
      }
      worst = std::max(worst, std::abs(length - spacing) / spacing);
    }
    last_x = x;
    fill_sample_row(o, order, x, c, row);
    row.back() = target;
    out.row(row);
  }
  out.finish();
  std::fprintf(stderr, "quatviz: unit speed: %zu samples %.6g rad apart on S^3, spacing within %.2g (relative)\n", n,
               spacing, worst);
}

// The curve at the parameters of an --at file (column u, or t with --times), in its order, each
// row's other columns passed through; the keys are read whole.
void interp_at(const InterpOptions& o, const QuatCurveOptions<double>& curve_options, int order, int precision,
               const InputSpool& keys) {
  const QuatCurve<double> curve = whole_curve(o, curve_options, keys);
  TableOptions at_table;
  at_table.detect_header = true;  // a bare column of numbers is read as u (or t)
  CsvReader at(o.at, at_table);
  const std::string_view column = o.times ? "t" : "u";
  const std::string_view wanted[] = {column};
  at.select(wanted);
  const std::size_t consumed[] = {std::size_t(at.column_of(0))};
  const std::vector<std::string> header = sample_header(o, order);
  CsvWriter out(o.out, pass_through_layout(at, consumed, header), precision);
  std::vector<double> row(header.size());
  double x = 0;
  while (at.next(std::span<double>(&x, 1))) {
    fill_sample_row(o, order, x, curve.evaluate(x, order), row);
    out.row(row, at.passed());
  }
  out.finish();
}

// The keys of a pass in binary (a temporary file, removed at the end), so that a second pass
// replays them without parsing the CSV again: 48 bytes a key on disk, one block in memory.
class KeyRecord {
 public:
  void add(const Key<double>& k, std::size_t line) {
    if (!file_) file_.emplace(std::filesystem::temp_directory_path(), "quatviz-keys");
    block_.push_back(Entry{k.time, k.q.w, k.q.x, k.q.y, k.q.z, double(line)});
    if (block_.size() == kBlock) flush();
  }
  void finish() {
    if (file_) {
      flush();
      if (std::fflush(file_->get()) != 0) throw Error("cannot write " + file_->path().string() + ": " + std::strerror(errno));
    }
    complete_ = true;
  }
  bool complete() const noexcept { return complete_; }
  void clear() {
    file_.reset();
    block_.clear();
    complete_ = false;
  }
  void rewind() {
    if (file_ && std::fseek(file_->get(), 0, SEEK_SET) != 0)
      throw Error("cannot reread " + file_->path().string() + ": " + std::strerror(errno));
    block_.clear();
    at_ = 0;
  }
  std::optional<Key<double>> next() {
    if (at_ == block_.size()) {
      if (!file_) return std::nullopt;
      block_.resize(kBlock);
      const std::size_t n = std::fread(block_.data(), sizeof(Entry), kBlock, file_->get());
      if (std::ferror(file_->get())) throw Error("cannot reread " + file_->path().string() + ": " + std::strerror(errno));
      block_.resize(n);
      at_ = 0;
      if (n == 0) return std::nullopt;
    }
    const Entry& e = block_[at_++];
    line_ = std::size_t(e.line);
    return Key<double>{e.t, Quatd{e.w, e.x, e.y, e.z}};
  }
  // The line of the key last replayed.
  std::size_t line() const noexcept { return line_; }

 private:
  struct Entry {
    double t, w, x, y, z, line;
  };
  static constexpr std::size_t kBlock = 4096;
  void flush() {
    if (!block_.empty() && std::fwrite(block_.data(), sizeof(Entry), block_.size(), file_->get()) != block_.size())
      throw Error("cannot write " + file_->path().string() + ": " + std::strerror(errno));
    block_.clear();
  }
  std::optional<TemporaryFile> file_;
  std::vector<Entry> block_;
  std::size_t at_ = 0, line_ = 0;
  bool complete_ = false;
};

// The most significant digits at which samples come from the compiled track.
constexpr long kCompiledPrecision = 12;

// The most samples written without --force: about 10 GB of CSV at 17 digits.
constexpr std::size_t kMaxSamplesWithoutForce = 100'000'000;
// Above this many keys decasteljau (O(n²) a sample) takes seconds per thousand samples.
constexpr std::size_t kSlowDeCasteljauKeys = 200;

// --motion: the keys are poses, interpolated as rigid motions (pose_interp.hpp); the rotation
// schemes' options do not apply.
int interp_motion(const InterpOptions& o, bool parse_only) {
  const std::pair<const char*, bool> rotation_only[] = {
      {"--scheme", !o.scheme.empty()},   {"--space", o.space.has_value()},     {"--ends", o.ends != "open"},
      {"--knots", o.knots.has_value()},  {"--alpha", o.alpha.has_value()},     {"--tension", o.tension.has_value()},
      {"--continuity", o.continuity.has_value()}, {"--bias", o.bias.has_value()},       {"--period", o.period.has_value()},
      {"--acceleration", o.acceleration}, {"--unit-speed", o.unit_speed},     {"--keep-signs", o.keep_signs},
      {"--uneven-tangents", o.uneven_tangents.has_value()}};
  for (const auto& [option, given] : rotation_only)
    if (given) throw Error(std::string(option) + " shapes a rotation curve; with --motion the keys are poses and it does not apply");
  if (o.smoothness && *o.motion != "rational")
    throw Error("--smoothness chooses the rational motion's; " + *o.motion + " is piecewise between keys");
  PoseInterpOptions p;
  p.in = o.in, p.out = o.out, p.at = o.at, p.motion = *o.motion, p.continuity = o.smoothness.value_or("c2");
  p.samples = o.samples, p.times = o.times, p.velocity = o.velocity, p.scalar_last = o.scalar_last;
  p.strict = o.strict, p.normalize = o.normalize, p.precision = o.precision, p.table = o.table;
  if (parse_only) {
    if (p.motion != "decoupled" && p.motion != "screw" && p.motion != "rational")
      throw Error("--motion: unknown motion '" + p.motion + "' (expected decoupled, screw or rational)");
    return 0;
  }
  interp_poses(p);
  return 0;
}

int interp(const InterpOptions& o, bool parse_only) {
  if (o.motion) return interp_motion(o, parse_only);
  if (o.smoothness) throw Error("--smoothness applies with --motion rational");
  if (o.scheme.empty()) throw UsageError("--scheme (or --motion, for pose keys) is required");
  CurveStreamOptions<double> s;
  QuatCurveOptions<double>& curve = s.curve;
  curve.spline.scheme = parse_spline_scheme(o.scheme);
  check_scheme_options(o, curve.spline.scheme);
  curve.spline.ends = parse_spline_ends(o.ends);
  curve.spline.spacing = parse_knot_spacing(o.knots.value_or("uniform"));
  curve.spline.alpha = o.alpha;
  curve.spline.tension = o.tension.value_or(0);
  curve.spline.continuity = o.continuity.value_or(0);
  curve.spline.bias = o.bias.value_or(0);
  if (o.uneven_tangents) {
    if (*o.uneven_tangents == "kochanek-bartels") curve.spline.uneven_tangents = UnevenTangents::kKochanekBartels;
    else if (*o.uneven_tangents == "catmull-rom") curve.spline.uneven_tangents = UnevenTangents::kCatmullRom;
    else throw Error("--uneven-tangents: unknown rule '" + *o.uneven_tangents + "' (expected kochanek-bartels or catmull-rom)");
  }
  curve.space = parse_curve_space(o.space.value_or("sphere"));
  if (o.samples.has_value() == !o.at.empty()) throw Error("give one of --samples N or --at FILE (the parameters to sample at)");
  if (o.unit_speed && !o.samples) throw Error("--unit-speed places --samples N at equal arc length; --at gives its own parameters");
  if (o.normalize && o.strict) throw Error("--normalize and --strict contradict each other: give one");
  curve.keep_signs = o.keep_signs;
  s.timed = o.times;
  const bool strict = o.strict, scalar_last = o.scalar_last;
  const bool velocity = o.velocity, acceleration = o.acceleration;
  s.samples = std::size_t(o.samples.value_or(0));
  if (s.samples > kMaxSamplesWithoutForce && !o.force)
    throw Error("--samples " + std::to_string(s.samples) + " would write over " +
                std::to_string(kMaxSamplesWithoutForce / 1'000'000) +
                " million rows (about 100 bytes each): add --force to write that many");
  s.window_segments = std::size_t(o.chunk_segments);
  const int precision = int(o.precision);
  const bool closed = curve.spline.ends == SplineEnds::kClosed;
  if (o.period) {
    if (!s.timed) throw Error("--period applies to closed curves with --times");
    if (!closed) throw Error("--period applies to closed curves (--ends closed)");
    curve.spline.period = *o.period;
    if (!(curve.spline.period > 0)) throw Error("--period: " + detail::format_number(curve.spline.period) + " is not > 0");
  } else if (s.timed && closed) {
    throw Error("a closed curve with --times needs --period (the duration of the whole loop)");
  }
  if (curve.spline.spacing != KnotSpacing::kUniform && s.timed)
    throw Error("--knots applies without --times (with times, the times are the knots)");
  s.order = acceleration ? 2 : velocity ? 1 : 0;
  // At 12 significant digits or fewer the compiled track's values (within 1e-13 rad of the
  // curve's) print the same digits as evaluation would, to within the last one's rounding.
  s.compiled = s.order == 0 && precision <= kCompiledPrecision;

  const std::string& in_path = o.in;
  const std::string& out_path = o.out;
  require_distinct_files(in_path, out_path);
  if (!o.at.empty()) {
    if (o.at == "-" && in_path == "-") throw Error("--at - and --in - would both read standard input: give one a file");
    require_distinct_files(o.at, out_path);
  }
  if (parse_only) return 0;  // the arguments are valid; no file is touched
  install_cleanup_on_signals();
  const InputSpool spool(in_path);
  read_key_tcb(o, curve.spline, spool);
  if (!o.at.empty()) {
    interp_at(o, curve, s.order, precision, spool);
    return 0;
  }
  if (o.unit_speed) {
    interp_unit_speed(o, curve, s.order, precision, spool);
    return 0;
  }

  // The first pass parses and checks the CSV and records each key (time, quaternion, line) in
  // binary; the later passes replay the record instead of parsing the text again.
  std::optional<QuatInput> input;
  KeyRecord record;
  bool replaying = false;
  KeySource<double> source;
  source.rewind = [&] {
    if (record.complete()) {
      record.rewind();
      replaying = true;
      return;
    }
    record.clear();
    input.reset();
    QuatInputOptions q;
    q.times = s.timed, q.strict = strict, q.normalize = o.normalize, q.scalar_last = scalar_last;
    q.table = o.table, q.others = OtherColumns::kIgnore;
    input.emplace(spool.path(), spool.name(), q);
  };
  source.next = [&]() -> std::optional<Key<double>> {
    if (replaying) return record.next();
    const std::optional<QuatRow> r = input->next();
    if (!r) {
      record.finish();
      return std::nullopt;
    }
    record.add(Key<double>{r->t, r->q}, r->line);
    return Key<double>{r->t, r->q};
  };
  source.where = [&] { return replaying ? spool.name() + ":" + std::to_string(record.line()) : input->where(); };
  bool warned = false;
  s.on_survey = [&](const CurveStreamSummary<double>& v) {
    input->report_normalized();
    warned = true;
    if (curve.spline.scheme == SplineScheme::kDeCasteljau && v.keys > kSlowDeCasteljauKeys)
      std::fprintf(stderr,
                   "quatviz: warning: decasteljau over %zu keys costs O(n^2) = %.3g slerps a sample; for long key lists "
                   "use catmull-rom, bspline, squad or slerp (O(1) a sample)\n",
                   v.keys, double(v.keys) * double(v.keys - 1) / 2);
  };

  std::vector<std::string> header{s.timed ? "t" : "u"};
  static constexpr std::array<const char*, 4> kScalarFirst{"w", "x", "y", "z"}, kScalarLast{"x", "y", "z", "w"};
  for (const char* c : scalar_last ? kScalarLast : kScalarFirst) header.emplace_back(c);
  if (velocity) header.insert(header.end(), {"wx", "wy", "wz"});
  if (acceleration) header.insert(header.end(), {"ax", "ay", "az"});

  std::optional<CsvWriter> out;
  std::vector<double> row(header.size());
  bool writing = false;  // errors of the output are not the input's
  try {
    stream_curve<double>(source, s, [&](std::size_t, double x, const CurveSample<double>& c) {
      writing = true;
      if (!out) out.emplace(out_path, header, precision);
      std::size_t f = 0;
      row[f++] = x;
      if (scalar_last) {
        for (double value : {c.q.x, c.q.y, c.q.z, c.q.w}) row[f++] = value;
      } else {
        for (double value : {c.q.w, c.q.x, c.q.y, c.q.z}) row[f++] = value;
      }
      if (velocity)
        for (double value : c.velocity) row[f++] = value;
      if (acceleration)
        for (double value : c.acceleration) row[f++] = value;
      out->row(row);
      writing = false;
    });
  } catch (const Error& e) {
    if (writing) throw;
    // Errors about the keys as a whole (too few, a bad period) name the file; those about one key
    // already name its line.
    const std::string what = e.what();
    if (what.rfind(spool.name(), 0) == 0) throw;
    throw Error(spool.name() + ": " + what);
  }
  if (!warned && input) input->report_normalized();
  if (!out) out.emplace(out_path, header, precision);
  out->finish();
  return 0;
}

}  // namespace

Runner declare_interp(CLI::App& app) {
  auto o = std::make_shared<InterpOptions>();
  describe(app, std::string(kDescription) + "\n\n" + kExample);
  require(text_option(app, "--in", o->in, "the keys: a CSV of w,x,y,z ('-': standard input)"));
  require(text_option(app, "--out", o->out, "the samples' CSV ('-': standard output)"));
  text_option(app, "--scheme", o->scheme,
              "slerp, bezier, catmull-rom, bspline, decasteljau, squad, kochanek-bartels, min-accel, "
              "rotation-spline (C2, as scipy's RotationSpline)");
  text_option(app, "--motion", o->motion,
              "or the keys are poses (columns px,py,pz besides the quaternion): decoupled (slerp + lerp), screw "
              "(ScLERP between keys), rational (Juttler's rational spline motion); writes px,py,pz and the "
              "quaternion, with --velocity wx,wy,wz (space frame) and vx,vy,vz (the origin's)");
  text_option(app, "--smoothness", o->smoothness, "--motion rational: c2 (a global cubic spline) or c1 (local)", "c2");
  text_option(app, "--space", o->space,
              "sphere (Schlag's construction with slerp), euclid (lerp on R^4, normalized), expmap (the "
              "cumulative exponential form), expmap-base (logs relative to the first point)",
              "sphere");
  text_option(app, "--ends", o->ends, "open, extrapolate, clamp, closed");
  integer_option(app, "--samples", o->samples, "how many samples to write, evenly spaced", 1, std::numeric_limits<long>::max());
  text_option(app, "--at", o->at,
              "or sample at the parameters of this CSV's column u (t with --times; a bare column of numbers "
              "needs no header), in its order, repeats allowed, its other columns passed through ('-': "
              "standard input)");
  flag_option(app, "--keep-signs", o->keep_signs,
              "use the quaternions as given, as points of S^3 (default: unflip consecutive ones so each dot with "
              "its predecessor is >= 0)");
  flag_option(app, "--times", o->times, "the keys are timed: a first column t; samples evenly spaced in time");
  flag_option(app, "--velocity", o->velocity, "add wx,wy,wz: the space-frame angular velocity per unit of u (or t)");
  flag_option(app, "--acceleration", o->acceleration, "add ax,ay,az: its derivative");
  flag_option(app, "--scalar-last", o->scalar_last, "quaternion columns x,y,z,w in and out");
  number_option(app, "--tension", o->tension, "kochanek-bartels tension (default 0)");
  number_option(app, "--continuity", o->continuity, "kochanek-bartels continuity (default 0)");
  number_option(app, "--bias", o->bias, "kochanek-bartels bias (default 0)");
  text_option(app, "--uneven-tangents", o->uneven_tangents,
              "kochanek-bartels and squad with --times: kochanek-bartels (their paper: even tangents scaled by "
              "2h_k/(h_k-1 + h_k)) or catmull-rom (the splines package: the non-uniform Catmull-Rom velocity)",
              "kochanek-bartels");
  text_option(app, "--knots", o->knots, "catmull-rom knot spacing without times: uniform, centripetal, chordal", "uniform");
  number_option(app, "--alpha", o->alpha,
                "or any catmull-rom knot exponent: intervals d(p_j, p_j+1)^alpha (0 uniform, 0.5 centripetal, 1 chordal)", 0, 1);
  number_option(app, "--period", o->period, "closed curves with --times: the duration of the whole loop");
  flag_option(app, "--strict", o->strict,
              "any deviation from unit length is an error (default: up to 1e-2 is normalized with a warning)");
  flag_option(app, "--normalize", o->normalize, "accept any non-zero quaternion and normalize it");
  flag_option(app, "--unit-speed", o->unit_speed,
              "place the samples at equal arc length on S^3 (constant angular speed) and add a column s, the "
              "length from the start; the keys are held in memory");
  declare_table_options(app, o->table, "w,x,y,z (t,w,x,y,z with --times)");
  integer_option(app, "--precision", o->precision,
                 "significant digits; at 12 or fewer, without derivatives, the samples come from the curve's "
                 "compiled track (within 1e-13 rad), else from its evaluation",
                 1, 17);
  integer_option(app, "--chunk-segments", o->chunk_segments,
                 "segments per evaluation window (the memory bound; the output is the same for every size)", 1,
                 1L << 30);
  flag_option(app, "--force", o->force, "allow more than 100 million samples (about 10 GB of CSV)");
  return [o](bool parse_only) { return interp(*o, parse_only); };
}

}  // namespace qv::app
