// mat3.hpp: the 3×3 matrices of rotations — products, transpose, determinant, columns, and the
// orthonormality measure from_matrix checks.

#include "quatviz/core/mat3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

TEST(Mat3, ProductTransposeDeterminant) {
  const Mat3<double> a{{1, 2, 3, 4, 5, 6, 7, 8, 10}};
  EXPECT_EQ(determinant(a), -3.0);
  EXPECT_EQ(transpose(a)(0, 2), 7.0);
  EXPECT_EQ(a * Mat3<double>::identity(), a);
  EXPECT_EQ((a * Vec3<double>{{1, 0, 0}}), a.column(0));
  EXPECT_EQ((a * a)(0, 0), 1.0 * 1 + 2 * 4 + 3 * 7);
  EXPECT_EQ(Mat3<double>::from_columns(a.column(0), a.column(1), a.column(2)), a);
  EXPECT_EQ(orthonormality_error(Mat3<double>::identity()), 0.0);
  const Mat3<double> stretched{{2, 0, 0, 0, 1, 0, 0, 0, 1}};
  EXPECT_EQ(orthonormality_error(stretched), 3.0);
  Mat3<double> with_nan = Mat3<double>::identity();
  with_nan(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(orthonormality_error(with_nan)));
}

// A rotation's matrix is orthonormal to round-off (8 eps: a few roundings of each entry), its
// transpose its inverse, its determinant 1.
TEST(Mat3, RotationMatricesAreOrthonormal) {
  const Mat3<double> r = to_matrix(from_axis_angle(Vec3<double>{{1, -2, 0.5}}, 2.3));
  constexpr double kEps8 = 8 * std::numeric_limits<double>::epsilon();
  EXPECT_LT(orthonormality_error(r), kEps8);
  EXPECT_NEAR(determinant(r), 1.0, kEps8);
  const Mat3<double> i = transpose(r) * r;
  for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(i.e[k], Mat3<double>::identity().e[k], kEps8);
  // Columns are the images of the axes.
  for (std::size_t c = 0; c < 3; ++c) {
    Vec3<double> e{};
    e[c] = 1;
    EXPECT_EQ(r * e, r.column(c));
  }
}

}  // namespace
}  // namespace qv
