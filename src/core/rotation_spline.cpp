#include "rotation_spline.hpp"

#include <algorithm>
#include <cmath>

#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"

namespace qv::detail {

namespace {

using V = Vec3<double>;
using M = std::array<std::array<double, 3>, 3>;

M identity() { return M{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

M skew(const V& r) { return M{{{0, -r[2], r[1]}, {r[2], 0, -r[0]}, {-r[1], r[0], 0}}}; }

M multiply(const M& a, const M& b) {
  M c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

V matrix_times(const M& a, const V& v) {
  V r{};
  for (int i = 0; i < 3; ++i) r[i] = a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2];
  return r;
}

M combine(double a, const M& x, double b, const M& y) {
  M c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i][j] = a * x[i][j] + b * y[i][j];
  return c;
}

M inverse(const M& a) {
  const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1], c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2],
               c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02, inv = 1 / det;
  return M{{{c00 * inv, (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * inv, (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * inv},
            {c01 * inv, (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * inv, (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * inv},
            {c02 * inv, (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * inv, (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * inv}}};
}

// θ̇ = A(θ) ω: A = I + ½[θ]× + k[θ]×², k = (1 − (n/2) cot(n/2))/n² (series below n = 1e-4).
M rate_to_rotvec_dot(const V& r) {
  const double n = norm(r);
  const double k = n > 1e-4 ? (1 - 0.5 * n / std::tan(0.5 * n)) / (n * n) : 1.0 / 12 + n * n / 720;
  const M s = skew(r);
  return combine(1, combine(1, identity(), 0.5, s), k, multiply(s, s));
}

// ω = A(θ)⁻¹ θ̇: I − k1[θ]× + k2[θ]×², k1 = (1 − cos n)/n², k2 = (n − sin n)/n³.
M rotvec_dot_to_rate(const V& r) {
  const double n = norm(r);
  const double k1 = n > 1e-4 ? (1 - std::cos(n)) / (n * n) : 0.5 - n * n / 24;
  const double k2 = n > 1e-4 ? (n - std::sin(n)) / (n * n * n) : 1.0 / 6 - n * n / 120;
  const M s = skew(r);
  return combine(1, combine(1, identity(), -k1, s), k2, multiply(s, s));
}

// The part of ω̇ = A⁻¹θ̈ + (d/dt A⁻¹) θ̇ that θ̈ does not carry.
V nonlinear_term(const V& r, const V& rd) {
  const double n = norm(r), n2 = n * n;
  const double dp = dot(r, rd);
  const V cp = cross(r, rd), ccp = cross(r, cp), dccp = cross(rd, cp);
  double k1, k2, k3;
  if (n > 1e-4) {
    k1 = (-n * std::sin(n) - 2 * (std::cos(n) - 1)) / (n2 * n2);
    k2 = (-2 * n + 3 * std::sin(n) - n * std::cos(n)) / (n2 * n2 * n);
    k3 = (n - std::sin(n)) / (n2 * n);
  } else {
    k1 = 1.0 / 12 - n2 / 180;
    k2 = -1.0 / 60 + n2 / 12604;
    k3 = 1.0 / 6 - n2 / 120;
  }
  return (cp * k1 + ccp * k2) * dp + dccp * k3;
}

}  // namespace

template <class T>
std::vector<std::array<Vec3<T>, 3>> rotation_spline_cubics(std::span<const Quat<T>> keys, std::span<const T> knots) {
  const std::size_t n = keys.size(), m = n - 1;
  std::vector<double> dt(m);
  std::vector<V> r(m), w(m);
  for (std::size_t k = 0; k < m; ++k) {
    dt[k] = double(knots[k + 1]) - double(knots[k]);
    const Quat<double> a = quat_cast<double>(keys[k]), b = quat_cast<double>(keys[k + 1]);
    r[k] = log_map(conjugate(a) * b) * 2.0;
    w[k] = r[k] * (1 / dt[k]);
  }
  std::vector<V> start(m), end_dot(m);
  if (n == 2) {
    start[0] = w[0], end_dot[0] = w[0];
  } else {
    const V first = w[0];
    std::vector<M> a(m), a_inv(m);
    for (std::size_t k = 0; k < m; ++k) a[k] = rate_to_rotvec_dot(r[k]), a_inv[k] = rotvec_dot_to_rate(r[k]);
    // The rates at the inner keys 1 … n−2 (block b is key b + 1): D_b ω_b + L_b ω_{b−1} + U_b ω_{b+1} = y_b,
    // D_b = 4(1/h_b + 1/h_{b+1}) I, L_b = 2 A⁻¹(r_b)/h_b, U_b = 2 A(r_{b+1})/h_{b+1}.
    const std::size_t blocks = n - 2;
    std::vector<V> y0(blocks);
    for (std::size_t b = 0; b < blocks; ++b) y0[b] = r[b] * (6 / (dt[b] * dt[b])) + r[b + 1] * (6 / (dt[b + 1] * dt[b + 1]));
    y0[0] = y0[0] - matrix_times(a_inv[0], first) * (2 / dt[0]);
    y0[blocks - 1] = y0[blocks - 1] - matrix_times(a[m - 1], w[m - 1]) * (2 / dt[m - 1]);
    std::vector<M> c(blocks);
    std::vector<V> d(blocks);
    for (int iteration = 0; iteration < 10; ++iteration) {
      // Block Thomas elimination on the right side with this iterate's nonlinear term.
      for (std::size_t b = 0; b < blocks; ++b) {
        const V y = y0[b] - nonlinear_term(r[b], matrix_times(a[b], w[b]));
        M diag = combine(4 * (1 / dt[b] + 1 / dt[b + 1]), identity(), 0, identity());
        V rhs = y;
        if (b > 0) {
          const M lower = combine(2 / dt[b], a_inv[b], 0, identity());
          diag = combine(1, diag, -1, multiply(lower, c[b - 1]));
          rhs = rhs - matrix_times(lower, d[b - 1]);
        }
        const M inv = inverse(diag);
        if (b + 1 < blocks) c[b] = multiply(inv, combine(2 / dt[b + 1], a[b + 1], 0, identity()));
        d[b] = matrix_times(inv, rhs);
      }
      bool converged = true;
      V next = d[blocks - 1];
      for (std::size_t b = blocks; b-- > 0;) {
        if (b + 1 < blocks) next = d[b] - matrix_times(c[b], next);
        for (int i = 0; i < 3; ++i) converged = converged && std::abs(next[i] - w[b][i]) < 1e-9 * (1 + std::abs(next[i]));
        w[b] = next;
      }
      if (converged) break;
    }
    for (std::size_t k = 0; k < m; ++k) end_dot[k] = matrix_times(a[k], w[k]);
    start[0] = first;
    for (std::size_t k = 1; k < m; ++k) start[k] = w[k - 1];
  }
  std::vector<std::array<Vec3<T>, 3>> out(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double h = dt[k];
    const V c0 = (r[k] * -2.0 + start[k] * h + end_dot[k] * h) * (1 / (h * h * h));
    const V c1 = (r[k] * 3.0 - start[k] * (2 * h) - end_dot[k] * h) * (1 / (h * h));
    // The fixed-point solve above (scipy's) can diverge for keys far apart in rotation at uneven
    // intervals: rates that run off to infinity, or so large that the cubic no longer reaches
    // the next key (r(h) = r_k up to rounding). That is an error, not a curve.
    const V reached = ((c0 * h + c1) * h + start[k]) * h;
    const double miss = norm(reached - r[k]), scale = 1 + norm(r[k]);
    if (!(miss <= 1e-6 * scale)) {
      double shortest = dt[0], longest = dt[0];
      for (double x : dt) shortest = std::min(shortest, x), longest = std::max(longest, x);
      const std::string how = std::isfinite(miss) ? " misses its end key by " + format_number(miss) + " rad"
                                                  : "'s rates are not finite";
      throw Error("rotation spline: the angular rates at the keys diverge (segment " + std::to_string(k + 1) + how +
                  "): keys far apart in rotation at intervals "
                  "from " + format_number(shortest) + " to " + format_number(longest) +
                  " are beyond its fixed-point solve; use catmull-rom, squad or kochanek-bartels, or keys closer in rotation");
    }
    for (int i = 0; i < 3; ++i) out[k][0][i] = T(c0[i]), out[k][1][i] = T(c1[i]), out[k][2][i] = T(start[k][i]);
  }
  return out;
}

template std::vector<std::array<Vec3<float>, 3>> rotation_spline_cubics(std::span<const Quat<float>>, std::span<const float>);
template std::vector<std::array<Vec3<double>, 3>> rotation_spline_cubics(std::span<const Quat<double>>, std::span<const double>);

}  // namespace qv::detail
