// quatviz mesh: the notes' frame pictures as mesh files for Blender or MeshLab — a curve's tube or
// ribbon swept by a frame family, with frame glyphs, or the two-degree-of-freedom joint surface.

#include <cstdio>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "quatviz/core/frames.hpp"
#include "quatviz/core/quat_surface.hpp"
#include "quatviz/core/space_curve.hpp"
#include "quatviz/scene/mesh_io.hpp"
#include "quatviz/scene/sweep.hpp"

namespace qv::app {

namespace {

constexpr const char* kHelp = R"(usage: quatviz mesh --out FILE.obj|FILE.ply [--shape tube|ribbon|frames|joint]
                    [--curve circle|helix|torus-knot|trefoil|inflection] [--p P --q Q]
                    [--radius R] [--minor-radius r] [--pitch H] [--turns N]
                    [--frame frenet|parallel|rmf] [--close] [--samples N]
                    [--thickness T] [--glyphs K] [--order xy|yx] [--range A]

Writes a mesh with normals (and per-vertex colours) for Blender or MeshLab:
  tube    a tube around the curve, swept by the frame family; a stripe along the frame's U
          (Frenet: N) direction shows its twist (the default shape)
  ribbon  a two-sided ribbon spanning the frame's U direction
  frames  the tube, thinner, with a glyph (three arrows, T red, U green, V blue) every K samples
  joint   the joint surface q(a, b) = exp(a/2 x) exp(b/2 y), a and b in [-A, A] (radians,
          default 2.5), shown in the unit ball by its vector part, coloured by hemisphere
          (--order yx: the other order)
--close spreads a closed curve's holonomy so its transported frame closes. Defaults: trefoil,
parallel, 400 samples, thickness 0.05, glyphs every 25 samples.

example: quatviz mesh --curve torus-knot --p 3 --q 5 --frame frenet --shape frames --out knot.ply
)";

}  // namespace

int run_mesh(std::span<const std::string_view> argv) {
  if (!argv.empty() && (argv[0] == "--help" || argv[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const Args args("mesh", argv,
                  {"--out", "--shape", "--curve", "--p", "--q", "--radius", "--minor-radius", "--pitch", "--turns",
                   "--frame", "--samples", "--thickness", "--glyphs", "--order", "--range"},
                  {"--close"});
  if (!args.has("--out")) throw Error("--out FILE.obj or FILE.ply is required");
  const std::string out(args.text("--out", ""));
  const std::string_view shape = args.text("--shape", "tube");
  Mesh mesh;
  if (shape == "joint") {
    const std::string_view order = args.text("--order", "xy");
    if (order != "xy" && order != "yx") throw Error("--order: '" + std::string(order) + "' is not xy or yx");
    const double range = args.number("--range", 2.5);
    if (!(range > 0)) throw Error("--range must be positive");
    const auto n = std::size_t(args.integer("--samples", 41, 2, 2000));
    const auto grid = joint_surface(-range, range, n, -range, range, n, order == "xy" ? JointOrder::kXThenY : JointOrder::kYThenX);
    mesh = quaternion_surface_mesh(grid);
  } else if (shape == "tube" || shape == "ribbon" || shape == "frames") {
    const auto curve = make_curve<double>(std::string(args.text("--curve", "trefoil")), int(args.integer("--p", 2, 1, 1000)),
                                          int(args.integer("--q", 3, 1, 1000)), args.number("--radius", 1.0),
                                          args.number("--minor-radius", 0.4), args.number("--pitch", 1.0),
                                          args.number("--turns", 2.0));
    const auto samples = sample_curve(*curve, std::size_t(args.integer("--samples", 400, 3, 10000000)));
    FrameOptions<double> options;
    options.close = args.has("--close");
    const FrameKind kind = parse_frame_kind(args.text("--frame", "parallel"));
    const FrameFamily<double> family = compute_frames(samples, kind, options);
    const auto thickness = float(args.number("--thickness", 0.05));
    if (shape == "ribbon") {
      mesh = sweep_ribbon(family, 2 * thickness);
    } else {
      TubeStyle style;
      style.radius = shape == "frames" ? thickness / 2 : thickness;
      mesh = sweep_tube(family, style);
      if (shape == "frames") {
        const auto every = std::size_t(args.integer("--glyphs", 25, 1, 10000000));
        std::vector<std::size_t> picks;
        for (std::size_t i = 0; i < family.frames.size(); i += every) picks.push_back(i);
        mesh.append(frame_glyphs(family, picks, 6 * thickness, thickness / 4));
      }
    }
    std::fprintf(stderr, "%s, %s frames: %zu samples", curve->name().c_str(), std::string(to_string(kind)).c_str(),
                 family.frames.size());
    if (kind == FrameKind::kFrenet) std::fprintf(stderr, ", %zu undefined, %zu normal flips", family.undefined_count, family.normal_flips);
    if (family.closed_curve)
      std::fprintf(stderr, ", holonomy %.6g rad%s, quaternion curve %s", family.holonomy,
                   family.holonomy_corrected ? " (spread)" : "", std::string(to_string(family.closure)).c_str());
    std::fprintf(stderr, "\n");
  } else {
    throw Error("--shape: '" + std::string(shape) + "' is not tube, ribbon, frames or joint");
  }
  write_mesh(mesh, out);
  std::fprintf(stderr, "wrote %s: %zu vertices, %zu triangles\n", out.c_str(), mesh.vertex_count(), mesh.triangles.size());
  return 0;
}

}  // namespace qv::app
