#pragma once
/// @file
/// Space curves whose frames the notes' "Quaternion Curves" draw: analytic curves with exact
/// derivatives (circle, helix, (p, q) torus knots — the trefoil among them — and a test curve with
/// an inflection and a straight stretch, where the curvature vanishes), and curves sampled from a
/// user's polyline, whose derivatives come from finite differences.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "quatviz/core/vec.hpp"

namespace qv {

/// A point of a curve with its first and second derivatives in the curve's parameter s.
template <class T>
struct CurveJet {
  Vec3<T> position{}, d1{}, d2{};
};

/// A smooth curve x(s), s ∈ [begin, end], with exact derivatives.
template <class T>
class AnalyticCurve {
 public:
  virtual ~AnalyticCurve() = default;
  /// x(s), x'(s), x''(s).
  virtual CurveJet<T> jet(T s) const = 0;
  virtual T begin() const = 0;
  virtual T end() const = 0;
  /// Whether x(end) = x(begin) with matching derivatives (a loop, sampled without repeating s = end).
  virtual bool closed() const = 0;
  /// A short description, e.g. "torus-knot p=2 q=3 R=1 r=0.4".
  virtual std::string name() const = 0;
};

/// The circle of the given radius in the xy-plane, s ∈ [0, 2π). Errors: radius ≤ 0.
template <class T>
std::unique_ptr<AnalyticCurve<T>> make_circle(T radius = T(1));

/// The helix (r cos s, r sin s, c s), c = pitch / 2π (pitch: rise per turn), s ∈ [0, 2π·turns].
/// Its Frenet frame has the closed form T = (−r sin s, r cos s, c)/w, N = (−cos s, −sin s, 0),
/// B = (c sin s, −c cos s, r)/w, w = sqrt(r² + c²); κ = r/w², τ = c/w². Errors: r ≤ 0, turns ≤ 0.
template <class T>
std::unique_ptr<AnalyticCurve<T>> make_helix(T radius = T(1), T pitch = T(1), T turns = T(2));

/// The (p, q) torus knot ((R + r cos qs) cos ps, (R + r cos qs) sin ps, r sin qs), s ∈ [0, 2π):
/// p turns around the torus' axis, q through its hole. Errors: p, q < 1, not coprime (that is a
/// link, not a knot), R ≤ r or r ≤ 0.
template <class T>
std::unique_ptr<AnalyticCurve<T>> make_torus_knot(int p = 2, int q = 3, T major_radius = T(1), T minor_radius = T(0.4));

/// The trefoil, the (2, 3) torus knot.
template <class T>
std::unique_ptr<AnalyticCurve<T>> make_trefoil();

/// A planar test curve (s, y(s), 0), s ∈ [−1, 1], with y = s³ + 3s⁴/2 for s < 0 and y = 0 for
/// s ≥ 0: C2, an inflection at s = −1/3 (y'' changes sign, so the Frenet normal flips) and a
/// straight stretch s ∈ [0, 1] (κ = 0: no Frenet frame at all).
template <class T>
std::unique_ptr<AnalyticCurve<T>> make_inflection_curve();

/// Makes a curve by name: "circle", "helix", "torus-knot", "trefoil", "inflection", with the
/// parameters of the functions above (unused ones ignored). Errors: an unknown name (listing the
/// valid ones) or invalid parameters.
template <class T>
std::unique_ptr<AnalyticCurve<T>> make_curve(const std::string& name, int p = 2, int q = 3, T radius = T(1),
                                             T minor_radius = T(0.4), T pitch = T(1), T turns = T(2));

/// A curve sampled for framing: positions with unit tangents and, where known, the curvature
/// vector's data for the Frenet frame.
template <class T>
struct CurveSamples {
  std::vector<T> s;                ///< the parameter of each sample (arc length for polylines)
  std::vector<Vec3<T>> position;
  std::vector<Vec3<T>> tangent;    ///< unit
  std::vector<Vec3<T>> normal;     ///< the unit principal normal where curvature > threshold, else 0
  std::vector<T> curvature;        ///< κ ≥ 0
  bool closed = false;
};

/// One sample of a curve, as the frame computations read it.
template <class T>
struct CurvePoint {
  Vec3<T> position{}, tangent{}, normal{};  ///< tangent unit; normal unit, or 0 where undefined
  T curvature = 0;
};

/// The exact sample of an analytic curve at parameter s: T = x'/|x'|, κ = |x' × x''|/|x'|³,
/// N = ((x' × x'') × x')/|…| (0 where x' × x'' = 0). Errors: x'(s) = 0 (naming s).
template <class T>
CurvePoint<T> analytic_point(const AnalyticCurve<T>& curve, T s);

/// The sample at polyline vertex `cur` between `prev` and `next` (nullptr at an open end, where
/// the tangent is the one chord's and the curvature and normal are left 0: see inherit_end).
/// Tangent: the circle's through the three points (exact for unevenly sampled circles);
/// curvature 2 sin(turn)/|next − prev|; a vertex where the polyline turns straight back is a cusp
/// (the incoming direction, infinite curvature, no normal). Precondition: no chord of length 0.
template <class T>
CurvePoint<T> polyline_point(const Vec3<T>* prev, const Vec3<T>& cur, const Vec3<T>* next);

/// An open polyline's end takes its neighbour's curvature and normal (made perpendicular to its
/// own tangent).
template <class T>
void inherit_end(CurvePoint<T>& end, const CurvePoint<T>& neighbour);

/// Makes the normal undefined (0) where κ · size does not exceed the threshold.
template <class T>
void apply_curvature_threshold(CurvePoint<T>& point, T size, T threshold);

/// The default threshold on κ · size (size: the curve's bounding-box diagonal, so the test is
/// scale-free) below which the principal normal, and so the Frenet frame, is undefined:
/// 1e-7 in double, 1e-4 in float.
template <class T>
constexpr T kDefaultCurvatureThreshold = sizeof(T) <= 4 ? T(1e-4) : T(1e-7);

/// n samples of an analytic curve at equal steps of s (a closed curve does not repeat s = end),
/// with exact tangents, curvature κ = |x' × x''| / |x'|³ and principal normal
/// N = ((x' × x'') × x') / |…| wherever κ · size > threshold (size: the curve's bounding-box
/// diagonal, so the threshold is scale-free). Errors: n < 2 (closed: n < 3).
template <class T>
CurveSamples<T> sample_curve(const AnalyticCurve<T>& curve, std::size_t n,
                             T curvature_threshold = kDefaultCurvatureThreshold<T>);

/// Samples a user's polyline (closed: the last point joins the first). Tangents are unit
/// central differences of the chords (each chord weighted by the other's length, exact for
/// circles sampled unevenly), curvature and normal from the turning of consecutive chords.
/// Errors (qv::Error, naming the index): fewer than 2 points (3 closed), a non-finite point,
/// two consecutive equal points (no tangent there).
template <class T>
CurveSamples<T> sample_polyline(std::span<const Vec3<T>> points, bool closed = false,
                                T curvature_threshold = kDefaultCurvatureThreshold<T>);

extern template std::unique_ptr<AnalyticCurve<float>> make_circle(float);
extern template std::unique_ptr<AnalyticCurve<double>> make_circle(double);
extern template std::unique_ptr<AnalyticCurve<float>> make_helix(float, float, float);
extern template std::unique_ptr<AnalyticCurve<double>> make_helix(double, double, double);
extern template std::unique_ptr<AnalyticCurve<float>> make_torus_knot(int, int, float, float);
extern template std::unique_ptr<AnalyticCurve<double>> make_torus_knot(int, int, double, double);
extern template std::unique_ptr<AnalyticCurve<float>> make_trefoil();
extern template std::unique_ptr<AnalyticCurve<double>> make_trefoil();
extern template std::unique_ptr<AnalyticCurve<float>> make_inflection_curve();
extern template std::unique_ptr<AnalyticCurve<double>> make_inflection_curve();
extern template std::unique_ptr<AnalyticCurve<float>> make_curve(const std::string&, int, int, float, float, float, float);
extern template std::unique_ptr<AnalyticCurve<double>> make_curve(const std::string&, int, int, double, double, double,
                                                                  double);
extern template CurvePoint<float> analytic_point(const AnalyticCurve<float>&, float);
extern template CurvePoint<double> analytic_point(const AnalyticCurve<double>&, double);
extern template CurvePoint<float> polyline_point(const Vec3<float>*, const Vec3<float>&, const Vec3<float>*);
extern template CurvePoint<double> polyline_point(const Vec3<double>*, const Vec3<double>&, const Vec3<double>*);
extern template void inherit_end(CurvePoint<float>&, const CurvePoint<float>&);
extern template void inherit_end(CurvePoint<double>&, const CurvePoint<double>&);
extern template void apply_curvature_threshold(CurvePoint<float>&, float, float);
extern template void apply_curvature_threshold(CurvePoint<double>&, double, double);
extern template CurveSamples<float> sample_curve(const AnalyticCurve<float>&, std::size_t, float);
extern template CurveSamples<double> sample_curve(const AnalyticCurve<double>&, std::size_t, double);
extern template CurveSamples<float> sample_polyline(std::span<const Vec3<float>>, bool, float);
extern template CurveSamples<double> sample_polyline(std::span<const Vec3<double>>, bool, double);

}  // namespace qv
