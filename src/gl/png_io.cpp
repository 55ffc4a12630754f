// PNG files of images through libpng (not in the web build, which saves from the canvas).

#include <png.h>

#include <cstdio>
#include <csetjmp>
#include <memory>
#include <string>
#include <system_error>

#include "quatviz/core/error.hpp"
#include "quatviz/gl/image.hpp"
#include "quatviz/scene/output_file.hpp"

namespace qv::gl {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors by longjmp; the message is kept here for the C++ side to throw.
thread_local char png_message[256];

[[noreturn]] void png_fail(png_structp png, png_const_charp message) {
  std::snprintf(png_message, sizeof png_message, "%s", message);
  png_longjmp(png, 1);
}

// The libpng calls, in functions with only trivially destructible locals, as setjmp requires.
bool png_write_rows(png_structp png, png_infop info, std::FILE* f, const Image& image) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, &image.rgba[std::size_t(y) * std::size_t(image.width) * 4]);
  png_write_end(png, nullptr);
  return true;
}

bool png_read_header(png_structp png, png_infop info, std::FILE* f, png_uint_32* w, png_uint_32* h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  *w = png_get_image_width(png, info);
  *h = png_get_image_height(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  return true;
}

bool png_read_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  return true;
}

void png_warn(png_structp, png_const_charp) {}

}  // namespace

void write_png(const std::filesystem::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw Error(path.string() + ": cannot write an empty image");
  if (image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    throw Error(path.string() + ": the pixel buffer does not match " + std::to_string(image.width) + "x" +
                std::to_string(image.height));
  OutputFile file(path.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_fail, png_warn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw Error(path.string() + ": out of memory");
  }
  const bool ok = png_write_rows(png, info, file.get(), image);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw Error(path.string() + ": " + png_message);
  file.commit();
}

Image read_png(const std::filesystem::path& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw Error(path.string() + ": cannot open (" + std::generic_category().message(errno) + ")");
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, f.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw Error(path.string() + ": not a PNG file");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_fail, png_warn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw Error(path.string() + ": out of memory");
  }
  Image image;
  png_uint_32 w = 0, h = 0;
  bool ok = png_read_header(png, info, f.get(), &w, &h);
  if (ok && (w == 0 || h == 0 || w > 32768 || h > 32768)) {
    std::snprintf(png_message, sizeof png_message, "unsupported size %ux%u", unsigned(w), unsigned(h));
    ok = false;
  }
  if (ok) {
    image.width = int(w);
    image.height = int(h);
    image.rgba.resize(std::size_t(w) * h * 4);
    std::vector<png_bytep> rows(h);
    for (png_uint_32 y = 0; y < h; ++y) rows[y] = &image.rgba[std::size_t(y) * w * 4];
    ok = png_read_rows(png, rows.data());
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw Error(path.string() + ": " + png_message);
  return image;
}

}  // namespace qv::gl
