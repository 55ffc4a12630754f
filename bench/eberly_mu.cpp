// Finds the scales μ of the last terms of the slerp's two series that minimize their largest
// errors, for each (cuts, terms) the slerps use (include/quatviz/core/sphere.hpp,
// detail::slerp_series_mu). With v = 2s − 1, φ = θ/2 and y = cos φ − 1 the kernel takes
//   sin(sθ)/sin θ, sin((1 − s)θ)/sin θ = A ± B,  A = cos(vφ)/(2 cos φ),  B = sin(vφ)/(2 sin φ),
// B by Eberly's series (v/2)(1 + g₁d₁(1 + g₂d₂(…(1 + μ g_N d_N)))), g_i = 1/(i(2i + 1)), and
// A = 1/2 + (d₁/(2 cos φ))·H with H = 1 + (d₀/6)(1 + h₂d₂(…(1 + μ h_M d_M))), h_n = 1/((n + 1)(2n + 1)),
// where d_j = (v² − j²)y. Each part is searched on its own (the error of A ± B is at most the sum),
// against long double over φ in (0, π/2^(cuts+2)], v in [−1, 1]: μ by four rounds of a grid search,
// each 80 steps around the last best. Prints the table.

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using Real = long double;

Real cos_part(Real v, Real y, Real inv_two_cos, int terms, Real mu) {
  Real h = 1;
  for (int n = terms; n >= 2; --n) h = 1 + (n == terms ? mu : 1) * (v * v - n * n) * y / ((n + 1) * (2 * n + 1)) * h;
  h = 1 + (terms == 1 ? mu : 1) * v * v * y / 6 * h;
  return 0.5L + (v * v - 1) * y * inv_two_cos * h;
}

Real sin_part(Real v, Real y, int terms, Real mu) {
  Real b = 1;
  for (int i = terms; i >= 1; --i) b = 1 + (i == terms ? mu : 1) * (v * v - i * i) * y / (i * (2 * i + 1)) * b;
  return v * b / 2;
}

Real largest_error(bool cosine, int terms, Real mu, Real phi_max) {
  Real worst = 0;
  for (int a = 1; a <= 300; ++a) {
    const Real phi = phi_max * a / 300, y = std::cos(phi) - 1, inv_two_cos = 1 / (2 * std::cos(phi));
    for (int b = 0; b <= 200; ++b) {
      const Real v = -1 + b / 100.0L;
      const Real e = cosine ? cos_part(v, y, inv_two_cos, terms, mu) - std::cos(v * phi) * inv_two_cos
                            : sin_part(v, y, terms, mu) - std::sin(v * phi) / (2 * std::sin(phi));
      worst = std::fmax(worst, std::fabs(e));
    }
  }
  return worst;
}

}  // namespace

int main() {
  // {cuts, part (0 sine, 1 cosine), terms}: the batched kernels' series (batch_kernels.inl) and the
  // scalar slerp's (sphere.hpp); a sine row also serves Eberly's series on a whole arc as wide as
  // its half angle (π/4 with no cut, π/8 with one).
  const int cases[][3] = {{0, 0, 3}, {0, 0, 4}, {0, 0, 5}, {0, 0, 6}, {0, 0, 15}, {0, 1, 2}, {0, 1, 5},
                          {0, 1, 13}, {1, 0, 2}, {1, 0, 3}, {1, 0, 9}, {1, 1, 1}, {1, 1, 2}};
  std::printf("cuts part terms  mu            largest error\n");
  for (const auto& c : cases) {
    const Real phi_max = std::numbers::pi_v<Real> / 4 / (1 << c[0]);
    const bool cosine = c[1] == 1;
    const int terms = c[2];
    Real lo = 0.5L, hi = 2.5L, best = 1e9L, best_mu = 1;
    for (int round = 0; round < 4; ++round) {
      const Real step = (hi - lo) / 80;
      for (Real mu = lo; mu <= hi; mu += step) {
        const Real e = largest_error(cosine, terms, mu, phi_max);
        if (e < best) best = e, best_mu = mu;
      }
      lo = best_mu - 2 * step, hi = best_mu + 2 * step;
    }
    std::printf("%4d %4s %5d  %.10Lf  %.3Lg\n", c[0], cosine ? "cos" : "sin", terms, best_mu, best);
  }
}
