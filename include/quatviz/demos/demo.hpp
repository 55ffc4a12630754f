#pragma once
/// @file
/// The demos: one for each figure and demo of Hanson's "Visualizing Quaternions, Part II". A
/// demo is data: its parameters' declarations and a function from (parameter values, time) to
/// a scene. It includes no GL and no GUI; the renderer, the command line and the viewer all
/// drive it through this interface.

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "quatviz/demos/params.hpp"
#include "quatviz/scene/scene.hpp"

namespace qv::demos {

/// One demo.
struct Demo {
  std::string name;     ///< the command-line name, e.g. "s1-projection"
  std::string title;    ///< a heading
  std::string caption;  ///< what the picture shows, a sentence or two
  std::string section;  ///< where it is in the notes, e.g. "The Spherical Projection Trick: S^1"
  std::vector<ParamSpec> params;
  double duration = 0;      ///< seconds of one loop of its animation; 0: it does not move
  double gallery_time = 0;  ///< the time the gallery shows
  std::function<Figure(const Params&, double time)> build;

  /// The parameters at their defaults.
  Params default_params() const { return Params(params); }
};

/// Every demo, in the notes' order.
std::span<const Demo> all_demos();

/// The demo of that name. Errors (qv::Error): an unknown name, listing the names.
const Demo& find_demo(std::string_view name);

/// Builds the demo's figure at `time` (clamped to [0, duration] for a moving demo), with the
/// demo's caption, and validates it. Errors: the params are not this demo's (a name it does not
/// declare), a time that is not finite.
Figure build_scene(const Demo& demo, const Params& params, double time);

}  // namespace qv::demos
