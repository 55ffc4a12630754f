#pragma once
/// @file
/// Two-parameter families of frames as surfaces on S^3 (the notes' "Surface describes
/// two-degree-of-freedom joint"): the joint surface q(α, β) = exp(α/2 x̂) exp(β/2 ŷ) — whose z
/// component sin(α/2) sin(β/2) is the notes' remark that "x and y rotations combine to give some
/// z rotation" — and a general sampler for any family q(u, v).

#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include "quatviz/core/quat.hpp"

namespace qv {

/// The order of the joint's two rotations.
enum class JointOrder {
  kXThenY,  ///< q = exp(α/2 x̂) exp(β/2 ŷ) = (c_α c_β, s_α c_β, c_α s_β, s_α s_β)
  kYThenX,  ///< q = exp(β/2 ŷ) exp(α/2 x̂) = (c_α c_β, s_α c_β, c_α s_β, −s_α s_β)
};

/// The joint's frame at angles α (about x) and β (about y), radians; c, s of the half angles.
template <class T>
Quat<T> joint_quaternion(T alpha, T beta, JointOrder order) noexcept {
  const T ca = std::cos(alpha / 2), sa = std::sin(alpha / 2), cb = std::cos(beta / 2), sb = std::sin(beta / 2);
  return Quat<T>{ca * cb, sa * cb, ca * sb, order == JointOrder::kXThenY ? sa * sb : -sa * sb};
}

/// A grid of quaternions q(u_i, v_j), rows i (u), columns j (v), sign-continuous along both.
template <class T>
struct QuatGrid {
  std::size_t rows = 0, cols = 0;
  std::vector<T> u, v;
  std::vector<Quat<T>> q;  ///< row-major: q[i * cols + j]
  const Quat<T>& at(std::size_t i, std::size_t j) const { return q[i * cols + j]; }
};

/// Samples any two-parameter family f(u, v) on a rows × cols grid over [u0, u1] × [v0, v1]
/// (both ends included), normalizing each value and choosing signs so that neighbours along the
/// first column and along every row have a non-negative dot. Any finite ranges (a span that
/// overflows, such as [−1e308, 1e308], is sampled by weighing its ends). Errors (qv::Error):
/// fewer than 2 rows or columns; a range that is not finite; a zero or non-finite value of f
/// (naming u and v).
template <class T>
QuatGrid<T> sample_quaternion_surface(const std::function<Quat<T>(T, T)>& f, T u0, T u1, std::size_t rows, T v0, T v1,
                                      std::size_t cols);

/// The joint surface over α ∈ [α0, α1], β ∈ [β0, β1].
template <class T>
QuatGrid<T> joint_surface(T alpha0, T alpha1, std::size_t rows, T beta0, T beta1, std::size_t cols, JointOrder order);

extern template QuatGrid<float> sample_quaternion_surface(const std::function<Quat<float>(float, float)>&, float, float,
                                                          std::size_t, float, float, std::size_t);
extern template QuatGrid<double> sample_quaternion_surface(const std::function<Quat<double>(double, double)>&, double,
                                                           double, std::size_t, double, double, std::size_t);
extern template QuatGrid<float> joint_surface(float, float, std::size_t, float, float, std::size_t, JointOrder);
extern template QuatGrid<double> joint_surface(double, double, std::size_t, double, double, std::size_t, JointOrder);

}  // namespace qv
