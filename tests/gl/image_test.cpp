#include "quatviz/gl/image.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../support/errors.hpp"

namespace qv::gl {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("quatviz_image_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

Image gradient(int w, int h) {
  Image im{w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &im.rgba[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
      p[0] = std::uint8_t(x * 255 / (w - 1));
      p[1] = std::uint8_t(y * 255 / (h - 1));
      p[2] = std::uint8_t((x + y) % 256);
      p[3] = 255;
    }
  return im;
}

using test::error_of;

TEST(Png, RoundTripsExactlyAndLeavesNoPartialFile) {
  const Image a = gradient(37, 21);
  const fs::path path = scratch() / "gradient.png";
  write_png(path, a);
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
  const Image b = read_png(path);
  EXPECT_EQ(b.width, 37);
  EXPECT_EQ(b.height, 21);
  EXPECT_EQ(b.rgba, a.rgba);
  const ImageDifference d = compare_images(a, b);
  EXPECT_EQ(d.max_abs, 0);
}

TEST(Png, ErrorsNameTheFileAndTheProblem) {
  EXPECT_NE(error_of([] { read_png(scratch() / "missing.png"); }).find("missing.png: cannot open"), std::string::npos);
  const fs::path text = scratch() / "text.png";
  std::ofstream(text) << "this is not a png file at all";
  EXPECT_NE(error_of([&] { read_png(text); }).find("text.png: not a PNG"), std::string::npos);
  // A PNG cut short: the header parses, the pixels do not.
  const fs::path whole = scratch() / "whole.png", cut = scratch() / "cut.png";
  write_png(whole, gradient(64, 64));
  fs::copy_file(whole, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(whole) / 2);
  EXPECT_NE(error_of([&] { read_png(cut); }).find("cut.png"), std::string::npos);
  EXPECT_NE(error_of([] { write_png(scratch() / "no" / "such" / "dir.png", gradient(4, 4)); }).find("cannot write"),
            std::string::npos);
  EXPECT_NE(error_of([] { write_png(scratch() / "empty.png", Image{}); }).find("empty image"), std::string::npos);
  Image wrong = gradient(4, 4);
  wrong.rgba.pop_back();
  EXPECT_NE(error_of([&] { write_png(scratch() / "wrong.png", wrong); }).find("does not match"), std::string::npos);
  EXPECT_FALSE(fs::exists(scratch() / "wrong.png"));
}

TEST(ImageMeasures, CoverageAndDifferences) {
  Image im{10, 10, std::vector<std::uint8_t>(400, 255)};
  for (int i = 0; i < 25; ++i) {
    im.rgba[std::size_t(i) * 4 + 0] = 255;
    im.rgba[std::size_t(i) * 4 + 1] = 0;
    im.rgba[std::size_t(i) * 4 + 2] = 0;
  }
  EXPECT_DOUBLE_EQ(color_coverage(im, Rgba{{1, 0, 0, 1}}), 0.25);
  EXPECT_DOUBLE_EQ(non_background_fraction(im, Rgba{{1, 1, 1, 1}}), 0.25);
  Image other = im;
  other.rgba[0 * 4 + 1] = 128;
  const ImageDifference d = compare_images(im, other, 0.1);
  EXPECT_NEAR(d.max_abs, 128 / 255.0, 1e-12);
  EXPECT_DOUBLE_EQ(d.fraction_over, 0.01);
  EXPECT_THROW(compare_images(im, gradient(5, 5)), Error);
}

}  // namespace
}  // namespace qv::gl
