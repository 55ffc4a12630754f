#pragma once
// What the demos share: the S^3 display options (parallel or polar projection, hemisphere
// colouring, the reference ball), projecting quaternion curves into panels, standard panels.

#include <span>
#include <string>
#include <vector>

#include "quatviz/core/quat.hpp"
#include "quatviz/demos/demo.hpp"
#include "quatviz/scene/shapes.hpp"
#include "quatviz/scene/sweep.hpp"

namespace qv::demos::detail {

inline Vec3<float> to_f(const Vec3<double>& v) { return {{float(v[0]), float(v[1]), float(v[2])}}; }
inline Vec3<double> vector_part(const Quatd& q) { return {{q.x, q.y, q.z}}; }

// The three parameters of every demo that draws S^3: "projection", "hemisphere-colors", "show-ball".
std::vector<ParamSpec> s3_view_params();

struct S3View {
  bool polar = false;             // stereographic from the south pole, q⃗ / (1 + q0)
  bool hemisphere_colors = true;  // colour by the sign of q0
  bool show_ball = true;
  float clip = 3.5f;  // polar: radius beyond which a curve is cut (the south pole is at ∞)
};
S3View read_s3_view(const Params& params);

// How a curve shows its hemispheres: in the north/south colours (one curve in a panel), or in
// its own colour, lighter in the south (several curves told apart by colour).
enum class HemisphereStyle { kNorthSouth, kTint };

// q's point in R^3 under the view's projection (polar: clipped to the clip radius, direction kept).
Vec3<float> project(const Quatd& q, const S3View& view);
// The colour of a point of the curve: its hemisphere's, or `color` without hemisphere colouring.
Rgba point_color(const Quatd& q, const S3View& view, const Rgba& color,
                 HemisphereStyle style = HemisphereStyle::kNorthSouth);

// A quaternion curve as polylines: hemisphere colours per vertex, cut where the polar image
// passes near infinity.
void add_quat_curve(Panel& panel, std::span<const Quatd> qs, const S3View& view, const Rgba& color, float width,
                    const std::string& tag, HemisphereStyle style = HemisphereStyle::kNorthSouth);
// Points of S^3 as spheres in the panel.
void add_quat_points(Panel& panel, std::span<const Quatd> qs, const S3View& view, const Rgba& color, float radius,
                     const std::string& tag);

// A 3D panel on the unit ball (or, polar, on the ball of radius 2 around the unit sphere that
// is the image of the equator q0 = 0), with its reference ball and axes labelled q1, q2, q3.
Panel ball_panel(const std::string& title, const S3View& view, float azimuth = 0.6f);

// The distance of q's polar image from the origin, |q⃗|/(1 + q0): 1 on the equator, beyond it
// in the south, ∞ at the south pole.
double polar_radius(const Quatd& q);
// Polar views only: widens a ball_panel's view to show what lies out to `radius` from the
// origin (up to the clip radius, beyond which project() draws points at the clip radius).
void fit_polar_view(Panel& ball, const S3View& view, double radius);
// Polar views only: a point whose image lies beyond the clip radius is drawn at the clip radius
// in its direction (project()); this adds the arrow on outward from there and its true
// distance, so the reader sees where it is.
void mark_beyond_clip(Panel& ball, const Quatd& q, const S3View& view);

// A 3D panel at an orbit camera on the origin, `half` the half-height of the view.
Panel orbit_panel(const std::string& title, float half = 1.35f, float azimuth = 0.6f, float elevation = 0.32f);
// A 2D panel on the xy plane centred at `center`.
Panel plane_panel(const std::string& title, Vec2<float> center = {}, float half = 1.35f);

Polyline segment(Vec3<float> a, Vec3<float> b, Rgba color, float width, bool dashed = false, std::string tag = {});
Label label(std::string text, Vec3<float> at, Anchor anchor = Anchor::kCenter, Rgba color = palette::kInk,
            float size = 17.0f, std::string tag = {});
// A label at a pixel of the panel's content area (below its title), text starting there.
Label screen_label(std::string text, float x, float y, Rgba color = palette::kInk, float size = 16.0f,
                   std::string tag = {});
// The demo's own parameters followed by the S^3 display parameters.
std::vector<ParamSpec> with_s3_view(std::vector<ParamSpec> own);
Spheres points(std::vector<Vec3<float>> centers, Rgba color, float radius, std::string tag = {});

// A value that advances with time from the parameter's value: base + rate · time, wrapped into
// [lo, hi) when the range is periodic.
double advance(double base, double rate, double time, double lo, double hi);

// The unit axis at azimuth (about z from +x) and elevation (above the xy plane).
Vec3<double> axis_from_angles(double azimuth, double elevation);

// "θ = 123°" style text.
std::string degrees(double radians, int decimals = 0);
std::string fixed(double v, int decimals = 2);

}  // namespace qv::demos::detail
