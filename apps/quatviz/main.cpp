// quatviz: the one executable of QuatViz, a dispatcher over subcommands.

#include <cstdio>
#include <exception>
#include <span>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "quatviz/core/error.hpp"

namespace {

struct Command {
  std::string_view name;
  std::string_view help;
  int (*run)(std::span<const std::string_view>);
};

#ifndef QUATVIZ_HAS_RENDERER
// A build without the renderer (QUATVIZ_BUILD_GL=OFF) has the data tools alone.
int without_renderer(std::span<const std::string_view>) {
  throw qv::Error("this quatviz was built without the renderer (QUATVIZ_BUILD_GL=OFF): rebuild with it for the demos");
}
#endif

#ifdef QUATVIZ_HAS_RENDERER
#define QV_RENDERER_COMMAND(f) f
#else
#define QV_RENDERER_COMMAND(f) without_renderer
#endif

constexpr Command kCommands[] = {
    {"tour", "print a short tour: a rotation as a quaternion, its frame, its projections", qv::app::run_tour},
    {"continuity", "measure the continuity of every spline scheme in every space", qv::app::run_continuity},
    {"interp", "interpolate quaternions from a CSV file with any scheme, space and ends", qv::app::run_interp},
    {"frames", "write the Frenet, parallel-transport or rotation-minimizing frames of a curve", qv::app::run_frames},
    {"convert", "convert rotations between quaternions, matrices, axis-angle, rotation vectors, Euler angles",
     qv::app::run_convert},
    {"project", "project quaternions to R^3 by the parallel or the polar projection", qv::app::run_project},
    {"view", "open a demo in the interactive viewer (widgets, camera, timeline, keyframe editor)",
     QV_RENDERER_COMMAND(qv::app::run_view)},
    {"demos", "list the demos of the notes and their parameters", QV_RENDERER_COMMAND(qv::app::run_demos)},
    {"render", "render a demo headless to PNG, or an animation to MP4 or PNG frames",
     QV_RENDERER_COMMAND(qv::app::run_render)},
    {"gallery", "render every demo into a folder with an index.html", QV_RENDERER_COMMAND(qv::app::run_gallery)},
    {"mesh", "write a curve's framed tube or ribbon, or the joint surface, as OBJ or PLY", qv::app::run_mesh},
};

void print_usage(std::FILE* out) {
  std::fprintf(out, "usage: quatviz <command> [arguments]\n\ncommands:\n");
  for (const Command& c : kCommands)
    std::fprintf(out, "  %-10.*s %.*s\n", int(c.name.size()), c.name.data(), int(c.help.size()), c.help.data());
  std::fprintf(out, "\n'quatviz <command> --help' describes one command.\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage(args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::printf("quatviz 0.1.0\n");
    return 0;
  }
  for (const Command& c : kCommands) {
    if (c.name != args[0]) continue;
    try {
      return c.run(std::span<const std::string_view>(args).subspan(1));
    } catch (const qv::Error& e) {
      std::fprintf(stderr, "quatviz %.*s: %s\n", int(c.name.size()), c.name.data(), e.what());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "quatviz %.*s: internal error: %s\n", int(c.name.size()), c.name.data(), e.what());
      return 3;
    }
  }
  std::fprintf(stderr, "quatviz: unknown command '%.*s'\n\n", int(args[0].size()), args[0].data());
  print_usage(stderr);
  return 2;
}
