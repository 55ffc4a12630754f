// The rigid-motion demos (docs/motions.md): an aircraft flown through key poses by the decoupled,
// the screw and Jüttler's rational motion, with the paths of its nose and wingtips; and a bent,
// twisted cylinder skinned by linear blending against dual quaternion blending.

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "common.hpp"
#include "quatviz/core/dual_quat.hpp"
#include "quatviz/core/rigid_motion.hpp"
#include "quatviz/core/rotation.hpp"
#include "registry.hpp"

namespace qv::demos::detail {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kKeys = 5;
constexpr float kAircraftSize = 1.1f;

// Five key poses on a rising loop, each heading along it, rolled by ±turn and pitched a little.
std::vector<Pose<double>> flight_keys(double turn) {
  const EulerSequence zyx = EulerSequence::parse("ZYX");
  std::vector<Pose<double>> keys;
  for (int i = 0; i < kKeys; ++i) {
    const double a = -0.9 * kPi + 1.8 * kPi * i / (kKeys - 1);
    const Vec3<double> p{{2.4 * std::cos(a), 1.6 * std::sin(a), 0.5 * std::sin(2 * a)}};
    const double heading = std::atan2(1.6 * std::cos(a), -2.4 * std::sin(a));
    const double roll = (i % 2 == 0 ? 1.0 : -1.0) * turn, pitch = -0.25 * std::cos(2 * a);
    keys.push_back({from_euler(zyx, Vec3<double>{{heading, pitch, roll}}), p});
  }
  return keys;
}

// The body points whose paths are drawn: the nose and the two wingtips (aircraft_mesh's).
const std::array<Vec3<double>, 3> kTracked{Vec3<double>{{kAircraftSize / 2.0, 0, 0}},
                                           Vec3<double>{{0, 0.95 * kAircraftSize / 2.0, 0}},
                                           Vec3<double>{{0, -0.95 * kAircraftSize / 2.0, 0}}};
const std::array<Rgba, 3> kTrackedColors{Rgba{{0.86f, 0.16f, 0.14f, 1.0f}}, Rgba{{0.16f, 0.34f, 0.90f, 1.0f}},
                                         Rgba{{0.18f, 0.66f, 0.22f, 1.0f}}};

// The pose of a piecewise motion between consecutive keys at u ∈ [0, kKeys − 1].
Pose<double> piecewise(const std::vector<Pose<double>>& keys, double u, bool screw) {
  const std::size_t k = std::min<std::size_t>(std::size_t(std::max(0.0, u)), keys.size() - 2);
  const double f = u - double(k);
  return screw ? sclerp(keys[k], keys[k + 1], f) : decoupled_interpolate(keys[k], keys[k + 1], f);
}

Panel motion_panel(const std::string& title, const std::vector<Pose<double>>& keys,
                   const std::function<Pose<double>(double)>& pose_at, double u_now, bool trails,
                   const RationalMotion<double>* rational) {
  Panel panel = orbit_panel(title, 3.3f, 0.35f, 0.75f);
  for (std::size_t i = 0; i < keys.size(); ++i)
    panel.meshes.push_back({transformed(aircraft_mesh(kAircraftSize), keys[i].rotation, to_f(keys[i].translation)), {}, 0.3f,
                            true, "key-" + std::to_string(i + 1)});
  if (trails) {
    for (std::size_t b = 0; b < kTracked.size(); ++b) {
      std::vector<Vec3<float>> pts;
      if (rational) {
        // The rational motion's paths are its exact rational Bezier curves, evaluated.
        for (const RationalBezier<double>& c : rational->trajectory(kTracked[b]))
          for (int j = pts.empty() ? 0 : 1; j <= 40; ++j) pts.push_back(to_f(c.evaluate(c.begin + (c.end - c.begin) * j / 40.0)));
      } else {
        for (int j = 0; j <= 40 * (kKeys - 1); ++j) pts.push_back(to_f(transform_point(pose_at(j / 40.0), kTracked[b])));
      }
      panel.lines.push_back(polyline(std::move(pts), kTrackedColors[b], 2.0f, std::string("path-") + "nlr"[b]));
    }
  }
  const Pose<double> now = pose_at(u_now);
  panel.meshes.push_back({transformed(aircraft_mesh(kAircraftSize), now.rotation, to_f(now.translation)), {}, 1.0f, true, "aircraft"});
  return panel;
}

Figure rigid_motions(const Params& p, double time) {
  const auto keys = flight_keys(p.number("turn"));
  const double u = advance(p.number("position"), (kKeys - 1) / 12.0, time, 0, kKeys - 1);
  const bool trails = p.toggle("trails");
  const MotionContinuity smooth = p.choice("smoothness") == "c1" ? MotionContinuity::kC1 : MotionContinuity::kC2;
  const RationalMotion<double> rational(keys, {}, smooth);
  Panel a = motion_panel("Decoupled: slerp and lerp", keys, [&](double x) { return piecewise(keys, x, false); }, u, trails, nullptr);
  Panel b = motion_panel("Screw: ScLERP between keys", keys, [&](double x) { return piecewise(keys, x, true); }, u, trails, nullptr);
  Panel c = motion_panel(std::string("Rational (J\u00FCttler), ") + (smooth == MotionContinuity::kC2 ? "C2" : "C1"), keys,
                         [&](double x) { return rational.pose(x); }, u, trails, &rational);
  a.labels.push_back(screen_label("nose", 12, 12, kTrackedColors[0], 15));
  a.labels.push_back(screen_label("left wingtip", 12, 32, kTrackedColors[1], 15));
  a.labels.push_back(screen_label("right wingtip", 12, 52, kTrackedColors[2], 15));

  const S3View view = read_s3_view(p);
  Panel ball = ball_panel("Their rotations on S^3", view);
  // A wide, short panel: stand back a little so the ball's top (and q3) stays below the title.
  ball.camera.eye = ball.camera.target + (ball.camera.eye - ball.camera.target) * 1.2f;
  ball.camera.half_height *= 1.2f;
  std::vector<Quatd> slerped, rational_q, key_q;
  for (int j = 0; j <= 60 * (kKeys - 1); ++j) {
    const double x = j / 60.0;
    slerped.push_back(piecewise(keys, x, false).rotation);
    rational_q.push_back(rational.pose(x).rotation);
  }
  // One sign along each curve, as the motions' keys are aligned.
  for (auto* curve : {&slerped, &rational_q})
    for (std::size_t i = 1; i < curve->size(); ++i)
      if (dot((*curve)[i], (*curve)[i - 1]) < 0) (*curve)[i] = -(*curve)[i];
  add_quat_curve(ball, slerped, view, palette::kSeries[0], 3.0f, "slerp-curve", HemisphereStyle::kTint);
  add_quat_curve(ball, rational_q, view, palette::kSeries[1], 3.0f, "rational-curve", HemisphereStyle::kTint);
  for (int i = 0; i < kKeys; ++i) key_q.push_back(rational_q[std::size_t(60 * i)]);
  add_quat_points(ball, key_q, view, palette::kInk, 0.035f, "keys");
  ball.labels.push_back(screen_label("decoupled and screw (both slerp)", 12, 12, palette::kSeries[0], 15));
  ball.labels.push_back(screen_label("rational", 12, 32, palette::kSeries[1], 15));
  Figure f;
  f.panels = panels_of(std::move(a), std::move(b), std::move(c), std::move(ball));
  layout_grid(f, 2);
  return f;
}

// Dual quaternion skinning against linear blend skinning: a cylinder along x over [0, 2], its
// vertices weighted between a fixed bone at the origin and a bone at x = 1 that bends about z
// and twists about x; the weights change smoothly over [0.6, 1.4].
struct SkinnedCylinder {
  Mesh mesh;
  double joint_radius = 0;  // the smallest distance from the skin to the bones' axis at x = 1
};

SkinnedCylinder skin(double bend, double twist, bool dual) {
  constexpr int kRings = 48, kSides = 40;
  constexpr double kRadius = 0.32;
  const Quatd r1 = from_axis_angle(Vec3<double>{{0, 0, 1}}, bend) * from_axis_angle(Vec3<double>{{1, 0, 0}}, twist);
  const Pose<double> bone0{}, bone1{r1, Vec3<double>{{1, 0, 0}} - rotate(r1, Vec3<double>{{1, 0, 0}})};
  const DualQuat<double> dq0 = to_dual_quat(bone0), dq1 = to_dual_quat(bone1);
  const Mat3<double> m1 = to_matrix(r1);
  SkinnedCylinder out;
  out.joint_radius = 1e9;
  Mesh& m = out.mesh;
  for (int i = 0; i <= kRings; ++i) {
    const double x = 2.0 * i / kRings;
    const double s = std::clamp((x - 0.6) / 0.8, 0.0, 1.0), w1 = s * s * (3 - 2 * s), w0 = 1 - w1;
    const Rgba color{{float(0.25 + 0.7 * w1), float(0.45 + 0.2 * w0), float(0.9 - 0.6 * w1), 1.0f}};
    for (int j = 0; j < kSides; ++j) {
      const double a = 2 * kPi * j / kSides;
      const Vec3<double> v{{x, kRadius * std::cos(a), kRadius * std::sin(a)}};
      Vec3<double> moved;
      if (dual) {
        const std::array<DualQuat<double>, 2> bones{dq0, dq1};
        const std::array<double, 2> w{w0, w1};
        moved = transform_point(dual_quaternion_blend<double>(bones, w), v);
      } else {
        moved = v * w0 + (m1 * v + bone1.translation) * w1;  // the blended matrices applied
      }
      if (i == kRings / 2) {
        // The distance from the deformed skin to the joint's own axis line (x at the joint,
        // turned half way): where the linear blend pinches it.
        const Vec3<double> axis = normalized(Vec3<double>{{1, 0, 0}} + rotate(r1, Vec3<double>{{1, 0, 0}}));
        const Vec3<double> d = moved - Vec3<double>{{1, 0, 0}};
        out.joint_radius = std::min(out.joint_radius, norm(d - axis * dot(d, axis)));
      }
      m.add_vertex(to_f(moved), Vec3<float>{{0, 0, 1}}, color);
    }
  }
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSides; ++j) {
      const auto a = std::uint32_t(i * kSides + j), b = std::uint32_t(i * kSides + (j + 1) % kSides);
      const auto c = std::uint32_t(a + kSides), d = std::uint32_t(b + kSides);
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  compute_normals(m);
  return out;
}

Panel skin_panel(const std::string& title, const SkinnedCylinder& s, double bend, double twist) {
  Panel panel = orbit_panel(title, 1.3f, -0.3f, 0.35f);
  panel.camera.target = {{1.0f, 0.0f, 0.0f}};
  panel.camera.eye = panel.camera.eye + Vec3<float>{{1.0f, 0.0f, 0.0f}};
  panel.meshes.push_back({s.mesh, {}, 0.8f, true, "skin"});  // translucent: the bones show inside
  // The bones: the first along x to the joint, the second from the joint, bent and twisted.
  const Quatd r1 = from_axis_angle(Vec3<double>{{0, 0, 1}}, bend) * from_axis_angle(Vec3<double>{{1, 0, 0}}, twist);
  const Vec3<float> joint{{1, 0, 0}}, end = joint + to_f(rotate(r1, Vec3<double>{{1, 0, 0}}));
  panel.lines.push_back(segment({}, joint, palette::kInk, 3.0f, false, "bone-1"));
  panel.lines.push_back(segment(joint, end, palette::kInk, 3.0f, false, "bone-2"));
  panel.labels.push_back(screen_label("radius at the joint " + fixed(s.joint_radius) + " (rest 0.32)", 12, 12, palette::kInk, 16,
                                      "joint-radius"));
  return panel;
}

Figure dual_quaternion_skinning(const Params& p, double time) {
  const double bend = p.number("bend");
  // The twist runs from the chosen one down to 0 and back over the loop.
  const double twist = p.number("twist") * (0.5 + 0.5 * std::cos(2 * kPi * time / 8.0));
  const SkinnedCylinder lbs = skin(bend, twist, false), dqs = skin(bend, twist, true);
  Figure f;
  f.panels = panels_of(skin_panel("Linear blend skinning", lbs, bend, twist),
                       skin_panel("Dual quaternion skinning", dqs, bend, twist));
  f.panels[0].labels.push_back(screen_label("twist " + degrees(twist) + ", bend " + degrees(bend), 12, 34, palette::kGuide, 15));
  layout_row(f);
  return f;
}

}  // namespace

void register_motion_demos(std::vector<Demo>& out) {
  out.push_back(
      {"rigid-motions", "Rigid motions through key poses",
       "An aircraft flown through five key poses three ways: decoupled (slerp of the rotation, lerp of the "
       "position), screw (ScLERP, a helix between keys) and Jüttler's rational spline motion, with the paths of "
       "its nose and wingtips (exact rational curves for the rational motion); and the rotations' curves on S^3.",
       "Interpolation: Jüttler's rational motions (dual quaternion curves)",
       with_s3_view({ParamSpec::number("turn", 0, 2.5, 1.0, "the roll, alternating in sign, at the keys (radians)"),
                     ParamSpec::choice("smoothness", {"c2", "c1"}, "c2", "the rational motion: a C2 spline or C1 Hermite segments"),
                     ParamSpec::number("position", 0, kKeys - 1, 1.6, "where along the keys the aircraft starts"),
                     ParamSpec::toggle("trails", true, "draw the nose's and wingtips' paths")}),
       12.0, 0.0, rigid_motions});
  out.push_back(
      {"dual-quaternion-skinning", "Dual quaternion skinning",
       "A cylinder on two bones, bent and twisted at the joint: linear blend skinning (blended matrices) "
       "collapses into the 'candy wrapper', dual quaternion blending (Kavan et al. 2008) keeps its volume; "
       "the label measures the skin's radius at the joint.",
       "Interpolation: dual quaternion blending (Kavan et al. 2008)",
       {ParamSpec::number("twist", 0, kPi, 2.8, "the second bone's twist about its length (radians)"),
        ParamSpec::number("bend", -kPi / 2, kPi / 2, 0.5, "the second bone's bend at the joint (radians)")},
       8.0, 0.0, dual_quaternion_skinning});
}

}  // namespace qv::demos::detail
