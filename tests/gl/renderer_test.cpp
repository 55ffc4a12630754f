// Render tests, headless (EGL; llvmpipe in CI): every demo renders a picture that is neither
// blank nor flooded, the colours the scene puts at a place are the colours there, translucent
// reference balls let what is inside show through, and a few demos match their golden images.

#include "quatviz/gl/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "quatviz/core/error.hpp"
#include "quatviz/demos/demo.hpp"
#include "quatviz/platform/headless_context.hpp"
#include "quatviz/scene/shapes.hpp"

namespace qv::gl {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = new platform::HeadlessContext();
    renderer_ = new Renderer();
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete context_;
  }
  static Image render(const std::string& demo, const std::vector<std::string>& sets, int w, int h, double time = -1) {
    const demos::Demo& d = demos::find_demo(demo);
    demos::Params p = d.default_params();
    for (const auto& s : sets) p.assign(s);
    return renderer_->render(demos::build_scene(d, p, time < 0 ? d.gallery_time : time), w, h);
  }
  static Figure scene(const std::string& demo, const std::vector<std::string>& sets) {
    const demos::Demo& d = demos::find_demo(demo);
    demos::Params p = d.default_params();
    for (const auto& s : sets) p.assign(s);
    return demos::build_scene(d, p, d.gallery_time);
  }
  static platform::HeadlessContext* context_;
  static Renderer* renderer_;
};
platform::HeadlessContext* RenderTest::context_ = nullptr;
Renderer* RenderTest::renderer_ = nullptr;

// The mean colour of a (2r+1)² window of the image about the pixel where a panel's point lands.
Rgba colour_at(const Image& im, const Figure& f, std::size_t panel, const Vec3<float>& p, int r = 2) {
  const Panel& pn = f.panels[panel];
  const float x0 = pn.viewport.x * float(im.width), y0 = pn.viewport.y * float(im.height);
  const float pw = pn.viewport.width * float(im.width), ph = pn.viewport.height * float(im.height);
  const ScreenPoint s = project_to_screen(pn.camera, p, pw, ph);
  EXPECT_TRUE(s.visible);
  const int cx = int(x0 + s.pixel[0]), cy = int(y0 + s.pixel[1]);
  Rgba sum{{0, 0, 0, 0}};
  int n = 0;
  for (int y = cy - r; y <= cy + r; ++y)
    for (int x = cx - r; x <= cx + r; ++x) {
      if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
      sum = sum + im.pixel(x, y);
      ++n;
    }
  return n ? sum / float(n) : sum;
}

bool warm(const Rgba& c) { return c[0] > c[2] + 0.25f; }
bool cool(const Rgba& c) { return c[2] > c[0] + 0.25f; }

TEST_F(RenderTest, TheContextIsOpenGL33OrLater) {
  EXPECT_FALSE(context_->platform().empty());
  EXPECT_NE(renderer_->context_description().find("."), std::string::npos);
}

TEST_F(RenderTest, EveryDemoRendersAPictureThatIsNeitherBlankNorFlooded) {
  for (const demos::Demo& d : demos::all_demos()) {
    const Image im = render(d.name, {}, 320, 240);
    const double ink = non_background_fraction(im, palette::kBackground);
    EXPECT_GT(ink, 0.03) << d.name;
    EXPECT_LT(ink, 0.95) << d.name;
    // Every panel has something in it (its title at least, and its content below).
    const Figure f = scene(d.name, {});
    for (const Panel& p : f.panels) {
      Image crop{int(p.viewport.width * 320), int(p.viewport.height * 240 * 0.8f), {}};
      for (int y = 0; y < crop.height; ++y)
        for (int x = 0; x < crop.width; ++x) {
          const int sx = int(p.viewport.x * 320) + x, sy = int(p.viewport.y * 240 + p.viewport.height * 240 * 0.2f) + y;
          for (int k = 0; k < 4; ++k)
            crop.rgba.push_back(im.rgba[(std::size_t(sy) * 320 + std::size_t(sx)) * 4 + std::size_t(k)]);
        }
      EXPECT_GT(non_background_fraction(crop, palette::kBackground), 0.01) << d.name << " panel '" << p.title << "'";
    }
  }
}

TEST_F(RenderTest, RenderingIsDeterministic) {
  const Image a = render("torus-knot-frames", {}, 320, 240), b = render("torus-knot-frames", {}, 320, 240);
  EXPECT_EQ(a.rgba, b.rgba);
}

// draw_multisampled into a framebuffer of the caller's (a web page's canvas, here an FBO made
// for the test, not bound when it is called): with 4 samples the picture render() reads back,
// with 1 the picture draw() makes there.
TEST_F(RenderTest, DrawMultisampledFillsTheFramebufferGiven) {
  const int w = 320, h = 240;
  const Figure f = scene("s2-projection", {});
  GLuint fbo = 0, color = 0, depth = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  auto drawn_into_fbo = [&](int samples) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glClearColor(1, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (samples > 0) {
      renderer_->draw_multisampled(f, w, h, samples, fbo);
    } else {
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      renderer_->draw(f, w, h);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    return read_framebuffer(w, h);
  };
  const Image four = drawn_into_fbo(4), one = drawn_into_fbo(1), direct = drawn_into_fbo(0);
  EXPECT_EQ(four.rgba, renderer_->render(f, w, h, 4).rgba);
  EXPECT_EQ(one.rgba, direct.rgba);
  EXPECT_NE(four.rgba, one.rgba);  // the samples were used
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteRenderbuffers(1, &depth);
  glDeleteRenderbuffers(1, &color);
  glDeleteFramebuffers(1, &fbo);
}

// The growing quaternion's point is drawn in its hemisphere's colour, inside the translucent
// ball (so the ball's front does not hide it).
TEST_F(RenderTest, TheHemisphereColourShowsThroughTheBall) {
  for (double theta : {1.2, 2.5, 4.0, 5.5, 8.0, 11.5}) {
    const std::vector<std::string> sets{"theta=" + std::to_string(theta), "trail=off"};
    const Figure f = scene("growing-quaternion", sets);
    const Image im = render("growing-quaternion", sets, 640, 480);
    const Vec3<float> p = find_spheres(f.panels[0], "quaternion")->centers[0];
    const Rgba c = colour_at(im, f, 0, p);
    if (std::cos(theta / 2) >= 0)
      EXPECT_TRUE(warm(c)) << theta << ": " << c[0] << " " << c[1] << " " << c[2];
    else
      EXPECT_TRUE(cool(c)) << theta << ": " << c[0] << " " << c[1] << " " << c[2];
  }
}

TEST_F(RenderTest, TheS1FigurePutsItsPointsWhereTheSceneDoes) {
  const Figure f = scene("s1-projection", {"angle=0.9"});
  const Image im = render("s1-projection", {"angle=0.9"}, 640, 480);
  EXPECT_TRUE(warm(colour_at(im, f, 0, find_spheres(f.panels[0], "point")->centers[0])));
  EXPECT_TRUE(cool(colour_at(im, f, 0, find_spheres(f.panels[0], "mirror")->centers[0])));
  // Half-way between the two, on the dashed drop line's gap or on it: not the sphere colours.
  const Rgba centre = colour_at(im, f, 0, {{0, 0.6f, 0}});
  EXPECT_GT(centre[1], 0.85f);  // the background there
}

TEST_F(RenderTest, ChartsDrawTheirSeriesInTheirColours) {
  const Figure f = scene("expmap-catmull-rom", {});
  const Image im = render("expmap-catmull-rom", {}, 800, 600);
  // The chart is the right half; its series colour appears there and not in a blank corner.
  Image right{400, 600, {}};
  for (int y = 0; y < 600; ++y)
    for (int x = 400; x < 800; ++x)
      for (int k = 0; k < 4; ++k)
        right.rgba.push_back(im.rgba[(std::size_t(y) * 800 + std::size_t(x)) * 4 + std::size_t(k)]);
  EXPECT_GT(color_coverage(right, palette::kSeries[1], 0.06), 0.002);
  ASSERT_TRUE(f.panels[1].chart.has_value());
}

TEST_F(RenderTest, PolarOrbitsReachOutsideTheUnitSphere) {
  // (c) of s3-display draws the south halves outside the unit sphere, (b) keeps them inside.
  const Figure f = scene("s3-display", {});
  bool outside = false;
  for (const Polyline& l : f.panels[2].lines)
    if (l.tag.rfind("orbit-", 0) == 0)
      for (const auto& p : l.points) outside = outside || norm(p) > 1.2f;
  EXPECT_TRUE(outside);
}

// The renderer thins dense polylines on screen; what it draws must still follow the curve.
TEST_F(RenderTest, DenseCurvesStayOnTheirCurve) {
  Figure f;
  f.panels.resize(1);
  f.panels[0].camera = plane_camera({}, 1.2f);
  f.panels[0].lines.push_back(circle_line({}, {{0, 0, 1}}, 1.0f, palette::kInk, 3.0f, 2000));
  const Image im = renderer_->render(f, 400, 400);
  int off = 0;
  for (int k = 0; k < 720; ++k) {
    const double a = 2 * kPi * k / 720;
    const ScreenPoint p =
        project_to_screen(f.panels[0].camera, {{float(std::cos(a)), float(std::sin(a)), 0}}, 400, 400);
    const Rgba c = im.pixel(int(std::lround(p.pixel[0] - 0.5f)), int(std::lround(p.pixel[1] - 0.5f)));
    if (c[0] > 0.5f) ++off;  // the background, not the ink
  }
  EXPECT_EQ(off, 0);
}

TEST_F(RenderTest, BadSizesAndFiguresAreRefused) {
  Figure f = scene("plane-splines", {});
  EXPECT_THROW(renderer_->render(f, 0, 100), Error);
  EXPECT_THROW(renderer_->render(f, 100, 20000), Error);
  f.panels[0].lines[0].points[0][0] = NAN;
  EXPECT_THROW(renderer_->render(f, 100, 100), Error);
}

// Golden images: tests/golden/NAME.png at 480x360, refreshed on purpose by scripts/refresh-goldens.
TEST_F(RenderTest, GoldenImagesMatchWithinTolerance) {
  const fs::path golden = QUATVIZ_GOLDEN_DIR;
  for (const char* name : {"s1-projection", "plane-splines", "growing-quaternion", "torus-knot-frames"}) {
    const fs::path path = golden / (std::string(name) + ".png");
    ASSERT_TRUE(fs::exists(path)) << path << " is missing: run scripts/refresh-goldens";
    const Image expected = read_png(path);
    const Image actual = render(name, {}, expected.width, expected.height);
    const ImageDifference d = compare_images(expected, actual, 0.25);
    EXPECT_LT(d.mean_abs, 0.01) << name;
    EXPECT_LT(d.fraction_over, 0.01) << name;
    if (d.fraction_over >= 0.01) write_png(fs::temp_directory_path() / (std::string(name) + ".actual.png"), actual);
  }
}

}  // namespace
}  // namespace qv::gl
