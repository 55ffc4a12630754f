#pragma once
/// @file
/// Fixed-size vectors of R^N (and so points of S^(N-1)): a std::array with arithmetic.
/// Run-time-sized vectors are plain std::span<T> / std::span<const T>; the algorithms of
/// sphere.hpp and projection.hpp take both.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

namespace qv {

/// A vector of R^N with value semantics; an aggregate, so `Vec<double, 3>{1, 2, 3}` works.
template <class T, std::size_t N>
struct Vec {
  static_assert(N >= 1, "a vector needs at least one component");
  std::array<T, N> c{};

  static constexpr std::size_t size() noexcept { return N; }
  constexpr T& operator[](std::size_t i) noexcept { return c[i]; }
  constexpr const T& operator[](std::size_t i) const noexcept { return c[i]; }
  constexpr T* data() noexcept { return c.data(); }
  constexpr const T* data() const noexcept { return c.data(); }
  constexpr auto begin() noexcept { return c.begin(); }
  constexpr auto end() noexcept { return c.end(); }
  constexpr auto begin() const noexcept { return c.begin(); }
  constexpr auto end() const noexcept { return c.end(); }

  /// A fixed-extent view of the components, for the span-based algorithms.
  constexpr std::span<T, N> span() noexcept { return std::span<T, N>(c); }
  /// A read-only fixed-extent view of the components.
  constexpr std::span<const T, N> span() const noexcept { return std::span<const T, N>(c); }

  friend constexpr bool operator==(const Vec&, const Vec&) = default;
};

template <class T>
using Vec2 = Vec<T, 2>;
template <class T>
using Vec3 = Vec<T, 3>;
template <class T>
using Vec4 = Vec<T, 4>;

/// Component-wise sum.
template <class T, std::size_t N>
constexpr Vec<T, N> operator+(const Vec<T, N>& a, const Vec<T, N>& b) noexcept {
  Vec<T, N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = a[i] + b[i];
  return r;
}

/// Component-wise difference.
template <class T, std::size_t N>
constexpr Vec<T, N> operator-(const Vec<T, N>& a, const Vec<T, N>& b) noexcept {
  Vec<T, N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = a[i] - b[i];
  return r;
}

/// Negation.
template <class T, std::size_t N>
constexpr Vec<T, N> operator-(const Vec<T, N>& a) noexcept {
  Vec<T, N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = -a[i];
  return r;
}

/// Scaling by s.
template <class T, std::size_t N>
constexpr Vec<T, N> operator*(const Vec<T, N>& a, T s) noexcept {
  Vec<T, N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = a[i] * s;
  return r;
}

/// Scaling by s.
template <class T, std::size_t N>
constexpr Vec<T, N> operator*(T s, const Vec<T, N>& a) noexcept {
  return a * s;
}

/// Division by s; precondition s != 0.
template <class T, std::size_t N>
constexpr Vec<T, N> operator/(const Vec<T, N>& a, T s) noexcept {
  Vec<T, N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = a[i] / s;
  return r;
}

/// Euclidean inner product.
template <class T, std::size_t N>
constexpr T dot(const Vec<T, N>& a, const Vec<T, N>& b) noexcept {
  T s = T(0);
  for (std::size_t i = 0; i < N; ++i) s += a[i] * b[i];
  return s;
}

/// Squared Euclidean length.
template <class T, std::size_t N>
constexpr T squared_norm(const Vec<T, N>& a) noexcept {
  return dot(a, a);
}

/// Euclidean length.
template <class T, std::size_t N>
T norm(const Vec<T, N>& a) noexcept {
  return std::sqrt(squared_norm(a));
}

namespace detail {

// The stable norm of p[0..n), see stable_norm.
template <class T>
T stable_norm(const T* p, std::size_t n) noexcept {
  T s2 = T(0);
  for (std::size_t i = 0; i < n; ++i) s2 += p[i] * p[i];
  if (s2 >= std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon() && s2 <= std::numeric_limits<T>::max())
    return std::sqrt(s2);
  if (std::isnan(s2)) return s2;
  T m = T(0);
  for (std::size_t i = 0; i < n; ++i) m = std::max(m, std::abs(p[i]));
  if (m == T(0) || std::isinf(m)) return m;
  T r2 = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    const T c = p[i] / m;
    r2 += c * c;
  }
  return m * std::sqrt(r2);
}

}  // namespace detail

/// |a| without spurious underflow or overflow (Eigen's stableNorm): the plain sqrt of the sum of
/// squares when that sum is a normal number, else the sum rescaled by the largest |a_i|. So a
/// vector as short as the smallest subnormal still has its length, not 0. NaN in, NaN out.
template <class T, std::size_t N>
T stable_norm(const Vec<T, N>& a) noexcept {
  return detail::stable_norm(a.data(), N);
}

namespace detail {
/// The exponent e for which vectors a and b scaled by 2^−e have their largest component in
/// [1, 2), or 0 when their squares need no scaling (all between sqrt(min/eps) and sqrt(max)/4)
/// or they are zero or not finite: geometry that is invariant under scaling (directions,
/// reflections) is computed on the scaled vectors without underflow or overflow.
template <class T, std::size_t N>
int unit_range_exponent(const Vec<T, N>& a, const Vec<T, N>& b) noexcept {
  T m = T(0);
  for (std::size_t i = 0; i < N; ++i) m = std::max({m, std::abs(a[i]), std::abs(b[i])});
  if (!(m > T(0)) || !std::isfinite(m)) return 0;
  const T lo = std::sqrt(std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon());
  const T hi = std::sqrt(std::numeric_limits<T>::max()) / T(4);
  if (m >= lo && m <= hi) return 0;
  return std::ilogb(m);
}

/// a·2^e, exact (scalbn on each component).
template <class T, std::size_t N>
Vec<T, N> scaled_by_power_of_two(const Vec<T, N>& a, int e) noexcept {
  Vec<T, N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = std::scalbn(a[i], e);
  return r;
}
}  // namespace detail

/// a / |a|; precondition |a| > 0 (a zero vector gives non-finite components).
template <class T, std::size_t N>
Vec<T, N> normalized(const Vec<T, N>& a) noexcept {
  return a / norm(a);
}

/// Cross product of R^3, right-handed: cross(x̂, ŷ) = ẑ.
template <class T>
constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

}  // namespace qv
