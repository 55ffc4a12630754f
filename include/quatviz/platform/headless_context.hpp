#pragma once
/// @file
/// A headless OpenGL 3.3 core context through EGL, for rendering with no display: Mesa's
/// surfaceless platform first (llvmpipe on a machine with no GPU and no X server), then EGL
/// devices (a GPU's EGL, e.g. NVIDIA's), then the default display with a pbuffer. The context
/// is current on the constructing thread until the object is destroyed; the renderer
/// (quatviz::gl) draws into framebuffers of its own.

#include <memory>
#include <string>

namespace qv::platform {

/// An OpenGL context with no window.
class HeadlessContext {
 public:
  /// Creates the context and makes it current. Errors (qv::Error) name each platform tried and
  /// why it failed, and the Debian packages that provide Mesa's EGL (libegl1, libegl-mesa0,
  /// libgl1-mesa-dri).
  HeadlessContext();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  /// Makes the context current on the calling thread again.
  void make_current();
  /// Which EGL platform gave the context: "surfaceless", "device" or "default".
  const std::string& platform() const noexcept { return platform_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string platform_;
};

}  // namespace qv::platform
