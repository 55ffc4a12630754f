// Finds the scale μ of the last term of Eberly's slerp series that minimizes its largest error,
// for each (cuts, terms) the batched kernels use (src/core/batch_kernels.inl, eberly_mu): the
// series for sin(tθ)/sin θ against long double over θ in (0, π/2^(cuts+1)], t in [0, 1], μ by
// three rounds of a grid search, each 200 steps around the last best. Prints the table.

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

long double series(long double t, long double x, int terms, long double mu) {
  long double c = 1;
  for (int i = terms; i >= 1; --i) {
    const long double scale = i == terms ? mu : 1;
    c = 1 + (scale / (i * (2 * i + 1)) * t * t - scale * i / (2 * i + 1)) * (x - 1) * c;
  }
  return t * c;
}

long double largest_error(int terms, long double mu, long double theta_max) {
  long double worst = 0;
  for (int a = 1; a <= 400; ++a) {
    const long double theta = theta_max * a / 400;
    for (int b = 0; b <= 200; ++b) {
      const long double t = b / 200.0L;
      worst =
          std::fmax(worst, std::fabs(series(t, std::cos(theta), terms, mu) - std::sin(t * theta) / std::sin(theta)));
    }
  }
  return worst;
}

}  // namespace

int main() {
  const int cases[][2] = {{0, 8}, {1, 3}, {1, 4}, {1, 5}, {1, 6}, {2, 9}};
  std::printf("cuts terms  mu            largest error\n");
  for (const auto& c : cases) {
    const long double theta_max = std::numbers::pi_v<long double> / 2 / (1 << c[0]);
    long double lo = 0.9L, hi = 2.5L, best = 1, best_mu = 1;
    for (int round = 0; round < 3; ++round) {
      const long double step = (hi - lo) / 200;
      for (long double mu = lo; mu <= hi; mu += step) {
        const long double e = largest_error(c[1], mu, theta_max);
        if (e < best) best = e, best_mu = mu;
      }
      lo = best_mu - 2 * step, hi = best_mu + 2 * step;
    }
    std::printf("%4d %5d  %.10Lf  %.3Lg\n", c[0], c[1], best_mu, best);
  }
}
