#include "font.hpp"

#ifdef QUATVIZ_HAVE_FREETYPE
#include <ft2build.h>
#include FT_FREETYPE_H
#endif

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

#include "quatviz/core/error.hpp"

namespace qv::gl {

#ifdef QUATVIZ_HAVE_FREETYPE
namespace {

std::vector<char32_t> atlas_code_points() {
  std::vector<char32_t> cps;
  for (char32_t c = 0x20; c < 0x7f; ++c) cps.push_back(c);
  for (char32_t c = 0xa0; c <= 0xff; ++c) cps.push_back(c);
  for (char32_t c = 0x391; c <= 0x3c9; ++c) cps.push_back(c);
  for (char32_t c = 0x2070; c <= 0x2089; ++c) cps.push_back(c);  // super- and subscript digits
  for (char32_t c : {0x2032, 0x2016, 0x2192, 0x2190, 0x2194, 0x21A6, 0x2212, 0x221A, 0x221E, 0x2208, 0x2225, 0x22A5,
                     0x2248, 0x2260, 0x2264, 0x2265, 0x2207, 0x2202, 0x222B, 0x2211, 0x00D7, 0x22C5, 0x2026, 0x2013,
                     0x2014, 0x2022, 0x20D7, 0x0302, 0x0307, 0x1D57, 0x2218, 0x27E8, 0x27E9, 0x2016, 0xFFFD})
    cps.push_back(c);
  return cps;
}

bool is_combining(char32_t c) { return (c >= 0x300 && c <= 0x36f) || (c >= 0x20d0 && c <= 0x20ff); }

}  // namespace
#endif

std::u32string decode_utf8(std::string_view s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int len = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + std::size_t(len) > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t c = len == 1 ? b : len == 2 ? (b & 0x1f) : len == 3 ? (b & 0x0f) : (b & 0x07);
    bool ok = true;
    for (int k = 1; k < len; ++k) {
      const auto n = static_cast<unsigned char>(s[i + std::size_t(k)]);
      if ((n >> 6) != 2) ok = false;
      c = (c << 6) | (n & 0x3f);
    }
    out.push_back(ok ? c : char32_t(0xFFFD));
    i += ok ? std::size_t(len) : 1;
  }
  return out;
}

FontAtlas::FontAtlas(const std::filesystem::path& font) {
  if (font.empty())
    throw Error("no font for labels: install Debian's fonts-dejavu-core or set QUATVIZ_FONT to a .ttf file");
  if (read_baked(font)) return;
#ifndef QUATVIZ_HAVE_FREETYPE
  throw Error(font.string() + ": not a baked glyph atlas (this build has no FreeType; quatviz_bake_font makes one)");
#else
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib)) throw Error("FreeType failed to start");
  FT_Face face = nullptr;
  if (FT_New_Face(lib, font.c_str(), 0, &face)) {
    FT_Done_FreeType(lib);
    throw Error(font.string() +
                ": cannot load the font (missing or not a TrueType file; QUATVIZ_FONT chooses another)");
  }
  FT_Set_Pixel_Sizes(face, 0, kFontPixels);
  ascender_ = float(face->size->metrics.ascender) / 64.0f;

  struct Raster {
    char32_t c;
    Glyph g;
    int w, h;
    std::vector<std::uint8_t> bits;
  };
  std::vector<Raster> rasters;
  for (char32_t c : atlas_code_points()) {
    const FT_UInt index = FT_Get_Char_Index(face, FT_ULong(c));
    if (index == 0 && c != 0x20) continue;
    if (FT_Load_Glyph(face, index, FT_LOAD_RENDER)) continue;
    const FT_GlyphSlot slot = face->glyph;
    Raster r{c, {}, int(slot->bitmap.width), int(slot->bitmap.rows), {}};
    r.g.left = float(slot->bitmap_left);
    r.g.top = float(slot->bitmap_top);
    r.g.width = float(r.w);
    r.g.height = float(r.h);
    r.g.advance = float(slot->advance.x) / 64.0f;
    r.g.combining = is_combining(c);
    r.bits.resize(std::size_t(r.w) * std::size_t(r.h));
    for (int y = 0; y < r.h; ++y)
      std::copy_n(slot->bitmap.buffer + std::ptrdiff_t(y) * slot->bitmap.pitch, r.w,
                  r.bits.begin() + std::ptrdiff_t(y) * r.w);
    rasters.push_back(std::move(r));
  }
  FT_Done_Face(face);
  FT_Done_FreeType(lib);

  // Shelf packing into a 1024-wide atlas, 2-pixel gutters so mipmaps do not bleed.
  width_ = 1024;
  int x = 2, y = 2, shelf = 0;
  std::vector<std::pair<int, int>> at(rasters.size());
  for (std::size_t i = 0; i < rasters.size(); ++i) {
    if (x + rasters[i].w + 4 > width_) {
      x = 2;
      y += shelf + 4;
      shelf = 0;
    }
    at[i] = {x, y};
    x += rasters[i].w + 4;
    shelf = std::max(shelf, rasters[i].h);
  }
  height_ = 1;
  while (height_ < y + shelf + 4) height_ *= 2;
  pixels_.assign(std::size_t(width_) * std::size_t(height_), 0);
  for (std::size_t i = 0; i < rasters.size(); ++i) {
    Raster& r = rasters[i];
    for (int row = 0; row < r.h; ++row)
      std::copy_n(r.bits.begin() + std::ptrdiff_t(row) * r.w, r.w,
                  pixels_.begin() + std::ptrdiff_t(at[i].second + row) * width_ + at[i].first);
    r.g.u0 = float(at[i].first) / float(width_);
    r.g.v0 = float(at[i].second) / float(height_);
    r.g.u1 = float(at[i].first + r.w) / float(width_);
    r.g.v1 = float(at[i].second + r.h) / float(height_);
    glyphs_[r.c] = r.g;
  }
  set_missing();
#endif
}

void FontAtlas::set_missing() {
  auto it = glyphs_.find(0xFFFD);
  if (it == glyphs_.end()) it = glyphs_.find(U'?');
  if (it != glyphs_.end()) missing_ = it->second;
}

// The baked file: the magic, width, height, ascender, the glyph count, each glyph (code point,
// u0 v0 u1 v1 left top width height advance, combining), then width × height coverage bytes.
void FontAtlas::save(const std::filesystem::path& path) const {
  std::ofstream out(path, std::ios::binary);
  auto put = [&](const auto& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); };
  out.write(kBakedMagic, 8);
  put(std::int32_t(width_)), put(std::int32_t(height_)), put(ascender_), put(std::uint32_t(glyphs_.size()));
  for (const auto& [c, g] : glyphs_) {
    put(std::uint32_t(c));
    for (float f : {g.u0, g.v0, g.u1, g.v1, g.left, g.top, g.width, g.height, g.advance}) put(f);
    put(std::uint8_t(g.combining));
  }
  out.write(reinterpret_cast<const char*>(pixels_.data()), std::streamsize(pixels_.size()));
  if (!out) throw Error(path.string() + ": cannot write the glyph atlas");
}

bool FontAtlas::read_baked(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  if (!in.read(magic, 8) || std::string_view(magic, 8) != std::string_view(kBakedMagic, 8)) return false;
  auto get = [&](auto& v) { in.read(reinterpret_cast<char*>(&v), sizeof v); };
  std::int32_t w = 0, h = 0;
  std::uint32_t count = 0;
  get(w), get(h), get(ascender_), get(count);
  if (!in || w <= 0 || h <= 0 || w > 8192 || h > 8192 || count > 65536)
    throw Error(path.string() + ": a damaged glyph atlas (its header)");
  width_ = w, height_ = h;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t c = 0;
    Glyph g;
    std::uint8_t combining = 0;
    get(c), get(g.u0), get(g.v0), get(g.u1), get(g.v1), get(g.left), get(g.top), get(g.width), get(g.height), get(g.advance);
    get(combining);
    g.combining = combining != 0;
    glyphs_[char32_t(c)] = g;
  }
  pixels_.resize(std::size_t(w) * std::size_t(h));
  in.read(reinterpret_cast<char*>(pixels_.data()), std::streamsize(pixels_.size()));
  if (!in) throw Error(path.string() + ": a damaged glyph atlas (truncated)");
  set_missing();
  return true;
}

const Glyph& FontAtlas::glyph(char32_t c) const noexcept {
  const auto it = glyphs_.find(c);
  return it == glyphs_.end() ? missing_ : it->second;
}

}  // namespace qv::gl
