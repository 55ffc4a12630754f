#pragma once
// The subcommands of the quatviz executable. Each takes the arguments after its name and
// returns the process exit status.

#include <span>
#include <string_view>

namespace qv::app {

int run_tour(std::span<const std::string_view> args);
int run_continuity(std::span<const std::string_view> args);
int run_mesh(std::span<const std::string_view> args);
// The demos of the notes: rendered headless to PNG or video, as a gallery, and listed.
int run_render(std::span<const std::string_view> args);
int run_gallery(std::span<const std::string_view> args);
int run_demos(std::span<const std::string_view> args);
// The interactive viewer (a window; without a display it says so and returns 2).
int run_view(std::span<const std::string_view> args);
// The data tools. With parse_only, a command validates its arguments (throwing qv::Error as it
// would) and returns 0 before touching any file: the seam the argument fuzzers use.
int run_interp(std::span<const std::string_view> args);
int run_interp(std::span<const std::string_view> args, bool parse_only);
int run_convert(std::span<const std::string_view> args);
int run_convert(std::span<const std::string_view> args, bool parse_only);
int run_project(std::span<const std::string_view> args);
int run_project(std::span<const std::string_view> args, bool parse_only);
int run_frames(std::span<const std::string_view> args);
int run_frames(std::span<const std::string_view> args, bool parse_only);

}  // namespace qv::app
