// quatviz_bake_font OUT [FONT]: rasterises the labels' glyph atlas (FONT, else the renderer's
// default font) and writes it to OUT for the builds that have no FreeType (the web build).

#include <cstdio>
#include <exception>
#include <filesystem>

#include "font.hpp"
#include "quatviz/gl/renderer.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: quatviz_bake_font OUT [FONT.ttf]\n");
    return 2;
  }
  try {
    const qv::gl::FontAtlas atlas(argc == 3 ? std::filesystem::path(argv[2]) : qv::gl::default_font_path());
    atlas.save(argv[1]);
    std::printf("%s: %dx%d atlas\n", argv[1], atlas.width(), atlas.height());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quatviz_bake_font: %s\n", e.what());
    return 1;
  }
  return 0;
}
