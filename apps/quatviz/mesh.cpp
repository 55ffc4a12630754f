// quatviz mesh: the notes' frame pictures as mesh files for Blender or MeshLab — a curve's tube or
// ribbon swept by a frame family, with frame glyphs, or the two-degree-of-freedom joint surface.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "curve_args.hpp"
#include "commands.hpp"
#include "quatviz/core/frames.hpp"
#include "quatviz/core/quat_surface.hpp"
#include "quatviz/core/space_curve.hpp"
#include "quatviz/scene/mesh_io.hpp"
#include "quatviz/scene/sweep.hpp"

namespace qv::app {

namespace {

constexpr const char* kDescription = R"(Writes a mesh with normals (and per-vertex colours) for Blender or MeshLab:
  tube    a tube around the curve, swept by the frame family; a stripe along the frame's U
          (Frenet: N) direction shows its twist (the default shape)
  ribbon  a two-sided ribbon spanning the frame's U direction
  frames  the tube, thinner, with a glyph (three arrows, T red, U green, V blue) every K samples
  joint   the joint surface q(a, b) = exp(a/2 x) exp(b/2 y), a and b in [-A, A] (radians,
          default 2.5), shown in the unit ball by its vector part, coloured by hemisphere
          (--order yx: the other order)
--close spreads a closed curve's holonomy so its transported frame closes. Defaults: trefoil,
parallel, 400 samples (joint: 41), thickness 0.05, glyphs every 25 samples.)";
constexpr const char* kExample =
    "example: quatviz mesh --curve torus-knot --p 3 --q 5 --frame frenet --shape frames --out knot.ply";

// A mesh's coordinates are 32-bit floats (OBJ and PLY as the scene layer writes them): every
// length the mesh is built from stays within 1e-30 to 1e30, where float keeps its digits.
constexpr double kMeshLength = 1e30;

struct MeshOptions {
  std::string out, shape = "tube", curve = "trefoil", frame = "parallel", order = "xy";
  long glyphs = 25;
  std::optional<long> samples;
  CurveArgs curve_args;
  double thickness = 0.05, range = 2.5;
  bool close = false;
};

int mesh_command(const MeshOptions& o) {
  const std::string& out = o.out;
  const std::string_view shape = o.shape;
  Mesh mesh;
  if (shape == "joint") {
    const std::string_view order = o.order;
    if (order != "xy" && order != "yx") throw Error("--order: '" + std::string(order) + "' is not xy or yx");
    const double range = o.range;
    if (!(range > 0)) throw Error("--range: " + detail::format_number(range) + " is not positive (a and b run over [-A, A])");
    if (o.samples && *o.samples > 2000) throw Error("--samples: " + std::to_string(*o.samples) + " is outside [2, 2000] for the joint surface");
    const auto n = std::size_t(o.samples.value_or(41));
    const auto grid = joint_surface(-range, range, n, -range, range, n, order == "xy" ? JointOrder::kXThenY : JointOrder::kYThenX);
    mesh = quaternion_surface_mesh(grid);
  } else if (shape == "tube" || shape == "ribbon" || shape == "frames") {
    if (o.samples && *o.samples < 3) throw Error("--samples: " + std::to_string(*o.samples) + " is outside [3, 10000000] for a curve");
    if (!(o.thickness >= 1 / kMeshLength && o.thickness <= kMeshLength))
      throw Error("--thickness: " + detail::format_number(o.thickness) +
                  " is outside [1e-30, 1e30] (a mesh's coordinates are 32-bit floats)");
    const auto curve = make_curve_from(o.curve, o.curve_args);
    const auto samples = sample_curve(*curve, std::size_t(o.samples.value_or(400)));
    double reach = 0;
    for (const Vec3<double>& p : samples.position)
      for (double c : p) reach = std::max(reach, std::abs(c));
    if (reach + 6 * o.thickness > kMeshLength)
      throw Error(curve->name() + ": reaches " + detail::format_number(reach) +
                  " from the origin, beyond the 1e30 a mesh's 32-bit coordinates hold (--radius, --pitch, --turns)");
    FrameOptions<double> options;
    options.close = o.close;
    const FrameKind kind = parse_frame_kind(o.frame);
    const FrameFamily<double> family = compute_frames(samples, kind, options);
    const auto thickness = float(o.thickness);
    if (shape == "ribbon") {
      mesh = sweep_ribbon(family, 2 * thickness);
    } else {
      TubeStyle style;
      style.radius = shape == "frames" ? thickness / 2 : thickness;
      mesh = sweep_tube(family, style);
      if (shape == "frames") {
        const auto every = std::size_t(o.glyphs);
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

}  // namespace

Runner declare_mesh(CLI::App& app) {
  auto o = std::make_shared<MeshOptions>();
  describe(app, std::string(kDescription) + "\n\n" + kExample);
  require(text_option(app, "--out", o->out, "the mesh file: FILE.obj or FILE.ply"));
  text_option(app, "--shape", o->shape, "tube, ribbon, frames or joint");
  text_option(app, "--curve", o->curve, "circle, helix, torus-knot, trefoil, inflection");
  declare_curve_args(app, o->curve_args);
  text_option(app, "--frame", o->frame, "frenet, parallel or rmf");
  flag_option(app, "--close", o->close, "spread a closed curve's holonomy so its transported frame closes");
  integer_option(app, "--samples", o->samples, "samples along the curve (default 400), or a side of the joint's grid (default 41)", 2, 10000000);
  number_option(app, "--thickness", o->thickness, "the tube's radius, the ribbon's half width");
  integer_option(app, "--glyphs", o->glyphs, "frames: a glyph every K samples", 1, 10000000);
  text_option(app, "--order", o->order, "joint: xy or yx");
  number_option(app, "--range", o->range, "joint: a and b in [-A, A], radians");
  return [o](bool parse_only) { return parse_only ? 0 : mesh_command(*o); };
}

}  // namespace qv::app
