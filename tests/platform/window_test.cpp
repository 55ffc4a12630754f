// window.hpp: without a display a window is refused with that reason (CI has none; the viewer's
// window tests run under xvfb in tests/apps/view_test.cpp); with one it opens with a framebuffer.

#include "quatviz/platform/window.hpp"

#include <gtest/gtest.h>

#include <string>

#include "quatviz/core/error.hpp"

namespace qv::platform {
namespace {

TEST(Window, OpensOnADisplayOrSaysThereIsNone) {
  if (!display_available()) {
    try {
      Window w;
      ADD_FAILURE() << "a window opened with no display";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("no display"), std::string::npos) << e.what();
    }
    return;
  }
  WindowOptions o;
  o.width = 320;
  o.height = 240;
  Window w(o);
  EXPECT_GT(w.framebuffer_width(), 0);
  EXPECT_GT(w.framebuffer_height(), 0);
}

}  // namespace
}  // namespace qv::platform
