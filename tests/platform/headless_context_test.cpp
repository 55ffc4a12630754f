// headless_context.hpp: an OpenGL 3.3 core context with no display (Mesa's llvmpipe in CI):
// created, current, reporting the EGL platform it came from, and current again on request.

#include "quatviz/platform/headless_context.hpp"

#include <gtest/gtest.h>

#include <string>

namespace qv::platform {
namespace {

TEST(HeadlessContext, GivesACurrentContextWithoutADisplay) {
  HeadlessContext context;
  const std::string& p = context.platform();
  EXPECT_TRUE(p == "surfaceless" || p == "device" || p == "default") << p;
  EXPECT_NO_THROW(context.make_current());
  // A second one on the same thread works too (each render test makes its own).
  HeadlessContext another;
  EXPECT_FALSE(another.platform().empty());
  EXPECT_NO_THROW(context.make_current());
}

}  // namespace
}  // namespace qv::platform
