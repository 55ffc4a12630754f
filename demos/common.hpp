#pragma once
// What the demos share: the S^3 display parameters every demo that draws S^3 has, read into the
// public qv::S3View (quatviz/scene/s3_view.hpp, which draws quaternion curves in the ball), and
// the small helpers of their figures.

#include <span>
#include <string>
#include <vector>

#include "quatviz/core/quat.hpp"
#include "quatviz/demos/demo.hpp"
#include "quatviz/scene/s3_view.hpp"
#include "quatviz/scene/shapes.hpp"
#include "quatviz/scene/sweep.hpp"

namespace qv::demos::detail {

inline Vec3<float> to_f(const Vec3<double>& v) { return {{float(v[0]), float(v[1]), float(v[2])}}; }
inline Vec3<double> vector_part(const Quatd& q) { return {{q.x, q.y, q.z}}; }

// The three parameters of every demo that draws S^3: "projection", "hemisphere-colors", "show-ball".
std::vector<ParamSpec> s3_view_params();

S3View read_s3_view(const Params& params);


// A 2D panel on the xy plane centred at `center`.
Panel plane_panel(const std::string& title, Vec2<float> center = {}, float half = 1.35f);

Polyline segment(Vec3<float> a, Vec3<float> b, Rgba color, float width, bool dashed = false, std::string tag = {});
// A polyline through `pts` in one colour and width.
Polyline polyline(std::vector<Vec3<float>> pts, Rgba color, float width, std::string tag = {}, bool dashed = false);
Label label(std::string text, Vec3<float> at, Anchor anchor = Anchor::kCenter, Rgba color = palette::kInk,
            float size = 17.0f, std::string tag = {});
// A label for a point of `radius` drawn at `at`: placed by the anchor as label() places it, but
// from the point's edge as the panel's camera sees it (right, left, up or down on the screen), so
// the text starts clear of the point.
Label point_label(const Panel& panel, std::string text, Vec3<float> at, float radius, Anchor anchor,
                  Rgba color = palette::kInk, float size = 17.0f);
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

// A figure's panels, moved in (a braced list would copy each panel, meshes and all: most of a
// frame's time in the demos with tubes and surfaces).
template <class... P>
std::vector<Panel> panels_of(P&&... panel) {
  std::vector<Panel> panels;
  panels.reserve(sizeof...(P));
  (panels.push_back(std::forward<P>(panel)), ...);
  return panels;
}

}  // namespace qv::demos::detail
