// A peer cross-check: Eigen 3.4 (test-only dependency) against quatviz::core on random inputs,
// for the Hamilton product, both matrix conversions and slerp. Eigen stores (x, y, z, w) and
// its Quaternion(w, x, y, z) constructor is scalar-first, like ours.

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "../support/generators.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/core.hpp"

namespace qv {
namespace {

using test::kEps;

QV_FLOATING_TEST_SUITE(EigenPeer);

template <class T>
Eigen::Quaternion<T> to_eigen(const Quat<T>& q) {
  return Eigen::Quaternion<T>(q.w, q.x, q.y, q.z);
}

template <class T>
Quat<T> from_eigen(const Eigen::Quaternion<T>& q) {
  return Quat<T>{q.w(), q.x(), q.y(), q.z()};
}

TYPED_TEST(EigenPeer, ProductAndRotationAgree) {
  using T = TypeParam;
  std::mt19937_64 rng(71);
  for (int n = 0; n < 5000; ++n) {
    const Quat<T> a = test::random_unit<T>(rng), b = test::random_unit<T>(rng);
    EXPECT_LE(test::max_abs_diff(a * b, from_eigen<T>(to_eigen(a) * to_eigen(b))), 4 * kEps<T>);
    const Vec3<T> v = test::random_unit_vec3<T>(rng);
    const Eigen::Matrix<T, 3, 1> ev = to_eigen(a) * Eigen::Matrix<T, 3, 1>(v[0], v[1], v[2]);
    EXPECT_LE(test::max_abs_diff(rotate(a, v), Vec3<T>{{ev.x(), ev.y(), ev.z()}}), 8 * kEps<T>);
  }
}

TYPED_TEST(EigenPeer, MatrixConversionsAgree) {
  using T = TypeParam;
  for (const Quat<T>& q : test::unit_quaternions<T>(72)) {
    const Eigen::Matrix<T, 3, 3> em = to_eigen(q).toRotationMatrix();
    const Mat3<T> m = to_matrix(q);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(m(r, c), em(r, c), 8 * kEps<T>);
    // Eigen's matrix → quaternion (also Shepperd-style) gives the same rotation, up to sign.
    const Quat<T> ours = from_matrix(m);
    const Quat<T> theirs = from_eigen<T>(Eigen::Quaternion<T>(em));
    EXPECT_LE(test::rotation_diff(ours, theirs), 8 * kEps<T>);
  }
}

// Eigen's slerp takes the shortest path and its own branch for nearly identical inputs (a
// linear blend below 1 − dot < eps), so the comparison is with QuatPath::kShortest, within
// 64 eps (Eigen's acos-based angle costs it digits; ours does not).
TYPED_TEST(EigenPeer, SlerpAgrees) {
  using T = TypeParam;
  std::mt19937_64 rng(73);
  for (int n = 0; n < 5000; ++n) {
    const Quat<T> a = test::random_unit<T>(rng), b = test::random_unit<T>(rng);
    for (T t : {T(0), T(0.2), T(0.5), T(0.8), T(1)}) {
      const Quat<T> ours = slerp(a, b, t, QuatPath::kShortest);
      const Quat<T> theirs = from_eigen<T>(to_eigen(a).slerp(t, to_eigen(b)));
      EXPECT_LE(test::rotation_diff(ours, theirs), 64 * kEps<T>) << "t=" << t;
    }
  }
}

}  // namespace
}  // namespace qv
