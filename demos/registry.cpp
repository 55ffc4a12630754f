#include "registry.hpp"

#include <algorithm>
#include <cmath>

#include "quatviz/core/error.hpp"

namespace qv::demos {

namespace {

// The notes' order (the numbering): projections, frames, curves, surfaces, splines.
const std::vector<Demo>& registry() {
  static const std::vector<Demo> demos = [] {
    std::vector<Demo> all, projection, frames, splines, motions;
    detail::register_projection_demos(projection);
    detail::register_frame_demos(frames);
    detail::register_spline_demos(splines);
    detail::register_motion_demos(motions);
    auto take = [&](std::vector<Demo>& from, const char* name) {
      auto it = std::find_if(from.begin(), from.end(), [&](const Demo& d) { return d.name == name; });
      all.push_back(std::move(*it));
      from.erase(it);
    };
    for (const char* n : {"s1-projection", "s2-projection", "s3-projection"}) take(projection, n);
    take(frames, "growing-quaternion");
    for (const char* n : {"ambiguity", "polar-projection", "s3-display"}) take(projection, n);
    for (const char* n : {"simple-curves", "torus-knot-frames", "joint-surface"}) take(frames, n);
    for (const char* n : {"de-casteljau", "plane-splines", "sphere-splines", "quaternion-splines", "expmap-catmull-rom",
                          "keyframe-animation"})
      take(splines, n);
    take(frames, "gimbal-lock");
    // The notes close with motions beyond Schlag's: rigid ones (Jüttler's, dual quaternions).
    for (const char* n : {"rigid-motions", "dual-quaternion-skinning"}) take(motions, n);
    return all;
  }();
  return demos;
}

}  // namespace

std::span<const Demo> all_demos() { return registry(); }

const Demo& find_demo(std::string_view name) {
  for (const Demo& d : registry())
    if (d.name == name) return d;
  std::string names;
  for (const Demo& d : registry()) names += (names.empty() ? "" : ", ") + d.name;
  throw Error("unknown demo '" + std::string(name) + "' (the demos: " + names + ")");
}

Figure build_scene(const Demo& demo, const Params& params, double time) {
  if (!std::isfinite(time)) throw Error("demo " + demo.name + ": the time is not finite");
  if (params.specs().size() != demo.params.size())
    throw Error("demo " + demo.name + ": these parameters belong to another demo");
  for (std::size_t i = 0; i < demo.params.size(); ++i)
    if (params.specs()[i].name != demo.params[i].name)
      throw Error("demo " + demo.name + ": parameter '" + params.specs()[i].name + "' is not this demo's");
  const double t = demo.duration > 0 ? std::clamp(time, 0.0, demo.duration) : 0.0;
  Figure figure = demo.build(params, t);
  figure.caption = demo.caption;
  validate(figure);
  return figure;
}

}  // namespace qv::demos
