// The table of subcommands. The demos' commands need the renderer; a build without it
// (QUATVIZ_BUILD_GL=OFF, the sanitizer preset) declares them all the same, and they say so.

#include <vector>

#include "commands.hpp"
#include "quatviz/core/error.hpp"

namespace qv::app {

namespace {

#ifndef QUATVIZ_HAS_RENDERER
Runner without_renderer(CLI::App& app) {
  accept_any_arguments(app);
  return [](bool) -> int {
    throw Error("this quatviz was built without the renderer (QUATVIZ_BUILD_GL=OFF): rebuild with it for the demos");
  };
}
#define QV_RENDERER_COMMAND(f) without_renderer
#else
#define QV_RENDERER_COMMAND(f) f
#endif

}  // namespace

std::span<const CommandSpec> all_commands() {
  static const std::vector<CommandSpec> commands = [] {
    const std::span<const CommandSpec> data = data_tool_commands();
    std::vector<CommandSpec> c{
        {"tour", "print a short tour: a rotation as a quaternion, its frame, its projections", declare_tour},
        {"continuity", "measure the continuity of every spline scheme in every space", declare_continuity}};
    c.insert(c.end(), data.begin(), data.end());
    c.insert(c.end(),
             {{"view", "open a demo in the interactive viewer (widgets, camera, timeline, keyframe editor)",
               QV_RENDERER_COMMAND(declare_view)},
              {"demos", "list the demos of the notes and their parameters", QV_RENDERER_COMMAND(declare_demos)},
              {"render", "render a demo headless to PNG, or an animation to MP4 or PNG frames",
               QV_RENDERER_COMMAND(declare_render)},
              {"gallery", "render every demo into a folder with an index.html", QV_RENDERER_COMMAND(declare_gallery)},
              {"mesh", "write a curve's framed tube or ribbon, or the joint surface, as OBJ or PLY", declare_mesh}});
    return c;
  }();
  return commands;
}

}  // namespace qv::app
