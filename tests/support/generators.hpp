#pragma once
// Inputs for the law tests: uniform random points of S^3 and R^3, and Eigen's list of
// adversarial cases (θ → 0 down to sqrt of the smallest normal, θ near π, w = −0.0, nearly
// identical and nearly antipodal pairs). Random values are drawn in double and rounded to T,
// so float and double see the same geometry.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "quatviz/core/mat3.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/vec.hpp"

namespace qv::test {

template <class T>
constexpr T kEps = std::numeric_limits<T>::epsilon();

inline constexpr std::size_t kRandomCount = 4000;

template <class T>
Quat<T> to_t(double w, double x, double y, double z) {
  return Quat<T>{T(w), T(x), T(y), T(z)};
}

// A uniformly distributed point of S^3 (normalized Gaussian), rounded to T and renormalized in T.
template <class T>
Quat<T> random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  double v[4];
  double n = 0;
  do {
    n = 0;
    for (double& c : v) {
      c = g(rng);
      n += c * c;
    }
  } while (n < 1e-6);
  n = std::sqrt(n);
  const Quat<T> q = to_t<T>(v[0] / n, v[1] / n, v[2] / n, v[3] / n);
  return q * (T(1) / norm(q));
}

template <class T>
Vec3<T> random_unit_vec3(std::mt19937_64& rng) {
  const Quat<T> q = random_unit<T>(rng);
  const Vec3<T> v = q.vec();
  return v / norm(v);
}

// The rotation by angle about a unit axis, built in long double then rounded, so that tests of
// qv's own axis-angle code do not depend on it.
template <class T>
Quat<T> rotation_about(const Vec3<T>& axis, long double angle) {
  const long double s = std::sin(angle / 2), c = std::cos(angle / 2);
  return Quat<T>{T(c), T(s * axis[0]), T(s * axis[1]), T(s * axis[2])};
}

// Random unit quaternions followed by the adversarial list.
template <class T>
std::vector<Quat<T>> unit_quaternions(std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::vector<Quat<T>> out;
  for (std::size_t i = 0; i < kRandomCount; ++i) out.push_back(random_unit<T>(rng));
  constexpr double kPi = std::numbers::pi;
  // Axis-aligned rotations and the double cover's special points.
  for (const Quat<T>& q : {to_t<T>(1, 0, 0, 0), to_t<T>(-1, 0, 0, 0), to_t<T>(0, 1, 0, 0), to_t<T>(0, 0, 1, 0),
                           to_t<T>(0, 0, 0, 1), to_t<T>(-0.0, 1, 0, 0), to_t<T>(-0.0, 0, -1, 0),
                           to_t<T>(-0.0, 0, 0, -1), to_t<T>(std::sqrt(0.5), std::sqrt(0.5), 0, 0),
                           to_t<T>(-std::sqrt(0.5), 0, 0, std::sqrt(0.5))})
    out.push_back(q);
  // θ → 0 down to sqrt of the smallest normal, θ near π and near 2π (w near −1), random axes.
  const double smallest = std::sqrt(double(std::numeric_limits<T>::min()));
  for (double theta = 0.5; theta >= smallest; theta /= 7.0) {
    const Vec3<T> axis = random_unit_vec3<T>(rng);
    out.push_back(rotation_about(axis, theta));
    out.push_back(rotation_about(axis, -theta));
    out.push_back(rotation_about(axis, kPi - theta));
    out.push_back(rotation_about(axis, kPi + theta));
    out.push_back(rotation_about(axis, 2 * kPi - theta));
  }
  return out;
}

// Pairs (a, b) of unit quaternions: random, then nearly identical, identical, orthogonal,
// nearly antipodal and antipodal.
template <class T>
std::vector<std::pair<Quat<T>, Quat<T>>> unit_pairs(std::uint64_t seed = 2) {
  std::mt19937_64 rng(seed);
  std::vector<std::pair<Quat<T>, Quat<T>>> out;
  for (std::size_t i = 0; i < kRandomCount; ++i) out.emplace_back(random_unit<T>(rng), random_unit<T>(rng));
  const double smallest = std::sqrt(double(std::numeric_limits<T>::min()));
  for (double theta = 0.5; theta >= smallest; theta /= 5.0) {
    const Quat<T> a = random_unit<T>(rng);
    const Quat<T> d = rotation_about(random_unit_vec3<T>(rng), theta);
    out.emplace_back(a, a * d);   // nearly identical
    out.emplace_back(a, -(a * d));  // nearly antipodal as points of S^3
  }
  for (int i = 0; i < 20; ++i) {
    const Quat<T> a = random_unit<T>(rng);
    out.emplace_back(a, a);
    out.emplace_back(a, -a);
    out.emplace_back(a, a * to_t<T>(0, 1, 0, 0));  // dot exactly 0 up to rounding
  }
  return out;
}

// Vectors of R^3 for exp/log laws: random directions with lengths across [0, π), and tiny ones.
template <class T>
std::vector<Vec3<T>> exp_map_vectors(std::uint64_t seed = 3) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> len(0.0, 3.1);
  std::vector<Vec3<T>> out;
  for (std::size_t i = 0; i < kRandomCount; ++i) out.push_back(random_unit_vec3<T>(rng) * T(len(rng)));
  const double smallest = std::sqrt(double(std::numeric_limits<T>::min()));
  for (double r = 0.5; r >= smallest; r /= 7.0) out.push_back(random_unit_vec3<T>(rng) * T(r));
  out.push_back(Vec3<T>{});
  return out;
}

// The largest component difference, the natural error measure of R^4.
template <class T>
T max_abs_diff(const Quat<T>& a, const Quat<T>& b) {
  return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

template <class T, std::size_t N>
T max_abs_diff(const Vec<T, N>& a, const Vec<T, N>& b) {
  T m = T(0);
  for (std::size_t i = 0; i < N; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

template <class T>
T max_abs_diff(const Mat3<T>& a, const Mat3<T>& b) {
  T m = T(0);
  for (std::size_t i = 0; i < 9; ++i) m = std::max(m, std::abs(a.e[i] - b.e[i]));
  return m;
}

// The same rotation up to the double cover: min over ±.
template <class T>
T rotation_diff(const Quat<T>& a, const Quat<T>& b) {
  return std::min(max_abs_diff(a, b), max_abs_diff(a, -b));
}

}  // namespace qv::test
