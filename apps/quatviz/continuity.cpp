// quatviz continuity: the measured continuity of every scheme in every space on one set of keys
// — the table docs/curves.md quotes.

#include <cstdio>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "quatviz/core/core.hpp"
#include "quatviz/core/quat_curve.hpp"

namespace qv::app {

namespace {

constexpr const char* kDescription = R"(Builds every scheme in every space on one set of keys (a seeded random walk on S^3: N keys,
each a rotation of STEP radians about a random axis from the last) and prints, per curve, the
largest jump across its joints of the value (geodesic distance on S^3), of the angular velocity
and of the angular acceleration (each relative to the curve's largest |w| and |alpha|), and the
distance of the curve from its keys (0 where it interpolates them).)";
constexpr const char* kExample = "example: quatviz continuity --keys 13 --step 0.6 --seed 7";

struct ContinuityOptions {
  long keys = 13, seed = 7;
  double step = 0.6;
};

std::vector<Quatd> random_walk(std::size_t n, double step, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  auto unit = [&] {
    Vec3<double> v{{g(rng), g(rng), g(rng)}};
    return v / norm(v);
  };
  std::vector<Quatd> q{Quatd::identity()};
  while (q.size() < n) q.push_back(q.back() * from_axis_angle(unit(), step));
  return q;
}

int continuity(const ContinuityOptions& options) {
  const auto n = std::size_t(options.keys);
  const double step = options.step;
  const auto seed = std::uint64_t(options.seed);
  const std::vector<Quatd> keys = random_walk(n, step, seed);
  std::printf("%zu keys, steps of %.3g rad, seed %llu\n\n", n, step, static_cast<unsigned long long>(seed));
  std::printf("%-17s %-12s %-12s %12s %12s %12s %12s\n", "scheme", "space", "ends", "value jump", "|dw|/max|w|",
              "|da|/max|a|", "off keys");
  struct Row {
    SplineScheme scheme;
    SplineEnds ends;
  };
  const Row rows[] = {{SplineScheme::kSlerp, SplineEnds::kOpen},      {SplineScheme::kBezier, SplineEnds::kOpen},
                      {SplineScheme::kCatmullRom, SplineEnds::kOpen}, {SplineScheme::kBSpline, SplineEnds::kOpen},
                      {SplineScheme::kSquad, SplineEnds::kOpen},      {SplineScheme::kKochanekBartels, SplineEnds::kOpen},
                      {SplineScheme::kMinAccel, SplineEnds::kOpen},   {SplineScheme::kRotationSpline, SplineEnds::kOpen}};
  for (const Row& row : rows) {
    std::vector<Quatd> pts = keys;
    if (row.scheme == SplineScheme::kBezier) pts.resize(((n - 1) / 3) * 3 + 1);
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kEuclid, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
      const bool own_space = row.scheme == SplineScheme::kMinAccel || row.scheme == SplineScheme::kRotationSpline;
      if (own_space && space != CurveSpace::kSphere) continue;
      QuatCurveOptions<double> o;
      o.spline.scheme = row.scheme;
      o.spline.ends = row.ends;
      o.space = space;
      const QuatCurve<double> curve(pts, o);
      const ContinuityReport<double> r = continuity_report(curve, 16);
      // Distance from the keys each scheme is meant to pass through (B-splines: from every key).
      double off = 0;
      for (std::size_t k = 0; k < pts.size(); ++k) {
        double x = double(k);
        if (row.scheme == SplineScheme::kBezier) {
          if (k % 3) continue;
          x = double(k / 3);
        } else if (row.scheme == SplineScheme::kCatmullRom || row.scheme == SplineScheme::kBSpline) {
          if (k == 0 || k + 1 == pts.size()) continue;
          x = double(k - 1);
        }
        off = std::max(off, geodesic_distance(curve(x), pts[k]));
      }
      std::printf("%-17s %-12s %-12s %12.2e %12.2e %12.2e %12.2e\n", std::string(to_string(row.scheme)).c_str(),
                  std::string(own_space ? "(own)" : to_string(space)).c_str(),
                  std::string(to_string(row.ends)).c_str(), r.max_value_jump,
                  r.max_velocity_jump / std::max(r.max_speed, 1e-300),
                  r.max_acceleration_jump / std::max(r.max_acceleration, 1e-300), off);
    }
  }
  return 0;
}

}  // namespace

Runner declare_continuity(CLI::App& app) {
  auto o = std::make_shared<ContinuityOptions>();
  describe(app, std::string(kDescription) + "\n\n" + kExample);
  integer_option(app, "--keys", o->keys, "how many keys", 4, 100000);
  number_option(app, "--step", o->step, "the rotation from key to key, radians");
  integer_option(app, "--seed", o->seed, "which random walk", 0, 1L << 62);
  return [o](bool parse_only) { return parse_only ? 0 : continuity(*o); };
}

}  // namespace qv::app
