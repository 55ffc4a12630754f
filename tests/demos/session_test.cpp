// The viewer's state without a window: the keyframe editor, the cameras, the timeline, scripts.

#include "quatviz/demos/session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/errors.hpp"
#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv::demos {
namespace {

using test::error_of;

TEST(DemoSession, TheKeyframeEditorAddsDeletesMovesAndSets) {
  DemoSession s(demos::find_demo("keyframe-animation"));
  ASSERT_TRUE(s.has_keys());
  const demos::KeyList before = s.keys();
  s.selected_key = 1;
  s.add_key();
  ASSERT_EQ(s.keys().size(), before.size() + 1);
  EXPECT_EQ(s.selected_key, 2u);
  // Half-way in time and on the shortest arc between its neighbours.
  EXPECT_DOUBLE_EQ(s.keys()[2].time, (before[1].time + before[2].time) / 2);
  EXPECT_NEAR(rotation_angle(before[1].q, s.keys()[2].q), rotation_angle(s.keys()[2].q, before[2].q), 1e-12);
  s.delete_key(2);
  EXPECT_EQ(s.keys(), before);
  s.move_key(0, 3);
  EXPECT_EQ(s.keys()[3].q, before[0].q);
  EXPECT_EQ(s.keys()[3].time, before[3].time);  // times stay in place
  const Quatd turn = from_axis_angle(Vec3<double>{{0, 0, 1}}, 1.0);
  s.set_key(4, turn);
  EXPECT_EQ(s.keys()[4].q, turn);
  // The parameter's rules hold in the editor: at least 4 keys, times increasing.
  while (s.keys().size() > 4) s.delete_key(0);
  EXPECT_NE(error_of([&] { s.delete_key(0); }).find("3 keys, but it takes [4, 64]"), std::string::npos);
  EXPECT_NE(error_of([&] { s.set_key_time(1, -100); }).find("does not follow"), std::string::npos);
}

TEST(DemoSession, DraggingAKeyTurnsItAboutTheViewAxes) {
  DemoSession s(demos::find_demo("keyframe-animation"));
  const Figure base = s.scene();
  const Quatd q0 = s.keys()[2].q;
  s.drag_key(base, 0, 2, 120, 0, 480);  // right: about the view's up direction
  const Quatd turn = s.keys()[2].q * conjugate(q0);
  const AxisAngle<double> aa = to_axis_angle(turn);
  EXPECT_NEAR(aa.angle, 120 * std::numbers::pi / 480, 1e-6);  // the view axes are floats
  const Camera& c = base.panels[0].camera;
  const Vec3<float> forward = normalized(c.target - c.eye), right = normalized(cross(forward, c.up));
  const Vec3<float> up = cross(right, forward);
  EXPECT_NEAR(std::abs(aa.axis[0] * up[0] + aa.axis[1] * up[1] + aa.axis[2] * up[2]), 1.0, 1e-5);
}

TEST(DemoSession, CamerasOrbitPanZoomAndLookAlongAxes) {
  DemoSession s(demos::find_demo("s3-projection"));
  const Figure base = s.scene();
  const Camera before = base.panels[0].camera;
  s.orbit(base, 0, 100, 0, 400);
  Camera after = s.figure().panels[0].camera;
  EXPECT_NEAR(norm(after.eye - after.target), norm(before.eye - before.target), 1e-4);  // same distance
  EXPECT_GT(norm(after.eye - before.eye), 0.1f);
  s.zoom(base, 0, 3);
  EXPECT_LT(norm(s.figure().panels[0].camera.eye - before.target), norm(before.eye - before.target));
  s.look_along(base, 0, 0, false);  // from +x
  after = s.figure().panels[0].camera;
  const Vec3<float> d = normalized(after.eye - after.target);
  EXPECT_NEAR(d[0], 1.0f, 1e-4);
  s.set_lens(base, 0, Lens::kOrthographic);
  EXPECT_EQ(s.figure().panels[0].camera.lens, Lens::kOrthographic);
  s.pan(base, 0, 50, 0, 400, 400);
  EXPECT_GT(norm(s.figure().panels[0].camera.target - before.target), 0.01f);
  s.reset_view(0);
  EXPECT_EQ(s.figure().panels[0].camera.eye, before.eye);
  // A plane figure pans and zooms but does not turn.
  DemoSession flat(demos::find_demo("s1-projection"));
  const Figure fb = flat.scene();
  flat.orbit(fb, 0, 100, 50, 400);
  EXPECT_EQ(flat.figure().panels[0].camera.eye, fb.panels[0].camera.eye);
}

// A moved camera written as camera_specs() and set on a fresh session (what the web page's URL
// does) gives the same camera: an orbited 3D panel to float rounding, a panned plane exactly;
// untouched panels write nothing.
TEST(DemoSession, CameraSpecsSetOnAnotherSessionGiveTheSameCameras) {
  for (const char* name : {"s3-projection", "s1-projection"}) {
    DemoSession s(demos::find_demo(name));
    EXPECT_TRUE(s.camera_specs().empty()) << name;
    const Figure base = s.scene();
    s.orbit(base, 0, 120, -40, 400);
    s.pan(base, 0, 30, 20, 400, 400);
    s.zoom(base, 0, 2);
    const std::vector<std::string> specs = s.camera_specs();
    ASSERT_EQ(specs.size(), 1u) << name;
    DemoSession fresh(demos::find_demo(name));
    const auto [panel, camera] = parse_camera_spec(specs[0]);
    EXPECT_EQ(panel, 0u);
    fresh.set_camera(fresh.scene(), panel, camera);
    const Camera want = s.figure().panels[0].camera, got = fresh.figure().panels[0].camera;
    EXPECT_LE(norm(got.eye - want.eye), 1e-4f * norm(want.eye - want.target)) << name;
    EXPECT_LE(norm(got.target - want.target), 1e-4f * norm(want.eye - want.target)) << name;
    EXPECT_NEAR(got.half_height, want.half_height, 1e-5f * want.half_height) << name;
    EXPECT_EQ(got.lens, want.lens) << name;
    EXPECT_EQ(fresh.camera_specs().size(), 1u) << name;
  }
}

TEST(DemoSession, TheTimelineLoopsOrStops) {
  DemoSession s(demos::find_demo("growing-quaternion"));
  const double d = s.demo().duration;
  s.playing = true;
  s.advance(d * 1.25);
  EXPECT_NEAR(s.time, d * 0.25, 1e-9);
  s.loop = false;
  s.advance(d);
  EXPECT_EQ(s.time, d);
  EXPECT_FALSE(s.playing);
  s.set_time(-3);
  EXPECT_EQ(s.time, 0);
}

TEST(DemoSession, ScriptsDriveEverythingAndNameTheirErrors) {
  DemoSession s(demos::find_demo("keyframe-animation"));
  EXPECT_EQ(s.run_script_line("set scheme squad  # a comment", "t:1").kind, ScriptAction::kNone);
  EXPECT_EQ(s.params().choice("scheme"), "squad");
  // The --set form is the same parser (Params::assign), with the same messages.
  s.run_script_line("set scheme=bspline", "t:1");
  EXPECT_EQ(s.params().choice("scheme"), "bspline");
  demos::Params by_flag = s.params();
  const std::string flag_error = error_of([&] { by_flag.assign("scheme=warp"); });
  EXPECT_NE(error_of([&] { s.run_script_line("set scheme=warp", "s.txt:2"); }).find(flag_error), std::string::npos)
      << flag_error;
  s.run_script_line("key axis-angle 2 0 0 1 1.5", "t:2");
  EXPECT_NEAR(rotation_angle(Quatd::identity(), s.keys()[1].q), 1.5, 1e-12);
  // An axis of any length but zero: 1e-200 (whose naive norm underflows) is still ẑ.
  s.run_script_line("key axis-angle 2 0 0 1e-200 1.5", "t:2");
  EXPECT_NEAR(s.keys()[1].q.z, std::sin(0.75), 1e-15);
  EXPECT_NE(error_of([&] { s.run_script_line("key axis-angle 2 0 -0 0 1.5", "t:2"); }).find("the axis is zero"),
            std::string::npos);
  s.run_script_line("key euler 3 ZYX 0.5 0 0", "t:3");
  EXPECT_NEAR(rotation_angle(Quatd::identity(), s.keys()[2].q), 0.5, 1e-12);
  s.run_script_line("time 3", "t:4");
  EXPECT_EQ(s.time, 3);
  s.run_script_line("orbit 2 40 10", "t:5");
  EXPECT_TRUE(s.views()[1].changed);
  const ScriptAction a = s.run_script_line("screenshot out.png", "t:6");
  EXPECT_EQ(a.kind, ScriptAction::kScreenshot);
  EXPECT_EQ(a.path, "out.png");
  EXPECT_EQ(s.run_script_line("frames 12", "t:7").frames, 12);
  EXPECT_NE(error_of([&] { s.run_script_line("fly away", "s.txt:8"); }).find("s.txt:8: unknown command 'fly'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { s.run_script_line("set scheme warp", "s.txt:9"); }).find("s.txt:9: parameter 'scheme'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { s.run_script_line("key delete 99", "s.txt:10"); }).find("key 99 does not exist"),
            std::string::npos);
  EXPECT_NE(error_of([&] { s.run_script_line("orbit 9 1 1", "s.txt:11"); }).find("panel 9 does not exist"),
            std::string::npos);
  s.run_script_line("demo s1-projection", "t:12");
  EXPECT_EQ(s.demo().name, "s1-projection");
  EXPECT_FALSE(s.has_keys());
}

TEST(DemoSession, TheSceneIsBuiltOnlyWhenSomethingChanges) {
  DemoSession s(demos::find_demo("torus-knot-frames"));
  const Figure* first = &s.scene();
  const auto first_tube = first->panels[0].meshes[0].mesh.positions[5];
  EXPECT_EQ(&s.scene(), first);
  s.params().set("p", 5L);
  const Figure& again = s.scene();
  EXPECT_NE(again.panels[0].meshes[0].mesh.positions[5], first_tube);
  EXPECT_TRUE(s.scene_error().empty());
  // Parameters the demo refuses (a (3, 3) torus knot is a link) keep the last picture and say why.
  s.params().set("p", 3L);
  EXPECT_EQ(s.scene().panels[0].meshes[0].mesh.positions[5], again.panels[0].meshes[0].mesh.positions[5]);
  EXPECT_NE(s.scene_error().find("common factor"), std::string::npos) << s.scene_error();
  // The shown figure carries the camera changes and the placement.
  s.orbit(s.scene(), 1, 30, 0, 400);
  const Figure& shown = s.shown(Rect{0.25f, 0, 0.75f, 1});
  EXPECT_NEAR(shown.panels[0].viewport.x, 0.25f + s.scene().panels[0].viewport.x * 0.75f, 1e-6);
  EXPECT_NE(shown.panels[1].camera.eye, s.scene().panels[1].camera.eye);
}

}  // namespace
}  // namespace qv::demos
