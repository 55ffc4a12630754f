#pragma once
// The analytic curves' options that `frames` and `mesh` share (circle, helix, torus knot, trefoil,
// inflection): declared once, checked once, made into a curve once.

#include <cmath>
#include <memory>
#include <string>

#include "cli.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/space_curve.hpp"

namespace qv::app {

struct CurveArgs {
  long p = 2, q = 3;
  double radius = 1.0, minor_radius = 0.4, pitch = 1.0, turns = 2.0;
};

// --p, --q, --radius, --minor-radius, --pitch, --turns.
inline void declare_curve_args(CLI::App& app, CurveArgs& a) {
  integer_option(app, "--p", a.p, "torus-knot: times around the torus's axis", 1, 1000);
  integer_option(app, "--q", a.q, "torus-knot: times around its tube", 1, 1000);
  number_option(app, "--radius", a.radius, "the curve's radius");
  number_option(app, "--minor-radius", a.minor_radius, "torus-knot: the tube's radius");
  number_option(app, "--pitch", a.pitch, "helix: the rise a turn");
  number_option(app, "--turns", a.turns, "helix: how many turns", -1e6, 1e6);
}

// The curve `name` with these sizes; errors name a size the curves cannot be sampled at (their
// positions and derivatives, up to the third, size × p³ for a knot, must stay finite).
inline std::unique_ptr<AnalyticCurve<double>> make_curve_from(const std::string& name, const CurveArgs& a) {
  constexpr double kLargestSize = 1e100, kSmallestSize = 1e-100;
  auto size = [](const char* option, double v) {
    if (v != 0 && !(std::abs(v) >= kSmallestSize && std::abs(v) <= kLargestSize))
      throw Error(std::string(option) + ": " + detail::format_number(v) +
                  " is outside the sizes the curves are sampled at (1e-100 to 1e100 in magnitude)");
    return v;
  };
  return make_curve<double>(name, int(a.p), int(a.q), size("--radius", a.radius), size("--minor-radius", a.minor_radius),
                            size("--pitch", a.pitch), a.turns);
}

}  // namespace qv::app
