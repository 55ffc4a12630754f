// quatviz interp: every interpolation scheme of the library on control points from a CSV file,
// sampled into a CSV file, in bounded memory through qv::stream_curve (local schemes window by
// window, with the whole curve's values bit for bit).

#include <array>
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

#include "args.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "quat_input.hpp"
#include "quatviz/core/quat_curve.hpp"
#include "quatviz/core/quat_curve_stream.hpp"
#include "quatviz/scene/output_file.hpp"

namespace qv::app {

namespace {

constexpr const char* kHelp = R"(usage: quatviz interp --in FILE --out FILE --scheme SCHEME [--space SPACE] [--ends ENDS]
                      --samples N [--keep-signs] [--times] [--velocity] [--acceleration]
                      [--scalar-last] [--tension T --continuity C --bias B] [--knots SPACING]
                      [--period P] [--strict] [--precision D] [--chunk-segments K] [--force]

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
  --chunk-segments  segments per evaluation window (default 4096): the memory bound; the
                  output is the same for every window size
  --force         allow more than 100 million samples (about 10 GB of CSV)
'-' reads standard input or writes standard output. The output appears whole or not at all
(written beside it and renamed; removed on an error, Ctrl-C or SIGTERM); a device such as
/dev/null is written in place.

Long key lists: slerp, bezier, catmull-rom, bspline, squad and kochanek-bartels cost O(1) a
sample and stream in bounded memory; decasteljau (O(n^2) a sample: warned above 200 keys) and
min-accel (a global optimization, about 14 KB a key) hold every key.

example: quatviz interp --in keys.csv --out curve.csv --scheme catmull-rom --space expmap
         --ends extrapolate --samples 200 --velocity
)";

// A temporary copy of standard input, so that it can be read twice; removed at the end, on an
// error, or on SIGINT / SIGTERM. Errors about its rows name "<stdin>".
class Spool {
 public:
  explicit Spool(const std::string& path) : path_(path), name_(path) {
    if (path != "-") return;
    temp_.emplace(std::filesystem::temp_directory_path(), "quatviz-stdin");
    char buf[1 << 16];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0)
      if (std::fwrite(buf, 1, n, temp_->get()) != n) break;
    const bool failed = std::fflush(temp_->get()) != 0 || std::ferror(temp_->get()) || std::ferror(stdin);
    if (failed) throw Error("cannot spool standard input to " + temp_->path().string() + ": " + std::strerror(errno));
    path_ = temp_->path().string();
    name_ = "<stdin>";
  }
  const std::string& path() const noexcept { return path_; }
  const std::string& name() const noexcept { return name_; }

 private:
  std::string path_, name_;
  std::optional<TemporaryFile> temp_;
};

// The most samples written without --force: about 10 GB of CSV at 17 digits.
constexpr std::size_t kMaxSamplesWithoutForce = 100'000'000;
// Above this many keys decasteljau (O(n²) a sample) takes seconds per thousand samples.
constexpr std::size_t kSlowDeCasteljauKeys = 200;

}  // namespace

int run_interp(std::span<const std::string_view> argv, bool parse_only) {
  if (!argv.empty() && (argv[0] == "--help" || argv[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const Args args("interp", argv,
                  {"--in", "--out", "--scheme", "--space", "--ends", "--samples", "--tension", "--continuity", "--bias",
                   "--knots", "--period", "--precision", "--chunk-segments"},
                  {"--keep-signs", "--times", "--velocity", "--acceleration", "--scalar-last", "--strict", "--force"});
  for (const char* required : {"--in", "--out", "--scheme", "--samples"})
    if (!args.has(required)) throw Error(std::string(required) + " is required (see 'quatviz interp --help')");
  CurveStreamOptions<double> s;
  QuatCurveOptions<double>& curve = s.curve;
  curve.spline.scheme = parse_spline_scheme(args.text("--scheme", ""));
  curve.spline.ends = parse_spline_ends(args.text("--ends", "open"));
  curve.spline.spacing = parse_knot_spacing(args.text("--knots", "uniform"));
  curve.spline.tension = args.number("--tension", 0);
  curve.spline.continuity = args.number("--continuity", 0);
  curve.spline.bias = args.number("--bias", 0);
  curve.space = parse_curve_space(args.text("--space", "sphere"));
  curve.keep_signs = args.has("--keep-signs");
  s.timed = args.has("--times");
  const bool strict = args.has("--strict"), scalar_last = args.has("--scalar-last");
  const bool velocity = args.has("--velocity"), acceleration = args.has("--acceleration");
  s.samples = std::size_t(args.integer("--samples", 0, 1, std::numeric_limits<long>::max()));
  if (s.samples > kMaxSamplesWithoutForce && !args.has("--force"))
    throw Error("--samples " + std::to_string(s.samples) + " would write over " +
                std::to_string(kMaxSamplesWithoutForce / 1'000'000) +
                " million rows (about 100 bytes each): add --force to write that many");
  s.window_segments = std::size_t(args.integer("--chunk-segments", 4096, 1, 1L << 30));
  const int precision = int(args.integer("--precision", 17, 1, 17));
  const bool closed = curve.spline.ends == SplineEnds::kClosed;
  if (args.has("--period")) {
    if (!s.timed) throw Error("--period applies to closed curves with --times");
    if (!closed) throw Error("--period applies to closed curves (--ends closed)");
    curve.spline.period = args.number("--period", 0);
    if (!(curve.spline.period > 0)) throw Error("--period: " + detail::format_number(curve.spline.period) + " is not > 0");
  } else if (s.timed && closed) {
    throw Error("a closed curve with --times needs --period (the duration of the whole loop)");
  }
  if (curve.spline.spacing != KnotSpacing::kUniform && s.timed)
    throw Error("--knots applies without --times (with times, the times are the knots)");
  s.order = acceleration ? 2 : velocity ? 1 : 0;

  const std::string in_path(args.text("--in", "")), out_path(args.text("--out", ""));
  require_distinct_files(in_path, out_path);
  if (parse_only) return 0;  // the arguments are valid; no file is touched
  install_cleanup_on_signals();
  const Spool spool(in_path);

  std::optional<QuatInput> input;
  KeySource<double> source;
  source.rewind = [&] {
    input.reset();
    input.emplace(spool.path(), spool.name(), s.timed, strict, scalar_last);
  };
  source.next = [&]() -> std::optional<Key<double>> {
    const std::optional<QuatRow> r = input->next();
    if (!r) return std::nullopt;
    return Key<double>{r->t, r->q};
  };
  source.where = [&] { return input->where(); };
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

int run_interp(std::span<const std::string_view> argv) { return run_interp(argv, false); }

}  // namespace qv::app
