// The OpenGL 3.3 core renderer: programs, buffers and the draw calls of every drawable kind.

#include "quatviz/gl/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "quatviz/core/error.hpp"
#include "quatviz/scene/shapes.hpp"
#include "renderer_impl.hpp"
#include "shaders.hpp"

namespace qv::gl {

namespace {

void attribute(GLuint index, int count, int stride_floats, int offset_floats) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, count, GL_FLOAT, GL_FALSE, GLsizei(stride_floats * sizeof(float)),
                        reinterpret_cast<const void*>(std::uintptr_t(offset_floats) * sizeof(float)));
}

}  // namespace

std::filesystem::path default_font_path() {
  if (const char* env = std::getenv("QUATVIZ_FONT"); env && *env) return env;
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf",
                        "/usr/share/fonts/dejavu/DejaVuSans.ttf"})
    if (std::filesystem::exists(p)) return p;
  return {};
}

GLsizei Renderer::Impl::load_mesh(const MeshItem& item) {
  const Mesh& m = item.mesh;
  if (m.triangles.empty()) return 0;
  std::vector<float> v;
  v.reserve(m.positions.size() * 10);
  const bool colored = m.colors.size() == m.positions.size();
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const auto& p = m.positions[i];
    const auto& n = m.normals.size() == m.positions.size() ? m.normals[i] : Vec3<float>{{0, 0, 1}};
    const Rgba c = colored ? m.colors[i] : item.color;
    v.insert(v.end(), {p[0], p[1], p[2], n[0], n[1], n[2], c[0], c[1], c[2], c[3]});
  }
  glUseProgram(mesh_program.id);
  set_camera_uniforms(mesh_program.id);
  glUniform1f(glGetUniformLocation(mesh_program.id, "u_opacity"), item.opacity);
  glUniform1i(glGetUniformLocation(mesh_program.id, "u_lit"), item.lit ? 1 : 0);
  glUniform1i(glGetUniformLocation(mesh_program.id, "u_orthographic"), orthographic ? 1 : 0);
  static_assert(sizeof(m.triangles[0]) == 3 * sizeof(GLuint));
  mesh_stream.fill(v, {3, 3, 4},
                   std::span<const GLuint>(reinterpret_cast<const GLuint*>(m.triangles.data()), m.triangles.size() * 3));
  return GLsizei(m.triangles.size() * 3);
}

void Renderer::Impl::draw_spheres(std::span<const Vec3<float>> centers, std::span<const float> radii,
                                  std::span<const Rgba> colors, bool back) {
  if (centers.empty()) return;
  std::vector<float> inst;
  inst.reserve(centers.size() * 8);
  for (std::size_t i = 0; i < centers.size(); ++i) {
    const float r = radii.size() == 1 ? radii[0] : radii[i];
    const Rgba& c = colors.size() == 1 ? colors[0] : colors[i];
    inst.insert(inst.end(), {centers[i][0], centers[i][1], centers[i][2], r, c[0], c[1], c[2], c[3]});
  }
  glUseProgram(sphere_program.id);
  set_camera_uniforms(sphere_program.id);
  glUniform1i(glGetUniformLocation(sphere_program.id, "u_orthographic"), orthographic ? 1 : 0);
  glUniform1i(glGetUniformLocation(sphere_program.id, "u_back"), back ? 1 : 0);
  glUniform1f(glGetUniformLocation(sphere_program.id, "u_pixel_world"), 2.0f / (projection(1, 1) * panel_height));
  glBindVertexArray(sphere_vao);
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(inst.size() * sizeof(float)), inst.data(), GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, shaders::kSphereCorners, GLsizei(centers.size()));
}

void Renderer::Impl::draw_lines(std::span<const Polyline> lines, float depth_bias) {
  const Mat4f clip = projection * view;
  const float hx = panel_width / 2, hy = panel_height / 2;
  std::vector<float> v;
  std::vector<GLuint> idx;
  for (const Polyline& l : lines) {
    const std::size_t n = l.points.size();
    if (n < 2) continue;
    std::vector<Vec4<float>> c(n);
    std::vector<float> arc(n, 0.0f);
    for (std::size_t i = 0; i < n; ++i) {
      c[i] = clip.transform(l.points[i]);
      if (i > 0) arc[i] = arc[i - 1] + norm(l.points[i] - l.points[i - 1]);
    }
    // Drop the points that lie within a quarter pixel of the chord of their neighbours (and
    // keep every change of colour or width): dense curves cost triangles, not looks.
    std::vector<std::size_t> kept{0};
    auto screen = [&](std::size_t i) {
      return Vec2<float>{{c[i][0] / std::max(c[i][3], 1e-5f) * hx, c[i][1] / std::max(c[i][3], 1e-5f) * hy}};
    };
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const bool same_look = (l.colors.size() == 1 || l.colors[i] == l.colors[kept.back()]) &&
                             (l.widths.size() == 1 || l.widths[i] == l.widths[kept.back()]);
      bool keep = !same_look || l.dashed || c[i][3] <= 1e-5f || c[i + 1][3] <= 1e-5f;
      if (!keep) {
        // Every point the chord from the last kept point to i + 1 would replace must lie
        // within a quarter pixel of it (runs are capped, so the test stays linear).
        const std::size_t from = kept.back();
        keep = i - from > 64;
        const Vec2<float> a = screen(from), b = screen(i + 1);
        const Vec2<float> ab = b - a;
        const float len = norm(ab);
        for (std::size_t j = from + 1; j <= i && !keep; ++j) {
          const Vec2<float> p = screen(j);
          const float off = len > 1e-6f ? std::abs(ab[0] * (p[1] - a[1]) - ab[1] * (p[0] - a[0])) / len : norm(p - a);
          keep = off > 0.25f;
        }
      }
      if (keep) kept.push_back(i);
    }
    kept.push_back(n - 1);
    const float dash = l.dashed ? 0.06f : 0.0f;
    const std::size_t count = kept.size();
    const std::size_t segments = l.closed ? count : count - 1;
    for (std::size_t s = 0; s < segments; ++s) {
      const std::size_t ends[2] = {kept[s], kept[(s + 1) % count]};
      const Vec4<float>& p0 = c[ends[0]];
      const Vec4<float>& p1 = c[ends[1]];
      if (p0[3] <= 1e-5f || p1[3] <= 1e-5f) continue;  // behind the eye
      float dx = (p1[0] / p1[3] - p0[0] / p0[3]) * hx, dy = (p1[1] / p1[3] - p0[1] / p0[3]) * hy;
      const float len = std::hypot(dx, dy);
      if (len > 1e-6f) {
        dx /= len;
        dy /= len;
      } else {
        dx = 1;
        dy = 0;
      }
      const auto base = GLuint(v.size() / 12);
      for (int e = 0; e < 2; ++e) {
        const std::size_t i = ends[e];
        const Vec4<float>& p = c[i];
        const Rgba& color = l.colors.size() == 1 ? l.colors[0] : l.colors[i];
        const float half = 0.5f * line_scale * (l.widths.size() == 1 ? l.widths[0] : l.widths[i]), w = half + 1.0f;
        const float ex = dx * w * (e == 0 ? -1.0f : 1.0f), ey = dy * w * (e == 0 ? -1.0f : 1.0f);
        const float segment_arc =
            l.closed && e == 1 && ends[1] == 0 ? arc[n - 1] + norm(l.points[0] - l.points[n - 1]) : arc[i];
        for (int side = -1; side <= 1; side += 2) {
          const float ox = (-dy * float(side) * w + ex) / hx, oy = (dx * float(side) * w + ey) / hy;
          v.insert(v.end(), {p[0] + ox * p[3], p[1] + oy * p[3], p[2] - depth_bias * p[3], p[3], color[0], color[1],
                             color[2], color[3], segment_arc, dash, float(side) * w, half});
        }
      }
      idx.insert(idx.end(), {base, base + 1, base + 2, base + 2, base + 1, base + 3});
    }
  }
  if (idx.empty()) return;
  glUseProgram(line_program.id);
  line_stream.fill(v, {4, 4, 2, 2}, idx);
  // Two passes: the lines' full pixels with depth, then their faded edges without it, so the
  // edges blend without keeping translucent things behind them from drawing.
  const bool depth_writes = depth_mask;
  const GLint part = glGetUniformLocation(line_program.id, "u_part");
  glUniform1i(part, 1);
  glDrawElements(GL_TRIANGLES, GLsizei(idx.size()), GL_UNSIGNED_INT, nullptr);
  glUniform1i(part, 2);
  set_depth_mask(false);
  glDrawElements(GL_TRIANGLES, GLsizei(idx.size()), GL_UNSIGNED_INT, nullptr);
  set_depth_mask(depth_writes);
}

void Renderer::Impl::draw_scene_panel(const Panel& panel, float label_top) {
  view = panel.camera.view_matrix();
  projection = panel.camera.projection_matrix(panel_width / panel_height);
  orthographic = panel.camera.lens == Lens::kOrthographic;
  glEnable(GL_DEPTH_TEST);
  set_depth_mask(true);
  glDisable(GL_CULL_FACE);

  // Opaque: meshes, spheres, then lines (slightly toward the eye, so lines on surfaces show).
  for (const MeshItem& m : panel.meshes)
    if (m.opacity >= 1.0f) draw_mesh(m);
  for (const Spheres& s : panel.spheres) draw_spheres(s.centers, s.radii, s.colors);
  draw_lines(panel.lines, 2e-4f);
  // The reference spheres' great circles, their colour a darker, more opaque shade of theirs.
  std::vector<Polyline> rings;
  for (const ReferenceSphere& r : panel.references) {
    if (!r.great_circles) continue;
    Rgba ring = r.color;
    ring[0] *= 0.7f;
    ring[1] *= 0.7f;
    ring[2] *= 0.8f;
    ring[3] = std::min(1.0f, r.color[3] * 2.5f + 0.2f);
    for (int k = 0; k < 3; ++k) {
      Vec3<float> n{};
      n[k] = 1;
      rings.push_back(circle_line(r.center, n, r.radius, ring, 1.2f));
    }
  }
  draw_lines(rings, 2e-4f);

  // Translucent: back to front by the depth of each item's centre, back faces first.
  struct Item {
    float depth;
    const MeshItem* mesh;
    const ReferenceSphere* sphere;
  };
  std::vector<Item> items;
  auto eye_depth = [&](const Vec3<float>& p) { return view.transform(p)[2]; };
  for (const MeshItem& m : panel.meshes) {
    if (m.opacity >= 1.0f || m.mesh.positions.empty()) continue;
    Vec3<float> lo = m.mesh.positions[0], hi = lo;
    for (const auto& p : m.mesh.positions)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    items.push_back({eye_depth((lo + hi) * 0.5f), &m, nullptr});
  }
  for (const ReferenceSphere& r : panel.references) items.push_back({eye_depth(r.center), nullptr, &r});
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth < b.depth; });
  set_depth_mask(false);
  for (const Item& it : items) {
    if (it.mesh) {
      // Uploaded once, drawn for both passes.
      const GLsizei count = load_mesh(*it.mesh);
      if (count == 0) continue;
      glEnable(GL_CULL_FACE);
      for (GLenum cull : {GL_FRONT, GL_BACK}) {
        glCullFace(cull);
        glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
      }
      glDisable(GL_CULL_FACE);
      continue;
    }
    const float r = it.sphere->radius;
    const Rgba c = it.sphere->color;
    for (const bool back : {true, false})
      draw_spheres(std::span<const Vec3<float>>(&it.sphere->center, 1), std::span<const float>(&r, 1),
                   std::span<const Rgba>(&c, 1), back);
  }
  set_depth_mask(true);

  for (const Label& l : panel.labels) {
    if (l.screen_space) {
      add_text(l.text, l.position[0] * ui, l.position[1] * ui + label_top, l.size, l.anchor, l.color);
      continue;
    }
    const ScreenPoint s = project_to_screen(panel.camera, l.position, panel_width, panel_height);
    if (s.visible) add_text(l.text, s.pixel[0], s.pixel[1], l.size, l.anchor, l.color);
  }
}

void Renderer::Impl::ensure_target(int w, int h, int samples) {
  if (w == target_width && h == target_height && samples == target_samples && msaa_fbo) return;
  release_target();
  glGenFramebuffers(1, &msaa_fbo);
  glGenRenderbuffers(1, &msaa_color);
  glGenRenderbuffers(1, &msaa_depth);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("renderer: cannot make a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer with " +
                std::to_string(samples) + " samples");
  glGenFramebuffers(1, &resolve_fbo);
  glGenRenderbuffers(1, &resolve_color);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, resolve_color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("renderer: cannot make the resolve framebuffer");
  target_width = w;
  target_height = h;
  target_samples = samples;
}

void Renderer::Impl::release_target() {
  if (!msaa_fbo) return;
  glDeleteFramebuffers(1, &msaa_fbo);
  glDeleteFramebuffers(1, &resolve_fbo);
  glDeleteRenderbuffers(1, &msaa_color);
  glDeleteRenderbuffers(1, &msaa_depth);
  glDeleteRenderbuffers(1, &resolve_color);
  msaa_fbo = resolve_fbo = msaa_color = msaa_depth = resolve_color = 0;
}

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>()) {
  const GLubyte* version = glGetString(GL_VERSION);
  if (!version) throw Error("renderer: no current OpenGL context");
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
#ifdef QUATVIZ_GLES
  constexpr int kNeeded = 30;
#else
  constexpr int kNeeded = 33;
#endif
  if (major * 10 + minor < kNeeded)
    throw Error(std::string("renderer: needs OpenGL 3.3 core, the context is ") +
                reinterpret_cast<const char*>(version));
  Impl& r = *impl_;
  glGetIntegerv(GL_MAX_SAMPLES, &r.max_samples);
  r.max_samples = std::max(1, r.max_samples);
  r.font = std::make_unique<FontAtlas>(options.font.empty() ? default_font_path() : options.font);
  const std::string prelude = std::string("#version 330 core\n") + shaders::kShading;
  r.mesh_program = Program::start("mesh", shaders::kMeshVertex, (prelude + shaders::kMeshFragmentMain).c_str());
  r.line_program = Program::start("line", shaders::kLineVertex, shaders::kLineFragment);
  r.text_program = Program::start("text", shaders::kTextVertex, shaders::kTextFragment);
  r.sphere_program = Program::start("sphere", shaders::kSphereVertex, (prelude + shaders::kSphereFragmentMain).c_str());
  r.mesh_stream.create();
  r.line_stream.create();
  r.text_stream.create();

  // The impostor polygon every sphere is drawn as (a strip zigzagging across the regular
  // 16-gon circumscribing the unit circle), and its per-sphere attributes.
  std::array<float, 2 * shaders::kSphereCorners> corners{};
  {
    constexpr int n = shaders::kSphereCorners;
    const double outer = 1.0 / std::cos(std::numbers::pi / n);
    for (int k = 0; k < n; ++k) {
      // 0, 1, n-1, 2, n-2, ...: each new corner makes a triangle with the two before it.
      const int corner = k == 0 ? 0 : (k % 2 == 1 ? (k + 1) / 2 : n - k / 2);
      const double a = 2 * std::numbers::pi * corner / n;
      corners[2 * k] = float(outer * std::cos(a));
      corners[2 * k + 1] = float(outer * std::sin(a));
    }
  }
  glGenVertexArrays(1, &r.sphere_vao);
  glGenBuffers(1, &r.corner_vbo);
  glGenBuffers(1, &r.instance_vbo);
  glBindVertexArray(r.sphere_vao);
  glBindBuffer(GL_ARRAY_BUFFER, r.corner_vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners.data(), GL_STATIC_DRAW);
  attribute(0, 2, 2, 0);
  glBindBuffer(GL_ARRAY_BUFFER, r.instance_vbo);
  attribute(3, 4, 8, 0);
  attribute(4, 4, 8, 4);
  glVertexAttribDivisor(3, 1);
  glVertexAttribDivisor(4, 1);
  glBindVertexArray(0);

  glGenTextures(1, &r.atlas_texture);
  glBindTexture(GL_TEXTURE_2D, r.atlas_texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, r.font->width(), r.font->height(), 0, GL_RED, GL_UNSIGNED_BYTE,
               r.font->pixels().data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  if (!options.defer_shader_checks) r.check_programs();
}

Renderer::~Renderer() {
  Impl& r = *impl_;
  r.release_target();
  glDeleteTextures(1, &r.atlas_texture);
  glDeleteBuffers(1, &r.instance_vbo);
  glDeleteBuffers(1, &r.corner_vbo);
  glDeleteVertexArrays(1, &r.sphere_vao);
  r.text_stream.destroy();
  r.line_stream.destroy();
  r.mesh_stream.destroy();
  for (Program* p : r.programs()) {
    glDeleteProgram(p->id);
    p->release_shaders();
  }
}

std::vector<TextBox> Renderer::text_boxes(const Figure& figure, int width, int height) {
  validate(figure);
  Impl& r = *impl_;
  r.ui = layout_scale(width, height);
  std::vector<TextBox> boxes;
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const Panel& panel = figure.panels[i];
    const float x = std::round(panel.viewport.x * float(width)), top = std::round(panel.viewport.y * float(height));
    const float w = std::max(1.0f, std::round((panel.viewport.x + panel.viewport.width) * float(width)) - x);
    const float h = std::max(1.0f, std::round((panel.viewport.y + panel.viewport.height) * float(height)) - top);
    auto add = [&](const std::string& text, float px, float py, float size, Anchor anchor, bool title) {
      const Impl::TextPlace t = r.place_text(decode_utf8(text), px, py, size, anchor);
      boxes.push_back({i,
                       text,
                       x + t.pen,
                       top + t.baseline - 0.76f * t.size,
                       x + t.pen + t.width,
                       top + t.baseline + 0.24f * t.size,
                       {x, top, x + w, top + h},
                       title});
    };
    if (!panel.title.empty()) add(panel.title, w / 2, 10 * r.ui, 20, Anchor::kBelow, true);
    if (panel.chart) continue;
    const float label_top = panel.title.empty() ? 0.0f : kTitleBand * r.ui;
    for (const Label& l : panel.labels) {
      if (l.screen_space) {
        add(l.text, l.position[0] * r.ui, l.position[1] * r.ui + label_top, l.size, l.anchor, false);
        continue;
      }
      const ScreenPoint s = project_to_screen(panel.camera, l.position, w, h);
      if (s.visible) add(l.text, s.pixel[0], s.pixel[1], l.size, l.anchor, false);
    }
  }
  return boxes;
}

float layout_scale(int width, int height) noexcept {
  return std::max(kMinLayoutScale, std::min(float(width) / 1280.0f, float(height) / 960.0f));
}

void Renderer::draw(const Figure& figure, int width, int height) {
  validate(figure);
  Impl& r = *impl_;
  r.check_programs();
  r.ui = layout_scale(width, height);
  r.line_scale = std::max(1.0f, r.ui);
  glDisable(GL_SCISSOR_TEST);
  r.set_depth_mask(true);
  glViewport(0, 0, width, height);
  glClearColor(figure.background[0], figure.background[1], figure.background[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // One depth function for every draw: the lines' faded edges need GL_LEQUAL to land on their
  // own cores, and a software rasterizer (SwiftShader, llvmpipe) compiles a shader variant for
  // each depth state it meets, 20-60 ms each on a page's first frame.
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_SCISSOR_TEST);
  for (const Panel& panel : figure.panels) {
    const int x = int(std::lround(panel.viewport.x * float(width)));
    const int top = int(std::lround(panel.viewport.y * float(height)));
    const int w = std::max(1, int(std::lround((panel.viewport.x + panel.viewport.width) * float(width))) - x);
    const int h = std::max(1, int(std::lround((panel.viewport.y + panel.viewport.height) * float(height))) - top);
    const int y = height - top - h;
    glViewport(x, y, w, h);
    glScissor(x, y, w, h);
    r.scissor_box = {x, y, w, h};
    glClear(GL_DEPTH_BUFFER_BIT);
    r.panel_width = float(w);
    r.panel_height = float(h);
    if (panel.chart)
      r.draw_chart_panel(*panel.chart, !panel.title.empty());
    else
      r.draw_scene_panel(panel, panel.title.empty() ? 0.0f : kTitleBand * r.ui);
    if (!panel.title.empty()) r.add_text(panel.title, float(w) / 2, 10 * r.ui, 20, Anchor::kBelow, palette::kInk);
    r.flush_text();
  }
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
}

void Renderer::draw_resolved(const Figure& figure, int width, int height, int samples) {
  Impl& r = *impl_;
  r.ensure_target(width, height, samples);
  glBindFramebuffer(GL_FRAMEBUFFER, r.msaa_fbo);
  draw(figure, width, height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, r.msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r.resolve_fbo);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, r.resolve_fbo);
}

void Renderer::draw_multisampled(const Figure& figure, int width, int height, int samples, unsigned framebuffer) {
  Impl& r = *impl_;
  samples = std::clamp(samples, 1, r.max_samples);
  if (samples <= 1 || width < 1 || height < 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    draw(figure, width, height);
    return;
  }
  draw_resolved(figure, width, height, samples);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

Image Renderer::render(const Figure& figure, int width, int height, int samples) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw Error("render: size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1..16384");
  validate(figure);
  Impl& r = *impl_;
  draw_resolved(figure, width, height, std::clamp(samples, 1, r.max_samples));
  Image image = read_framebuffer(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw Error("render: OpenGL error 0x" + [&] {
      char b[16];
      std::snprintf(b, sizeof b, "%04x", e);
      return std::string(b);
    }());
  return image;
}

Image read_framebuffer(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(std::size_t(width) * std::size_t(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  // GL's rows run bottom to top: swap them in place.
  const std::size_t stride = std::size_t(width) * 4;
  for (int row = 0; row < height / 2; ++row)
    std::swap_ranges(image.rgba.begin() + std::ptrdiff_t(std::size_t(row) * stride),
                     image.rgba.begin() + std::ptrdiff_t(std::size_t(row + 1) * stride),
                     image.rgba.begin() + std::ptrdiff_t(std::size_t(height - 1 - row) * stride));
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

std::string Renderer::context_description() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", " + (version ? version : "?");
}

}  // namespace qv::gl
