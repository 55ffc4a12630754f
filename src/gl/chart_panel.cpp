// The renderer's 2D charts: axes with nice ticks, series and markers in the panel's pixels.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "renderer_impl.hpp"

namespace qv::gl {

namespace {

// Nice tick values covering [lo, hi]: steps of 1, 2 or 5 times a power of ten.
std::vector<float> nice_ticks(float lo, float hi, int target = 5) {
  std::vector<float> ticks;
  const float span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return {lo};
  const float raw = span / float(target);
  const float mag = std::pow(10.0f, std::floor(std::log10(raw)));
  const float norm_step = raw / mag;
  const float step = (norm_step < 1.5f ? 1.0f : norm_step < 3.5f ? 2.0f : norm_step < 7.5f ? 5.0f : 10.0f) * mag;
  for (float t = std::ceil(lo / step - 1e-4f) * step; t <= hi + step * 1e-4f; t += step)
    ticks.push_back(std::abs(t) < step * 1e-6f ? 0.0f : t);
  return ticks;
}

std::string tick_text(float v, float step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : std::min(6, int(std::ceil(-std::log10(step) - 1e-4)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, double(v));
  std::string s = buf;
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "\u2212");
  return s;
}

}  // namespace

void Renderer::Impl::draw_chart_panel(const Chart& chart, bool has_title) {
  // Pixel space: the line shader with an orthographic map of the panel's pixels (y down).
  view = Mat4f::identity();
  projection = Mat4f::identity();
  projection(0, 0) = 2 / panel_width;
  projection(0, 3) = -1;
  projection(1, 1) = -2 / panel_height;
  projection(1, 3) = 1;
  // The depth test stays on: everything here lies at depth 0.5, which GL_LEQUAL always passes
  // in a panel whose depth was cleared, and one depth state fewer is one shader variant fewer
  // for a software rasterizer to compile.

  float x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool any = false;
  for (const auto& s : chart.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!any) {
        x0 = x1 = s.x[i];
        y0 = y1 = s.y[i];
        any = true;
      }
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  if (chart.x_range) std::tie(x0, x1) = std::pair((*chart.x_range)[0], (*chart.x_range)[1]);
  if (chart.y_range) {
    std::tie(y0, y1) = std::pair((*chart.y_range)[0], (*chart.y_range)[1]);
  } else {
    const float pad = std::max(0.06f * (y1 - y0), 1e-3f * std::max(1.0f, std::abs(y1)));
    y0 -= pad;
    y1 += pad;
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;

  const float left = 70 * ui, right = panel_width - 18 * ui,
              top = ((has_title ? 44.0f : 16.0f) + (chart.y_label.empty() ? 0.0f : 22.0f)) * ui,
              bottom = panel_height - 52 * ui;
  auto px = [&](float x) { return left + (x - x0) / (x1 - x0) * (right - left); };
  auto py = [&](float y) { return bottom - (y - y0) / (y1 - y0) * (bottom - top); };
  auto segment = [](float ax, float ay, float bx, float by, Rgba c, float w) {
    Polyline l;
    l.points = {{{ax, ay, 0}}, {{bx, by, 0}}};
    l.colors = {c};
    l.widths = {w};
    return l;
  };

  std::vector<Polyline> frame;
  const Rgba grid{{0.88f, 0.88f, 0.90f, 1.0f}};
  const std::vector<float> xt = nice_ticks(x0, x1), yt = nice_ticks(y0, y1);
  const float xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (float t : xt) {
    frame.push_back(segment(px(t), top, px(t), bottom, grid, 1));
    add_text(tick_text(t, xstep), px(t), bottom, 14, Anchor::kBelow, palette::kInk);
  }
  for (float t : yt) {
    frame.push_back(segment(left, py(t), right, py(t), grid, 1));
    add_text(tick_text(t, ystep), left, py(t), 14, Anchor::kLeft, palette::kInk);
  }
  frame.push_back(segment(left, bottom, right, bottom, palette::kInk, 1.5f));
  frame.push_back(segment(left, top, left, bottom, palette::kInk, 1.5f));
  draw_lines(frame, 0);

  // Series and markers, clipped to the plot rectangle.
  const std::array<GLint, 4> saved = scissor_box;
  // A panel too small for its margins gets an empty plot area, not a negative one.
  glScissor(saved[0] + GLint(left), saved[1] + GLint(std::max(0.0f, panel_height - bottom)),
            GLsizei(std::max(0.0f, right - left)), GLsizei(std::max(0.0f, bottom - top)));
  std::vector<Polyline> data;
  // Markers as pixel-space dashes (5 px on, 5 off).
  for (float m : chart.x_markers)
    for (float y = top; y < bottom; y += 10 * ui)
      data.push_back(segment(px(m), y, px(m), std::min(bottom, y + 5 * ui), palette::kHighlight, 1.5f));
  for (const auto& s : chart.series) {
    Polyline l;
    for (std::size_t i = 0; i < s.x.size(); ++i) l.points.push_back({{px(s.x[i]), py(s.y[i]), 0}});
    l.colors = {s.color};
    l.widths = {s.width};
    data.push_back(std::move(l));
  }
  draw_lines(data, 0);
  glScissor(saved[0], saved[1], saved[2], saved[3]);

  // Legend, top right, and axis labels.
  float ly = top + 14 * ui;
  std::vector<Polyline> swatches;
  for (const auto& s : chart.series) {
    if (s.name.empty()) continue;
    const float w = text_width(decode_utf8(s.name), 15 * ui);
    swatches.push_back(segment(right - w - 40 * ui, ly, right - w - 16 * ui, ly, s.color, std::max(1.5f, s.width)));
    add_text(s.name, right - w - 12 * ui, ly, 15, Anchor::kRight, palette::kInk);
    ly += 20 * ui;
  }
  draw_lines(swatches, 0);
  if (!chart.x_label.empty())
    add_text(chart.x_label, (left + right) / 2, panel_height - 10 * ui, 16, Anchor::kAbove, palette::kInk);
  if (!chart.y_label.empty()) add_text(chart.y_label, left - 40 * ui, top - 14 * ui, 16, Anchor::kRight, palette::kInk);
}
}  // namespace qv::gl
