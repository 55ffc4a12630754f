#pragma once
/// @file
/// 3×3 matrices, row-major: the frames of the notes ("Visualize Quaternion Rotations": each
/// unit quaternion is a 3×3 frame). A rotation matrix's columns are the images of x̂, ŷ, ẑ.

#include <array>
#include <cstddef>

#include "quatviz/core/vec.hpp"

namespace qv {

/// A 3×3 matrix stored row-major: m(r, c) = m.e[3 * r + c].
template <class T>
struct Mat3 {
  std::array<T, 9> e{};

  constexpr T& operator()(std::size_t r, std::size_t c) noexcept { return e[3 * r + c]; }
  constexpr const T& operator()(std::size_t r, std::size_t c) const noexcept { return e[3 * r + c]; }

  /// The identity matrix.
  static constexpr Mat3 identity() noexcept { return Mat3{{T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)}}; }

  /// The matrix whose columns are c0, c1, c2 (a frame from its three axes).
  static constexpr Mat3 from_columns(const Vec3<T>& c0, const Vec3<T>& c1, const Vec3<T>& c2) noexcept {
    return Mat3{{c0[0], c1[0], c2[0], c0[1], c1[1], c2[1], c0[2], c1[2], c2[2]}};
  }

  /// Column c (0, 1, 2): the image of the c-th basis vector.
  constexpr Vec3<T> column(std::size_t c) const noexcept { return {{e[c], e[3 + c], e[6 + c]}}; }

  friend constexpr bool operator==(const Mat3&, const Mat3&) = default;
};

/// Matrix times column vector.
template <class T>
constexpr Vec3<T> operator*(const Mat3<T>& m, const Vec3<T>& v) noexcept {
  return {{m(0, 0) * v[0] + m(0, 1) * v[1] + m(0, 2) * v[2], m(1, 0) * v[0] + m(1, 1) * v[1] + m(1, 2) * v[2],
           m(2, 0) * v[0] + m(2, 1) * v[1] + m(2, 2) * v[2]}};
}

/// Matrix product: (a * b) v = a (b v).
template <class T>
constexpr Mat3<T> operator*(const Mat3<T>& a, const Mat3<T>& b) noexcept {
  Mat3<T> r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return r;
}

/// Transpose.
template <class T>
constexpr Mat3<T> transpose(const Mat3<T>& m) noexcept {
  return Mat3<T>{{m(0, 0), m(1, 0), m(2, 0), m(0, 1), m(1, 1), m(2, 1), m(0, 2), m(1, 2), m(2, 2)}};
}

/// Determinant.
template <class T>
constexpr T determinant(const Mat3<T>& m) noexcept {
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

/// The largest |(mᵀm − I)_ij|: 0 for an orthogonal matrix, the measure from_matrix checks;
/// NaN when m has a NaN entry.
template <class T>
constexpr T orthonormality_error(const Mat3<T>& m) noexcept {
  const Mat3<T> g = transpose(m) * m;
  T worst = T(0);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const T d = g(i, j) - (i == j ? T(1) : T(0));
      const T a = d < T(0) ? -d : d;
      if (!(a <= worst)) worst = a;  // so that a NaN entry makes the error NaN, not 0
    }
  return worst;
}

}  // namespace qv
