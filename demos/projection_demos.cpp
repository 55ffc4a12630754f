// The spherical projection trick (the notes' S^1, S^2 and S^3 figures), the north/south
// ambiguity, and the polar (stereographic) projection that removes it.

#include <cmath>
#include <numbers>

#include "common.hpp"
#include "quatviz/core/rotation.hpp"
#include "registry.hpp"

namespace qv::demos::detail {

namespace {

constexpr double kPi = std::numbers::pi;

// The S^1 figures are drawn with q1 horizontal (x) and q0 vertical (y).
Vec3<float> s1_point(double q0, double q1) { return {{float(q1), float(q0), 0.0f}}; }

Figure s1_projection(const Params& p, double time) {
  const double a = advance(p.number("angle"), 2 * kPi / 12.0, time, -kPi, kPi);
  const double q0 = std::cos(a), q1 = std::sin(a);
  Panel panel = plane_panel("A point of S^1 and its projection q1", {{0.0f, 0.05f}}, 1.45f);
  panel.lines.push_back(circle_line({}, {{0, 0, 1}}, 1.0f, palette::kGuide, 1.5f));
  panel.lines.push_back(segment({{-1.0f, 0, 0}}, {{1.0f, 0, 0}}, palette::kInk, 5.0f, false, "projection-interval"));
  panel.lines.push_back(segment({{-1.3f, 0, 0}}, {{1.3f, 0, 0}}, palette::kGuide, 1.0f));
  panel.lines.push_back(segment({{0, -1.3f, 0}}, {{0, 1.3f, 0}}, palette::kGuide, 1.0f));
  panel.labels.push_back(label("q1", {{1.3f, 0, 0}}, Anchor::kRight));
  // Beside the axis' tip, not above it, where the title band would meet it at small sizes.
  panel.labels.push_back(label("q0", {{0, 1.27f, 0}}, Anchor::kRight));
  const Rgba c = hemisphere_color(q0);
  panel.lines.push_back(segment(s1_point(q0, q1), s1_point(0, q1), palette::kGuide, 2.0f, true, "drop"));
  panel.spheres.push_back(points({s1_point(q0, q1)}, c, 0.055f, "point"));
  panel.spheres.push_back(points({s1_point(0, q1)}, palette::kHighlight, 0.045f, "projection"));
  // Below the interval's thick line, beside the drop line on the side toward the centre, clear of
  // the projected point, the line and the drop.
  const float side = q1 >= 0 ? -0.06f : 0.06f;
  panel.labels.push_back(label("q1 = " + fixed(q1), s1_point(0, q1) + Vec3<float>{{side, -0.09f, 0}},
                               q1 >= 0 ? Anchor::kLeft : Anchor::kRight, palette::kHighlight));
  const std::string sign = q0 >= 0 ? "+" : "\u2212";
  panel.labels.push_back(label("q0 = " + sign + "\u221A(1 \u2212 q1\u00B2) = " + fixed(q0), s1_point(q0, q1) * 1.12f,
                               q1 >= 0 ? Anchor::kRight : Anchor::kLeft, c));
  if (p.toggle("show-mirror")) {
    const Rgba m = hemisphere_color(-q0);
    panel.lines.push_back(segment(s1_point(-q0, q1), s1_point(0, q1), palette::kGuide, 1.5f, true));
    Spheres mirror = points({s1_point(-q0, q1)}, m, 0.045f, "mirror");
    panel.spheres.push_back(mirror);
    panel.labels.push_back(label(q0 >= 0 ? "lower: same q1" : "upper: same q1", s1_point(-q0, q1) * 1.12f,
                                 q1 >= 0 ? Anchor::kRight : Anchor::kLeft, m));
  }
  panel.labels.push_back(label("upper (q0 \u2265 0)", {{-1.4f, 1.2f, 0}}, Anchor::kRight, palette::kNorth, 16));
  panel.labels.push_back(label("lower (q0 < 0)", {{-1.4f, -1.2f, 0}}, Anchor::kRight, palette::kSouth, 16));
  Figure f;
  f.panels.push_back(std::move(panel));
  return f;
}

// S^2 drawn with q0 vertical (z) over the (q1, q2) disk.
Vec3<float> s2_point(double q0, double q1, double q2) { return {{float(q1), float(q2), float(q0)}}; }

Figure s2_projection(const Params& p, double time) {
  const double lat = p.number("latitude");
  const double lon = advance(p.number("longitude"), 2 * kPi / 12.0, time, -kPi, kPi);
  const double q0 = std::sin(lat), q1 = std::cos(lat) * std::cos(lon), q2 = std::cos(lat) * std::sin(lon);
  Panel sphere = orbit_panel("S^2 over the (q1, q2) disk, q0 up", 1.35f, 0.5f, 0.35f);
  ReferenceSphere s2;
  s2.tag = "s2";
  sphere.references.push_back(s2);
  MeshItem disk{disk_mesh({}, {{0, 0, 1}}, 1.0f, Rgba{{0.95f, 0.85f, 0.55f, 1.0f}}), {}, 0.35f, false, "disk"};
  sphere.meshes.push_back(std::move(disk));
  const Vec3<float> north = s2_point(q0, q1, q2), south = s2_point(-q0, q1, q2), flat = s2_point(0, q1, q2);
  sphere.lines.push_back(segment(north, south, palette::kGuide, 2.0f, true, "drop"));
  sphere.spheres.push_back(points({north}, hemisphere_color(q0), 0.05f, "point"));
  if (p.toggle("show-mirror")) sphere.spheres.push_back(points({south}, hemisphere_color(-q0), 0.045f, "mirror"));
  sphere.spheres.push_back(points({flat}, palette::kHighlight, 0.04f, "projection"));
  sphere.labels.push_back(label("q0", {{0, 0, 1.25f}}, Anchor::kAbove));
  // The hemisphere labels sit a point's radius off their points (above the upper, below the lower).
  const Vec3<float> lift{{0, 0, 0.07f}};
  const bool up = q0 >= 0;
  sphere.labels.push_back(label(up ? "north" : "south", up ? north + lift : north - lift, up ? Anchor::kAbove : Anchor::kBelow,
                                hemisphere_color(q0)));
  if (p.toggle("show-mirror"))
    sphere.labels.push_back(label(up ? "south" : "north", up ? south - lift : south + lift, up ? Anchor::kBelow : Anchor::kAbove,
                                  hemisphere_color(-q0)));

  Panel top = plane_panel("The projection: (q1, q2) in the unit disk", {}, 1.35f);
  top.meshes.push_back({disk_mesh({}, {{0, 0, 1}}, 1.0f, Rgba{{0.98f, 0.93f, 0.78f, 1.0f}}), {}, 1.0f, false, "disk"});
  top.lines.push_back(circle_line({}, {{0, 0, 1}}, 1.0f, palette::kInk, 2.0f));
  top.lines.push_back(segment({{-1.2f, 0, 0.01f}}, {{1.2f, 0, 0.01f}}, palette::kGuide, 1.0f));
  top.lines.push_back(segment({{0, -1.2f, 0.01f}}, {{0, 1.2f, 0.01f}}, palette::kGuide, 1.0f));
  top.labels.push_back(label("q1", {{1.2f, 0, 0}}, Anchor::kRight));
  top.labels.push_back(label("q2", {{0, 1.2f, 0}}, Anchor::kAbove));
  top.spheres.push_back(points({{{float(q1), float(q2), 0.02f}}}, palette::kHighlight, 0.05f, "projection"));
  top.labels.push_back(label("q0 = \u00B1\u221A(1 \u2212 q1\u00B2 \u2212 q2\u00B2) = \u00B1" + fixed(std::abs(q0)),
                             {{float(q1), float(q2) - 0.08f, 0}}, Anchor::kBelow, palette::kInk, 16));
  Figure f;
  f.panels = panels_of(std::move(sphere), std::move(top));
  layout_row(f);
  return f;
}

Figure s3_projection(const Params& p, double time) {
  const S3View view = read_s3_view(p);
  const Vec3<double> n = axis_from_angles(p.number("axis-azimuth"), p.number("axis-elevation"));
  const double theta = advance(p.number("theta"), 4 * kPi / 16.0, time, 0, 4 * kPi);
  const Quatd q = from_axis_angle(n, theta);
  Panel ball = ball_panel(view.polar ? "S^3 by the polar projection" : "S^3 in the solid ball by q\u20D7", view);
  std::vector<Quatd> orbit;
  for (int i = 0; i <= 400; ++i) {
    const double t = 4 * kPi * i / 400.0;
    orbit.push_back(from_axis_angle(n, t));
  }
  add_quat_curve(ball, orbit, view, palette::kGuide, 1.5f, "orbit");
  ball.lines.push_back(segment({}, project(q, view), palette::kGuide, 1.5f, true, "radius"));
  add_quat_points(ball, std::span<const Quatd>(&q, 1), view, palette::kHighlight, 0.06f, "point");
  // The depth cue: a drop line from the point to the q1q2 plane and its foot there, so a point
  // inside the ball reads as inside it, not on its front or back.
  const Vec3<float> at = project(q, view), foot{{at[0], at[1], 0.0f}};
  if (!view.polar && std::abs(at[2]) > 1e-3f) {
    ball.lines.push_back(segment(at, foot, palette::kHighlight, 1.5f, true, "drop-line"));
    ball.lines.push_back(segment({}, foot, palette::kGuide, 1.0f, true, "foot-radius"));
    ball.spheres.push_back(points({foot}, palette::kGuide, 0.025f, "foot"));
  }
  // A southern point's polar image lies outside the unit sphere: the view widens to it, and
  // past the clip radius it is drawn at the edge with an arrow and its distance.
  fit_polar_view(ball, view, polar_radius(q));
  mark_beyond_clip(ball, q, view);
  ball.labels.push_back(
      screen_label("q = (" + fixed(q.w) + ", " + fixed(q.x) + ", " + fixed(q.y) + ", " + fixed(q.z) + ")", 12, 12,
                   point_color(q, view, palette::kInk), 17, "components"));
  ball.labels.push_back(
      screen_label(q.w >= 0 ? "north: q0 \u2265 0" : "south: q0 < 0", 12, 36, hemisphere_color(q.w), 17));

  // Seen from nearer the y axis than the other panels, so that the y axis and its name stand
  // clear of n̂ at the default axis.
  Panel frame = orbit_panel("The rotation it is: " + degrees(theta) + " about n\u0302", 1.3f, 1.1f);
  add_axes(frame, 1.0f, {"x", "y", "z"}, 1.0f);
  for (auto& m : frame_arrows(q, {}, 0.9f, 0.03f)) frame.meshes.push_back(std::move(m));
  frame.meshes.push_back(
      {arrow_mesh(to_f(n) * -1.15f, to_f(n) * 2.3f, 0.012f, palette::kHighlight), {}, 1.0f, true, "axis"});
  frame.labels.push_back(label("n\u0302", to_f(n) * 1.2f, Anchor::kAbove, palette::kHighlight));
  Figure f;
  f.panels = panels_of(std::move(ball), std::move(frame));
  layout_row(f);
  return f;
}

Figure ambiguity(const Params& p, double time) {
  const double h = p.number("height"), direction = p.number("direction");
  const double r = std::sqrt(std::max(0.0, 1 - h * h));
  const Vec3<float> flat{{float(r * std::cos(direction)), float(r * std::sin(direction)), 0.0f}};
  Panel vectors = orbit_panel("(h, q\u20D7) and (\u2212h, q\u20D7) share one projection", 1.35f, 0.5f, 0.3f);
  vectors.references.push_back(ReferenceSphere{});
  vectors.meshes.push_back(
      {disk_mesh({}, {{0, 0, 1}}, 1.0f, Rgba{{0.95f, 0.85f, 0.55f, 1.0f}}), {}, 0.35f, false, "disk"});
  const Vec3<float> north = flat + Vec3<float>{{0, 0, float(h)}}, south = flat - Vec3<float>{{0, 0, float(h)}};
  vectors.meshes.push_back({arrow_mesh({}, north, 0.025f, palette::kNorth), {}, 1.0f, true, "north-vector"});
  vectors.meshes.push_back({arrow_mesh({}, south, 0.025f, palette::kSouth), {}, 1.0f, true, "south-vector"});
  vectors.lines.push_back(segment(north, south, palette::kGuide, 2.0f, true));
  vectors.spheres.push_back(points({flat}, palette::kHighlight, 0.045f, "projection"));
  vectors.labels.push_back(label("(h, q\u20D7)", north, Anchor::kAbove, palette::kNorth));
  vectors.labels.push_back(label("(\u2212h, q\u20D7)", south, Anchor::kBelow, palette::kSouth));
  vectors.labels.push_back(point_label(vectors, "q\u20D7", flat, 0.045f, Anchor::kRight, palette::kHighlight));

  // A great circle through both poles: its projection runs back and forth along one diameter.
  const S3View view{false, true, true};
  Panel orbit = orbit_panel("An orbit through both poles projects to a line", 1.35f, 0.5f, 0.3f);
  orbit.references.push_back(ReferenceSphere{});
  const Vec3<float> u{{float(std::cos(direction)), float(std::sin(direction)), 0.0f}};
  Polyline circle;
  circle.colors.clear();
  for (int i = 0; i < 256; ++i) {
    const double s = 2 * kPi * i / 256.0;
    circle.points.push_back(u * float(std::sin(s)) + Vec3<float>{{0, 0, float(std::cos(s))}});
    circle.colors.push_back(hemisphere_color(std::cos(s)));
  }
  circle.closed = true;
  circle.widths = {3.0f};
  circle.tag = "orbit";
  orbit.lines.push_back(circle);
  orbit.lines.push_back(segment(u * -1.0f, u, palette::kHighlight, 4.0f, false, "orbit-projection"));
  const double s = advance(p.number("orbit-phase"), 2 * kPi / 8.0, time, 0, 2 * kPi);
  const Vec3<float> on = u * float(std::sin(s)) + Vec3<float>{{0, 0, float(std::cos(s))}};
  orbit.spheres.push_back(points({on}, hemisphere_color(std::cos(s)), 0.05f, "moving"));
  orbit.spheres.push_back(points({u * float(std::sin(s))}, palette::kHighlight, 0.04f, "moving-projection"));
  orbit.lines.push_back(segment(on, u * float(std::sin(s)), palette::kGuide, 1.5f, true));
  orbit.labels.push_back(screen_label(std::cos(s) >= 0 ? "north half: outward" : "south half: back along the line", 12,
                                      12, hemisphere_color(std::cos(s)), 16));
  (void)view;
  Figure f;
  f.panels = panels_of(std::move(vectors), std::move(orbit));
  layout_row(f);
  return f;
}

Figure polar_projection(const Params& p, double time) {
  const int rays = int(p.integer("rays"));
  const double phase = advance(p.number("phase"), 2 * kPi / 20.0, time, 0, 2 * kPi);
  // S^1: from the south pole (q0 = −1) through each point to the line q0 = 0.
  Panel s1 = plane_panel("S^1: x = q1 / (1 + q0), the south pole to \u221E", {{0.0f, 0.0f}}, 1.9f);
  s1.lines.push_back(circle_line({}, {{0, 0, 1}}, 1.0f, palette::kGuide, 2.0f));
  s1.lines.push_back(segment({{-3.2f, 0, 0}}, {{3.2f, 0, 0}}, palette::kInk, 1.5f, false, "line"));
  s1.lines.back().unbounded = true;  // the image line runs on to ∞ past the view
  const Vec3<float> pole = s1_point(-1, 0);
  s1.spheres.push_back(points({pole}, palette::kInk, 0.05f, "south-pole"));
  s1.labels.push_back(point_label(s1, "south pole \u2192 \u221E", pole, 0.05f, Anchor::kBelow));
  Spheres on_circle, on_line;
  on_circle.tag = "circle-points";
  on_line.tag = "line-points";
  on_line.unbounded = true;  // images of points near the south pole, far along the line
  on_circle.colors.clear();
  on_line.colors.clear();
  on_circle.radii = on_line.radii = {0.04f};
  for (int i = 0; i < rays; ++i) {
    const double a = phase + 2 * kPi * (i + 0.5) / rays;
    const double q0 = std::cos(a), q1 = std::sin(a);
    if (q0 < -0.985) continue;  // the image is off the figure
    const double x = q1 / (1 + q0);
    const Rgba c = hemisphere_color(q0);
    const Vec3<float> image{{float(std::clamp(x, -3.2, 3.2)), 0.0f, 0.0f}};
    s1.lines.push_back(segment(pole, std::abs(x) > 3.2 ? image : (q0 >= 0 ? s1_point(q0, q1) : image),
                               Rgba{{c[0], c[1], c[2], 0.55f}}, 1.2f));
    s1.lines.back().unbounded = true;  // rays near the south pole meet the line far out
    on_circle.centers.push_back(s1_point(q0, q1));
    on_circle.colors.push_back(c);
    if (std::abs(x) <= 3.2) {
      on_line.centers.push_back(image);
      on_line.colors.push_back(c);
    }
  }
  s1.spheres.push_back(on_circle);
  if (!on_line.centers.empty()) s1.spheres.push_back(on_line);
  s1.labels.push_back(
      label("north \u2192 inside (\u22121, 1)", {{-1.85f, 1.55f, 0}}, Anchor::kRight, palette::kNorth, 16));
  s1.labels.push_back(label("south \u2192 outside", {{-1.85f, 1.3f, 0}}, Anchor::kRight, palette::kSouth, 16));

  // S^2: circles of latitude map to concentric circles; the equator to the unit circle.
  Panel s2 = orbit_panel("S^2: the plane image, north inside the unit circle", 1.8f, 0.5f, 0.45f);
  s2.references.push_back(ReferenceSphere{});
  for (double lat : {-0.9, -0.6, -0.3, 0.0, 0.3, 0.6, 0.9}) {
    const Rgba c = lat == 0 ? palette::kInk : hemisphere_color(lat);
    const float z = float(std::sin(lat)), rr = float(std::cos(lat));
    s2.lines.push_back(circle_line({{0, 0, z}}, {{0, 0, 1}}, rr, Rgba{{c[0], c[1], c[2], 0.6f}}, 1.2f));
    const float image = rr / (1 + z);
    if (image < 2.4f) {
      Polyline flat = circle_line({}, {{0, 0, 1}}, image, c, 2.8f);
      flat.tag = "latitude-image";
      flat.unbounded = true;  // southern latitudes' images grow toward ∞
      s2.lines.push_back(flat);
    }
  }
  s2.spheres.push_back(points({{{0, 0, -1}}}, palette::kInk, 0.05f, "south-pole"));
  for (int i = 0; i < 3; ++i) {
    const double a = phase + 2 * kPi * i / 3.0, lat = 0.45;
    const Vec3<float> on{
        {float(std::cos(lat) * std::cos(a)), float(std::cos(lat) * std::sin(a)), float(std::sin(lat))}};
    const Vec3<float> image = Vec3<float>{{on[0], on[1], 0}} / (1 + on[2]);
    s2.lines.push_back(segment({{0, 0, -1}}, on, palette::kGuide, 1.2f, true));
    s2.spheres.push_back(points({on}, palette::kNorth, 0.04f));
    s2.spheres.push_back(points({image}, palette::kHighlight, 0.035f));
  }
  Figure f;
  f.panels = panels_of(std::move(s1), std::move(s2));
  layout_row(f);
  return f;
}

// Orbits of S^3 (great circles cos s · a + sin s · b) for the s3-display figure.
std::vector<std::vector<Quatd>> display_orbits(int count, double tilt) {
  std::vector<std::vector<Quatd>> out;
  for (int k = 0; k < count; ++k) {
    const double phi = kPi * k / count;
    // a and b orthonormal in R^4, each orbit passing through both hemispheres.
    const Quatd a =
        normalized(Quatd{std::cos(tilt), std::sin(tilt) * std::cos(phi), std::sin(tilt) * std::sin(phi), 0.0});
    Quatd b{0.0, -std::sin(phi) * 0.6, std::cos(phi) * 0.6, 0.8};
    b = normalized(b - a * dot(a, b));
    std::vector<Quatd> qs;
    for (int i = 0; i <= 360; ++i) {
      const double s = 2 * kPi * i / 360.0;
      qs.push_back(a * std::cos(s) + b * std::sin(s));
    }
    out.push_back(std::move(qs));
  }
  return out;
}

Figure s3_display(const Params& p, double time) {
  const double theta = advance(p.number("theta"), 4 * kPi / 16.0, time, 0, 4 * kPi);
  const Vec3<double> n = axis_from_angles(0.7, 0.5);
  const Quatd q = from_axis_angle(n, theta);
  const S3View parallel{false, true, p.toggle("show-ball")};
  S3View polar = parallel;
  polar.polar = true;

  Panel a = ball_panel("(a) a point by its vector part", parallel);
  a.lines.push_back(segment({}, project(q, parallel), palette::kGuide, 1.5f, true));
  add_quat_points(a, std::span<const Quatd>(&q, 1), parallel, palette::kHighlight, 0.06f, "point");

  const auto orbits = display_orbits(int(p.integer("orbits")), p.number("tilt"));
  Panel b = ball_panel("(b) orbits through north and south", parallel);
  Panel c = ball_panel("(c) polar: north at 0, south at \u221E", polar);
  for (std::size_t k = 0; k < orbits.size(); ++k) {
    add_quat_curve(b, orbits[k], parallel, palette::kSeries[k % 7], 3.0f, "orbit-" + std::to_string(k),
                   HemisphereStyle::kTint);
    add_quat_curve(c, orbits[k], polar, palette::kSeries[k % 7], 3.0f, "orbit-" + std::to_string(k),
                   HemisphereStyle::kTint);
  }
  // In the polar view the orbits pass through the south pole, at ∞: they leave the panel.
  for (Polyline& l : c.lines)
    if (l.tag.rfind("orbit-", 0) == 0) l.unbounded = true;
  c.spheres.push_back(points({{{0, 0, 0}}}, palette::kNorth, 0.05f, "north-pole"));
  c.labels.push_back(point_label(c, "north pole", {{0, 0, 0}}, 0.05f, Anchor::kBelow, palette::kNorth, 15));
  Figure f;
  f.panels = panels_of(std::move(a), std::move(b), std::move(c));
  layout_row(f);
  return f;
}

}  // namespace

void register_projection_demos(std::vector<Demo>& out) {
  out.push_back({"s1-projection",
                 "2D unit vector projection",
                 "A point (q0, q1) of the unit circle S^1 is shown by q1 alone, in the interval [-1, 1]; q0 = "
                 "±√(1 − q1²) is inferred, up to the upper/lower ambiguity.",
                 "The Spherical Projection Trick: S^1 (Demo: 2D Unit Vector Projection)",
                 {ParamSpec::number("angle", -kPi, kPi, 0.9, "the point's angle from the q0 axis, radians"),
                  ParamSpec::toggle("show-mirror", true, "show the point of the other half with the same q1")},
                 12.0,
                 0.0,
                 s1_projection});
  out.push_back({"s2-projection",
                 "3D unit vector projection",
                 "A point of S^2 is shown by its projection (q1, q2) into the unit disk; the north and south points "
                 "(±q0, q1, q2) share it.",
                 "The Spherical Projection Trick: S^2",
                 {ParamSpec::number("latitude", -kPi / 2, kPi / 2, 0.6, "the point's latitude above the disk, radians"),
                  ParamSpec::number("longitude", -kPi, kPi, 0.7, "the point's longitude, radians"),
                  ParamSpec::toggle("show-mirror", true, "show the point of the other hemisphere")},
                 12.0,
                 0.0,
                 s2_projection});
  auto s3_params = s3_view_params();
  s3_params.insert(s3_params.begin(),
                   {ParamSpec::number("theta", 0, 4 * kPi, 2.2, "the rotation angle θ of q = (cos θ/2, n̂ sin θ/2)"),
                    ParamSpec::number("axis-azimuth", -kPi, kPi, 0.6, "the axis n̂'s azimuth, radians"),
                    ParamSpec::number("axis-elevation", -kPi / 2, kPi / 2, 0.45, "the axis n̂'s elevation, radians")});
  out.push_back({"s3-projection", "4D unit vector projection",
                 "A unit quaternion, a point of S^3, shown in the solid ball by its vector part q⃗; the colour says "
                 "which hemisphere (the sign of q0) it is in. Beside it, the rotation it represents.",
                 "The Spherical Projection Trick: S^3 (Demo: 4D Unit Vector Projection)", s3_params, 16.0, 0.0,
                 s3_projection});
  out.push_back({"ambiguity",
                 "The north/south ambiguity",
                 "The vectors (h, q⃗) and (−h, q⃗) have one projection; an orbit through both poles projects to a "
                 "diameter that its projection runs along, out and back again.",
                 "The Spherical Projection Trick: the ambiguity",
                 {ParamSpec::number("height", 0, 1, 0.6, "h, the q0 of the northern vector"),
                  ParamSpec::number("direction", -kPi, kPi, 0.8, "the direction of q⃗ in the disk, radians"),
                  ParamSpec::number("orbit-phase", 0, 2 * kPi, 2.2, "where the moving point is on the orbit")},
                 8.0,
                 0.0,
                 ambiguity});
  out.push_back({"polar-projection",
                 "The polar projection",
                 "Projecting from the south pole onto the equatorial plane (x = q⃗ / (1 + q0)) removes the ambiguity: "
                 "the northern hemisphere lands inside the unit circle, the southern outside, the south pole at "
                 "infinity.",
                 "Polar Projection",
                 {ParamSpec::integer("rays", 3, 48, 14, "how many points of S^1 to project"),
                  ParamSpec::number("phase", 0, 2 * kPi, 0.0, "turns the projected points around the circle")},
                 20.0,
                 0.0,
                 polar_projection});
  out.push_back({"s3-display",
                 "Displaying S^3",
                 "(a) A point of S^3 by its vector part; (b) orbits through the northern and southern hemispheres, "
                 "coloured by hemisphere; (c) the same orbits by the polar projection, the north pole at the origin "
                 "and the south pole at infinity.",
                 "Visualizing S^3: the three displays",
                 {ParamSpec::number("theta", 0, 4 * kPi, 2.0, "the rotation angle of the point in (a)"),
                  ParamSpec::integer("orbits", 1, 6, 3, "how many orbits (great circles) to draw"),
                  ParamSpec::number("tilt", 0, kPi / 2, 0.9, "how far the orbits lean from the poles"),
                  ParamSpec::toggle("show-ball", true, "draw the translucent reference ball")},
                 16.0,
                 0.0,
                 s3_display});
}

}  // namespace qv::demos::detail
