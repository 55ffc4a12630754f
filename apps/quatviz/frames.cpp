// quatviz frames: the frame family of a curve (analytic, or a polyline from CSV) as a CSV of
// points and sign-continuous unit quaternions.

#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "quatviz/core/frames.hpp"
#include "quatviz/core/space_curve.hpp"

namespace qv::app {

namespace {

constexpr const char* kHelp = R"(usage: quatviz frames (--curve NAME [--p P --q Q --radius R --minor-radius r --pitch H --turns N]
                       | --in FILE) --frame frenet|parallel|rmf --samples N --out FILE [--close]
                       [--precision D]

Writes the frames of a curve as i,px,py,pz,w,x,y,z: the point, then the frame as a unit
quaternion whose rotation matrix has the columns (T, N, B) for frenet and (T, U, V) for parallel
and rmf, sign-continuous along the curve. Curves: circle, helix, torus-knot, trefoil, inflection
(N samples), or --in FILE with columns x,y,z (a polyline; it is closed when its last point
repeats its first; --samples is then not used). --close spreads a closed curve's holonomy so its
transported frame closes. The last line on standard error says whether the quaternion curve
closes, ends at -q0 (it closes twice around), or is open.

example: quatviz frames --curve trefoil --frame frenet --samples 400 --out trefoil.csv
)";

}  // namespace

int run_frames(std::span<const std::string_view> argv, bool parse_only) {
  if (!argv.empty() && (argv[0] == "--help" || argv[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const Args args("frames", argv,
                  {"--curve", "--in", "--p", "--q", "--radius", "--minor-radius", "--pitch", "--turns", "--frame",
                   "--samples", "--out", "--precision"},
                  {"--close"});
  if (args.has("--curve") == args.has("--in")) throw Error("give one of --curve NAME or --in FILE");
  for (const char* required : {"--frame", "--out"})
    if (!args.has(required)) throw Error(std::string(required) + " is required (see 'quatviz frames --help')");
  const FrameKind kind = parse_frame_kind(args.text("--frame", ""));
  const int precision = int(args.integer("--precision", 17, 1, 17));
  std::unique_ptr<AnalyticCurve<double>> curve;
  std::size_t count = 0;
  if (args.has("--curve")) {
    if (!args.has("--samples")) throw Error("--samples is required with --curve");
    curve = make_curve<double>(std::string(args.text("--curve", "")), int(args.integer("--p", 2, 1, 1000)),
                               int(args.integer("--q", 3, 1, 1000)), args.number("--radius", 1.0),
                               args.number("--minor-radius", 0.4), args.number("--pitch", 1.0), args.number("--turns", 2.0));
    // The frames are held in memory, about 150 bytes a sample.
    count = std::size_t(args.integer("--samples", 0, 2, 10000000));
  }
  if (parse_only) return 0;  // the arguments are valid; no file is touched
  CurveSamples<double> samples;
  if (curve) {
    samples = sample_curve(*curve, count);
  } else {
    CsvReader in{std::string(args.text("--in", ""))};
    const std::string_view cols[] = {"x", "y", "z"};
    in.select(cols);
    std::vector<Vec3<double>> points;
    double v[3];
    while (in.next(std::span<double>(v, 3))) points.push_back(Vec3<double>{{v[0], v[1], v[2]}});
    const bool closed = points.size() > 3 && points.front() == points.back();
    if (closed) points.pop_back();
    try {
      samples = sample_polyline(std::span<const Vec3<double>>(points), closed);
    } catch (const Error& e) {
      throw Error(in.path() + ": " + e.what());
    }
  }
  FrameOptions<double> options;
  options.close = args.has("--close");
  const FrameFamily<double> family = compute_frames(samples, kind, options);
  const std::vector<std::string> header{"i", "px", "py", "pz", "w", "x", "y", "z"};
  CsvWriter out(std::string(args.text("--out", "")), header, precision);
  for (std::size_t i = 0; i < family.frames.size(); ++i) {
    const FrameSample<double>& f = family.frames[i];
    const double row[] = {double(i), f.position[0], f.position[1], f.position[2], f.q.w, f.q.x, f.q.y, f.q.z};
    out.row(row);
  }
  out.finish();
  if (kind == FrameKind::kFrenet && family.undefined_count)
    std::fprintf(stderr, "quatviz: the Frenet frame is undefined (zero curvature) at %zu of %zu samples\n",
                 family.undefined_count, family.frames.size());
  if (family.closed_curve && kind != FrameKind::kFrenet)
    std::fprintf(stderr, "quatviz: holonomy %.17g rad%s\n", family.holonomy, family.holonomy_corrected ? ", spread to close" : "");
  std::fprintf(stderr, "quaternion curve %s\n",
               family.closure == QuaternionClosure::kCloses           ? "closes"
               : family.closure == QuaternionClosure::kEndsAtAntipode ? "ends at -q0"
                                                                      : "is open");
  return 0;
}

int run_frames(std::span<const std::string_view> argv) { return run_frames(argv, false); }

}  // namespace qv::app
