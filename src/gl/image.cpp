#include "quatviz/gl/image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "quatviz/core/error.hpp"

namespace qv::gl {

namespace {

int channel_difference(const std::uint8_t* a, const std::uint8_t* b) {
  return std::max({std::abs(int(a[0]) - int(b[0])), std::abs(int(a[1]) - int(b[1])), std::abs(int(a[2]) - int(b[2]))});
}

}  // namespace

Rgba Image::pixel(int x, int y) const noexcept {
  const std::uint8_t* p = &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
  return Rgba{{p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f}};
}

double color_coverage(const Image& image, const Rgba& color, double tolerance) noexcept {
  if (image.rgba.empty()) return 0;
  const std::uint8_t c[3] = {std::uint8_t(std::lround(std::clamp(color[0], 0.0f, 1.0f) * 255)),
                             std::uint8_t(std::lround(std::clamp(color[1], 0.0f, 1.0f) * 255)),
                             std::uint8_t(std::lround(std::clamp(color[2], 0.0f, 1.0f) * 255))};
  const int limit = int(tolerance * 255);
  std::size_t hits = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    if (channel_difference(&image.rgba[i], c) <= limit) ++hits;
  return double(hits) / double(image.rgba.size() / 4);
}

double non_background_fraction(const Image& image, const Rgba& background, double tolerance) noexcept {
  return image.rgba.empty() ? 0.0 : 1.0 - color_coverage(image, background, tolerance);
}

ImageDifference compare_images(const Image& a, const Image& b, double threshold) {
  if (a.width != b.width || a.height != b.height)
    throw Error("compare_images: sizes differ (" + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
                std::to_string(b.width) + "x" + std::to_string(b.height) + ")");
  ImageDifference d;
  if (a.rgba.empty()) return d;
  double sum = 0;
  std::size_t over = 0;
  int worst = 0;
  const int limit = int(threshold * 255);
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    for (int k = 0; k < 3; ++k) sum += std::abs(int(a.rgba[i + k]) - int(b.rgba[i + k]));
    const int m = channel_difference(&a.rgba[i], &b.rgba[i]);
    worst = std::max(worst, m);
    if (m > limit) ++over;
  }
  const double pixels = double(a.rgba.size() / 4);
  d.mean_abs = sum / (pixels * 3 * 255);
  d.fraction_over = double(over) / pixels;
  d.max_abs = worst / 255.0;
  return d;
}

}  // namespace qv::gl
