// The renderer's text: glyph quads from the baked atlas, placed by their anchors and drawn once
// a panel.

#include "renderer_impl.hpp"

namespace qv::gl {

float Renderer::Impl::text_width(const std::u32string& text, float size) const {
  const float scale = size / float(FontAtlas::kFontPixels);
  float w = 0;
  for (char32_t c : text) {
    const Glyph& g = font->glyph(c);
    if (!g.combining) w += g.advance * scale;
  }
  return w;
}

Renderer::Impl::TextPlace Renderer::Impl::place_text(const std::u32string& text, float x, float y, float unscaled_size,
                                                     Anchor anchor) const {
  const float size = unscaled_size * ui;
  const float w = text_width(text, size), cap = size * 0.72f, gap = size * 0.35f;
  float pen = x - w / 2, baseline = y + cap / 2;
  switch (anchor) {
    case Anchor::kCenter:
      break;
    case Anchor::kAbove:
      baseline = y - gap;
      break;
    case Anchor::kBelow:
      baseline = y + gap + cap;
      break;
    case Anchor::kLeft:
      pen = x - gap - w;
      break;
    case Anchor::kRight:
      pen = x + gap;
      break;
  }
  return {pen, baseline, w, size};
}

void Renderer::Impl::add_text(const std::string& utf8, float x, float y, float unscaled_size, Anchor anchor,
                              const Rgba& color) {
  const std::u32string text = decode_utf8(utf8);
  const TextPlace place = place_text(text, x, y, unscaled_size, anchor);
  float pen = place.pen;
  const float baseline = place.baseline, size = place.size;
  const float scale = size / float(FontAtlas::kFontPixels);
  float previous_pen = pen, previous_advance = 0;
  for (char32_t c : text) {
    const Glyph& g = font->glyph(c);
    float gx = pen + g.left * scale;
    if (g.combining && g.advance > 0) gx = previous_pen + (previous_advance - g.width * scale) / 2;
    const float gy = baseline - g.top * scale, gw = g.width * scale, gh = g.height * scale;
    if (gw > 0 && gh > 0) {
      const auto base = GLuint(text_vertices.size() / 8);
      for (int k = 0; k < 4; ++k) {
        const bool right = k == 1 || k == 2, bottom = k >= 2;
        text_vertices.insert(text_vertices.end(), {gx + (right ? gw : 0), gy + (bottom ? gh : 0), right ? g.u1 : g.u0,
                                                   bottom ? g.v1 : g.v0, color[0], color[1], color[2], color[3]});
      }
      text_indices.insert(text_indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    if (!g.combining || g.advance <= 0) {
      previous_pen = pen;
      previous_advance = g.advance * scale;
      pen += g.advance * scale;
    }
  }
}

void Renderer::Impl::flush_text() {
  if (text_indices.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glUseProgram(text_program.id);
  glUniform2f(glGetUniformLocation(text_program.id, "u_viewport"), panel_width, panel_height);
  glUniform1i(glGetUniformLocation(text_program.id, "u_atlas"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, atlas_texture);
  text_stream.fill(text_vertices, {2, 2, 4}, text_indices);
  glDrawElements(GL_TRIANGLES, GLsizei(text_indices.size()), GL_UNSIGNED_INT, nullptr);
  text_vertices.clear();
  text_indices.clear();
  glEnable(GL_DEPTH_TEST);
}
}  // namespace qv::gl
