#include "quatviz/core/quat_surface.hpp"

#include <cmath>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {

template <class T>
QuatGrid<T> sample_quaternion_surface(const std::function<Quat<T>(T, T)>& f, T u0, T u1, std::size_t rows, T v0, T v1,
                                      std::size_t cols) {
  if (rows < 2 || cols < 2)
    throw Error("quaternion surface: needs at least 2 x 2 samples, got " + std::to_string(rows) + " x " + std::to_string(cols));
  if (!std::isfinite(u0) || !std::isfinite(u1) || !std::isfinite(v0) || !std::isfinite(v1))
    throw Error("quaternion surface: the ranges [" + detail::format_number(double(u0)) + ", " +
                detail::format_number(double(u1)) + "] x [" + detail::format_number(double(v0)) + ", " +
                detail::format_number(double(v1)) + "] are not finite");
  QuatGrid<T> g;
  g.rows = rows;
  g.cols = cols;
  // The k-th of n evenly spaced points of [a, b], its ends exact; a span b - a that overflows
  // (ends of opposite signs near the largest finite value) is weighed out instead.
  auto at = [](T a, T b, std::size_t k, std::size_t n) {
    if (k + 1 == n) return b;
    const T s = T(k) / T(n - 1), span = b - a;
    return std::isfinite(span) ? a + span * s : a * (T(1) - s) + b * s;
  };
  for (std::size_t i = 0; i < rows; ++i) g.u.push_back(at(u0, u1, i, rows));
  for (std::size_t j = 0; j < cols; ++j) g.v.push_back(at(v0, v1, j, cols));
  g.q.resize(rows * cols);
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < cols; ++j) {
      const Quat<T> q = f(g.u[i], g.v[j]);
      const T n = norm(q);
      if (!(n > T(0)) || !std::isfinite(n))
        throw Error("quaternion surface: the family is zero or not finite at u = " + detail::format_number(double(g.u[i])) +
                    ", v = " + detail::format_number(double(g.v[j])));
      Quat<T> unit = normalized(q);
      // Continue the sign from the left neighbour, or from the row above for the first column.
      const Quat<T>* previous = j > 0 ? &g.q[i * cols + j - 1] : (i > 0 ? &g.q[(i - 1) * cols] : nullptr);
      if (previous && dot(*previous, unit) < T(0)) unit = -unit;
      g.q[i * cols + j] = unit;
    }
  }
  return g;
}

template <class T>
QuatGrid<T> joint_surface(T alpha0, T alpha1, std::size_t rows, T beta0, T beta1, std::size_t cols, JointOrder order) {
  return sample_quaternion_surface<T>([order](T a, T b) { return joint_quaternion(a, b, order); }, alpha0, alpha1, rows,
                                      beta0, beta1, cols);
}

template QuatGrid<float> sample_quaternion_surface(const std::function<Quat<float>(float, float)>&, float, float,
                                                   std::size_t, float, float, std::size_t);
template QuatGrid<double> sample_quaternion_surface(const std::function<Quat<double>(double, double)>&, double, double,
                                                    std::size_t, double, double, std::size_t);
template QuatGrid<float> joint_surface(float, float, std::size_t, float, float, std::size_t, JointOrder);
template QuatGrid<double> joint_surface(double, double, std::size_t, double, double, std::size_t, JointOrder);

}  // namespace qv
