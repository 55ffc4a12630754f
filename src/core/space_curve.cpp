#include "quatviz/core/space_curve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {

namespace {

// Parameters in curve names: six significant digits, "0.4" rather than "0.40000000000000002".
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

template <class T>
class Circle final : public AnalyticCurve<T> {
 public:
  explicit Circle(T r) : r_(r) {}
  CurveJet<T> jet(T s) const override {
    const T c = std::cos(s), n = std::sin(s);
    return {{{r_ * c, r_ * n, T(0)}}, {{-r_ * n, r_ * c, T(0)}}, {{-r_ * c, -r_ * n, T(0)}}};
  }
  T begin() const override { return T(0); }
  T end() const override { return T(2) * std::numbers::pi_v<T>; }
  bool closed() const override { return true; }
  std::string name() const override { return "circle r=" + short_number(double(r_)); }

 private:
  T r_;
};

template <class T>
class Helix final : public AnalyticCurve<T> {
 public:
  Helix(T r, T pitch, T turns) : r_(r), c_(pitch / (T(2) * std::numbers::pi_v<T>)), pitch_(pitch), turns_(turns) {}
  CurveJet<T> jet(T s) const override {
    const T c = std::cos(s), n = std::sin(s);
    return {{{r_ * c, r_ * n, c_ * s}}, {{-r_ * n, r_ * c, c_}}, {{-r_ * c, -r_ * n, T(0)}}};
  }
  T begin() const override { return T(0); }
  T end() const override { return T(2) * std::numbers::pi_v<T> * turns_; }
  bool closed() const override { return false; }
  std::string name() const override {
    return "helix r=" + short_number(double(r_)) + " pitch=" + short_number(double(pitch_)) +
           " turns=" + short_number(double(turns_));
  }

 private:
  T r_, c_, pitch_, turns_;
};

template <class T>
class TorusKnot final : public AnalyticCurve<T> {
 public:
  TorusKnot(int p, int q, T big, T small) : p_(p), q_(q), big_(big), small_(small) {}
  CurveJet<T> jet(T s) const override {
    const T p = T(p_), q = T(q_);
    const T cp = std::cos(p * s), sp = std::sin(p * s), cq = std::cos(q * s), sq = std::sin(q * s);
    const T rho = big_ + small_ * cq, drho = -small_ * q * sq, ddrho = -small_ * q * q * cq;
    CurveJet<T> j;
    j.position = {{rho * cp, rho * sp, small_ * sq}};
    j.d1 = {{drho * cp - rho * p * sp, drho * sp + rho * p * cp, small_ * q * cq}};
    j.d2 = {{ddrho * cp - T(2) * drho * p * sp - rho * p * p * cp, ddrho * sp + T(2) * drho * p * cp - rho * p * p * sp,
             -small_ * q * q * sq}};
    return j;
  }
  T begin() const override { return T(0); }
  T end() const override { return T(2) * std::numbers::pi_v<T>; }
  bool closed() const override { return true; }
  std::string name() const override {
    return "torus-knot p=" + std::to_string(p_) + " q=" + std::to_string(q_) + " R=" + short_number(double(big_)) +
           " r=" + short_number(double(small_));
  }

 private:
  int p_, q_;
  T big_, small_;
};

template <class T>
class InflectionCurve final : public AnalyticCurve<T> {
 public:
  CurveJet<T> jet(T s) const override {
    CurveJet<T> j;
    if (s < T(0)) {
      j.position = {{s, s * s * s + T(1.5) * s * s * s * s, T(0)}};
      j.d1 = {{T(1), T(3) * s * s + T(6) * s * s * s, T(0)}};
      j.d2 = {{T(0), T(6) * s + T(18) * s * s, T(0)}};
    } else {
      j.position = {{s, T(0), T(0)}};
      j.d1 = {{T(1), T(0), T(0)}};
      j.d2 = {{T(0), T(0), T(0)}};
    }
    return j;
  }
  T begin() const override { return T(-1); }
  T end() const override { return T(1); }
  bool closed() const override { return false; }
  std::string name() const override { return "inflection"; }
};

template <class T>
T bounding_diagonal(const std::vector<Vec3<T>>& p) {
  Vec3<T> lo = p.front(), hi = p.front();
  for (const Vec3<T>& v : p)
    for (std::size_t i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], v[i]);
      hi[i] = std::max(hi[i], v[i]);
    }
  // In halves, so that a box spanning ±max stays finite; stable_norm for tiny and huge curves.
  return T(2) * stable_norm(hi * T(0.5) - lo * T(0.5));
}

// Principal normals where κ · size clears the threshold; zero (undefined) elsewhere.
// The one rule for where the principal normal exists: κ · size above the threshold.
template <class T>
bool normal_defined(T curvature, T size, T threshold) {
  return curvature * size > threshold;
}

template <class T>
void clear_small_curvature(CurveSamples<T>& c, T threshold) {
  const T size = bounding_diagonal(c.position);
  for (std::size_t i = 0; i < c.position.size(); ++i)
    if (!normal_defined(c.curvature[i], size, threshold)) c.normal[i] = Vec3<T>{};
}

}  // namespace

template <class T>
std::unique_ptr<AnalyticCurve<T>> make_circle(T radius) {
  if (!(radius > T(0))) throw Error("circle: the radius must be positive, got " + detail::format_number(double(radius)));
  return std::make_unique<Circle<T>>(radius);
}

template <class T>
std::unique_ptr<AnalyticCurve<T>> make_helix(T radius, T pitch, T turns) {
  if (!(radius > T(0))) throw Error("helix: the radius must be positive, got " + detail::format_number(double(radius)));
  if (!(turns > T(0))) throw Error("helix: the number of turns must be positive, got " + detail::format_number(double(turns)));
  if (!std::isfinite(pitch)) throw Error("helix: the pitch must be finite");
  return std::make_unique<Helix<T>>(radius, pitch, turns);
}

template <class T>
std::unique_ptr<AnalyticCurve<T>> make_torus_knot(int p, int q, T major_radius, T minor_radius) {
  if (p < 1 || q < 1) throw Error("torus-knot: p and q must be >= 1, got p=" + std::to_string(p) + " q=" + std::to_string(q));
  if (std::gcd(p, q) != 1)
    throw Error("torus-knot: p=" + std::to_string(p) + " and q=" + std::to_string(q) +
                " have a common factor, which makes a link of several curves, not a knot");
  if (!(minor_radius > T(0)) || !(major_radius > minor_radius))
    throw Error("torus-knot: needs 0 < r < R, got R=" + detail::format_number(double(major_radius)) +
                " r=" + detail::format_number(double(minor_radius)));
  return std::make_unique<TorusKnot<T>>(p, q, major_radius, minor_radius);
}

template <class T>
std::unique_ptr<AnalyticCurve<T>> make_trefoil() {
  return make_torus_knot<T>(2, 3, T(1), T(0.4));
}

template <class T>
std::unique_ptr<AnalyticCurve<T>> make_inflection_curve() {
  return std::make_unique<InflectionCurve<T>>();
}

template <class T>
std::unique_ptr<AnalyticCurve<T>> make_curve(const std::string& name, int p, int q, T radius, T minor_radius, T pitch,
                                             T turns) {
  if (name == "circle") return make_circle(radius);
  if (name == "helix") return make_helix(radius, pitch, turns);
  if (name == "torus-knot") return make_torus_knot(p, q, radius, minor_radius);
  if (name == "trefoil") return make_trefoil<T>();
  if (name == "inflection") return make_inflection_curve<T>();
  throw Error("unknown curve '" + name + "' (use one of circle, helix, torus-knot, trefoil, inflection)");
}

template <class T>
CurvePoint<T> analytic_point(const AnalyticCurve<T>& curve, T s) {
  const CurveJet<T> j = curve.jet(s);
  const T speed = norm(j.d1);
  if (!(speed > T(0))) throw Error(curve.name() + ": the curve stops (x' = 0) at s = " + detail::format_number(double(s)));
  const Vec3<T> bend = cross(j.d1, j.d2);
  const Vec3<T> nv = cross(bend, j.d1);
  const T nn = norm(nv);
  return CurvePoint<T>{j.position, j.d1 / speed, nn > T(0) ? nv / nn : Vec3<T>{}, norm(bend) / (speed * speed * speed)};
}

template <class T>
CurvePoint<T> polyline_point(const Vec3<T>* prev, const Vec3<T>& cur, const Vec3<T>* next) {
  CurvePoint<T> p;
  p.position = cur;
  // The frame is invariant under scaling the polyline: chords whose squares would underflow or
  // overflow are scaled by a power of two first (exact), and the curvature scaled back.
  Vec3<T> a = prev ? cur - *prev : Vec3<T>{}, b = next ? *next - cur : Vec3<T>{};
  const int e = detail::unit_range_exponent(a, b);
  if (e != 0) a = detail::scaled_by_power_of_two(a, -e), b = detail::scaled_by_power_of_two(b, -e);
  if (!prev || !next) {
    p.tangent = normalized(next ? b : a);
    return p;
  }
  const T la = norm(a), lb = norm(b);
  // The tangent of the circle through the three points: exact for unevenly sampled circles.
  const Vec3<T> sum = a * (lb / la) + b * (la / lb);
  if (!(norm(sum) > T(16) * std::numeric_limits<T>::epsilon() * (la + lb))) {
    p.tangent = a / la;
    p.curvature = std::numeric_limits<T>::infinity();
    return p;
  }
  p.tangent = normalized(sum);
  const Vec3<T> ua = a / la, ub = b / lb;
  const T turn = std::atan2(norm(cross(ua, ub)), dot(ua, ub));
  p.curvature = std::scalbn(T(2) * std::sin(turn) / norm(a + b), -e);
  Vec3<T> nv = ub - ua;
  nv = nv - p.tangent * dot(nv, p.tangent);
  const T nn = norm(nv);
  if (nn > T(0)) p.normal = nv / nn;
  return p;
}

template <class T>
void inherit_end(CurvePoint<T>& end, const CurvePoint<T>& neighbour) {
  end.curvature = neighbour.curvature;
  const Vec3<T> nv = neighbour.normal - end.tangent * dot(neighbour.normal, end.tangent);
  const T nn = norm(nv);
  end.normal = nn > T(0) ? nv / nn : Vec3<T>{};
}

template <class T>
void apply_curvature_threshold(CurvePoint<T>& point, T size, T threshold) {
  if (!normal_defined(point.curvature, size, threshold)) point.normal = Vec3<T>{};
}

template <class T>
CurveSamples<T> sample_curve(const AnalyticCurve<T>& curve, std::size_t n, T curvature_threshold) {
  const bool closed = curve.closed();
  if (n < (closed ? 3u : 2u))
    throw Error(curve.name() + ": needs at least " + std::to_string(closed ? 3 : 2) + " samples, got " + std::to_string(n));
  CurveSamples<T> c;
  c.closed = closed;
  const T a = curve.begin(), b = curve.end();
  const std::size_t steps = closed ? n : n - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const T s = i + 1 == n && !closed ? b : a + (b - a) * T(i) / T(steps);
    const CurvePoint<T> p = analytic_point(curve, s);
    c.s.push_back(s);
    c.position.push_back(p.position);
    c.tangent.push_back(p.tangent);
    c.normal.push_back(p.normal);
    c.curvature.push_back(p.curvature);
  }
  clear_small_curvature(c, curvature_threshold);
  return c;
}

template <class T>
CurveSamples<T> sample_polyline(std::span<const Vec3<T>> points, bool closed, T curvature_threshold) {
  const std::size_t n = points.size();
  if (n < (closed ? 3u : 2u))
    throw Error("polyline: needs at least " + std::to_string(closed ? 3 : 2) + " points, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      if (!std::isfinite(points[i][k])) throw Error("polyline: point " + std::to_string(i) + " is not finite");
  const std::size_t chords = closed ? n : n - 1;
  for (std::size_t i = 0; i < chords; ++i)
    if (!(stable_norm(points[(i + 1) % n] - points[i]) > T(0)))
      throw Error("polyline: points " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                  " are equal, so there is no tangent between them");
  CurveSamples<T> c;
  c.closed = closed;
  T s = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3<T>* prev = closed || i > 0 ? &points[(i + n - 1) % n] : nullptr;
    const Vec3<T>* next = closed || i + 1 < n ? &points[(i + 1) % n] : nullptr;
    const CurvePoint<T> p = polyline_point(prev, points[i], next);
    c.s.push_back(s);
    if (i < chords) s += stable_norm(points[(i + 1) % n] - points[i]);
    c.position.push_back(p.position);
    c.tangent.push_back(p.tangent);
    c.normal.push_back(p.normal);
    c.curvature.push_back(p.curvature);
  }
  if (!closed && n >= 3) {
    for (std::size_t e : {std::size_t(0), n - 1}) {
      const std::size_t from = e == 0 ? 1 : n - 2;
      CurvePoint<T> end{c.position[e], c.tangent[e], c.normal[e], c.curvature[e]};
      inherit_end(end, CurvePoint<T>{c.position[from], c.tangent[from], c.normal[from], c.curvature[from]});
      c.normal[e] = end.normal;
      c.curvature[e] = end.curvature;
    }
  }
  clear_small_curvature(c, curvature_threshold);
  return c;
}

#define QV_INSTANTIATE_SPACE_CURVE(T)                                                                    \
  template std::unique_ptr<AnalyticCurve<T>> make_circle(T);                                             \
  template std::unique_ptr<AnalyticCurve<T>> make_helix(T, T, T);                                        \
  template std::unique_ptr<AnalyticCurve<T>> make_torus_knot(int, int, T, T);                            \
  template std::unique_ptr<AnalyticCurve<T>> make_trefoil();                                             \
  template std::unique_ptr<AnalyticCurve<T>> make_inflection_curve();                                    \
  template std::unique_ptr<AnalyticCurve<T>> make_curve(const std::string&, int, int, T, T, T, T);       \
  template CurvePoint<T> analytic_point(const AnalyticCurve<T>&, T);                                     \
  template CurvePoint<T> polyline_point(const Vec3<T>*, const Vec3<T>&, const Vec3<T>*);                 \
  template void inherit_end(CurvePoint<T>&, const CurvePoint<T>&);                                       \
  template void apply_curvature_threshold(CurvePoint<T>&, T, T);                                         \
  template CurveSamples<T> sample_curve(const AnalyticCurve<T>&, std::size_t, T);                        \
  template CurveSamples<T> sample_polyline(std::span<const Vec3<T>>, bool, T);
QV_INSTANTIATE_SPACE_CURVE(float)
QV_INSTANTIATE_SPACE_CURVE(double)

}  // namespace qv
