// Quaternion frames: the growing quaternion, simple quaternion curves and the frames they carry,
// the torus knot's Frenet and parallel-transport frames, the two-degree-of-freedom joint
// surface, and gimbal lock.

#include <cmath>
#include <numbers>

#include "common.hpp"
#include "quatviz/core/frames.hpp"
#include "quatviz/core/quat_surface.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/space_curve.hpp"
#include "quatviz/scene/sweep.hpp"
#include "registry.hpp"

namespace qv::demos::detail {

namespace {

constexpr double kPi = std::numbers::pi;

Figure growing_quaternion(const Params& p, double time) {
  const S3View view = read_s3_view(p);
  const Vec3<double> n = axis_from_angles(p.number("axis-azimuth"), p.number("axis-elevation"));
  const double theta = advance(p.number("theta"), 4 * kPi / 16.0, time, 0, 4 * kPi);
  const Quatd q = from_axis_angle(n, theta);

  Panel ball = ball_panel("q = (cos \u03B8/2, n\u0302 sin \u03B8/2), \u03B8 = " + degrees(theta), view);
  ball.lines.push_back(segment(to_f(n) * -1.0f, to_f(n), palette::kGuide, 1.5f, true, "axis"));
  if (p.toggle("trail")) {
    std::vector<Quatd> trail;
    const int steps = std::max(2, int(theta / (4 * kPi) * 400));
    for (int i = 0; i <= steps; ++i) trail.push_back(from_axis_angle(n, theta * i / steps));
    add_quat_curve(ball, trail, view, palette::kHighlight, 4.0f, "trail");
  }
  add_quat_points(ball, std::span<const Quatd>(&q, 1), view, palette::kHighlight, 0.06f, "quaternion");
  add_quat_points(ball, std::vector<Quatd>{Quatd::identity()}, view, palette::kInk, 0.035f, "identity");
  ball.labels.push_back(point_label(ball, "identity", {}, 0.035f, Anchor::kBelow, palette::kInk, 15));
  // The trail grows out to q's image: the polar view widens to it (the parallel one is the ball).
  fit_polar_view(ball, view, polar_radius(q));
  mark_beyond_clip(ball, q, view);
  const std::string length =
      view.polar ? "|q\u20D7|/(1 + q0) = |tan \u03B8/4| = " + fixed(polar_radius(q))
                 : "|q\u20D7| = |sin \u03B8/2| = " + fixed(std::abs(std::sin(theta / 2)));
  ball.labels.push_back(screen_label(length, 12, 12, palette::kInk, 17, "length"));

  Panel frame = orbit_panel("The frame it represents", 1.3f, 1.1f);  // from nearer y: its axis clear of n̂
  // The fixed world axes, dashed and named, that the frame's arrows turn away from.
  const char* axis_names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    Vec3<float> e{};
    e[k] = 1.0f;
    frame.lines.push_back(segment({}, e, palette::kGuide, 1.5f, true));
    frame.labels.push_back(label(axis_names[k], e * 1.08f, Anchor::kCenter, palette::kGuide, 15));
  }
  for (auto& m : frame_arrows(q, {}, 1.0f, 0.035f)) frame.meshes.push_back(std::move(m));
  frame.meshes.push_back(
      {arrow_mesh(to_f(n) * -1.2f, to_f(n) * 2.4f, 0.012f, palette::kHighlight), {}, 1.0f, true, "axis"});
  frame.labels.push_back(label("n\u0302", to_f(n) * 1.25f, Anchor::kAbove, palette::kHighlight));
  if (p.toggle("show-object")) frame.meshes.push_back({transformed(aircraft_mesh(0.8f), q), {}, 1.0f, true, "object"});
  Figure f;
  f.panels = panels_of(std::move(ball), std::move(frame));
  layout_row(f);
  return f;
}

Figure simple_curves(const Params& p, double time) {
  const S3View view = read_s3_view(p);
  const double theta_max = p.number("max-angle"), cone = p.number("cone-angle");
  const double s_now = advance(p.number("position"), 1.0 / 8.0, time, 0, 1);
  const Vec3<double> fixed_axis = normalized(Vec3<double>{{1, 0.4, 0.3}});
  auto fixed_curve = [&](double s) { return from_axis_angle(fixed_axis, theta_max * s); };
  auto moving_curve = [&](double s) {
    const double phi = 2 * kPi * s;
    const Vec3<double> axis{{std::sin(cone) * std::cos(phi), std::sin(cone) * std::sin(phi), std::cos(cone)}};
    return from_axis_angle(axis, theta_max * s);
  };
  Panel ball = ball_panel("Curves in the ball", view);
  std::vector<Quatd> a, b;
  for (int i = 0; i <= 200; ++i) {
    a.push_back(fixed_curve(i / 200.0));
    b.push_back(moving_curve(i / 200.0));
  }
  add_quat_curve(ball, a, view, palette::kSeries[0], 4.0f, "fixed-axis", HemisphereStyle::kTint);
  add_quat_curve(ball, b, view, palette::kSeries[1], 4.0f, "moving-axis", HemisphereStyle::kTint);
  const Quatd qa = fixed_curve(s_now), qb = moving_curve(s_now);
  ball.spheres.push_back(points({project(qa, view)}, palette::kSeries[0], 0.05f, "fixed-now"));
  ball.spheres.push_back(points({project(qb, view)}, palette::kSeries[1], 0.05f, "moving-now"));
  ball.labels.push_back(screen_label("about a fixed axis", 12, 12, palette::kSeries[0], 16));
  ball.labels.push_back(screen_label("about a moving axis", 12, 34, palette::kSeries[1], 16));

  // The frames they carry, in two rows at equal steps of the curve parameter.
  Panel frames;
  frames.title = "The frames they carry";
  frames.camera = camera_along_axis(1, 8.0f, 3.6f, true);
  frames.camera.eye = {{0.0f, -8.0f, 0.6f}};
  // Each row of frames has a lane below it where its object moves, clear of the frames' arrows.
  constexpr float kFixedZ = 1.35f, kMovingZ = -0.45f, kLane = 0.8f;
  const int count = 6;
  for (int i = 0; i < count; ++i) {
    const double s = double(i) / (count - 1);
    const float x = -2.75f + 5.5f * float(i) / float(count - 1);
    for (auto& m : frame_arrows(fixed_curve(s), {{x, 0, kFixedZ}}, 0.42f, 0.02f)) frames.meshes.push_back(std::move(m));
    for (auto& m : frame_arrows(moving_curve(s), {{x, 0, kMovingZ}}, 0.42f, 0.02f)) frames.meshes.push_back(std::move(m));
    frames.labels.push_back(label("s = " + fixed(s, 1), {{x, 0, kMovingZ - kLane - 0.55f}}, Anchor::kCenter, palette::kInk, 14));
  }
  const float xn = -2.75f + 5.5f * float(s_now);
  frames.meshes.push_back({transformed(aircraft_mesh(0.5f), fixed_curve(s_now), {{xn, 0, kFixedZ - kLane}}), {}, 0.45f, true,
                          "fixed-object"});
  frames.meshes.push_back({transformed(aircraft_mesh(0.5f), moving_curve(s_now), {{xn, 0, kMovingZ - kLane}}), {}, 0.45f, true,
                          "moving-object"});
  // Each row's name above it, from its first frame on: left of the rows it would leave the panel.
  frames.labels.push_back(label("fixed axis", {{-3.2f, 0, kFixedZ + 0.55f}}, Anchor::kRight, palette::kSeries[0], 15));
  frames.labels.push_back(label("moving axis", {{-3.2f, 0, kMovingZ + 0.55f}}, Anchor::kRight, palette::kSeries[1], 15));
  Figure f;
  f.panels = panels_of(std::move(ball), std::move(frames));
  f.panels[0].viewport = {0, 0, 0.42f, 1};
  f.panels[1].viewport = {0.42f, 0, 0.58f, 1};
  return f;
}

// The frames of a closed curve over two loops: the second is the first right-multiplied by the
// rotation the frame picked up going once around (holonomy, or the −1 of a sign flip).
std::vector<Quatd> twice_around(const FrameFamily<double>& family) {
  std::vector<Quatd> qs;
  for (const auto& fr : family.frames) qs.push_back(fr.q);
  const Quatd carry = conjugate(family.frames.front().q) * family.end_frame;
  for (const auto& fr : family.frames) qs.push_back(fr.q * carry);
  qs.push_back(family.end_frame * carry);
  return qs;
}

Figure torus_knot_frames(const Params& p, double time) {
  const S3View view = read_s3_view(p);
  const int pk = int(p.integer("p")), qk = int(p.integer("q"));
  const auto curve = make_torus_knot<double>(pk, qk, 1.0, 0.42);
  const CurveSamples<double> samples = sample_curve(*curve, std::size_t(p.integer("samples")));
  const FrameFamily<double> frenet = compute_frames(samples, FrameKind::kFrenet);
  const FrameFamily<double> transport = compute_frames(samples, FrameKind::kParallelTransport);
  const int glyph_count = int(p.integer("glyphs"));
  std::vector<std::size_t> glyphs;
  for (int i = 0; i < glyph_count; ++i)
    glyphs.push_back(std::size_t(i) * samples.position.size() / std::size_t(glyph_count));

  // The animation: one trip around the knot in the demo's loop, from `position` on.
  const double position = advance(p.number("position"), 1.0 / 12.0, time, 0, 1);
  const std::size_t now_index = std::min(samples.position.size() - 1, std::size_t(position * double(samples.position.size())));
  TubeStyle tube;
  tube.radius = 0.07f;
  tube.sides = 8;
  tube.color = Rgba{{0.82f, 0.82f, 0.86f, 1.0f}};
  auto knot_panel = [&](const std::string& title, const FrameFamily<double>& family, const std::string& tag) {
    Panel panel = orbit_panel(title, 1.55f, 0.3f, 0.9f);
    // The tube through at most 160 of the frames: finer is invisible and costs triangles.
    FrameFamily<double> coarse = family;
    const std::size_t step = std::max<std::size_t>(1, family.frames.size() / 160);
    coarse.frames.clear();
    for (std::size_t i = 0; i < family.frames.size(); i += step) coarse.frames.push_back(family.frames[i]);
    // Half-transparent: each T glyph runs along the centreline, inside the tube.
    panel.meshes.push_back({sweep_tube(coarse, tube), {}, 0.45f, true, tag + "-tube"});
    panel.meshes.push_back({frame_glyphs(family, glyphs, 0.32f, 0.014f, 6), {}, 1.0f, true, tag + "-frames"});
    // The frame now: larger, at the knot's point that the animation has reached.
    const auto& now = family.frames[now_index];
    for (auto& m : frame_arrows(now.q, to_f(now.position), 0.5f, 0.028f)) panel.meshes.push_back(std::move(m));
    panel.spheres.push_back(points({to_f(now.position)}, palette::kHighlight, 0.06f, tag + "-now"));
    return panel;
  };
  Panel a = knot_panel("Frenet frames (T, N, B)", frenet, "frenet");
  Panel b = knot_panel("Parallel-transport frames", transport, "transport");
  b.labels.push_back(screen_label("holonomy " + degrees(transport.holonomy, 1), 12, 12, palette::kInk, 16));
  Panel c = ball_panel("Their quaternion curves, twice around", view);
  // A wide, short panel: stand back a little so the ball's top (and q3) stays below the title.
  c.camera.eye = c.camera.target + (c.camera.eye - c.camera.target) * 1.15f;
  c.camera.half_height *= 1.15f;
  add_quat_curve(c, twice_around(frenet), view, palette::kSeries[0], 2.5f, "frenet-curve", HemisphereStyle::kTint);
  add_quat_curve(c, twice_around(transport), view, palette::kSeries[1], 2.5f, "transport-curve",
                 HemisphereStyle::kTint);
  // Where each frame now is on its quaternion curve (its first time around).
  const std::array<Quatd, 2> now_q{frenet.frames[now_index].q, transport.frames[now_index].q};
  c.spheres.push_back(points({project(now_q[0], view)}, palette::kSeries[0], 0.045f, "frenet-now"));
  c.spheres.push_back(points({project(now_q[1], view)}, palette::kSeries[1], 0.045f, "transport-now"));
  c.labels.push_back(screen_label("Frenet", 12, 12, palette::kSeries[0], 16));
  c.labels.push_back(screen_label("parallel transport", 12, 34, palette::kSeries[1], 16));
  Figure f;
  f.panels = panels_of(std::move(a), std::move(b), std::move(c));
  f.panels[0].viewport = {0, 0, 0.5f, 0.5f};
  f.panels[1].viewport = {0.5f, 0, 0.5f, 0.5f};
  f.panels[2].viewport = {0.25f, 0.5f, 0.5f, 0.5f};
  return f;
}

Figure joint_surface_demo(const Params& p, double time) {
  const S3View view = read_s3_view(p);
  const double range_a = p.number("alpha-range"), range_b = p.number("beta-range");
  const JointOrder order = p.choice("order") == "x-then-y" ? JointOrder::kXThenY : JointOrder::kYThenX;
  const QuatGrid<double> grid = joint_surface(-range_a, range_a, 41, -range_b, range_b, 41, order);
  Panel ball = ball_panel("The joint's surface in quaternion space", view);
  MeshItem surface{
      quaternion_surface_mesh(grid, view.polar ? SurfaceProjection::kStereographic : SurfaceProjection::kParallel),
      {},
      0.85f,
      true,
      "surface"};
  if (!view.hemisphere_colors) surface.mesh.colors.assign(surface.mesh.positions.size(), palette::kSeries[1]);
  ball.meshes.push_back(std::move(surface));
  const double phase = 2 * kPi * time / 10.0;
  const double alpha = range_a * std::sin(phase + p.number("phase")),
               beta = range_b * std::sin(2 * (phase + p.number("phase")));
  const Quatd q = joint_quaternion(alpha, beta, order);
  add_quat_points(ball, std::span<const Quatd>(&q, 1), view, palette::kHighlight, 0.05f, "joint-now");

  Panel arm = orbit_panel("The joint at \u03B1 = " + degrees(alpha) + ", \u03B2 = " + degrees(beta), 1.9f, 0.6f, 0.35f);
  arm.meshes.push_back({sphere_mesh({}, 0.1f, 24, 12, palette::kGuide), {}, 1.0f, true, "socket"});
  const Vec3<float> tip = to_f(rotate(q, Vec3<double>{{0, 0, 1}}));
  arm.meshes.push_back({arrow_mesh({}, tip, 0.04f, Rgba{{0.8f, 0.8f, 0.84f, 1.0f}}), {}, 1.0f, true, "arm"});
  for (auto& m : frame_arrows(q, tip, 0.45f, 0.018f)) arm.meshes.push_back(std::move(m));
  // The range: where the arm's tip can go, the image of the (α, β) rectangle's boundary.
  Polyline range;
  range.tag = "range";
  range.colors = {palette::kSeries[1]};
  range.widths = {2.0f};
  range.closed = true;
  const int side = 60;
  for (int k = 0; k < 4 * side; ++k) {
    const int e = k / side;
    const double u = double(k % side) / side, w = 2 * u - 1;
    const double ra = e == 0 ? w : e == 1 ? 1 : e == 2 ? -w : -1, rb = e == 0 ? -1 : e == 1 ? w : e == 2 ? 1 : -w;
    range.points.push_back(to_f(rotate(joint_quaternion(ra * range_a, rb * range_b, order), Vec3<double>{{0, 0, 1}})));
  }
  arm.lines.push_back(std::move(range));
  arm.lines.push_back(segment({}, {{0, 0, 1.2f}}, palette::kGuide, 1.5f, true));
  arm.labels.push_back(screen_label("the arm's range", 12, 12, palette::kSeries[1], 16));
  Figure f;
  f.panels = panels_of(std::move(ball), std::move(arm));
  layout_row(f);
  return f;
}

Figure gimbal_lock(const Params& p, double time) {
  const S3View view = read_s3_view(p);
  const double yaw = advance(p.number("yaw"), 2 * kPi / 12.0, time, -kPi, kPi);
  const double pitch = p.number("pitch"), roll = p.number("roll");
  const EulerSequence zyx = EulerSequence::parse("ZYX");
  const Quatd q = from_euler(zyx, Vec3<double>{{yaw, pitch, roll}});
  const Quatd q_yaw = from_euler(zyx, Vec3<double>{{yaw, 0, 0}});
  const Quatd q_pitch = from_euler(zyx, Vec3<double>{{yaw, pitch, 0}});
  const bool locked = std::abs(std::abs(pitch) - kPi / 2) < 1e-3;

  Panel gimbal =
      orbit_panel(locked ? "Gimbal lock: the yaw and roll axes coincide" : "Gimbal: yaw (z), pitch (y), roll (x)",
                  1.35f, 0.9f, 0.35f);
  const Vec3<float> yaw_axis{{0, 0, 1}};
  const Vec3<float> pitch_axis = to_f(rotate(q_yaw, Vec3<double>{{0, 1, 0}}));
  const Vec3<float> roll_axis = to_f(rotate(q_pitch, Vec3<double>{{1, 0, 0}}));
  gimbal.meshes.push_back({ring_mesh({}, pitch_axis, 1.15f, 0.035f, palette::kAxisZ), {}, 1.0f, true, "yaw-ring"});
  gimbal.meshes.push_back({ring_mesh({}, roll_axis, 0.98f, 0.035f, palette::kAxisY), {}, 1.0f, true, "pitch-ring"});
  gimbal.meshes.push_back({ring_mesh({}, to_f(rotate(q, Vec3<double>{{0, 0, 1}})), 0.82f, 0.035f, palette::kAxisX),
                           {},
                           1.0f,
                           true,
                           "roll-ring"});
  gimbal.lines.push_back(segment(yaw_axis * -1.4f, yaw_axis * 1.4f, palette::kAxisZ, 3.0f, false, "yaw-axis"));
  gimbal.lines.push_back(segment(pitch_axis * -1.3f, pitch_axis * 1.3f, palette::kAxisY, 3.0f, false, "pitch-axis"));
  gimbal.lines.push_back(segment(roll_axis * -1.2f, roll_axis * 1.2f, palette::kAxisX, 3.0f, true, "roll-axis"));
  gimbal.meshes.push_back({transformed(aircraft_mesh(1.1f), q), {}, 1.0f, true, "object"});
  gimbal.labels.push_back(screen_label("yaw " + degrees(yaw) + "  pitch " + degrees(pitch) + "  roll " + degrees(roll),
                                       12, 12, palette::kInk, 16));

  // Each Euler angle varied alone, and the quaternion's third direction at q.
  Panel ball =
      ball_panel(locked ? "Two Euler angles move q along one circle" : "q as each Euler angle varies", view, 1.9f);
  std::vector<Quatd> by_yaw, by_roll, by_pitch, free_turn;
  // At pitch ±90° the angular velocities Euler rates reach are z and the pitch axis; the
  // turn about their common perpendicular is the one they lose.
  const Vec3<double> lost = normalized(cross(Vec3<double>{{0, 0, 1}}, rotate(q_yaw, Vec3<double>{{0, 1, 0}})));
  for (int i = 0; i <= 120; ++i) {
    const double d = (i / 120.0 - 0.5) * 2 * kPi / 3;
    by_yaw.push_back(from_euler(zyx, Vec3<double>{{yaw + d, pitch, roll}}));
    by_pitch.push_back(from_euler(zyx, Vec3<double>{{yaw, pitch + d, roll}}));
    by_roll.push_back(from_euler(zyx, Vec3<double>{{yaw, pitch, roll + d}}));
    free_turn.push_back(from_axis_angle(lost, d) * q);
  }
  const S3View plain{view.polar, false, view.show_ball};
  add_quat_curve(ball, by_yaw, plain, palette::kAxisZ, 6.0f, "vary-yaw");
  add_quat_curve(ball, by_roll, plain, palette::kAxisX, 3.0f, "vary-roll");
  add_quat_curve(ball, by_pitch, plain, palette::kAxisY, 3.0f, "vary-pitch");
  add_quat_curve(ball, free_turn, plain, palette::kHighlight, 2.5f, "quaternion-direction");
  add_quat_points(ball, std::span<const Quatd>(&q, 1), view, palette::kInk, 0.045f, "q");
  const char* lines[] = {"vary yaw", "vary pitch", "vary roll", "a turn Euler angles cannot start"};
  const Rgba colors[] = {palette::kAxisZ, palette::kAxisY, palette::kAxisX, palette::kHighlight};
  for (int k = 0; k < 4; ++k) {
    ball.labels.push_back(screen_label(lines[k], 12, 12.0f + 22.0f * float(k), colors[k], 16));
  }
  Figure f;
  f.panels = panels_of(std::move(gimbal), std::move(ball));
  layout_row(f);
  return f;
}

}  // namespace

void register_frame_demos(std::vector<Demo>& out) {
  out.push_back(
      {"growing-quaternion", "The growing quaternion",
       "q = (cos θ/2, n̂ sin θ/2) as θ runs from 0 to 4π: the vector part grows along n̂ from the identity "
       "at the origin to the boundary of the ball at θ = π, comes back through the southern hemisphere and "
       "returns at 4π; beside it, the rotated frame it represents.",
       "Quaternion Frames (Demo: Growing Quaternion)",
       with_s3_view({ParamSpec::number("theta", 0, 4 * kPi, 1.5 * kPi, "the angle θ where the animation starts"),
                     ParamSpec::number("axis-azimuth", -kPi, kPi, 0.5, "the axis n̂'s azimuth, radians"),
                     ParamSpec::number("axis-elevation", -kPi / 2, kPi / 2, 0.5, "the axis n̂'s elevation, radians"),
                     ParamSpec::toggle("trail", true, "draw q's path from the identity"),
                     ParamSpec::toggle("show-object", true, "draw the rotated object in the frame")}),
       16.0, 0.0, growing_quaternion});
  out.push_back({"simple-curves", "Simple quaternion curves",
                 "A rotation about a fixed axis is a straight line through the origin of the ball; about a moving "
                 "axis it curves. Beside them, the frames the two curves carry.",
                 "Quaternion Curves (Demo: Simple Quaternion Curves)",
                 with_s3_view({ParamSpec::number("max-angle", 0.1, 2 * kPi, 0.9 * kPi, "the rotation angle at the end"),
                               ParamSpec::number("cone-angle", 0, kPi / 2, 0.6, "the moving axis's angle from z"),
                               ParamSpec::number("position", 0, 1, 0.7, "where on the curves the current frame is")}),
                 8.0, 0.0, simple_curves});
  out.push_back({"torus-knot-frames", "Frames of a torus knot",
                 "A (p, q) torus knot as a tube with its Frenet frames and its parallel-transport frames (the stripe "
                 "shows the twist), and both frame families' quaternion curves in the ball, followed twice around; the "
                 "large frame travels along the knot and its quaternion along each curve.",
                 "Quaternion Curves: Frenet and parallel-transport frames (Hanson & Ma 1995)",
                 with_s3_view({ParamSpec::integer("p", 1, 7, 2, "times around the torus's axis"),
                               ParamSpec::integer("q", 1, 9, 3, "times around the torus's tube"),
                               ParamSpec::integer("samples", 64, 4000, 400, "samples along the knot"),
                               ParamSpec::integer("glyphs", 0, 120, 30, "how many frames to draw as arrows"),
                               ParamSpec::number("position", 0, 1, 0.3,
                                                 "where along the knot the moving frame starts (a fraction of the loop)")}),
                 12.0, 0.0, torus_knot_frames});
  out.push_back(
      {"joint-surface", "The surface of a two-degree-of-freedom joint",
       "q(α, β) = exp(α/2 x̂) exp(β/2 ŷ): all the orientations a joint with two rotation axes can take, a "
       "surface in quaternion space; the point follows the joint's current pose.",
       "Quaternion Surfaces: a joint's range",
       with_s3_view({ParamSpec::number("alpha-range", 0.1, kPi, 1.4, "α runs over ±this, radians"),
                     ParamSpec::number("beta-range", 0.1, kPi, 1.0, "β runs over ±this, radians"),
                     ParamSpec::choice("order", {"x-then-y", "y-then-x"}, "x-then-y", "which rotation comes first"),
                     ParamSpec::number("phase", 0, 2 * kPi, 2.2, "where the animated pose starts")}),
       10.0, 0.0, joint_surface_demo});
  out.push_back(
      {"gimbal-lock", "Gimbal lock",
       "Yaw–pitch–roll Euler angles lose a degree of freedom at pitch ±90°: the yaw and roll axes line up "
       "and varying either moves q along the same circle, while a quaternion can turn in every direction "
       "from any orientation — the reason for Shoemake's choice of quaternions.",
       "Why quaternions: Euler angles and gimbal lock",
       with_s3_view({ParamSpec::number("yaw", -kPi, kPi, 0.5, "rotation about z, radians"),
                     ParamSpec::number("pitch", -kPi / 2, kPi / 2, kPi / 2, "rotation about the new y, radians"),
                     ParamSpec::number("roll", -kPi, kPi, 0.3, "rotation about the newest x, radians")}),
       12.0, 0.0, gimbal_lock});
}

}  // namespace qv::demos::detail
