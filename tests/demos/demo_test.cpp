// Every demo builds a valid scene for every choice and at the ends of every range, and the
// geometry the notes describe is what the scenes hold.

#include "quatviz/demos/demo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quatviz/core/error.hpp"
#include "quatviz/core/space_curve.hpp"
#include "quatviz/scene/shapes.hpp"

namespace qv::demos {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Demos, TheNotesDemosAreAllThereInOrder) {
  const std::vector<std::string> expected{
      "s1-projection",      "s2-projection", "s3-projection",  "growing-quaternion", "ambiguity",
      "polar-projection",   "s3-display",    "simple-curves",  "torus-knot-frames",  "joint-surface",
      "de-casteljau",       "plane-splines", "sphere-splines", "quaternion-splines", "expmap-catmull-rom",
      "keyframe-animation", "gimbal-lock",   "rigid-motions",  "dual-quaternion-skinning"};
  std::vector<std::string> names;
  for (const Demo& d : all_demos()) names.push_back(d.name);
  EXPECT_EQ(names, expected);
  for (const Demo& d : all_demos()) {
    EXPECT_FALSE(d.title.empty()) << d.name;
    EXPECT_FALSE(d.caption.empty()) << d.name;
    EXPECT_FALSE(d.section.empty()) << d.name;
    for (const auto& s : d.params) EXPECT_FALSE(s.help.empty()) << d.name << " " << s.name;
  }
}

TEST(Demos, UnknownNamesAreListed) {
  try {
    find_demo("s4-projection");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s3-projection"), std::string::npos) << e.what();
  }
}

TEST(Demos, EveryDemoBuildsOverItsTimeline) {
  for (const Demo& d : all_demos()) {
    const Params p = d.default_params();
    for (double t : {0.0, d.duration * 0.37, d.duration, d.duration + 5}) {
      const Figure f = build_scene(d, p, t);
      EXPECT_FALSE(f.panels.empty()) << d.name;
      EXPECT_EQ(f.caption, d.caption);
      for (const Panel& panel : f.panels)
        EXPECT_TRUE(panel.chart || !panel.meshes.empty() || !panel.lines.empty() || !panel.spheres.empty())
            << d.name << ": panel '" << panel.title << "' is empty";
    }
  }
}

TEST(Demos, EveryChoiceAndEveryRangeEndBuilds) {
  for (const Demo& d : all_demos())
    for (const ParamSpec& s : d.params) {
      std::vector<ParamValue> values;
      switch (s.kind) {
        case ParamKind::kNumber:
          values = {s.min, s.max};
          break;
        case ParamKind::kInteger:
          values = {long(s.min), long(s.max)};
          break;
        case ParamKind::kToggle:
          values = {true, false};
          break;
        case ParamKind::kChoice:
          for (const auto& c : s.choices) values.push_back(c);
          break;
        case ParamKind::kColor:
          values = {Rgba{{0, 0, 0, 1}}};
          break;
        case ParamKind::kKeys: {
          // The fewest keys it takes, and a list with a sign flip and a long gap.
          const KeyList fallback = std::get<KeyList>(s.fallback);
          KeyList few(fallback.begin(), fallback.begin() + std::ptrdiff_t(s.min));
          KeyList flipped = fallback;
          flipped[1].q = -flipped[1].q;
          flipped.back().time += 30;
          values = {few, flipped};
          break;
        }
      }
      for (const ParamValue& v : values) {
        Params p = d.default_params();
        p.set(s.name, v);
        EXPECT_NO_THROW(build_scene(d, p, d.duration / 2)) << d.name << " " << s.name << "=" << p.text(s.name);
      }
    }
}

TEST(Demos, KeyframeAnimationRunsEverySchemeInEverySpace) {
  const Demo& d = find_demo("keyframe-animation");
  const Params defaults = d.default_params();
  for (const std::string& scheme : defaults.spec("scheme").choices)
    for (const std::string& space : defaults.spec("space").choices) {
      Params p = d.default_params();
      p.assign("scheme=" + scheme);
      p.assign("space=" + space);
      const Figure f = build_scene(d, p, 3.0);
      const Polyline* curve = find_line(f.panels[1], "curve");
      ASSERT_NE(curve, nullptr) << scheme << " " << space;
      for (const auto& q : curve->points) EXPECT_LE(norm(q), 1.0f + 1e-5f) << scheme << " " << space;
    }
}

TEST(KeyframeAnimation, TheObjectPassesThroughEveryTimedKey) {
  const Demo& d = find_demo("keyframe-animation");
  Params p = d.default_params();
  p.assign("keys=0:1,0,0,0; 1:0.9238795,0,0,0.3826834; 2.5:0.7071068,0,0,0.7071068; 4:0.3826834,0,0,0.9238795");
  p.assign("scheme=catmull-rom");
  // By default (extrapolated ends) the animation runs from the first key's time to the last's:
  // start = 0 is key 1 (t = 0, no turn), start → 1 is key 4 (t = 4, 135°). Over open ends
  // Catmull-Rom runs from the second key to the last but one: key 2 (t = 1, 45°) to key 3
  // (t = 2.5, 90°), and the figure says so.
  struct Expect {
    const char* ends;
    double start, angle;
  };
  for (const Expect& x : {Expect{"extrapolate", 0.0, 0.0}, Expect{"extrapolate", 0.9999, 3 * kPi / 4},
                          Expect{"clamp", 0.0, 0.0}, Expect{"clamp", 0.9999, 3 * kPi / 4},
                          Expect{"open", 0.0, kPi / 4}, Expect{"open", 0.9999, kPi / 2}}) {
    p.assign(std::string("ends=") + x.ends);
    p.set("start", x.start);
    const Figure f = build_scene(d, p, 0);
    const MeshItem* object = find_mesh(f.panels[0], "object");
    ASSERT_NE(object, nullptr);
    // The mesh is the aircraft turned and moved: a difference of two of its vertices, the nose
    // tip and a tail vertex, turns by the object's rotation (here about z only).
    const Mesh plain = aircraft_mesh(0.6f);
    std::size_t tip = 0, tail = 0;
    for (std::size_t i = 0; i < plain.positions.size(); ++i) {
      if (plain.positions[i][0] > plain.positions[tip][0]) tip = i;
      if (plain.positions[i][0] < plain.positions[tail][0]) tail = i;
    }
    const Vec3<float> before = plain.positions[tip] - plain.positions[tail];
    const Vec3<float> after = object->mesh.positions[tip] - object->mesh.positions[tail];
    const double turned = std::atan2(after[1], after[0]) - std::atan2(before[1], before[0]);
    EXPECT_NEAR(after[2], before[2], 1e-4) << x.ends << " " << x.start;
    EXPECT_NEAR(turned, x.angle, 0.02) << x.ends << " " << x.start;
    bool says_open = false;
    for (const Label& l : f.panels[0].labels) says_open = says_open || l.text.find("second key") != std::string::npos;
    EXPECT_EQ(says_open, std::string(x.ends) == "open") << x.ends;
  }
  p.assign("ends=extrapolate");
  const std::string e = [&] {
    try {
      p.assign("keys=0:1,0,0,0; 0:1,0,0,0; 1:1,0,0,0; 2:1,0,0,0");
    } catch (const Error& x) {
      return std::string(x.what());
    }
    return std::string();
  }();
  EXPECT_NE(e.find("key 2's time 0 does not follow 0"), std::string::npos) << e;
}

TEST(KeyframeAnimation, ComparingTwoSchemesDrawsBoth) {
  const Demo& d = find_demo("keyframe-animation");
  Params p = d.default_params();
  p.assign("compare=squad");
  const Figure f = build_scene(d, p, 2);
  EXPECT_NE(find_mesh(f.panels[0], "compare-object"), nullptr);
  EXPECT_NE(find_line(f.panels[1], "compare-curve"), nullptr);
  EXPECT_EQ(f.panels[2].chart->series.size(), 4u);
}

TEST(Demos, ParamsOfAnotherDemoAreRefused) {
  EXPECT_THROW(build_scene(find_demo("s1-projection"), find_demo("gimbal-lock").default_params(), 0), Error);
  EXPECT_THROW(build_scene(find_demo("s1-projection"), find_demo("s1-projection").default_params(), NAN), Error);
}

// The growing quaternion's vector part has length sin(θ/2) along n̂, coloured by its hemisphere.
TEST(GrowingQuaternion, TheVectorPartIsSinHalfThetaAlongTheAxis) {
  const Demo& d = find_demo("growing-quaternion");
  for (double theta : {0.0, 0.4, 1.5, kPi, 4.0, 5.5, 2 * kPi, 8.0, 11.0}) {
    Params p = d.default_params();
    p.set("theta", theta);
    p.set("axis-azimuth", 0.3);
    p.set("axis-elevation", -0.4);
    const Vec3<double> n{{std::cos(-0.4) * std::cos(0.3), std::cos(-0.4) * std::sin(0.3), std::sin(-0.4)}};
    const Figure f = build_scene(d, p, 0);
    const Spheres* s = find_spheres(f.panels[0], "quaternion");
    ASSERT_NE(s, nullptr);
    const Vec3<float> v = s->centers[0];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], std::sin(theta / 2) * n[k], 1e-6) << theta;
    EXPECT_EQ(s->colors[0], hemisphere_color(std::cos(theta / 2))) << theta;
    // The trail runs from the identity (the origin) to q.
    if (theta > 0.1) {
      const Polyline* trail = find_line(f.panels[0], "trail");
      ASSERT_NE(trail, nullptr);
      EXPECT_LT(norm(trail->points.front()), 1e-6);
    }
  }
}

// The hemisphere colour follows the sign of q0 and parallel projections stay in the unit ball;
// the polar projection puts the north inside the unit sphere and the south outside.
TEST(S3Projection, ParallelInTheBallPolarSeparatesTheHemispheres) {
  const Demo& d = find_demo("s3-projection");
  for (double theta : {0.3, 1.2, 2.9, 3.4, 5.0, 6.0, 7.0, 9.0, 12.4}) {
    for (const char* projection : {"parallel", "polar"}) {
      Params p = d.default_params();
      p.set("theta", theta);
      p.assign(std::string("projection=") + projection);
      const Figure f = build_scene(d, p, 0);
      const Spheres* s = find_spheres(f.panels[0], "point");
      ASSERT_NE(s, nullptr);
      const double q0 = std::cos(theta / 2), r = norm(s->centers[0]);
      EXPECT_EQ(s->colors[0], hemisphere_color(q0));
      if (std::string(projection) == "parallel") {
        EXPECT_NEAR(r, std::abs(std::sin(theta / 2)), 1e-6);
      } else {
        EXPECT_EQ(r<1.0, q0> 0) << theta;
      }
      for (const Polyline& l : f.panels[0].lines) {
        if (l.tag != "orbit" || std::string(projection) != "parallel") continue;
        for (const auto& x : l.points) EXPECT_LE(norm(x), 1.0f + 1e-6f);
      }
    }
  }
}

TEST(S3Display, OrbitsLieInTheBallAndCrossBothHemispheres) {
  const Figure f = build_scene(find_demo("s3-display"), find_demo("s3-display").default_params(), 0);
  ASSERT_EQ(f.panels.size(), 3u);
  int lines = 0;
  for (const Polyline& l : f.panels[1].lines) {
    if (l.tag.rfind("orbit-", 0) != 0) continue;
    ++lines;
    for (const auto& x : l.points) EXPECT_LE(norm(x), 1.0f + 1e-6f);
    // Tinted south: more than one colour along each orbit.
    bool differ = false;
    for (const auto& c : l.colors) differ = differ || c != l.colors.front();
    EXPECT_TRUE(differ) << l.tag;
  }
  EXPECT_EQ(lines, 3);
  const Spheres* pole = find_spheres(f.panels[2], "north-pole");
  ASSERT_NE(pole, nullptr);
  EXPECT_EQ(norm(pole->centers[0]), 0.0f);
}

TEST(S1Projection, TheProjectionIsQ1AndTheMirrorSharesIt) {
  const Demo& d = find_demo("s1-projection");
  for (double a : {-2.5, -0.3, 0.9, 2.0}) {
    Params p = d.default_params();
    p.set("angle", a);
    const Figure f = build_scene(d, p, 0);
    const Vec3<float> point = find_spheres(f.panels[0], "point")->centers[0];
    const Vec3<float> flat = find_spheres(f.panels[0], "projection")->centers[0];
    const Vec3<float> mirror = find_spheres(f.panels[0], "mirror")->centers[0];
    EXPECT_NEAR(norm(point), 1.0f, 1e-6);
    EXPECT_NEAR(flat[0], std::sin(a), 1e-6);
    EXPECT_EQ(flat[1], 0.0f);
    EXPECT_NEAR(mirror[0], point[0], 1e-6);
    EXPECT_NEAR(mirror[1], -point[1], 1e-6);
    EXPECT_EQ(find_spheres(f.panels[0], "point")->colors[0], hemisphere_color(std::cos(a)));
  }
}

TEST(GimbalLock, AtNinetyDegreesYawAndRollTraceOneCircle) {
  const Demo& d = find_demo("gimbal-lock");
  const Figure locked = build_scene(d, d.default_params(), 0);
  const Panel& ball = locked.panels[1];
  const Polyline* yaw = find_line(ball, "vary-yaw");
  const Polyline* roll = find_line(ball, "vary-roll");
  ASSERT_TRUE(yaw && roll);
  ASSERT_EQ(yaw->points.size(), roll->points.size());
  const std::size_t n = yaw->points.size();
  for (std::size_t i = 0; i < n; ++i) EXPECT_LT(norm(yaw->points[i] - roll->points[n - 1 - i]), 1e-5f) << i;
  Params p = d.default_params();
  p.set("pitch", 0.3);
  const Figure free = build_scene(d, p, 0);
  const Polyline* yaw2 = find_line(free.panels[1], "vary-yaw");
  const Polyline* roll2 = find_line(free.panels[1], "vary-roll");
  EXPECT_GT(norm(yaw2->points.front() - roll2->points.back()), 0.05f);
}

TEST(TorusKnotFrames, TheQuaternionCurvesGoTwiceAround) {
  const Figure f = build_scene(find_demo("torus-knot-frames"), find_demo("torus-knot-frames").default_params(), 0);
  const Panel& ball = f.panels[2];
  for (const char* tag : {"frenet-curve", "transport-curve"}) {
    const Polyline* l = find_line(ball, tag);
    ASSERT_NE(l, nullptr) << tag;
    // The default samples a loop, twice, plus the closing point.
    const long samples = find_demo("torus-knot-frames").default_params().integer("samples");
    EXPECT_EQ(l->points.size(), std::size_t(2 * samples + 1)) << tag;
    for (const auto& x : l->points) EXPECT_LE(norm(x), 1.0f + 1e-5f);
  }
}

// The animation: the large frame travels along the knot, and its quaternion along each curve.
TEST(TorusKnotFrames, TheMovingFrameTravelsAlongTheKnotAndItsCurve) {
  const Demo& d = find_demo("torus-knot-frames");
  ASSERT_GT(d.duration, 0.0);
  auto nearest = [](const std::vector<Vec3<float>>& pts, const Vec3<float>& x) {
    float best = 1e30f;
    for (const auto& p : pts) best = std::min(best, norm(p - x));
    return best;
  };
  std::vector<Vec3<float>> at;
  for (double time : {0.0, 3.0, 6.0}) {
    const Figure f = build_scene(d, d.default_params(), time);
    for (const char* tag : {"frenet", "transport"}) {
      const Spheres* knot_point = find_spheres(f.panels[tag[0] == 'f' ? 0 : 1], std::string(tag) + "-now");
      ASSERT_NE(knot_point, nullptr) << tag;
      const auto curve = make_torus_knot<double>(2, 3, 1.0, 0.42);
      std::vector<Vec3<float>> knot;
      for (int i = 0; i < 4000; ++i) {
        const Vec3<double> x = curve->jet(curve->begin() + (curve->end() - curve->begin()) * i / 4000.0).position;
        knot.push_back(Vec3<float>{{float(x[0]), float(x[1]), float(x[2])}});
      }
      EXPECT_LE(nearest(knot, knot_point->centers[0]), 2e-3f) << tag << " at " << time;
      const Spheres* ball_point = find_spheres(f.panels[2], std::string(tag) + "-now");
      const Polyline* line = find_line(f.panels[2], std::string(tag) + "-curve");
      ASSERT_NE(ball_point, nullptr);
      ASSERT_NE(line, nullptr);
      EXPECT_LE(nearest(line->points, ball_point->centers[0]), 1e-5f) << tag << " at " << time;
    }
    at.push_back(find_spheres(f.panels[0], "frenet-now")->centers[0]);
  }
  EXPECT_GT(norm(at[0] - at[1]), 0.1f);
  EXPECT_GT(norm(at[1] - at[2]), 0.1f);
}

// rigid-motions: each motion's aircraft is at a key pose at a key's parameter, and the rational
// panel's paths (its exact rational curves) pass through the tracked points of every key.
TEST(RigidMotions, TheAircraftMeetTheKeysAndThePathsPassThemToo) {
  const Demo& d = find_demo("rigid-motions");
  Params p = d.default_params();
  p.set("position", 2.0);  // the third key, at time 0
  const Figure f = build_scene(d, p, 0);
  ASSERT_EQ(f.panels.size(), 4u);
  const MeshItem* key = find_mesh(f.panels[0], "key-3");
  ASSERT_NE(key, nullptr);
  for (std::size_t panel = 0; panel < 3; ++panel) {
    const MeshItem* now = find_mesh(f.panels[panel], "aircraft");
    ASSERT_NE(now, nullptr) << panel;
    ASSERT_EQ(now->mesh.positions.size(), key->mesh.positions.size());
    float gap = 0;
    for (std::size_t i = 0; i < key->mesh.positions.size(); ++i) gap = std::max(gap, norm(now->mesh.positions[i] - key->mesh.positions[i]));
    EXPECT_LE(gap, 1e-5f) << panel;
  }
  const Polyline* nose = find_line(f.panels[2], "path-n");
  ASSERT_NE(nose, nullptr);
  // The key's nose (the mesh's tip, its farthest point along the body) lies on the path.
  Vec3<float> tip = key->mesh.positions[0];
  const Vec3<float> centre = [&] {
    Vec3<float> c{};
    for (const auto& x : key->mesh.positions) c = c + x * (1.0f / float(key->mesh.positions.size()));
    return c;
  }();
  for (const auto& x : key->mesh.positions)
    if (norm(x - centre) > norm(tip - centre)) tip = x;
  float nearest = 1e30f;
  for (const auto& x : nose->points) nearest = std::min(nearest, norm(x - tip));
  EXPECT_LE(nearest, 0.02f);
}

// dual-quaternion-skinning: at the default twist the linear blend pinches the joint (the candy
// wrapper) and dual quaternion blending keeps its radius; unbent and untwisted, both keep it.
TEST(DualQuaternionSkinning, TheLinearBlendCollapsesAndTheDualQuaternionOneDoesNot) {
  const Demo& d = find_demo("dual-quaternion-skinning");
  auto radius = [](const Panel& panel) {
    for (const Label& l : panel.labels)
      if (l.tag == "joint-radius") return std::stod(l.text.substr(std::string("radius at the joint ").size()));
    ADD_FAILURE() << "no joint-radius label";
    return 0.0;
  };
  const Figure f = build_scene(d, d.default_params(), 0);
  EXPECT_LT(radius(f.panels[0]), 0.32 * 0.3);
  EXPECT_GT(radius(f.panels[1]), 0.32 * 0.9);
  Params rest = d.default_params();
  rest.set("twist", 0.0);
  rest.set("bend", 0.0);
  const Figure g = build_scene(d, rest, 0);
  EXPECT_NEAR(radius(g.panels[0]), 0.32, 0.005);
  EXPECT_NEAR(radius(g.panels[1]), 0.32, 0.005);
}

TEST(JointSurface, TheSurfaceIsTheJointsQuaternions) {
  const Figure f = build_scene(find_demo("joint-surface"), find_demo("joint-surface").default_params(), 0);
  const MeshItem* s = find_mesh(f.panels[0], "surface");
  ASSERT_NE(s, nullptr);
  // Every vertex is the vector part of exp(α/2 x) exp(β/2 y) = (cc, sc, cs, ss): |q⃗|² = 1 − c_α² c_β²
  // and x·y = z·w... so q1 q2 = q3 q0 with q0 = √(1 − |q⃗|²).
  for (const auto& v : s->mesh.positions) {
    const double q0 = std::sqrt(std::max(0.0, 1.0 - double(dot(v, v))));
    EXPECT_NEAR(double(v[0]) * v[1], double(v[2]) * q0, 2e-6);
  }
}

}  // namespace
}  // namespace qv::demos

namespace qv::demos {
namespace {

// Whether p lies inside the panel camera's view (square viewport: the conservative case, since
// the field of view measures the shorter side).
bool in_view(const Panel& panel, const Vec3<float>& p) {
  const Vec4<float> c = (panel.camera.projection_matrix(1.0f) * panel.camera.view_matrix()).transform(p);
  return c[3] > 0 && std::abs(c[0] / c[3]) <= 1 && std::abs(c[1] / c[3]) <= 1;
}

// A southern point under the polar projection lies outside the unit ball: the view widens to show
// it, and the captions give the polar values.
TEST(PolarProjection, SouthernPointsStayInView) {
  for (const char* name : {"s3-projection", "growing-quaternion"}) {
    const Demo& d = find_demo(name);
    for (double theta : {1.0, 4.0, 5.0, 5.6, 6.2}) {
      Params p = d.default_params();
      p.assign("projection=polar");
      p.set("theta", theta);
      const Figure f = build_scene(d, p, 0);
      const Spheres* s = find_spheres(f.panels[0], std::string(name) == "s3-projection" ? "point" : "quaternion");
      ASSERT_NE(s, nullptr) << name << " theta=" << theta;
      ASSERT_EQ(s->centers.size(), 1u);
      EXPECT_TRUE(in_view(f.panels[0], s->centers[0])) << name << " theta=" << theta;
      // Beyond the clip radius the point is marked with its true distance.
      const double r = std::tan(theta / 4);
      bool marked = false;
      for (const Label& l : f.panels[0].labels) marked = marked || l.tag == "beyond-clip";
      EXPECT_EQ(marked, r > 3.5) << name << " theta=" << theta;
      if (std::string(name) == "growing-quaternion") {
        bool caption = false;
        for (const Label& l : f.panels[0].labels) caption = caption || (l.tag == "length" && l.text.find("tan") != std::string::npos);
        EXPECT_TRUE(caption) << "theta=" << theta;
      }
    }
  }
}

// A scheme that leaves keys out or passes near them says so.
TEST(KeyframeAnimation, SaysWhenASchemeLeavesKeysOut) {
  const Demo& d = find_demo("keyframe-animation");
  Params p = d.default_params();  // six keys
  p.assign("scheme=bezier");
  const Figure f = build_scene(d, p, 0);
  bool said = false;
  for (const Label& l : f.panels[0].labels) said = said || l.text.find("first 4 of 6") != std::string::npos;
  EXPECT_TRUE(said);
  p.assign("scheme=bspline");
  const Figure g = build_scene(d, p, 0);
  said = false;
  for (const Label& l : g.panels[0].labels) said = said || l.text.find("no 'extrapolate' ends") != std::string::npos;
  EXPECT_TRUE(said);
}

}  // namespace
}  // namespace qv::demos
