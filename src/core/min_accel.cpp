#include "quatviz/core/min_accel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/interpolators.hpp"
#include "quatviz/core/spline.hpp"

namespace qv {

namespace {

using V3 = Vec3<double>;

// A symmetric positive definite pentadiagonal matrix (band 2), factored as L D Lᵀ.
struct Pentadiagonal {
  std::vector<double> d, e, f;  // A(i,i), A(i,i+1), A(i,i+2)

  explicit Pentadiagonal(std::size_t n) : d(n, 0.0), e(n, 0.0), f(n, 0.0) {}

  void add(std::size_t i, std::size_t j, double v) {
    if (i > j) std::swap(i, j);
    if (j == i) d[i] += v;
    else if (j == i + 1) e[i] += v;
    else f[i] += v;
  }

  // In place: d ← D, e ← L(i+1, i), f ← L(i+2, i).
  void factor() {
    const std::size_t n = d.size();
    for (std::size_t i = 0; i < n; ++i) {
      double di = d[i];
      if (i >= 1) di -= e[i - 1] * e[i - 1] * d[i - 1];
      if (i >= 2) di -= f[i - 2] * f[i - 2] * d[i - 2];
      d[i] = di;
      if (!(di > 0)) throw Error("min_accel_spline: the normal equations are singular (repeated keys?)");
      if (i + 1 < n) {
        double ei = e[i];
        if (i >= 1) ei -= f[i - 1] * e[i - 1] * d[i - 1];
        e[i] = ei / di;
      }
      if (i + 2 < n) f[i] = f[i] / di;
    }
  }

  void solve(std::vector<double>& b) const {
    const std::size_t n = d.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (i >= 1) b[i] -= e[i - 1] * b[i - 1];
      if (i >= 2) b[i] -= f[i - 2] * b[i - 2];
    }
    for (std::size_t i = 0; i < n; ++i) b[i] /= d[i];
    for (std::size_t i = n; i-- > 0;) {
      if (i + 1 < n) b[i] -= e[i] * b[i + 1];
      if (i + 2 < n) b[i] -= f[i] * b[i + 2];
    }
  }
};

struct Problem {
  std::vector<double> x;     // parameter of each sample
  std::vector<bool> fixed;   // keys
  bool closed = false;
  double period = 0;         // closed: x of the wrap-around copy of sample 0 is x[0] + period
  bool negate_wrap = false;  // closed: the loop closes through −q_0 (its keys end on the far side)

  std::size_t size() const { return x.size(); }
  double h(std::size_t j) const {  // the interval j → j + 1
    return j + 1 < x.size() ? x[j + 1] - x[j] : x[0] + period - x[j];
  }
};

// Sample b seen as the neighbour of sample j: negated when the pair straddles a negated wrap.
Quatd neighbour(const Problem& p, const std::vector<Quatd>& q, std::size_t j, std::size_t b) {
  const bool wraps = p.closed && ((b + 1) % p.size() == 0 ? j == 0 : (j + 1) % p.size() == 0 ? b == 0 : false);
  return p.negate_wrap && wraps ? -q[b] : q[b];
}

// The interior nodes j whose acceleration term enters E, with their neighbours.
template <class F>
void for_each_term(const Problem& p, F&& f) {
  const std::size_t n = p.size();
  if (p.closed) {
    for (std::size_t j = 0; j < n; ++j) f((j + n - 1) % n, j, (j + 1) % n, p.h((j + n - 1) % n), p.h(j));
  } else {
    for (std::size_t j = 1; j + 1 < n; ++j) f(j - 1, j, j + 1, p.h(j - 1), p.h(j));
  }
}

double energy(const Problem& p, const std::vector<Quatd>& q) {
  double e = 0;
  for_each_term(p, [&](std::size_t a, std::size_t j, std::size_t b, double ha, double hb) {
    const V3 w_before = log_map(conjugate(neighbour(p, q, j, a)) * q[j]) * (2.0 / ha);
    const V3 w_after = log_map(conjugate(q[j]) * neighbour(p, q, j, b)) * (2.0 / hb);
    const double m = 0.5 * (ha + hb);
    e += squared_norm((w_after - w_before) / m) * m;
  });
  return e;
}

// One Gauss–Newton direction δ (one V3 per sample; zero at keys).
std::vector<V3> gauss_newton_step(const Problem& p, const std::vector<Quatd>& q) {
  const std::size_t n = p.size();
  Pentadiagonal a(n);
  std::array<std::vector<double>, 3> g;
  for (auto& c : g) c.assign(n, 0.0);
  double wrap = 0;  // closed: the one coupling across the cut at sample 0, between n−1 and 1
  for_each_term(p, [&](std::size_t ia, std::size_t j, std::size_t ib, double ha, double hb) {
    const double m = 0.5 * (ha + hb), s = std::sqrt(m);
    const V3 w_before = log_map(conjugate(neighbour(p, q, j, ia)) * q[j]) * (2.0 / ha);
    const V3 w_after = log_map(conjugate(q[j]) * neighbour(p, q, j, ib)) * (2.0 / hb);
    const V3 r = (w_after - w_before) * (s / m);
    const std::array<std::size_t, 3> idx{ia, j, ib};
    const std::array<double, 3> c{s * 2.0 / (ha * m), -s * (2.0 / hb + 2.0 / ha) / m, s * 2.0 / (hb * m)};
    for (std::size_t u = 0; u < 3; ++u) {
      if (p.fixed[idx[u]]) continue;
      for (int comp = 0; comp < 3; ++comp) g[std::size_t(comp)][idx[u]] += c[u] * r[std::size_t(comp)];
      for (std::size_t v = u; v < 3; ++v) {
        if (p.fixed[idx[v]]) continue;
        const std::size_t lo = std::min(idx[u], idx[v]), hi = std::max(idx[u], idx[v]);
        const double value = c[u] * c[v];
        if (hi - lo <= 2) {
          a.add(lo, hi, value);
        } else {
          wrap += value;  // only (1, n − 1) is possible: the cut sits at the fixed sample 0
        }
      }
    }
  });
  for (std::size_t i = 0; i < n; ++i)
    if (p.fixed[i]) a.d[i] = 1.0;
  a.factor();
  std::array<std::vector<double>, 3> y = g;
  for (auto& c : y) a.solve(c);
  if (p.closed && wrap != 0 && n > 3) {
    // A = B + γ (e₁ e_{n−1}ᵀ + e_{n−1} e₁ᵀ): Woodbury with U = [e₁, e_{n−1}], C = [[0, γ], [γ, 0]].
    std::vector<double> z1(n, 0.0), z2(n, 0.0);
    z1[1] = 1;
    z2[n - 1] = 1;
    a.solve(z1);
    a.solve(z2);
    const double inv = 1.0 / wrap;
    // M = C⁻¹ + Uᵀ Z.
    const double m11 = z1[1], m12 = inv + z2[1], m21 = inv + z1[n - 1], m22 = z2[n - 1];
    const double det = m11 * m22 - m12 * m21;
    for (auto& c : y) {
      const double r1 = c[1], r2 = c[n - 1];
      const double s1 = (m22 * r1 - m12 * r2) / det, s2 = (-m21 * r1 + m11 * r2) / det;
      for (std::size_t i = 0; i < n; ++i) c[i] -= z1[i] * s1 + z2[i] * s2;
    }
  }
  std::vector<V3> step(n);
  for (std::size_t i = 0; i < n; ++i) step[i] = p.fixed[i] ? V3{} : V3{{-y[0][i], -y[1][i], -y[2][i]}};
  return step;
}

// float_params: the samples' parameters are rounded to float before the solve, so that a float
// curve's spline through the samples uses the very parameters they were optimized at.
MinAccelResult<double> solve(std::span<const Quatd> keys, std::span<const double> times, bool closed, double period,
                             const MinAccelOptions<double>& options, bool float_params = false) {
  const std::size_t n = keys.size();
  check_spline_points(SplineScheme::kMinAccel, closed ? SplineEnds::kClosed : SplineEnds::kOpen, n);
  if (options.samples_per_segment < 2)
    throw Error("min_accel_spline: samples_per_segment must be >= 2, got " + std::to_string(options.samples_per_segment));
  const std::size_t m = std::size_t(options.samples_per_segment);

  // The start: the Catmull-Rom spline on S^3 through every key (Schlag's pyramid of slerps),
  // whose construction also validates the times. A Spline, not a QuatCurve: QuatCurve builds
  // the optimizing spline through this solver, which so depends on the splines alone.
  SplineOptions<double> start;
  start.scheme = SplineScheme::kCatmullRom;
  start.ends = closed ? SplineEnds::kClosed : SplineEnds::kExtrapolate;
  start.period = period;
  const bool negate_wrap = closed && dot(keys.back(), keys.front()) < 0;
  start.negate_on_wrap = negate_wrap;
  const Spline<Quatd, Slerp<Quatd>> initial(keys, start, Slerp<Quatd>{}, times);

  Problem p;
  p.closed = closed;
  p.negate_wrap = negate_wrap;
  const std::size_t segments = closed ? n : n - 1;
  auto key_x = [&](std::size_t k) {
    if (k == n) return times.empty() ? double(n) : times[0] + period;
    return times.empty() ? double(k) : times[k];
  };
  p.period = closed ? key_x(n) - key_x(0) : 0.0;
  std::vector<Quatd> q;
  for (std::size_t k = 0; k < segments; ++k) {
    for (std::size_t i = 0; i < m; ++i) {
      double x = key_x(k) + (key_x(k + 1) - key_x(k)) * double(i) / double(m);
      if (float_params) x = double(float(x));
      p.x.push_back(x);
      p.fixed.push_back(i == 0);
      q.push_back(i == 0 ? keys[k] : initial(x));
    }
  }
  if (!closed) {
    p.x.push_back(key_x(n - 1));
    p.fixed.push_back(true);
    q.push_back(keys[n - 1]);
  }

  MinAccelResult<double> r;
  r.initial_energy = energy(p, q);
  double e = r.initial_energy;
  for (int it = 0; it < options.max_iterations; ++it) {
    const std::vector<V3> step = gauss_newton_step(p, q);
    double size = 0;
    for (const V3& s : step) size = std::max(size, norm(s));
    if (size < 1e-15) {
      r.converged = true;
      break;
    }
    double scale = 1;
    bool accepted = false;
    std::vector<Quatd> trial(q.size());
    for (int halving = 0; halving < 30 && !accepted; ++halving, scale *= 0.5) {
      for (std::size_t i = 0; i < q.size(); ++i) trial[i] = q[i] * exp_map(step[i] * scale);
      const double te = energy(p, trial);
      if (te <= e) {
        accepted = true;
        const double drop = e - te;
        q.swap(trial);
        e = te;
        r.iterations = it + 1;
        if (drop <= options.relative_tolerance * std::max(e, 1e-300)) r.converged = true;
      }
    }
    if (!accepted) {
      r.converged = true;  // no step lowers E any more: a minimum to round-off
      break;
    }
    if (r.converged) break;
  }
  r.energy = e;
  r.samples = std::move(q);
  r.params = std::move(p.x);
  return r;
}

}  // namespace

MinAccelResult<double> min_accel_spline(std::span<const Quatd> keys, std::span<const double> times, bool closed,
                                        double period, const MinAccelOptions<double>& options) {
  return solve(keys, times, closed, period, options);
}

MinAccelResult<float> min_accel_spline(std::span<const Quatf> keys, std::span<const float> times, bool closed,
                                       float period, const MinAccelOptions<float>& options) {
  // Solved in double (the energy's second differences need the digits), returned in float, at
  // float parameters: rounded after the solve, a track's 2.5 ms sample spacing at t ≈ 1000 s
  // took 6e-5 s (2.4%) of rounding, and the curve through the samples moved 2.3e-3 rad.
  std::vector<Quatd> k;
  for (const Quatf& q : keys) k.push_back(quat_cast<double>(q));
  std::vector<double> t(times.begin(), times.end());
  MinAccelOptions<double> o{options.samples_per_segment, options.max_iterations, double(options.relative_tolerance)};
  const MinAccelResult<double> d = solve(k, t, closed, double(period), o, true);
  MinAccelResult<float> r;
  for (const Quatd& q : d.samples) r.samples.push_back(quat_cast<float>(q));
  for (double x : d.params) r.params.push_back(float(x));
  r.iterations = d.iterations;
  r.initial_energy = float(d.initial_energy);
  r.energy = float(d.energy);
  r.converged = d.converged;
  return r;
}

}  // namespace qv
