#pragma once
// A glyph atlas rasterised once from a TrueType font with FreeType: ASCII, Latin-1, Greek and
// the mathematical symbols the notes' labels use, at one pixel size, mipmapped for smaller text.

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace qv::gl {

struct Glyph {
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // atlas texture coordinates
  float left = 0, top = 0;               // bitmap offset from the pen, pixels at kFontPixels
  float width = 0, height = 0;           // bitmap size, pixels at kFontPixels
  float advance = 0;
  bool combining = false;  // drawn over the previous glyph, no advance
};

class FontAtlas {
 public:
  static constexpr int kFontPixels = 48;
  // Rasterises a TrueType font with FreeType, or reads an atlas that save() wrote (a file that
  // starts with kBakedMagic); builds without FreeType (the web build) read baked atlases only.
  explicit FontAtlas(const std::filesystem::path& font);
  // Writes the atlas (metrics, glyphs and pixels) for the builds that have no FreeType.
  void save(const std::filesystem::path& path) const;
  static constexpr char kBakedMagic[9] = "QVATLAS1";
  const Glyph& glyph(char32_t c) const noexcept;
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  const std::vector<std::uint8_t>& pixels() const noexcept { return pixels_; }
  float ascender() const noexcept { return ascender_; }

 private:
  bool read_baked(const std::filesystem::path& path);
  void set_missing();
  std::unordered_map<char32_t, Glyph> glyphs_;
  Glyph missing_;
  int width_ = 0, height_ = 0;
  float ascender_ = 0;
  std::vector<std::uint8_t> pixels_;
};

// Decodes UTF-8, replacing malformed bytes with U+FFFD.
std::u32string decode_utf8(std::string_view text);

}  // namespace qv::gl
