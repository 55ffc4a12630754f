#pragma once
/// @file
/// RGBA8 images, PNG files, and the measurements the render tests make on pictures: colour
/// coverage and a tolerant comparison with a reference image.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "quatviz/scene/mesh.hpp"

namespace qv::gl {

/// An image, RGBA8, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< width · height · 4 bytes

  /// The pixel at column x, row y (from the top) as a colour in [0, 1].
  Rgba pixel(int x, int y) const noexcept;
};

/// Writes the image as an 8-bit RGBA PNG. The file appears whole or not at all: it is written
/// to FILE.partial and renamed. Errors (qv::Error, naming the path): an empty image, a size that
/// does not match the pixel buffer, an unwritable folder.
void write_png(const std::filesystem::path& path, const Image& image);

/// Reads a PNG (any bit depth and colour type; converted to RGBA8). Errors name the path and
/// the problem (missing, not a PNG, truncated).
Image read_png(const std::filesystem::path& path);

/// The fraction of pixels within `tolerance` (max over R, G, B of |difference| / 255) of `color`.
double color_coverage(const Image& image, const Rgba& color, double tolerance = 0.08) noexcept;

/// The fraction of pixels that differ from `background` by more than `tolerance`.
double non_background_fraction(const Image& image, const Rgba& background, double tolerance = 0.04) noexcept;

/// How two images of one size differ.
struct ImageDifference {
  double mean_abs = 0;       ///< mean over pixels and R, G, B of |a − b| / 255
  double fraction_over = 0;  ///< pixels whose largest channel difference exceeds `threshold`
  double max_abs = 0;        ///< the largest channel difference / 255
};
/// Compares a and b (errors if their sizes differ, naming both).
ImageDifference compare_images(const Image& a, const Image& b, double threshold = 0.1);

}  // namespace qv::gl
