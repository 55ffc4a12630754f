#pragma once
/// @file
/// Drawing quaternions in the ball, as the notes' figures do ("Visualizing a Quaternion??",
/// "Displaying S^3"): the vector part q⃗ in the unit ball (parallel projection, with the
/// hemisphere of q0 in the colour), or q⃗ / (1 + q0) from the south pole (polar projection);
/// quaternion curves as hemisphere-coloured polylines, points as spheres, and the standard ball
/// panel with its reference sphere and q1, q2, q3 axes. Every demo that draws S^3 draws through
/// this; a user draws their own quaternion curves the same way into a Panel.

#include <span>
#include <string>

#include "quatviz/core/compiled_curve.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/scene/scene.hpp"

namespace qv {

/// How S^3 is shown.
struct S3View {
  bool polar = false;             ///< stereographic from the south pole, q⃗ / (1 + q0)
  bool hemisphere_colors = true;  ///< colour by the sign of q0
  bool show_ball = true;          ///< the translucent reference ball (polar: the equator's sphere)
  float clip = 3.5f;              ///< polar: the radius beyond which a curve is cut (the south pole is at ∞)
};

/// How a curve shows its hemispheres: in the north/south colours (one curve in a panel), or in
/// its own colour, lighter in the south (several curves told apart by colour).
enum class HemisphereStyle { kNorthSouth, kTint };

/// q's point in R^3 under the view's projection (polar: clipped to the clip radius, direction kept).
Vec3<float> project(const Quatd& q, const S3View& view);
/// The colour of a point of the curve: its hemisphere's, or `color` without hemisphere colouring.
Rgba point_color(const Quatd& q, const S3View& view, const Rgba& color,
                 HemisphereStyle style = HemisphereStyle::kNorthSouth);

/// A quaternion curve as polylines: hemisphere colours per vertex, cut where the polar image
/// passes near infinity.
void add_quat_curve(Panel& panel, std::span<const Quatd> qs, const S3View& view, const Rgba& color, float width,
                    const std::string& tag, HemisphereStyle style = HemisphereStyle::kNorthSouth);
/// A quaternion curve drawn the same way from `samples` (≥ 2) evenly spaced parameters over
/// [begin, end], sampled through its compiled track (compiled_curve.hpp: the fused kernels, within
/// 1e-13 rad of the curve). Errors (qv::Error): fewer than 2 samples, a range that is not finite.
void add_quat_curve(Panel& panel, const CompiledCurve<double>& track, double begin, double end, std::size_t samples,
                    const S3View& view, const Rgba& color, float width, const std::string& tag,
                    HemisphereStyle style = HemisphereStyle::kNorthSouth);
/// Points of S^3 as spheres in the panel.
void add_quat_points(Panel& panel, std::span<const Quatd> qs, const S3View& view, const Rgba& color, float radius,
                     const std::string& tag);

/// A 3D panel on the unit ball (or, polar, on the ball of radius 2 around the unit sphere that
/// is the image of the equator q0 = 0), with its reference ball and axes labelled q1, q2, q3.
Panel ball_panel(const std::string& title, const S3View& view, float azimuth = 0.6f);

/// The distance of q's polar image from the origin, |q⃗|/(1 + q0): 1 on the equator, beyond it
/// in the south, ∞ at the south pole.
double polar_radius(const Quatd& q);
/// Polar views only: widens a ball_panel's view to show what lies out to `radius` from the
/// origin (up to the clip radius, beyond which project() draws points at the clip radius).
void fit_polar_view(Panel& ball, const S3View& view, double radius);
/// Polar views only: a point whose image lies beyond the clip radius is drawn at the clip radius
/// in its direction (project()); this adds the arrow on outward from there and its true
/// distance, so the reader sees where it is.
void mark_beyond_clip(Panel& ball, const Quatd& q, const S3View& view);

/// A 3D panel at an orbit camera on the origin, `half` the half-height of the view.
Panel orbit_panel(const std::string& title, float half = 1.35f, float azimuth = 0.6f, float elevation = 0.32f);

}  // namespace qv
