#pragma once
// The renderer's private parts: its programs, buffers and per-frame state (Renderer::Impl),
// shared by renderer.cpp (the frame, meshes, spheres, lines, scene panels), text_drawing.cpp and
// chart_panel.cpp.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "font.hpp"
#include "gl_api.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/gl/renderer.hpp"
#include "quatviz/scene/scene.hpp"

namespace qv::gl {

// OpenGL ES 3.0 (WebGL 2) takes the same shaders with GLSL ES 3.00's version line and default
// precisions in place of "#version 330 core".
#ifdef QUATVIZ_GLES
inline std::string shader_source(const char* source) {
  constexpr std::string_view kCore = "#version 330 core\n";
  std::string s = source;
  if (s.starts_with(kCore))
    s.replace(0, kCore.size(), "#version 300 es\nprecision highp float;\nprecision highp int;\n");
  return s;
}
#else
inline std::string shader_source(const char* source) { return source; }
#endif

inline GLuint start_shader(GLenum kind, const char* glsl) {
  const GLuint s = glCreateShader(kind);
  const std::string text = shader_source(glsl);
  const char* source = text.c_str();
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  return s;
}

// A program handed to the driver to compile and link. Whether that worked is asked only in
// check(): in WebGL each such question is a round trip that waits for the GPU process, so the
// renderer asks once, for every program, when it first needs them.
struct Program {
  const char* name = "";
  GLuint id = 0, vertex = 0, fragment = 0;

  static Program start(const char* name, const char* vertex, const char* fragment) {
    Program p{name, glCreateProgram(), start_shader(GL_VERTEX_SHADER, vertex),
              start_shader(GL_FRAGMENT_SHADER, fragment)};
    glAttachShader(p.id, p.vertex);
    glAttachShader(p.id, p.fragment);
    glLinkProgram(p.id);
    return p;
  }
  // Throws naming the shader that does not compile or the program that does not link, with the
  // driver's log; then the shaders are no longer needed.
  void check() {
    GLint ok = 0;
    glGetProgramiv(id, GL_LINK_STATUS, &ok);
    char log[2048] = {};
    if (!ok) {
      for (const GLuint shader : {vertex, fragment}) {
        GLint compiled = 0;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
        if (!compiled) {
          glGetShaderInfoLog(shader, sizeof log, nullptr, log);
          throw Error(std::string("renderer: the ") + name + (shader == vertex ? " vertex" : " fragment") +
                      " shader does not compile: " + log);
        }
      }
      glGetProgramInfoLog(id, sizeof log, nullptr, log);
      throw Error(std::string("renderer: the ") + name + " program does not link: " + log);
    }
    release_shaders();
  }
  void release_shaders() {
    if (vertex) glDeleteShader(vertex);
    if (fragment) glDeleteShader(fragment);
    vertex = fragment = 0;
  }
};

// A vertex array with one vertex buffer and one index buffer, refilled for each draw.
struct Stream {
  GLuint vao = 0, vbo = 0, ebo = 0;
  void create() {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ebo);
  }
  void destroy() {
    glDeleteBuffers(1, &ebo);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
  }
  // Binds the vertex array and refills it: interleaved float vertices whose attribute k (at
  // location k) has sizes[k] floats, and the triangles' indices.
  void fill(std::span<const float> vertices, std::initializer_list<int> sizes, std::span<const GLuint> indices) {
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size_bytes()), vertices.data(), GL_STREAM_DRAW);
    int stride = 0;
    for (int n : sizes) stride += n;
    GLuint location = 0;
    int offset = 0;
    for (int n : sizes) {
      glEnableVertexAttribArray(location);
      glVertexAttribPointer(location++, n, GL_FLOAT, GL_FALSE, GLsizei(stride * sizeof(float)),
                            reinterpret_cast<const void*>(std::uintptr_t(offset) * sizeof(float)));
      offset += n;
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size_bytes()), indices.data(), GL_STREAM_DRAW);
  }
};


// The band at a panel's top that its title takes; screen-space labels start below it.
constexpr float kTitleBand = 40.0f;

struct Renderer::Impl {
  Program mesh_program, line_program, text_program, sphere_program;
  bool programs_checked = false;
  std::array<Program*, 4> programs() { return {&mesh_program, &line_program, &text_program, &sphere_program}; }
  // Whether every program compiled and linked (asked once; RendererOptions::defer_shader_checks).
  void check_programs() {
    if (programs_checked) return;
    for (Program* p : programs()) p->check();
    programs_checked = true;
  }
  Stream mesh_stream, line_stream, text_stream;
  // Sphere impostors: the 16-gon's corners, and the per-sphere instance data.
  GLuint sphere_vao = 0, corner_vbo = 0, instance_vbo = 0;
  GLuint atlas_texture = 0;
  std::unique_ptr<FontAtlas> font;
  // The offscreen targets, kept between renders of one size.
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0, resolve_fbo = 0, resolve_color = 0;
  int target_width = 0, target_height = 0, target_samples = 0;
  int max_samples = 1;  // GL_MAX_SAMPLES, read once

  // Per-panel state.
  float panel_width = 1, panel_height = 1;
  // layout_scale of the image being drawn: every size in pixels below is multiplied by it, but
  // line widths only grow (a thinner line than asked would fade at small sizes).
  float ui = 1, line_scale = 1;
  Mat4f view, projection;
  bool orthographic = false;
  std::vector<float> text_vertices;
  std::vector<GLuint> text_indices;

  // The depth mask and the panel's scissor box as last set here: kept rather than read back,
  // since a glGet is a round trip that waits for the GPU in WebGL.
  bool depth_mask = true;
  std::array<GLint, 4> scissor_box{};
  void set_depth_mask(bool on) {
    glDepthMask(on ? GL_TRUE : GL_FALSE);
    depth_mask = on;
  }

  void set_camera_uniforms(GLuint program) {
    glUniformMatrix4fv(glGetUniformLocation(program, "u_view"), 1, GL_FALSE, view.m.data());
    glUniformMatrix4fv(glGetUniformLocation(program, "u_projection"), 1, GL_FALSE, projection.m.data());
  }

  // Binds the mesh program and stream, filled with the item's vertices and triangles, and sets
  // its uniforms; returns the number of indices to draw (0 for a mesh without triangles).
  GLsizei load_mesh(const MeshItem& item);
  void draw_mesh(const MeshItem& item) {
    if (const GLsizei count = load_mesh(item)) glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
  }

  // Spheres as impostors (shaders.hpp): centers, radii and colours (each one for all or one
  // per sphere); `back` draws their far surfaces.
  void draw_spheres(std::span<const Vec3<float>> centers, std::span<const float> radii, std::span<const Rgba> colors,
                    bool back = false);

  // Lines in the current camera (3D) or, with pixel_space, in the panel's pixels (y down).
  // Wide lines: each segment becomes a screen-space quad, built here on the CPU (llvmpipe runs
  // geometry shaders slowly), one pixel wider than the line so the fragment shader can fade its
  // edges, and extended by half its width at both ends so joints have no gaps.
  void draw_lines(std::span<const Polyline> lines, float depth_bias);

  float text_width(const std::u32string& text, float size) const;

  // Where text at a pixel of the panel goes, placed by the anchor: its pen start, baseline and
  // width at the scaled size.
  struct TextPlace {
    float pen, baseline, width, size;
  };
  TextPlace place_text(const std::u32string& text, float x, float y, float unscaled_size, Anchor anchor) const;

  // Queues text at a pixel of the panel, placed by the anchor.
  void add_text(const std::string& utf8, float x, float y, float unscaled_size, Anchor anchor, const Rgba& color);

  void flush_text();

  void draw_scene_panel(const Panel& panel, float label_top);

  void draw_chart_panel(const Chart& chart, bool has_title);

  void ensure_target(int w, int h, int samples);

  void release_target();
};

}  // namespace qv::gl
