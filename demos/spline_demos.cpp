// Interpolation: de Casteljau's iterated construction, Schlag's Bezier / Catmull-Rom / uniform
// B-spline in the plane, on S^2 and on S^3, the exponential-map Catmull-Rom, and keyframe
// animation with any scheme and space.

#include <cmath>
#include <iterator>
#include <numbers>
#include <optional>

#include "common.hpp"
#include "quatviz/core/compiled_curve.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/interpolators.hpp"
#include "quatviz/core/quat_curve.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/sphere.hpp"
#include "quatviz/core/spline.hpp"
#include "registry.hpp"

namespace qv::demos::detail {

namespace {

constexpr double kPi = std::numbers::pi;
using V3 = Vec3<double>;

// The three schemes the notes compare, with their colours.
struct SchemeStyle {
  SplineScheme scheme;
  const char* name;
  const char* toggle;
  Rgba color;
};
const SchemeStyle kSchemes[] = {{SplineScheme::kBezier, "Bezier", "bezier", palette::kSeries[0]},
                                {SplineScheme::kCatmullRom, "Catmull-Rom", "catmull-rom", palette::kSeries[1]},
                                {SplineScheme::kBSpline, "uniform B-spline", "bspline", palette::kSeries[2]}};

std::vector<ParamSpec> scheme_toggles() {
  return {ParamSpec::toggle("bezier", true, "draw the Bezier spline (control points p_3k are interpolated)"),
          ParamSpec::toggle("catmull-rom", true, "draw the Catmull-Rom spline (interpolates every point)"),
          ParamSpec::toggle("bspline", true, "draw the uniform cubic B-spline (C2, interpolates none)")};
}

void add_legend(Panel& panel, const Params& p) {
  float y = 12;
  for (const SchemeStyle& s : kSchemes) {
    if (!p.toggle(s.toggle)) continue;
    panel.labels.push_back(screen_label(s.name, 12, y, s.color, 16));
    y += 22;
  }
}

// Seven control points of a zigzag, in the plane or (normalized, lifted) on S^2.
std::vector<V3> plane_controls(double spread) {
  std::vector<V3> pts;
  for (int i = 0; i < 7; ++i) {
    const double x = -1.2 + 2.4 * i / 6.0;
    const double y = (i % 2 == 0 ? -0.45 : 0.45) * spread + 0.15 * std::sin(1.7 * i);
    pts.push_back({{x, y, 0}});
  }
  return pts;
}

std::vector<V3> sphere_controls(double spread) {
  std::vector<V3> pts;
  for (const V3& p : plane_controls(spread)) pts.push_back(normalized(V3{{p[0] * 0.8, p[1] * 0.8, 0.75}}));
  return pts;
}

template <class L>
std::vector<Vec3<float>> sample_spline(std::span<const V3> controls, SplineScheme scheme, int per_segment) {
  SplineOptions<double> options;
  options.scheme = scheme;
  const Spline<V3, L> spline(controls, options);
  std::vector<Vec3<float>> out;
  const double a = spline.domain_begin(), b = spline.domain_end();
  const int n = std::max(2, int(spline.segment_count()) * per_segment);
  for (int i = 0; i <= n; ++i) out.push_back(to_f(spline(a + (b - a) * i / n)));
  return out;
}

std::vector<Vec3<float>> to_f(std::span<const V3> pts) {
  std::vector<Vec3<float>> out;
  for (const V3& p : pts) out.push_back(detail::to_f(p));
  return out;
}

// One level of de Casteljau's construction: lerp or slerp between neighbours.
std::vector<V3> decasteljau_level(std::span<const V3> pts, double t, bool spherical) {
  std::vector<V3> out;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    out.push_back(spherical ? slerp(pts[i], pts[i + 1], t) : pts[i] + (pts[i + 1] - pts[i]) * t);
  return out;
}

V3 decasteljau_point(std::vector<V3> pts, double t, bool spherical) {
  while (pts.size() > 1) pts = decasteljau_level(pts, t, spherical);
  return pts[0];
}

Panel decasteljau_panel(const std::string& title, std::vector<V3> controls, double t, bool spherical) {
  Panel panel = spherical ? orbit_panel(title, 1.2f, 0.25f, 1.25f) : plane_panel(title, {{0.0f, 0.1f}}, 1.15f);
  if (spherical) panel.references.push_back(ReferenceSphere{});
  std::vector<Vec3<float>> curve, traced;
  for (int i = 0; i <= 200; ++i) {
    const double s = i / 200.0;
    curve.push_back(detail::to_f(decasteljau_point(controls, s, spherical)));
    if (s <= t) traced.push_back(curve.back());
  }
  panel.lines.push_back(polyline(curve, palette::kGuide, 1.5f, "curve"));
  if (traced.size() >= 2) panel.lines.push_back(polyline(traced, palette::kInk, 4.0f, "traced"));
  // Each level's polygon (a great-circle arc between neighbours on S^2).
  std::vector<V3> level = controls;
  for (int depth = 0; level.size() > 1; ++depth) {
    const Rgba c = palette::kSeries[std::size_t(depth) % 7];
    for (std::size_t i = 0; i + 1 < level.size(); ++i) {
      std::vector<Vec3<float>> arc;
      for (int k = 0; k <= 24; ++k) {
        const double u = k / 24.0;
        arc.push_back(
            detail::to_f(spherical ? slerp(level[i], level[i + 1], u) : level[i] + (level[i + 1] - level[i]) * u));
      }
      panel.lines.push_back(polyline(arc, c, depth == 0 ? 2.5f : 2.0f, "level-" + std::to_string(depth)));
    }
    panel.spheres.push_back(points(to_f(level), c, depth == 0 ? 0.04f : 0.03f, "points-" + std::to_string(depth)));
    level = decasteljau_level(level, t, spherical);
  }
  panel.spheres.push_back(points({detail::to_f(level[0])}, palette::kHighlight, 0.05f, "curve-point"));
  panel.labels.push_back(screen_label("t = " + fixed(t), 12, 12, palette::kInk, 17));
  // The legend: each level's colour, as the polygons and points above use them.
  const char* names[] = {"control points", "level 1", "level 2"};
  float y = 36;
  for (std::size_t depth = 0; depth + 1 < controls.size() && depth < std::size(names); ++depth, y += 20)
    panel.labels.push_back(screen_label(names[depth], 12, y, palette::kSeries[depth % 7], 15));
  panel.labels.push_back(screen_label("the curve's point at t", 12, y, palette::kHighlight, 15));
  return panel;
}

Figure de_casteljau(const Params& p, double time) {
  const double t = std::abs(advance(p.number("t"), 0.25, time, -1, 1));  // there and back
  const double lift = p.number("sphere-height");
  std::vector<V3> plane{{{-1.0, -0.6, 0}}, {{-0.55, 0.75, 0}}, {{0.55, 0.8, 0}}, {{1.0, -0.5, 0}}};
  std::vector<V3> sphere;
  for (const V3& c : plane) sphere.push_back(normalized(V3{{c[0], c[1], lift}}));
  Figure f;
  f.panels = panels_of(decasteljau_panel("de Casteljau: iterated LERP", plane, t, false),
                       decasteljau_panel("On the sphere: iterated SLERP", sphere, t, true));
  layout_row(f);
  return f;
}

// The enabled schemes through the controls, the controls themselves and the legend, as a figure.
template <class L>
Figure scheme_figure(Panel panel, const Params& p, std::span<const V3> controls) {
  for (const SchemeStyle& s : kSchemes)
    if (p.toggle(s.toggle))
      panel.lines.push_back(polyline(sample_spline<L>(controls, s.scheme, 64), s.color, 3.5f, s.toggle));
  panel.spheres.push_back(points(to_f(controls), palette::kInk, 0.03f, "controls"));
  add_legend(panel, p);
  Figure f;
  f.panels.push_back(std::move(panel));
  return f;
}

Figure plane_splines(const Params& p, double) {
  const auto controls = plane_controls(p.number("spread"));
  Panel panel = plane_panel("Three splines on the same control points", {{0.0f, 0.0f}}, 0.95f);
  panel.lines.push_back(polyline(to_f(controls), palette::kGuide, 1.5f, "control-polygon", true));
  return scheme_figure<Lerp<V3>>(std::move(panel), p, controls);
}

Figure sphere_splines(const Params& p, double) {
  const auto controls = sphere_controls(p.number("spread"));
  Panel panel = orbit_panel("The same on S^2, with SLERP", 1.2f, 0.0f, 1.05f);
  panel.references.push_back(ReferenceSphere{});
  std::vector<Vec3<float>> polygon;
  for (std::size_t i = 0; i + 1 < controls.size(); ++i)
    for (int k = 0; k < 24; ++k) polygon.push_back(detail::to_f(slerp(controls[i], controls[i + 1], k / 24.0)));
  polygon.push_back(detail::to_f(controls.back()));
  panel.lines.push_back(polyline(polygon, palette::kGuide, 1.5f, "control-polygon", true));
  return scheme_figure<Slerp<V3>>(std::move(panel), p, controls);
}

// Seven orientations the quaternion demos interpolate, sign-continuous.
std::vector<Quatd> quaternion_keys() {
  const EulerSequence zyx = EulerSequence::parse("ZYX");
  const double keys[][3] = {{0, 0, 0},        {0.9, 0.3, 0.4},   {1.8, -0.2, 1.2}, {2.6, 0.6, 0.2},
                            {3.3, 0.1, -0.9}, {4.2, -0.5, -0.2}, {5.0, 0.2, 0.8}};
  std::vector<Quatd> qs;
  for (const auto& k : keys) {
    Quatd q = from_euler(zyx, V3{{k[0], k[1], k[2]}});
    if (!qs.empty() && dot(q, qs.back()) < 0) q = -q;
    qs.push_back(q);
  }
  return qs;
}

QuatCurve<double> quaternion_curve(std::span<const Quatd> keys, SplineScheme scheme, CurveSpace space,
                                   std::span<const double> times = {}) {
  QuatCurveOptions<double> options;
  options.spline.scheme = scheme;
  options.space = space;
  return QuatCurve<double>(keys, options, times);
}

// A curve drawn in the ball from `samples` evenly spaced over its domain, through its compiled track.
void add_whole_curve(Panel& ball, const CompiledCurve<double>& track, std::size_t samples, const S3View& view,
                     const Rgba& color, float width, const std::string& tag, HemisphereStyle style) {
  const QuatCurve<double>& c = track.curve();
  add_quat_curve(ball, track, c.domain_begin(), c.domain_end(), samples, view, color, width, tag, style);
}

// The keyframes' orientations (their times are not used by these untimed splines).
std::vector<Quatd> key_orientations(const KeyList& keys) {
  std::vector<Quatd> qs;
  for (const TimedKey& k : keys) qs.push_back(k.q);
  return qs;
}

Figure quaternion_splines(const Params& p, double time) {
  const S3View view = read_s3_view(p);
  const auto keys = key_orientations(p.keys("keys"));
  // Bezier takes 3m + 1 control points: it uses the longest such run of the keys.
  const std::vector<Quatd> bezier_keys(keys.begin(), keys.begin() + std::ptrdiff_t((keys.size() - 1) / 3 * 3 + 1));
  auto keys_for = [&](SplineScheme scheme) -> const std::vector<Quatd>& {
    return scheme == SplineScheme::kBezier ? bezier_keys : keys;
  };
  Panel ball = ball_panel("The same on S^3, projected", view);
  // The view turns halfway towards where the keys lie, so curves crowded on one side of the
  // ball (the default keys sit near its top) face the viewer instead of running along its rim.
  Vec3<float> centroid{};
  for (const Quatd& k : keys) centroid = centroid + project(k, view) * (1.0f / float(keys.size()));
  if (norm(centroid) > 0.25f) {
    const Vec3<float> from = ball.camera.eye - ball.camera.target;
    const float distance = norm(from);
    ball.camera.eye = ball.camera.target + normalized(normalized(from) + normalized(centroid)) * distance;
  }
  add_quat_points(ball, keys, view, palette::kInk, 0.035f, "keys");
  const double u = advance(p.number("position"), 1.0 / 12.0, time, 0, 1);
  const SchemeStyle* animated = nullptr;
  for (const SchemeStyle& s : kSchemes) {
    if (p.choice("animate") == s.toggle) animated = &s;
    if (!p.toggle(s.toggle)) continue;
    const CompiledCurve<double> track(quaternion_curve(keys_for(s.scheme), s.scheme, CurveSpace::kSphere));
    add_whole_curve(ball, track, 301, view, s.color, 3.5f, s.toggle, HemisphereStyle::kTint);
  }
  add_legend(ball, p);
  Panel object = orbit_panel("The object the " + std::string(animated->name) + " animates", 1.35f, 0.7f, 0.35f);
  const auto curve = quaternion_curve(keys_for(animated->scheme), animated->scheme, CurveSpace::kSphere);
  const Quatd q = curve(curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * u);
  object.meshes.push_back({transformed(aircraft_mesh(1.3f), q), {}, 1.0f, true, "object"});
  for (auto& m : frame_arrows(q, {}, 0.95f, 0.012f)) object.meshes.push_back(std::move(m));
  ball.spheres.push_back(points({project(q, view)}, palette::kHighlight, 0.055f, "now"));
  Figure f;
  f.panels = panels_of(std::move(ball), std::move(object));
  layout_row(f);
  return f;
}

// Many keys from a smooth random walk of rotations (a fixed linear congruential generator, so a
// seed always gives the same keys).
std::vector<Quatd> random_walk_keys(int count, long seed, double step) {
  std::uint64_t state = std::uint64_t(seed) * 6364136223846793005ULL + 1442695040888963407ULL;
  auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) / double(1ULL << 53) * 2 - 1;
  };
  std::vector<Quatd> qs{Quatd::identity()};
  V3 drift{{0.6, 0.2, 0.3}};
  for (int i = 1; i < count; ++i) {
    drift = normalized(drift + V3{{uniform(), uniform(), uniform()}} * 0.7);
    qs.push_back(normalized(qs.back() * qv::exp(Quatd::pure(drift * (step / 2)))));
  }
  return qs;
}

Figure expmap_catmull_rom(const Params& p, double time) {
  const S3View view = read_s3_view(p);
  const auto keys = random_walk_keys(int(p.integer("keys")), p.integer("seed"), p.number("step"));
  const CompiledCurve<double> track(quaternion_curve(keys, SplineScheme::kCatmullRom, CurveSpace::kExpMap));
  const QuatCurve<double>& curve = track.curve();
  Panel ball = ball_panel("Catmull-Rom by the exponential map", view);
  const int n = int(keys.size()) * 24;
  add_whole_curve(ball, track, std::size_t(n) + 1, view, p.color("curve-color"), 3.0f, "curve", HemisphereStyle::kTint);
  add_quat_points(ball, keys, view, palette::kInk, 0.028f, "keys");
  const double a = curve.domain_begin(), b = curve.domain_end();
  const double x = a + (b - a) * advance(0.0, 1.0 / 20.0, time, 0, 1);
  ball.spheres.push_back(points({project(curve(x), view)}, palette::kHighlight, 0.05f, "now"));

  Panel chart;
  chart.title = "Angular speed |\u03C9| along the curve";
  Chart c;
  c.x_label = "curve parameter (one unit per key)";
  c.y_label = "|\u03C9|, radians per unit";
  Chart::Series speed{"|\u03C9|", {}, {}, p.color("curve-color"), 2.5f};
  std::vector<CurveSample<double>> samples(std::size_t(n) + 1);
  track.sample_uniform(a, b, samples, 1);
  for (int i = 0; i <= n; ++i) {
    speed.x.push_back(float(a + (b - a) * i / n));
    speed.y.push_back(float(norm(samples[std::size_t(i)].velocity)));
  }
  c.series.push_back(std::move(speed));
  c.x_markers = {float(x)};
  chart.chart = std::move(c);
  Figure f;
  f.panels = panels_of(std::move(ball), std::move(chart));
  f.panels[0].viewport = {0, 0, 0.5f, 1};
  f.panels[1].viewport = {0.5f, 0.15f, 0.5f, 0.7f};
  return f;
}

const std::vector<std::string> kAnimationSchemes{"slerp",     "bezier",          "catmull-rom", "bspline", "squad",
                                                 "kochanek-bartels", "min-accel", "rotation-spline"};

std::vector<std::string> compare_choices() {
  std::vector<std::string> c{"none"};
  c.insert(c.end(), kAnimationSchemes.begin(), kAnimationSchemes.end());
  return c;
}

// The demo's default keys: six orientations two seconds apart.
KeyList default_animation_keys() {
  const auto qs = quaternion_keys();
  KeyList keys;
  for (std::size_t i = 0; i < 6; ++i) keys.push_back({2.0 * double(i), qs[i]});
  return keys;
}

// One scheme's track through the keys: timed where the scheme takes times, else on the curve's
// own parameter mapped onto the keys' time span; Bezier uses the first 3m + 1 keys.
struct Track {
  std::vector<Quatd> keys;
  std::vector<double> times;
  bool timed = false;
  std::optional<CompiledCurve<double>> compiled;
  const QuatCurve<double>* curve = nullptr;  // the compiled track's
  double t0 = 0, t1 = 1;  // the keys' time span, which the animation runs over
  std::string note;       // what the scheme does not do with the keys as given (shown in the figure)

  Quatd at(double t) const { return (*curve)(parameter(t)); }
  double parameter(double t) const {
    if (timed) return t;
    const double a = curve->domain_begin(), b = curve->domain_end();
    return a + (b - a) * (t - t0) / (t1 - t0);
  }
  // n + 1 samples evenly spaced over [t0, t1], with ω and α per second (not per unit of the
  // curve parameter), through the compiled track.
  std::vector<CurveSample<double>> samples(int n) const {
    std::vector<CurveSample<double>> s(std::size_t(n) + 1);
    compiled->sample_uniform(parameter(t0), parameter(t1), s, 2);
    if (!timed) {
      const double rate = (curve->domain_end() - curve->domain_begin()) / (t1 - t0);
      for (CurveSample<double>& c : s) c.velocity = c.velocity * rate, c.acceleration = c.acceleration * (rate * rate);
    }
    return s;
  }
};

// One scheme's track. The ends asked for ("extrapolate": through every key, from the first time
// to the last) apply where the scheme has them; otherwise the scheme's own are used and the
// track's note says so, as it says when keys are left out or only approximated.
Track make_animation_track(const KeyList& keys, const std::string& scheme, const Params& p) {
  Track track;
  QuatCurveOptions<double> options;
  options.spline.scheme = parse_spline_scheme(scheme);
  options.space = parse_curve_space(p.choice("space"));
  options.spline.tension = p.number("tension");
  const SplineScheme sc = options.spline.scheme;
  std::size_t n = keys.size();
  std::vector<std::string> notes;
  if (sc == SplineScheme::kBezier && (n - 1) % 3 != 0) {
    const std::size_t used = (n - 1) / 3 * 3 + 1;
    notes.push_back("bezier takes 3m + 1 keys: it uses the first " + std::to_string(used) + " of " + std::to_string(n));
    n = used;
  }
  if (sc == SplineScheme::kBezier || sc == SplineScheme::kBSpline)
    notes.push_back(scheme + " passes near its inner keys, not through them");
  const SplineEnds wanted = parse_spline_ends(p.choice("ends"));
  options.spline.ends = wanted;
  try {
    check_spline_points(sc, wanted, n);
  } catch (const Error&) {
    options.spline.ends = SplineEnds::kOpen;
    if (wanted != SplineEnds::kOpen)
      notes.push_back(scheme + " has no '" + std::string(to_string(wanted)) + "' ends: open ends");
  }
  if (sc == SplineScheme::kCatmullRom && options.spline.ends == SplineEnds::kOpen)
    notes.push_back("open ends: the animation runs from the second key to the last but one");
  for (std::size_t i = 0; i < n; ++i) {
    track.keys.push_back(keys[i].q);
    track.times.push_back(keys[i].time);
  }
  track.t0 = track.times.front();
  track.t1 = track.times.back();
  track.timed = sc != SplineScheme::kBezier && sc != SplineScheme::kBSpline && sc != SplineScheme::kMinAccel;
  track.compiled.emplace(QuatCurve<double>(track.keys, options,
                                            track.timed ? std::span<const double>(track.times) : std::span<const double>()));
  track.curve = &track.compiled->curve();
  // Open Catmull-Rom covers only the keys between the first and last: animate over that.
  if (track.timed) {
    track.t0 = track.curve->domain_begin();
    track.t1 = track.curve->domain_end();
  }
  for (const std::string& note : notes) track.note += (track.note.empty() ? "" : "; ") + note;
  return track;
}

Figure keyframe_animation(const Params& p, double time) {
  const S3View view = read_s3_view(p);
  const KeyList& keys = p.keys("keys");
  std::vector<std::pair<std::string, Track>> tracks;
  tracks.emplace_back(p.choice("scheme"), make_animation_track(keys, p.choice("scheme"), p));
  if (p.choice("compare") != "none")
    tracks.emplace_back(p.choice("compare"), make_animation_track(keys, p.choice("compare"), p));
  const Track& main = tracks[0].second;
  const double t0 = main.t0, t1 = main.t1;
  const double now = t0 + (t1 - t0) * advance(p.number("start"), 1.0 / 12.0, time, 0, 1);

  // The flight: the objects move along an arc while they turn; ghosts at the keys.
  Panel flight = orbit_panel("Flying through the keyframes (" + p.choice("space") + ")", 1.5f, 0.4f, 0.5f);
  const double k0 = keys.front().time, k1 = keys.back().time;
  auto place = [&](double t, float lift) {
    const double u = (t - k0) / (k1 - k0);
    return Vec3<float>{{float(2.2 * (u - 0.5)), float(0.5 * std::sin(kPi * u)), lift}};
  };
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const float lift = tracks.size() > 1 ? (k == 0 ? 0.35f : -0.35f) : 0.0f;
    std::vector<Vec3<float>> path;
    for (int i = 0; i <= 100; ++i) path.push_back(place(k0 + (k1 - k0) * i / 100.0, lift));
    flight.lines.push_back(polyline(path, palette::kSeries[1 + k], 1.5f, "path-" + std::to_string(k), true));
    const Quatd q = tracks[k].second.at(now);
    flight.meshes.push_back(
        {transformed(aircraft_mesh(0.6f), q, place(now, lift)), {}, 1.0f, true, k == 0 ? "object" : "compare-object"});
    for (auto& m : frame_arrows(q, place(now, lift), 0.42f, 0.01f)) flight.meshes.push_back(std::move(m));
    const std::string& note = tracks[k].second.note;
    flight.labels.push_back(screen_label(tracks[k].first + (note.empty() ? "" : " (" + note + ")"), 12,
                                         12.0f + 22.0f * float(k), palette::kSeries[1 + k], 16,
                                         k == 0 ? "scheme" : "compare-scheme"));
  }
  if (p.toggle("ghosts"))
    for (std::size_t i = 0; i < keys.size(); ++i)
      flight.meshes.push_back({transformed(aircraft_mesh(0.38f), keys[i].q, place(keys[i].time, 0)),
                               {},
                               0.35f,
                               true,
                               "key-" + std::to_string(i)});

  Panel ball = ball_panel("The quaternion curves", view);
  std::vector<Quatd> key_qs;
  for (const TimedKey& k : keys) key_qs.push_back(k.q);
  add_quat_points(ball, key_qs, view, palette::kInk, 0.035f, "keys");
  Panel chart;
  chart.title = "Angular speed and acceleration";
  Chart c;
  c.x_label = "time, s";
  c.y_label = "rad/s, rad/s\u00B2";
  const int n = 400;
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const Track& track = tracks[k].second;
    const std::string suffix = tracks.size() > 1 ? " " + tracks[k].first : "";
    std::vector<Quatd> qs;
    Chart::Series speed{"|\u03C9|" + suffix, {}, {}, palette::kSeries[1 + k], 2.5f};
    // α in a lighter shade of ω's colour (and a thinner line), so the legend tells them apart.
    Rgba light = palette::kSeries[1 + k];
    for (std::size_t ch = 0; ch < 3; ++ch) light[ch] = 0.45f * light[ch] + 0.55f;
    Chart::Series accel{"|\u03B1| / 4" + suffix, {}, {}, light, 1.8f};
    const std::vector<CurveSample<double>> samples = track.samples(n);
    for (int i = 0; i <= n; ++i) {
      const double t = t0 + (t1 - t0) * i / n;
      const CurveSample<double>& s = samples[std::size_t(i)];
      qs.push_back(s.q);
      speed.x.push_back(float(t));
      speed.y.push_back(float(norm(s.velocity)));
      accel.x.push_back(float(t));
      accel.y.push_back(float(norm(s.acceleration) / 4));
    }
    add_quat_curve(ball, qs, view, palette::kSeries[1 + k], 3.0f, k == 0 ? "curve" : "compare-curve",
                   tracks.size() > 1 ? HemisphereStyle::kTint : HemisphereStyle::kNorthSouth);
    ball.spheres.push_back(
        points({project(track.at(now), view)}, palette::kHighlight, 0.05f, k == 0 ? "now" : "compare-now"));
    c.series.push_back(std::move(speed));
    if (p.toggle("acceleration")) c.series.push_back(std::move(accel));
  }
  c.x_markers = {float(now)};
  chart.chart = std::move(c);
  Figure f;
  f.panels = panels_of(std::move(flight), std::move(ball), std::move(chart));
  f.panels[0].viewport = {0, 0, 0.55f, 0.62f};
  f.panels[1].viewport = {0.55f, 0, 0.45f, 0.62f};
  f.panels[2].viewport = {0, 0.62f, 1, 0.38f};
  return f;
}

}  // namespace

void register_spline_demos(std::vector<Demo>& out) {
  out.push_back(
      {"de-casteljau",
       "de Casteljau's construction",
       "A cubic Bezier point by iterated linear interpolation of the control polygon, and the same iterated "
       "construction on the sphere with SLERP in place of LERP; every intermediate point shown.",
       "Interpolation: de Casteljau and SLERP",
       {ParamSpec::number("t", 0, 1, 0.4, "the curve parameter of the construction"),
        ParamSpec::number("sphere-height", 0.2, 2.0, 0.8, "how far the sphere's control points sit above the equator")},
       8.0,
       0.0,
       de_casteljau});
  auto plane = scheme_toggles();
  plane.push_back(ParamSpec::number("spread", 0.2, 2.0, 1.0, "how far the control points zigzag"));
  out.push_back({"plane-splines", "Splines in the plane",
                 "Bezier, Catmull-Rom and uniform B-spline on the same control points, by Schlag's recursive "
                 "construction with the Euclidean interpolator, with the control polygon.",
                 "Interpolation: Schlag's splines with a Euclidean interpolator", plane, 0.0, 0.0, plane_splines});
  out.push_back({"sphere-splines", "Splines on the sphere",
                 "The same three splines on S^2, by the same recursive construction with SLERP as the interpolator.",
                 "Interpolation: Schlag's splines with a spherical interpolator", plane, 0.0, 0.0, sphere_splines});
  auto quaternion = with_s3_view(scheme_toggles());
  KeyList seven;
  for (const Quatd& q : quaternion_keys()) seven.push_back({double(seven.size()), q});
  quaternion.insert(quaternion.begin(),
                    ParamSpec::keys("keys", 4, 64, seven, "the control points (orientations; times are not used)"));
  quaternion.push_back(ParamSpec::choice("animate", {"bezier", "catmull-rom", "bspline"}, "catmull-rom",
                                         "which spline turns the object"));
  quaternion.push_back(ParamSpec::number("position", 0, 1, 0.35, "where on the spline the object is"));
  out.push_back({"quaternion-splines", "Splines on S^3",
                 "The same three splines on S^3 (quaternion keyframes), projected into the ball, and the object the "
                 "chosen one animates.",
                 "Interpolation: quaternion splines (Demo: Interpolated Keyframe Quaternion Curves)", quaternion, 12.0,
                 0.0, quaternion_splines});
  out.push_back({"expmap-catmull-rom", "Catmull-Rom by the exponential map",
                 "A Catmull-Rom spline through many keys in the cumulative exponential-map form (Kim, Kim and Shin), "
                 "with its angular speed: continuous, with no jumps at the keys.",
                 "The exponential map and its cumulative form",
                 with_s3_view({ParamSpec::integer("keys", 4, 80, 24, "how many keys"),
                               ParamSpec::integer("seed", 0, 1000000, 7, "which random walk of keys"),
                               ParamSpec::number("step", 0.1, 2.0, 0.7, "the rotation angle between keys, radians"),
                               ParamSpec::color("curve-color", palette::kSeries[1],
                                                "the curve's colour (lighter in the south)")}),
                 20.0, 0.0, expmap_catmull_rom});
  out.push_back(
      {"keyframe-animation", "Keyframe animation",
       "An aircraft flown through keyframed orientations by the chosen scheme and space, its quaternion "
       "curve in the ball, and its angular speed and acceleration against time.",
       "Interpolation: keyframe animation, Barr et al.'s optimizing splines",
       with_s3_view({ParamSpec::keys("keys", 4, 64, default_animation_keys(),
                                     "the keyframes: time (s) and orientation; edit them in the viewer"),
                     ParamSpec::choice("scheme", kAnimationSchemes, "catmull-rom", "the interpolation scheme"),
                     ParamSpec::choice("ends", {"extrapolate", "clamp", "open"}, "extrapolate",
                                       "the ends: extrapolate and clamp pass through every key from the first time "
                                       "to the last; open Catmull-Rom starts at the second key"),
                     ParamSpec::choice("compare", compare_choices(), "none", "a second scheme flown beside the first"),
                     ParamSpec::choice("space", {"sphere", "euclid", "expmap"}, "sphere",
                                       "spherical (Schlag/SLERP), Euclidean (normalized), or exponential map"),
                     ParamSpec::number("tension", -1, 1, 0, "Kochanek–Bartels tension"),
                     ParamSpec::number("start", 0, 1, 0.3, "where in the animation the picture is"),
                     ParamSpec::toggle("ghosts", true, "draw the keyframes as translucent objects"),
                     ParamSpec::toggle("acceleration", true, "plot the angular acceleration too")}),
       12.0, 0.0, keyframe_animation});
}

}  // namespace qv::demos::detail
