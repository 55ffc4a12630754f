#pragma once
/// @file
/// The OpenGL 3.3 core renderer of quatviz::scene figures. It draws into whatever context is
/// current when it is made and used (quatviz::platform makes headless EGL contexts and GLFW
/// windows; any other 3.3 core context works): lit, shaded meshes and instanced spheres, wide
/// polylines expanded to screen-space quads on the CPU, translucent reference spheres sorted
/// back to front with their back halves first, text from a TrueType font, and 2D charts. Offscreen renders
/// use a multisampled framebuffer (MSAA) resolved before readback.

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "quatviz/gl/image.hpp"
#include "quatviz/scene/scene.hpp"

namespace qv::gl {

/// How a renderer is set up.
struct RendererOptions {
  /// The TrueType font for labels; empty: $QUATVIZ_FONT, else DejaVu Sans (Debian's
  /// fonts-dejavu-core) where it is installed.
  std::filesystem::path font;
  /// Whether the shaders' compile and link results are asked for at the first draw rather than
  /// in the constructor. In WebGL each such question waits for the GPU process; deferred, the
  /// page goes on while they compile. Errors then come from that first draw.
  bool defer_shader_checks = false;
};

/// Draws figures with the current OpenGL context.
/// A title or label as drawn: its panel, text, box and the panel's box (pixels, origin top-left).
struct TextBox {
  std::size_t panel = 0;
  std::string text;
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::array<float, 4> panel_box{};  ///< x0, y0, x1, y1
  bool title = false;
};

class Renderer {
 public:
  /// Compiles the shaders and loads the font. Preconditions: an OpenGL ≥ 3.3 core context is
  /// current on this thread and stays current while the renderer is used and destroyed.
  /// Errors (qv::Error): an older context, a shader that fails to compile or link (with its log;
  /// from the first draw instead with defer_shader_checks), a missing or unreadable font (naming
  /// the path and the package that provides it).
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws the figure into the bound draw framebuffer, of width × height pixels, clearing it.
  /// The figure is validated first (qv::validate), so a bad figure draws nothing and throws.
  void draw(const Figure& figure, int width, int height);

  /// Draws the figure into `framebuffer` (an OpenGL framebuffer object; 0, the default one, a
  /// window's or a web page's canvas) of width × height pixels with up to `samples` MSAA samples
  /// (clamped to what the context offers): drawn into the renderer's multisampled target,
  /// resolved, and copied there (two blits, so that framebuffer's format need not match). With
  /// samples ≤ 1 it draws straight there, as draw() does. For a context made without
  /// multisampling of its own (a web page chooses per device, with no second context to ask).
  void draw_multisampled(const Figure& figure, int width, int height, int samples, unsigned framebuffer = 0);
  /// Renders the figure offscreen at width × height with up to `samples` MSAA samples (clamped
  /// to what the context offers) and returns the picture. Errors: a size outside [1, 16384].
  Image render(const Figure& figure, int width, int height, int samples = 4);

  /// Where draw(figure, width, height) puts each panel title and each visible label: their boxes
  /// in the image's pixels (origin top-left; the font's ascent and descent), for layout checks.
  std::vector<TextBox> text_boxes(const Figure& figure, int width, int height);

  /// The GL_RENDERER and GL_VERSION strings of the context ("llvmpipe (LLVM 15.0.6, 256 bits),
  /// 4.5 (Core Profile) Mesa 22.3.6").
  std::string context_description() const;

 private:
  // Draws into the multisampled target and resolves it; the resolved picture is left bound for
  // reading.
  void draw_resolved(const Figure& figure, int width, int height, int samples);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The bound read framebuffer's bottom-left width × height pixels as an opaque RGBA8 image, top
/// row first. Precondition: a current context whose read framebuffer is at least that large.
Image read_framebuffer(int width, int height);

/// The smallest layout_scale: text at a small image stays legible (labels of 18 px at 1280×960
/// are 10.8 px at 640×480 and below, titles 12 px).
inline constexpr float kMinLayoutScale = 0.6f;

/// The factor every size the renderer lays out in pixels takes for an image of width × height
/// (text, labels placed in pixels, the title band, chart margins; line widths where it is above
/// 1): 1 at the
/// gallery's 1280×960, in proportion to the image's smaller side relative to it (2.25 at
/// 3840×2160), at least kMinLayoutScale. So a figure keeps its proportions at every size.
float layout_scale(int width, int height) noexcept;

/// The default font file: $QUATVIZ_FONT if set, else the first DejaVu Sans found in Debian's
/// font folders; empty if none.
std::filesystem::path default_font_path();

}  // namespace qv::gl
