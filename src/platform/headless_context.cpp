#include "quatviz/platform/headless_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>
#include <vector>

#include "quatviz/core/error.hpp"

namespace qv::platform {

namespace {

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default:
      return "EGL error " + std::to_string(e);
  }
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

}  // namespace

struct HeadlessContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;

  // Initializes `d` and makes a 3.3 core context on it (with a 1×1 pbuffer if `pbuffer`).
  bool try_display(EGLDisplay d, bool pbuffer, std::string& why) {
    if (d == EGL_NO_DISPLAY) {
      why = "no display";
      return false;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) {
      why = "eglInitialize: " + egl_error_name(eglGetError());
      return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      why = "no desktop OpenGL API: " + egl_error_name(eglGetError());
      eglTerminate(d);
      return false;
    }
    EGLConfig config = nullptr;
    EGLint count = 0;
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE,
                                        pbuffer ? EGL_PBUFFER_BIT : 0,
                                        EGL_RENDERABLE_TYPE,
                                        EGL_OPENGL_BIT,
                                        EGL_RED_SIZE,
                                        8,
                                        EGL_GREEN_SIZE,
                                        8,
                                        EGL_BLUE_SIZE,
                                        8,
                                        EGL_DEPTH_SIZE,
                                        24,
                                        EGL_NONE};
    const bool configless = !pbuffer && has_extension(eglQueryString(d, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
    if (!configless && (!eglChooseConfig(d, config_attributes, &config, 1, &count) || count < 1)) {
      why = "no OpenGL config: " + egl_error_name(eglGetError());
      eglTerminate(d);
      return false;
    }
    const EGLint context_attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext c = eglCreateContext(d, configless ? EGL_NO_CONFIG_KHR : config, EGL_NO_CONTEXT, context_attributes);
    if (c == EGL_NO_CONTEXT) {
      why = "no OpenGL 3.3 core context: " + egl_error_name(eglGetError());
      eglTerminate(d);
      return false;
    }
    EGLSurface s = EGL_NO_SURFACE;
    if (pbuffer) {
      const EGLint surface_attributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
      s = eglCreatePbufferSurface(d, config, surface_attributes);
    }
    if (!eglMakeCurrent(d, s, s, c)) {
      why = "eglMakeCurrent: " + egl_error_name(eglGetError());
      if (s != EGL_NO_SURFACE) eglDestroySurface(d, s);
      eglDestroyContext(d, c);
      eglTerminate(d);
      return false;
    }
    display = d;
    context = c;
    surface = s;
    return true;
  }
};

HeadlessContext::HeadlessContext() : impl_(std::make_unique<Impl>()) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  std::string report;
  std::string why;

  if (get_platform_display && has_extension(client, "EGL_MESA_platform_surfaceless")) {
    if (impl_->try_display(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), false,
                           why)) {
      platform_ = "surfaceless";
      return;
    }
    report += "surfaceless: " + why + "; ";
  } else {
    report += "surfaceless: not offered; ";
  }

  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (get_platform_display && query_devices && has_extension(client, "EGL_EXT_platform_device")) {
    EGLint n = 0;
    std::vector<EGLDeviceEXT> devices(16);
    if (query_devices(EGLint(devices.size()), devices.data(), &n))
      for (EGLint i = 0; i < n; ++i)
        if (impl_->try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[std::size_t(i)], nullptr), true,
                               why)) {
          platform_ = "device";
          return;
        }
    report += "device: " + (n == 0 ? std::string("no devices") : why) + "; ";
  } else {
    report += "device: not offered; ";
  }

  if (impl_->try_display(eglGetDisplay(EGL_DEFAULT_DISPLAY), true, why)) {
    platform_ = "default";
    return;
  }
  report += "default display: " + why;
  throw Error("no headless OpenGL 3.3 context (" + report +
              "). Install Mesa's EGL and software renderer: Debian's libegl1, libegl-mesa0 and libgl1-mesa-dri");
}

HeadlessContext::~HeadlessContext() {
  if (impl_->display == EGL_NO_DISPLAY) return;
  eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (impl_->surface != EGL_NO_SURFACE) eglDestroySurface(impl_->display, impl_->surface);
  eglDestroyContext(impl_->display, impl_->context);
  eglTerminate(impl_->display);
}

void HeadlessContext::make_current() {
  if (!eglMakeCurrent(impl_->display, impl_->surface, impl_->surface, impl_->context))
    throw Error("headless context: eglMakeCurrent: " + egl_error_name(eglGetError()));
}

}  // namespace qv::platform
