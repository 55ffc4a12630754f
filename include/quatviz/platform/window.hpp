#pragma once
/// @file
/// A desktop window with an OpenGL 3.3 core context (GLFW), and Dear ImGui bound to it (its
/// GLFW and OpenGL 3 back ends, from Debian's libimgui-dev, are compiled into this target). The
/// viewer draws figures into the window with quatviz::gl and its widgets with ImGui.

#include <memory>
#include <string>

#include "quatviz/gl/image.hpp"

namespace qv::platform {

/// Whether a display is there to open windows on ($DISPLAY or $WAYLAND_DISPLAY is set and GLFW
/// can start), without opening one.
bool display_available();

/// How a window is made.
struct WindowOptions {
  std::string title = "QuatViz";
  int width = 1280, height = 800;  ///< the window's size in screen coordinates
  int samples = 4;                 ///< MSAA samples of the default framebuffer (0: none)
  bool visible = true;
  bool vsync = true;  ///< false: swap as fast as it renders (benchmarks)
};

/// The mouse and keyboard as the viewer reads them each frame.
struct InputState {
  double cursor_x = 0, cursor_y = 0;  ///< pixels from the window's top-left
  bool left = false, right = false, middle = false;
  double scroll = 0;  ///< wheel steps since the last frame
  bool shift = false, control = false;
};

/// A window with a current OpenGL 3.3 core context and an ImGui context.
class Window {
 public:
  /// Opens the window and makes its context current. Errors (qv::Error): no display ("no display
  /// to open a window on"), GLFW failing to start or to make a 3.3 core context (with its message).
  explicit Window(const WindowOptions& options = {});
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// Processes events; false once the user has asked to close the window.
  bool poll();
  /// Starts an ImGui frame (call after poll, before any ImGui widget).
  void begin_gui_frame();
  /// Draws the ImGui frame into the bound framebuffer.
  void render_gui();
  /// Shows the frame.
  void swap();

  /// The framebuffer's size in pixels (may differ from the window size on high-DPI screens).
  int framebuffer_width() const;
  int framebuffer_height() const;
  /// The mouse and keys now; scroll is what accumulated since the previous call.
  InputState input();
  /// Whether ImGui wants the mouse (it is over a widget), so the scene should not take it.
  bool gui_wants_mouse() const;
  /// Whether a key (GLFW key code) went down since the previous call.
  bool key_pressed(int glfw_key);

  /// The default framebuffer's back buffer as drawn so far (call before swap), RGBA8, top row first.
  gl::Image read_back_buffer() const;

  /// Whether the context renders in software (Mesa's llvmpipe or softpipe), where MSAA in the
  /// window costs about half the frame rate.
  bool software_renderer() const;

  /// Asks the window to close (poll then returns false).
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace qv::platform
