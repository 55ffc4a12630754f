#include "quatviz/platform/window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "../gl/gl_api.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/gl/renderer.hpp"

namespace qv::platform {

namespace {

std::string last_glfw_error() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR) return "no error reported";
  return description ? description : "GLFW error " + std::to_string(code);
}

bool display_variable_set() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

}  // namespace

// GLFW starts once a process and stops at exit: starting and stopping it around each window
// reconnects to the X server each time, and Xvfb was seen refusing such a quick reconnection.
static bool start_glfw() {
  static const bool started = [] {
    if (!glfwInit()) return false;
    std::atexit(glfwTerminate);
    return true;
  }();
  return started;
}

bool display_available() { return display_variable_set() && start_glfw(); }

struct Window::Impl {
  GLFWwindow* window = nullptr;
  double scroll = 0;
  std::set<int> pressed;
};

Window::Window(const WindowOptions& options) : impl_(std::make_unique<Impl>()) {
  if (!display_variable_set()) throw Error("no display to open a window on (DISPLAY and WAYLAND_DISPLAY are not set)");
  if (!start_glfw()) throw Error("no display to open a window on (GLFW cannot start: " + last_glfw_error() + ")");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, options.samples);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  impl_->window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (!impl_->window) {
    throw Error("cannot open an OpenGL 3.3 core window: " + last_glfw_error());
  }
  glfwMakeContextCurrent(impl_->window);
  glfwSwapInterval(options.vsync ? 1 : 0);
  glfwSetWindowUserPointer(impl_->window, impl_.get());
  // Installed before ImGui's back end, which chains to them.
  glfwSetScrollCallback(impl_->window, [](GLFWwindow* w, double, double dy) {
    static_cast<Impl*>(glfwGetWindowUserPointer(w))->scroll += dy;
  });
  glfwSetKeyCallback(impl_->window, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_PRESS) static_cast<Impl*>(glfwGetWindowUserPointer(w))->pressed.insert(key);
  });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini files left in the user's folder
  // The labels' font (DejaVu Sans) for the widgets too, with the notes' characters: Greek, the
  // combining arrow of q⃗ and the hat of n̂, sub- and superscripts, arrows and operators.
  // ImGui's own font is ASCII only; it stays where no font file is found.
  static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0300, 0x036F, 0x0370, 0x03FF, 0x1D00, 0x1DBF, 0x2000, 0x209F,
                                    0x20D0, 0x20FF, 0x2190, 0x21FF, 0x2200, 0x22FF, 0x27E8, 0x27E9, 0};
  if (const std::filesystem::path font = gl::default_font_path(); !font.empty())
    ImGui::GetIO().Fonts->AddFontFromFileTTF(font.c_str(), 15.0f, nullptr, kRanges);
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(impl_->window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

Window::~Window() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(impl_->window);
}

bool Window::poll() {
  glfwPollEvents();
  return !glfwWindowShouldClose(impl_->window);
}

void Window::begin_gui_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Window::render_gui() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void Window::swap() { glfwSwapBuffers(impl_->window); }

int Window::framebuffer_width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return w;
}

int Window::framebuffer_height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return h;
}

InputState Window::input() {
  InputState s;
  glfwGetCursorPos(impl_->window, &s.cursor_x, &s.cursor_y);
  // Cursor positions are in screen coordinates; scale them to framebuffer pixels.
  int ww = 1, wh = 1;
  glfwGetWindowSize(impl_->window, &ww, &wh);
  s.cursor_x *= double(framebuffer_width()) / double(ww > 0 ? ww : 1);
  s.cursor_y *= double(framebuffer_height()) / double(wh > 0 ? wh : 1);
  s.left = glfwGetMouseButton(impl_->window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  s.right = glfwGetMouseButton(impl_->window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  s.middle = glfwGetMouseButton(impl_->window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  s.shift = glfwGetKey(impl_->window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
            glfwGetKey(impl_->window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  s.control = glfwGetKey(impl_->window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
              glfwGetKey(impl_->window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
  s.scroll = impl_->scroll;
  impl_->scroll = 0;
  return s;
}

bool Window::gui_wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }

bool Window::key_pressed(int glfw_key) { return impl_->pressed.erase(glfw_key) > 0; }

gl::Image Window::read_back_buffer() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  return gl::read_framebuffer(framebuffer_width(), framebuffer_height());
}

bool Window::software_renderer() const {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string r = name ? name : "";
  return r.find("llvmpipe") != std::string::npos || r.find("softpipe") != std::string::npos;
}

void Window::close() { glfwSetWindowShouldClose(impl_->window, GLFW_TRUE); }

}  // namespace qv::platform
