#pragma once
/// @file
/// One curve segment as a pyramid of interpolations: de Casteljau's construction, Schlag's
/// recursive cubic (Graphics Gems II, 1991; the notes' "Spline Families")
///   S(x1, x2, x3, x4, t) = L(L(L(x1, x2, f12), L(x2, x3, f23), f123),
///                            L(L(x2, x3, f23), L(x3, x4, f34), f234), f),
/// and its non-uniform generalisations: the Barry–Goldman pyramid of Catmull-Rom with any knots
/// and de Boor's pyramid of the cubic B-spline. Every node is L(left, right, f) with f an affine
/// function (s − a)/(b − a) of the segment's parameter s, so one evaluator serves every family
/// and every interpolator L (interpolators.hpp). Squad's tree (Shoemake 1987) is the one
/// non-triangular pyramid: L(L(x1, x4, t), L(x2, x3, t), 2t(1 − t)).

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "quatviz/core/error.hpp"

namespace qv {

/// The three cubic families of the notes.
enum class CubicFamily { kBezier, kCatmullRom, kBSpline };

/// The notes' f-parameters of Schlag's cubic S(x1, x2, x3, x4, t).
template <class T>
struct SchlagParams {
  T f12, f23, f34, f123, f234, f;
};

/// The f-parameters exactly as the notes list them. Catmull-Rom: t+1, t, t−1, (t+1)/2, t/2, t.
/// Bezier: all t. Uniform B-spline: (t+2)/3, (t+1)/3, t/3, (t+1)/2, t/2, t.
template <class T>
constexpr SchlagParams<T> schlag_params(CubicFamily family, T t) noexcept {
  switch (family) {
    case CubicFamily::kCatmullRom: return {t + 1, t, t - 1, (t + 1) / 2, t / 2, t};
    case CubicFamily::kBSpline: return {(t + 2) / 3, (t + 1) / 3, t / 3, (t + 1) / 2, t / 2, t};
    case CubicFamily::kBezier: break;
  }
  return {t, t, t, t, t, t};
}

/// Schlag's recursive cubic, literally as the notes write it, over any interpolator L.
template <class P, class L>
P schlag_cubic(const P& x1, const P& x2, const P& x3, const P& x4, const SchlagParams<typename L::Scalar>& f,
               const L& interp) {
  const P l23 = interp(x2, x3, f.f23);
  return interp(interp(interp(x1, x2, f.f12), l23, f.f123), interp(l23, interp(x3, x4, f.f34), f.f234), f.f);
}

/// A value and its first two derivatives, for carrying basis functions through a pyramid.
template <class T>
struct Jet {
  T v{0}, d1{0}, d2{0};
};

/// The interpolation pyramid of one segment. Nodes of a triangular pyramid are numbered level by
/// level: level r = 1..degree has degree + 1 − r nodes, node j of level r interpolating nodes
/// j and j + 1 of level r − 1 (level 0 being the points) with f = (s − a)/(b − a).
template <class T>
class Pyramid {
 public:
  enum class Kind { kTriangle, kSquad };
  struct Node {
    T a{0}, b{1};
  };

  /// de Casteljau of the given degree (Bezier when 3), every f = (s − lo)/(hi − lo).
  static Pyramid bernstein(int degree, T lo = T(0), T hi = T(1)) {
    if (degree < 1) throw Error("a Bernstein pyramid needs degree >= 1, got " + std::to_string(degree));
    Pyramid p(Kind::kTriangle, degree, lo, hi);
    p.bernstein_ = true;
    return p;
  }

  /// The Barry–Goldman pyramid of Catmull-Rom with knots t0 < t1 < t2 < t3 (Barry and Goldman,
  /// SIGGRAPH 1988): the segment from the second point to the third over s ∈ [t1, t2]. Knots
  /// −1, 0, 1, 2 give the notes' uniform Catmull-Rom (tension ½). Strictly increasing knots
  /// are a precondition (the Spline builder guarantees them).
  static Pyramid barry_goldman(T t0, T t1, T t2, T t3) {
    Pyramid p(Kind::kTriangle, 3, t1, t2);
    p.nodes_ = {Node{t0, t1}, Node{t1, t2}, Node{t2, t3}, Node{t0, t2}, Node{t1, t3}, Node{t1, t2}};
    return p;
  }

  /// de Boor's pyramid of a cubic B-spline segment with knots u = (u₋₂, u₋₁, u₀, u₁, u₂, u₃):
  /// s ∈ [u₀, u₁]. Knots −2 … 3 give the notes' uniform B-spline.
  static Pyramid de_boor(const std::array<T, 6>& u) {
    Pyramid p(Kind::kTriangle, 3, u[2], u[3]);
    p.nodes_ = {Node{u[0], u[3]}, Node{u[1], u[4]}, Node{u[2], u[5]},
                Node{u[1], u[3]}, Node{u[2], u[4]}, Node{u[2], u[3]}};
    return p;
  }

  /// Squad's tree over points (q_i, s_i, s_{i+1}, q_{i+1}) for s ∈ [lo, hi].
  static Pyramid squad(T lo = T(0), T hi = T(1)) {
    Pyramid p(Kind::kSquad, 3, lo, hi);
    p.bernstein_ = true;  // its one parameter t is (s − lo)/(hi − lo), as in a Bernstein pyramid
    return p;
  }

  /// The same pyramid over another scalar, knot by knot (widening is exact): to evaluate a float
  /// curve's construction in double.
  template <class U>
  Pyramid<U> cast() const {
    Pyramid<U> p(typename Pyramid<U>::Kind(int(kind_)), degree_, U(lo_), U(hi_));
    p.bernstein_ = bernstein_;
    for (std::size_t i = 0; i < nodes_.size(); ++i) p.nodes_[i] = {U(nodes_[i].a), U(nodes_[i].b)};
    return p;
  }

  Kind kind() const noexcept { return kind_; }
  int degree() const noexcept { return degree_; }
  std::size_t point_count() const noexcept { return std::size_t(degree_) + 1; }
  /// The parameter interval [lo, hi] over which the segment runs.
  T lo() const noexcept { return lo_; }
  T hi() const noexcept { return hi_; }
  /// The affine map of node j at level r (1-based).
  Node node(int level, int j) const noexcept {
    if (bernstein_) return Node{lo_, hi_};
    return nodes_[std::size_t(node_index(level, j))];
  }

 private:
  Pyramid(Kind kind, int degree, T lo, T hi) : kind_(kind), degree_(degree), lo_(lo), hi_(hi) {}
  int node_index(int level, int j) const noexcept {
    // Levels 1..r−1 hold degree, degree − 1, ... nodes.
    int index = 0;
    for (int r = 1; r < level; ++r) index += degree_ + 1 - r;
    return index + j;
  }

  template <class U>
  friend class Pyramid;

  Kind kind_;
  int degree_;
  T lo_, hi_;
  bool bernstein_ = false;
  std::array<Node, 6> nodes_{};
};

/// Evaluates a pyramid at parameter s over the points (pyramid.point_count() of them) with the
/// interpolator L. s outside [lo, hi] extrapolates the segment's own construction.
template <class P, class L>
P evaluate_pyramid(const Pyramid<typename L::Scalar>& pyramid, std::span<const P> points,
                   typename L::Scalar s, const L& interp) {
  using T = typename L::Scalar;
  auto f = [&](int level, int j) {
    const auto n = pyramid.node(level, j);
    return (s - n.a) / (n.b - n.a);
  };
  if (pyramid.kind() == Pyramid<T>::Kind::kSquad) {
    const T t = f(1, 0);
    return interp(interp(points[0], points[3], t), interp(points[1], points[2], t), T(2) * t * (T(1) - t));
  }
  const int degree = pyramid.degree();
  std::array<P, 4> small;
  std::vector<P> large;
  P* level = small.data();
  if (degree > 3) {
    large.assign(points.begin(), points.end());
    level = large.data();
  } else {
    for (int i = 0; i <= degree; ++i) small[std::size_t(i)] = points[std::size_t(i)];
  }
  for (int r = 1; r <= degree; ++r)
    for (int j = 0; j <= degree - r; ++j) level[j] = interp(level[j], level[j + 1], f(r, j));
  return level[0];
}

/// evaluate_pyramid of two pyramids, into out0 and out1: the same values as two calls. An
/// interpolator's overload may interleave the two constructions' independent work (the
/// quaternion slerp's does: a cubic's three levels are a chain of dependent slerps, and two
/// chains side by side keep the processor busy while each waits on its own).
template <class P, class L>
void evaluate_pyramid_pair(const Pyramid<typename L::Scalar>& pyramid0, std::span<const P> points0,
                           typename L::Scalar s0, const Pyramid<typename L::Scalar>& pyramid1,
                           std::span<const P> points1, typename L::Scalar s1, const L& interp, P& out0, P& out1) {
  out0 = evaluate_pyramid(pyramid0, points0, s0, interp);
  out1 = evaluate_pyramid(pyramid1, points1, s1, interp);
}

/// de Casteljau's construction of degree points.size() − 1 over the interpolator L, at t ∈ [0, 1]
/// (outside: extrapolation). With Slerp it is the notes' iterated SLERP. Needs two points or more.
template <class P, class L>
P de_casteljau(std::span<const P> points, typename L::Scalar t, const L& interp) {
  if (points.size() < 2) throw Error("de_casteljau needs at least 2 points, got " + std::to_string(points.size()));
  return evaluate_pyramid(Pyramid<typename L::Scalar>::bernstein(int(points.size()) - 1), points, t, interp);
}

/// The weights w_j(s) with which the Euclidean (lerp) pyramid combines its points, p(s) = Σ w_j x_j,
/// with their first and second derivatives in s: the pyramid's basis functions (Bernstein for
/// Bezier, the cardinal basis for Catmull-Rom, the B-spline basis), whatever its knots. They
/// drive the cumulative exponential form. out.size() must be pyramid.point_count().
template <class T>
void pyramid_weights(const Pyramid<T>& pyramid, T s, std::span<Jet<T>> out);

extern template void pyramid_weights(const Pyramid<float>&, float, std::span<Jet<float>>);
extern template void pyramid_weights(const Pyramid<double>&, double, std::span<Jet<double>>);
extern template void pyramid_weights(const Pyramid<long double>&, long double, std::span<Jet<long double>>);

}  // namespace qv
