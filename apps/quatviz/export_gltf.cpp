// quatviz export-gltf: a pose track as a glTF 2.0 animation of the aircraft (or a mesh file's
// object), for Blender, game engines and web viewers; optionally the paths of body points as
// polylines (OBJ or PLY).

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "pose_interp.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/scene/gltf.hpp"
#include "quatviz/scene/mesh_io.hpp"
#include "quatviz/scene/output_file.hpp"
#include "quatviz/scene/shapes.hpp"

namespace qv::app {
namespace {

constexpr const char* kDescription = R"(Writes key poses (columns px,py,pz besides the quaternion w,x,y,z, found by name; t first with
--times, in seconds) as a glTF 2.0 file (.gltf, JSON with the data embedded, or .glb): the aircraft
mesh on a node animated by a translation and a rotation channel. With --motion decoupled (the
default) the keys themselves are the keyframes, interpolated LINEAR, which is the decoupled motion
exactly (glTF lerps translations and slerps rotations); with --motion screw the motion is sampled at
--fps frames a second, LINEAR between them; with --motion rational the rotation is glTF's
CUBICSPLINE exactly (the keys with the spline's tangents: the rational motion's rotation is its
cubic normalized, as glTF's is) and the translation is sampled at --fps, LINEAR. --paths writes the paths of the nose and
the wingtips as polylines (OBJ or PLY; for the rational motion from its exact rational curves).
In Blender: File > Import > glTF 2.0, then play the timeline.)";
constexpr const char* kExample = R"(example: quatviz export-gltf --in poses.csv --times --motion rational --fps 60 --out flight.glb --paths paths.obj)";

struct ExportOptions {
  std::string in, out, paths, motion = "decoupled", smoothness = "c2";
  bool times = false, strict = false, normalize = false, scalar_last = false;
  double fps = 30, size = 1;
  TableOptions table;
};

int export_gltf(const ExportOptions& o, bool parse_only) {
  const PoseMotion motion = parse_pose_motion(o.motion);
  const MotionContinuity smooth = parse_smoothness(o.smoothness);
  if (o.smoothness != "c2" && motion != PoseMotion::kRational)
    throw Error("--smoothness chooses the rational motion's; " + o.motion + " is piecewise between keys");
  if (!(o.fps > 0) || !std::isfinite(o.fps)) throw Error("--fps: " + detail::format_number(o.fps) + " is not a positive rate");
  if (!(o.size > 0) || !std::isfinite(o.size)) throw Error("--size: " + detail::format_number(o.size) + " is not a positive size");
  require_distinct_files(o.in, o.out);
  if (!o.paths.empty()) require_distinct_files(o.in, o.paths);
  if (parse_only) return 0;
  install_cleanup_on_signals();
  PoseKeys k = read_pose_keys(PoseKeyOptions{o.in, o.times, o.strict, o.normalize, o.scalar_last, o.table});
  std::optional<PoseCurve> curve;
  try {
    curve.emplace(motion, smooth, k.keys, k.times);
  } catch (const Error& e) {
    throw Error(k.name + ": " + e.what());
  }
  std::vector<double> times;
  std::vector<Pose<double>> poses;
  if (motion == PoseMotion::kDecoupled) {
    times = k.times;
    poses = k.keys;
  } else {
    const double span = curve->end() - curve->begin();
    const auto frames = std::size_t(std::ceil(span * o.fps));
    if (frames > 10'000'000) throw Error("--fps " + detail::format_number(o.fps) + " over " + detail::format_number(span) + " s is more than 10^7 frames");
    for (std::size_t i = 0; i <= frames; ++i) {
      const double t = i == frames ? curve->end() : curve->begin() + double(i) / o.fps;
      times.push_back(t);
      poses.push_back(curve->at(t).pose);
    }
  }
  GltfAnimation a = GltfAnimation::from_poses("aircraft", aircraft_mesh(float(o.size)), times, poses);
  if (const RationalMotion<double>* r = curve->rational()) {
    // The rational motion's rotation is its cubic spline A(t) normalized: glTF's CUBICSPLINE
    // rotation exactly, with the keys as keyframes and the spline's derivatives as tangents.
    GltfRotationTrack& rt = a.rotation;
    rt = GltfRotationTrack{};
    rt.interpolation = GltfInterpolation::kCubicSpline;
    const std::size_t segments = r->segment_count();
    for (std::size_t j = 0; j <= segments; ++j) {
      rt.times.push_back(r->times()[j]);
      const std::size_t after = std::min(j, segments - 1), before = j == 0 ? 0 : j - 1;
      const auto ca = r->controls(after), cb = r->controls(before);
      const double ha = r->times()[after + 1] - r->times()[after], hb = r->times()[before + 1] - r->times()[before];
      rt.values.push_back(j < segments ? ca[0].real : cb[3].real);
      const Quatd out = (ca[1].real - ca[0].real) * (3.0 / ha), in = (cb[3].real - cb[2].real) * (3.0 / hb);
      rt.out_tangents.push_back(j < segments ? out : in);
      rt.in_tangents.push_back(j > 0 ? in : out);
    }
  }
  // glTF's time starts where the keys do; an animation from a negative time is shifted to 0.
  const double shift = a.translation.times.front() < 0 ? -a.translation.times.front() : 0.0;
  for (double& t : a.translation.times) t += shift;
  for (double& t : a.rotation.times) t += shift;
  if (!o.paths.empty()) {
    const double s = o.size / 2;
    const Vec3<double> points[] = {{{s, 0, 0}}, {{0, 0.95 * s, 0}}, {{0, -0.95 * s, 0}}};
    std::vector<std::vector<Vec3<float>>> lines;
    for (const Vec3<double>& x : points) {
      std::vector<Vec3<float>> line;
      auto add = [&](const Vec3<double>& p) { line.push_back(Vec3<float>{{float(p[0]), float(p[1]), float(p[2])}}); };
      if (const RationalMotion<double>* r = curve->rational()) {
        for (const RationalBezier<double>& c : r->trajectory(x))
          for (int j = line.empty() ? 0 : 1; j <= 64; ++j) add(c.evaluate(c.begin + (c.end - c.begin) * j / 64.0));
      } else {
        const std::size_t n = 64 * (k.keys.size() - 1);
        for (std::size_t j = 0; j <= n; ++j)
          add(transform_point(curve->at(curve->begin() + (curve->end() - curve->begin()) * double(j) / double(n)).pose, x));
      }
      lines.push_back(std::move(line));
    }
    write_polylines(lines, o.paths);
  }
  write_gltf(o.out, a);
  return 0;
}

}  // namespace

Runner declare_export_gltf(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  describe(app, std::string(kDescription) + "\n\n" + kExample);
  require(text_option(app, "--in", o->in, "the key poses' CSV ('-': standard input)"));
  require(text_option(app, "--out", o->out, "FILE.gltf or FILE.glb"));
  flag_option(app, "--times", o->times, "the keys are timed: a first column t, in seconds (else one key a second)");
  text_option(app, "--motion", o->motion, "decoupled (the keys as LINEAR keyframes: exact; the default), screw or rational (sampled)");
  text_option(app, "--smoothness", o->smoothness, "--motion rational: c2 (the default) or c1");
  number_option(app, "--fps", o->fps, "frames a second for screw and rational (default 30)");
  number_option(app, "--size", o->size, "the aircraft's length (default 1)");
  text_option(app, "--paths", o->paths, "also write the nose's and wingtips' paths as polylines: FILE.obj or FILE.ply");
  flag_option(app, "--scalar-last", o->scalar_last, "quaternion columns x,y,z,w");
  flag_option(app, "--strict", o->strict, "any deviation from unit length is an error");
  flag_option(app, "--normalize", o->normalize, "accept any non-zero quaternion and normalize it");
  declare_table_options(app, o->table, "px,py,pz,w,x,y,z (t first with --times)");
  return [o](bool parse_only) { return export_gltf(*o, parse_only); };
}

}  // namespace qv::app
