// End-to-end tests of quatviz demos, render and gallery: the real binary, headless.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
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

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(DemosCommand, ListsEveryDemoAndOnesParameters) {
  const auto r = quatviz({"demos"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const demos::Demo& d : demos::all_demos()) EXPECT_NE(r.out.find(d.name), std::string::npos) << d.name;
  const auto one = quatviz({"demos", "keyframe-animation"});
  ASSERT_EQ(one.status, 0) << one.err;
  for (const char* s : {"scheme", "squad", "min-accel", "space", "expmap", "projection", "parallel | polar"})
    EXPECT_NE(one.out.find(s), std::string::npos) << s;
  const auto bad = quatviz({"demos", "nope"});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("unknown demo 'nope'"), std::string::npos) << bad.err;
}

TEST(RenderCommand, WritesThePictureAtTheSizeAsked) {
  const fs::path out = scratch() / "growing.png";
  const auto r = quatviz({"render", "growing-quaternion", "--set", "theta=pi/2", "--set", "trail=off", "--size",
                          "200x150", "--out", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const gl::Image im = gl::read_png(out);
  EXPECT_EQ(im.width, 200);
  EXPECT_EQ(im.height, 150);
  EXPECT_GT(gl::non_background_fraction(im, palette::kBackground), 0.03);
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

TEST(RenderCommand, ParameterChangesChangeThePicture) {
  const fs::path a = scratch() / "a.png", b = scratch() / "b.png";
  ASSERT_EQ(quatviz({"render", "gimbal-lock", "--size", "240x180", "--out", a.string()}).status, 0);
  ASSERT_EQ(quatviz({"render", "gimbal-lock", "--set", "pitch=0.2", "--size", "240x180", "--out", b.string()}).status,
            0);
  EXPECT_GT(gl::compare_images(gl::read_png(a), gl::read_png(b)).fraction_over, 0.01);
}

TEST(RenderCommand, BadArgumentsAreNamedAndWriteNothing) {
  const fs::path out = scratch() / "never.png";
  struct Case {
    std::vector<std::string> args;
    const char* message;
    int status = 1;
  };
  const std::vector<Case> cases{
      {{"render", "growing-quaternion", "--set", "theta=20", "--out", out.string()},
       "'theta': 20 is outside [0, 12.566"},
      {{"render", "growing-quaternion", "--set", "colour=red", "--out", out.string()}, "unknown parameter 'colour'"},
      {{"render", "growing-quaternion", "--set", "theta", "--out", out.string()}, "is not NAME=VALUE"},
      {{"render", "s5-projection", "--out", out.string()}, "unknown demo 's5-projection'"},
      {{"render", "s1-projection", "--size", "big", "--out", out.string()}, "--size: 'big' is not WxH"},
      {{"render", "s1-projection", "--out", (scratch() / "no" / "x.png").string()}, "does not exist"},
      {{"render", "s1-projection", "--out", (scratch() / "x.jpg").string()}, "a still is written as .png"},
      {{"render", "s1-projection", "--out", out.string(), "--fps", "0", "--frames", "2"}, "--fps: 0 is outside (0, 240]"},
      {{"render", "s1-projection", "--out", out.string(), "--fps", "300", "--frames", "2"}, "--fps: 300 is outside (0, 240]"},
      // Command lines the parser refuses exit with status 2.
      {{"render", "s1-projection"}, "--out is required", 2},
      {{"render", "s1-projection", "--out", out.string(), "--out", out.string()}, "--out", 2},
      {{"render", "s1-projection", "--sise", "10x10", "--out", out.string()}, "unknown argument '--sise'", 2},
  };
  for (const Case& c : cases) {
    const auto r = quatviz(c.args);
    EXPECT_EQ(r.status, c.status) << c.message << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCommand, FramesToPngWriteANumberedSequence) {
  const fs::path out = scratch() / "seq.png";
  const auto r = quatviz({"render", "s1-projection", "--frames", "3", "--size", "120x90", "--out", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* n : {"seq-0001.png", "seq-0002.png", "seq-0003.png"}) EXPECT_TRUE(fs::exists(scratch() / n)) << n;
  EXPECT_FALSE(fs::exists(scratch() / "seq-0004.png"));
  // The point moves: the frames differ.
  EXPECT_GT(
      gl::compare_images(gl::read_png(scratch() / "seq-0001.png"), gl::read_png(scratch() / "seq-0003.png")).max_abs,
      0.2);
  EXPECT_EQ(r.err.find("does not move with time"), std::string::npos) << r.err;
  // A demo with nothing animated says its frames are one picture.
  for (const demos::Demo& d : demos::all_demos()) {
    if (d.duration > 0) continue;
    const auto still = quatviz({"render", d.name, "--frames", "2", "--size", "64x48", "--out", (scratch() / "still.png").string()});
    ASSERT_EQ(still.status, 0) << still.err;
    EXPECT_NE(still.err.find(d.name + " does not move with time"), std::string::npos) << still.err;
  }
}

TEST(RenderCommand, FramesToMp4GoThroughFfmpegWhenItIsInstalled) {
  if (::access("/usr/bin/ffmpeg", X_OK) != 0) GTEST_SKIP() << "ffmpeg is not installed (Debian: ffmpeg)";
  const fs::path out = scratch() / "it's a film.mp4";  // a quote and a space: no shell in between
  const auto r = quatviz({"render", "s1-projection", "--frames", "12", "--fps", "12", "--size", "161x121", "--out",
                          out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(out));
  EXPECT_GT(fs::file_size(out), 1000u);
  EXPECT_FALSE(fs::exists(out.string() + ".partial.mp4"));
}

TEST(GalleryCommand, RendersEveryDemoWithAnIndex) {
  const fs::path dir = scratch() / "gallery";
  const auto r = quatviz({"gallery", "--out", dir.string(), "--size", "240x180"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = slurp(dir / "index.html");
  for (const demos::Demo& d : demos::all_demos()) {
    EXPECT_TRUE(fs::exists(dir / (d.name + ".png"))) << d.name;
    EXPECT_NE(html.find("src=\"" + d.name + ".png\""), std::string::npos) << d.name;
    EXPECT_NE(html.find(d.section.substr(0, 20)), std::string::npos) << d.name;
  }
  EXPECT_NE(r.out.find("index.html"), std::string::npos);
  const auto only = quatviz(
      {"gallery", "--out", (scratch() / "two").string(), "--size", "160x120", "--only", "plane-splines,ambiguity"});
  ASSERT_EQ(only.status, 0) << only.err;
  EXPECT_TRUE(fs::exists(scratch() / "two" / "ambiguity.png"));
  EXPECT_FALSE(fs::exists(scratch() / "two" / "s1-projection.png"));
}

}  // namespace
}  // namespace qv
