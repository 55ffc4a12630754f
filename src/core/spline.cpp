#include "quatviz/core/spline.hpp"

#include <array>
#include <string>

namespace qv {

namespace {

// In the order of the enumerations.
constexpr std::array<std::string_view, 9> kSchemeNames{"slerp",       "bezier", "catmull-rom",      "bspline",
                                                       "decasteljau", "squad",  "kochanek-bartels", "min-accel",
                                                       "rotation-spline"};
constexpr std::array<std::string_view, 4> kEndsNames{"open", "extrapolate", "clamp", "closed"};
constexpr std::array<std::string_view, 3> kSpacingNames{"uniform", "centripetal", "chordal"};

[[noreturn]] void throw_points(SplineScheme scheme, SplineEnds ends, const std::string& need, std::size_t n) {
  throw Error(std::string(to_string(scheme)) + " with ends '" + std::string(to_string(ends)) + "' needs " + need +
              ", got " + std::to_string(n));
}

[[noreturn]] void throw_ends(SplineScheme scheme, SplineEnds ends, const char* valid) {
  throw Error(std::string(to_string(scheme)) + " has no ends '" + std::string(to_string(ends)) + "' (it takes " +
              valid + ")");
}

}  // namespace

std::string_view to_string(SplineScheme scheme) noexcept { return kSchemeNames[std::size_t(scheme)]; }
std::string_view to_string(SplineEnds ends) noexcept { return kEndsNames[std::size_t(ends)]; }
std::string_view to_string(KnotSpacing spacing) noexcept { return kSpacingNames[std::size_t(spacing)]; }

SplineScheme parse_spline_scheme(std::string_view name) { return SplineScheme(detail::parse_name(kSchemeNames, name, "scheme")); }
SplineEnds parse_spline_ends(std::string_view name) { return SplineEnds(detail::parse_name(kEndsNames, name, "ends")); }
KnotSpacing parse_knot_spacing(std::string_view name) {
  return KnotSpacing(detail::parse_name(kSpacingNames, name, "knot spacing"));
}

void check_spline_points(SplineScheme scheme, SplineEnds ends, std::size_t n) {
  const bool closed = ends == SplineEnds::kClosed;
  switch (scheme) {
    case SplineScheme::kSlerp:
    case SplineScheme::kMinAccel:
      if (ends != SplineEnds::kOpen && !closed) throw_ends(scheme, ends, "'open' or 'closed'");
      if (n < (closed ? 3u : 2u)) throw_points(scheme, ends, closed ? "at least 3 control points" : "at least 2 control points", n);
      return;
    case SplineScheme::kBezier:
      if (ends != SplineEnds::kOpen) throw_ends(scheme, ends, "'open' only");
      if (n < 4 || (n - 1) % 3 != 0) throw_points(scheme, ends, "3m + 1 control points (4, 7, 10, ...)", n);
      return;
    case SplineScheme::kDeCasteljau:
    case SplineScheme::kRotationSpline:
      if (ends != SplineEnds::kOpen) throw_ends(scheme, ends, "'open' only");
      if (n < 2) throw_points(scheme, ends, "at least 2 control points", n);
      return;
    case SplineScheme::kCatmullRom:
      if (ends == SplineEnds::kOpen && n < 4) throw_points(scheme, ends, "at least 4 control points", n);
      if (closed && n < 3) throw_points(scheme, ends, "at least 3 control points", n);
      if (n < 2) throw_points(scheme, ends, "at least 2 control points", n);
      return;
    case SplineScheme::kBSpline:
      if (ends != SplineEnds::kOpen && !closed) throw_ends(scheme, ends, "'open' or 'closed'");
      if (!closed && n < 4) throw_points(scheme, ends, "at least 4 control points", n);
      if (closed && n < 3) throw_points(scheme, ends, "at least 3 control points", n);
      return;
    case SplineScheme::kSquad:
    case SplineScheme::kKochanekBartels:
      if (n < (closed ? 3u : 2u)) throw_points(scheme, ends, closed ? "at least 3 control points" : "at least 2 control points", n);
      return;
  }
}

std::size_t spline_segment_count(SplineScheme scheme, SplineEnds ends, std::size_t n) noexcept {
  const bool closed = ends == SplineEnds::kClosed;
  switch (scheme) {
    case SplineScheme::kBezier: return (n - 1) / 3;
    case SplineScheme::kDeCasteljau: return 1;
    case SplineScheme::kCatmullRom: return closed ? n : (ends == SplineEnds::kOpen ? n - 3 : n - 1);
    case SplineScheme::kBSpline: return closed ? n : n - 3;
    case SplineScheme::kSlerp:
    case SplineScheme::kSquad:
    case SplineScheme::kKochanekBartels:
    case SplineScheme::kMinAccel: return closed ? n : n - 1;
    case SplineScheme::kRotationSpline: return n - 1;
  }
  return 0;
}

namespace detail {

void throw_bad_times(std::size_t key, double time, double previous) {
  if (!std::isfinite(time)) throw Error("key " + std::to_string(key) + " has time " + format_number(time) + ", which is not finite");
  throw Error("times must increase strictly: key " + std::to_string(key) + " has time " + format_number(time) +
              ", not after key " + std::to_string(key - 1) + " at " + format_number(previous));
}

void throw_times_too_close(std::size_t key, double time, double previous) {
  throw Error("key " + std::to_string(key) + " at time " + format_number(time) + " is too close to key " +
              std::to_string(key - 1) + " at " + format_number(previous) +
              ": the reciprocal of their interval overflows (spread the times, or scale them up)");
}

void throw_time_overflow(const char* what, double a, double b) {
  throw Error(std::string(what) + " (" + format_number(a) + " to " + format_number(b) +
              ") overflows the floating-point type: shift or scale the times");
}

void throw_spline_needs_tangents(SplineScheme scheme) {
  throw Error(std::string(to_string(scheme)) +
              " places inner points along tangents, which S^n has no transport for: use Lerp (R^n) or quaternions");
}

}  // namespace detail
}  // namespace qv
