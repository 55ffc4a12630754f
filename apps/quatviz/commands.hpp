#pragma once
// The subcommands of the quatviz executable: each declares its options on its CLI11 app (cli.hpp)
// and returns what runs it.

#include "cli.hpp"

namespace qv::app {

// The data tools (core and scene only).
Runner declare_tour(CLI::App& app);
Runner declare_continuity(CLI::App& app);
Runner declare_interp(CLI::App& app);
Runner declare_frames(CLI::App& app);
Runner declare_convert(CLI::App& app);
Runner declare_project(CLI::App& app);
Runner declare_apply(CLI::App& app);
Runner declare_random(CLI::App& app);
Runner declare_mean(CLI::App& app);
Runner declare_align(CLI::App& app);
Runner declare_mesh(CLI::App& app);
Runner declare_export_gltf(CLI::App& app);
// The demos of the notes: the interactive viewer (a window; without a display it says so and
// returns 2), rendered headless to PNG or video, as a gallery, and listed.
Runner declare_view(CLI::App& app);
Runner declare_render(CLI::App& app);
Runner declare_gallery(CLI::App& app);
Runner declare_demos(CLI::App& app);

}  // namespace qv::app
