#include "quatviz/scene/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {

namespace {

// Viridis at t = k/8, k = 0..8 (values of matplotlib's published table), interpolated linearly.
constexpr std::array<std::array<float, 3>, 9> kViridis{{{0.267004f, 0.004874f, 0.329415f},
                                                        {0.282623f, 0.140926f, 0.457517f},
                                                        {0.229739f, 0.322361f, 0.545706f},
                                                        {0.172719f, 0.448791f, 0.557885f},
                                                        {0.127568f, 0.566949f, 0.550556f},
                                                        {0.134692f, 0.658636f, 0.517649f},
                                                        {0.266941f, 0.748751f, 0.440573f},
                                                        {0.477504f, 0.821444f, 0.318195f},
                                                        {0.993248f, 0.906157f, 0.143936f}}};

// Moreland's cool-warm at its two ends and middle.
constexpr std::array<std::array<float, 3>, 3> kCoolwarm{
    {{0.230f, 0.299f, 0.754f}, {0.865f, 0.865f, 0.865f}, {0.706f, 0.016f, 0.150f}}};

template <std::size_t N>
Rgba table_lookup(const std::array<std::array<float, 3>, N>& table, double t) {
  const double x = t * double(N - 1);
  const std::size_t i = std::min<std::size_t>(std::size_t(x), N - 2);
  const float f = float(x - double(i));
  Rgba c{{0, 0, 0, 1}};
  for (int k = 0; k < 3; ++k) c[k] = table[i][k] * (1 - f) + table[i + 1][k] * f;
  return c;
}

constexpr std::array<std::string_view, 3> kNames{"viridis", "coolwarm", "rainbow"};

}  // namespace

Rgba colormap(Colormap map, double t) noexcept {
  t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  switch (map) {
    case Colormap::kViridis:
      return table_lookup(kViridis, t);
    case Colormap::kCoolwarm:
      return table_lookup(kCoolwarm, t);
    case Colormap::kRainbow: {
      // HSV hue wheel at saturation 0.75, value 0.9.
      const double h = t * 6.0;
      const int sector = std::min(int(h), 5);
      const float f = float(h - sector), v = 0.9f, p = v * 0.25f, q = v * (1 - 0.75f * f),
                  u = v * (1 - 0.75f * (1 - f));
      const std::array<std::array<float, 3>, 6> rgb{{{v, u, p}, {q, v, p}, {p, v, u}, {p, q, v}, {u, p, v}, {v, p, q}}};
      return Rgba{{rgb[sector][0], rgb[sector][1], rgb[sector][2], 1.0f}};
    }
  }
  return Rgba{{0, 0, 0, 1}};
}

std::string_view to_string(Colormap map) noexcept { return kNames[std::size_t(map)]; }

Colormap parse_colormap(std::string_view name) {
  return Colormap(detail::parse_name(std::span<const std::string_view>(kNames), name, "colour map"));
}

Rgba hemisphere_color(double q0) noexcept { return std::signbit(q0) ? palette::kSouth : palette::kNorth; }

}  // namespace qv
