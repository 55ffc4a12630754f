// The viewer in a real window (CI runs these under Xvfb): every demo opens and screenshots, the
// window's picture matches the headless render of the same demo and parameters, a scripted
// session that edits a key and moves the timeline turns the object as the parameters say, and
// without a display the viewer says so and exits with status 2.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_program.hpp"
#include "quatviz/demos/demo.hpp"
#include "quatviz/gl/image.hpp"

namespace qv {
namespace {

namespace fs = std::filesystem;
using test::scratch;

using test::quatviz;

void expect_alike(const fs::path& a, const fs::path& b, const std::string& what) {
  const gl::ImageDifference d = gl::compare_images(gl::read_png(a), gl::read_png(b), 0.25);
  EXPECT_LT(d.mean_abs, 0.02) << what;
  EXPECT_LT(d.fraction_over, 0.02) << what;
}

TEST(View, WithoutADisplayItSaysSoAndPointsToRender) {
  const auto r = test::run_program("/usr/bin/env", {"-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", QUATVIZ_EXE, "view"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("quatviz render"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(View, EveryDemoOpensAndMatchesTheHeadlessRender) {
  for (const demos::Demo& d : demos::all_demos()) {
    const fs::path window = scratch() / (d.name + "-window.png"), headless = scratch() / (d.name + "-headless.png");
    const auto v = quatviz({"view", d.name, "--size", "400x300", "--screenshot", window.string(), "--frames", "3"});
    ASSERT_EQ(v.status, 0) << d.name << ": " << v.err;
    const gl::Image im = gl::read_png(window);
    EXPECT_EQ(im.width, 400);
    EXPECT_EQ(im.height, 300);
    EXPECT_GT(gl::non_background_fraction(im, palette::kBackground), 0.03) << d.name;
    ASSERT_EQ(quatviz({"render", d.name, "--size", "400x300", "--out", headless.string()}).status, 0);
    expect_alike(window, headless, d.name);
  }
}

TEST(View, AScriptedSessionTurnsTheObjectAsItsParametersSay) {
  const fs::path script = scratch() / "edit.txt", before = scratch() / "before.png", after = scratch() / "after.png";
  std::ofstream(script) << "# a scripted session\n"
                           "set scheme slerp\n"
                           "set start 0.5\n"
                           "frames 2\n"
                           "screenshot "
                        << before.string()
                        << "\n"
                           "key axis-angle 3 0 0 1 3.0\n"
                           "key axis-angle 4 1 0 0 2.0\n"
                           "frames 2\n"
                           "screenshot "
                        << after.string() << "\n";
  const auto r =
      quatviz({"view", "keyframe-animation", "--size", "480x360", "--script", script.string(), "--print-params"});
  ASSERT_EQ(r.status, 0) << r.err;
  // The edit changed the picture: the object turned, its curve moved.
  EXPECT_GT(gl::compare_images(gl::read_png(before), gl::read_png(after), 0.25).fraction_over, 0.005);
  // And it is the picture of the parameters the session ended with.
  std::vector<std::string> args{"render", "keyframe-animation", "--size", "480x360"};
  std::istringstream flags(r.out);
  for (std::string line; std::getline(flags, line);) args.push_back(line);
  const fs::path headless = scratch() / "after-headless.png";
  args.insert(args.end(), {"--out", headless.string()});
  ASSERT_EQ(quatviz(args).status, 0);
  expect_alike(after, headless, "scripted keyframe edit");
}

TEST(View, ScriptErrorsNameTheFileAndLine) {
  const fs::path script = scratch() / "bad.txt";
  std::ofstream(script) << "set theta 1\nspin around\n";
  const auto r = quatviz({"view", "growing-quaternion", "--size", "200x150", "--script", script.string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.txt:2: unknown command 'spin'"), std::string::npos) << r.err;
}

// The camera follows the script, and the session printed by --print-params (parameters, time
// and the changed cameras) renders headless to the same picture: an orbited, zoomed view of an
// animated demo part-way through its loop.
TEST(View, TheCameraFollowsTheScript) {
  const fs::path script = scratch() / "orbit.txt", still = scratch() / "still.png", turned = scratch() / "turned.png";
  std::ofstream(script) << "screenshot " << still.string() << "\norbit 1 150 40\nzoom 1 2\ntime 2.5\nframes 2\nscreenshot "
                        << turned.string() << "\n";
  const auto r = quatviz({"view", "keyframe-animation", "--size", "400x300", "--script", script.string(), "--print-params"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(gl::compare_images(gl::read_png(still), gl::read_png(turned), 0.25).fraction_over, 0.01);
  EXPECT_NE(r.out.find("--time\n2.5\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--camera\n1="), std::string::npos) << r.out;
  std::vector<std::string> args{"render", "keyframe-animation", "--size", "400x300"};
  std::istringstream flags(r.out);
  for (std::string line; std::getline(flags, line);) args.push_back(line);
  const fs::path headless = scratch() / "turned-headless.png";
  args.insert(args.end(), {"--out", headless.string()});
  const auto rendered = quatviz(args);
  ASSERT_EQ(rendered.status, 0) << rendered.err;
  expect_alike(turned, headless, "orbited camera at t = 2.5");
  // Without the camera the headless picture differs: the camera is what made them alike.
  const fs::path plain = scratch() / "plain-headless.png";
  ASSERT_EQ(quatviz({"render", "keyframe-animation", "--size", "400x300", "--time", "2.5", "--out", plain.string()}).status, 0);
  EXPECT_GT(gl::compare_images(gl::read_png(turned), gl::read_png(plain), 0.25).fraction_over, 0.01);
  const auto bad = quatviz({"render", "keyframe-animation", "--camera", "9=0,-4,0,0,0,0,0,0,1,perspective,0.6,1.3", "--out",
                            (scratch() / "never.png").string()});
  EXPECT_NE(bad.err.find("--camera: panel 9 does not exist"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace qv
