// The cost per sample of every curve scheme in every space (value only, and with angular
// velocity and acceleration), and the time to solve the optimizing spline. Each benchmark
// evaluates 1024 parameters spread over the curve's domain; the reported time is per sample.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "quatviz/core/core.hpp"
#include "quatviz/core/min_accel.hpp"
#include "quatviz/core/quat_curve.hpp"

namespace {

using namespace qv;

std::vector<Quatd> walk(std::size_t n, double step) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g;
  std::vector<Quatd> q{Quatd::identity()};
  while (q.size() < n) {
    Vec3<double> axis{{g(rng), g(rng), g(rng)}};
    q.push_back(q.back() * from_axis_angle(axis, step));
  }
  return q;
}

void curve_samples(benchmark::State& state, SplineScheme scheme, CurveSpace space, int order) {
  const std::vector<Quatd> keys = walk(scheme == SplineScheme::kDeCasteljau ? 8 : 31, 0.5);
  QuatCurveOptions<double> o;
  o.spline.scheme = scheme;
  o.space = space;
  const QuatCurve<double> curve(keys, o);
  std::vector<double> xs(1024);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(curve.domain_begin(), curve.domain_end());
  for (double& x : xs) x = u(rng);
  std::vector<CurveSample<double>> out(xs.size());
  for (auto _ : state) {
    curve.sample(std::span<const double>(xs), std::span<CurveSample<double>>(out), order);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(xs.size()));
}

void register_curves() {
  const SplineScheme schemes[] = {SplineScheme::kSlerp,       SplineScheme::kBezier, SplineScheme::kCatmullRom,
                                  SplineScheme::kBSpline,     SplineScheme::kDeCasteljau, SplineScheme::kSquad,
                                  SplineScheme::kKochanekBartels, SplineScheme::kMinAccel};
  for (SplineScheme s : schemes) {
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kEuclid, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
      if (s == SplineScheme::kMinAccel && space != CurveSpace::kSphere) continue;
      for (int order : {0, 2}) {
        const std::string name = "curve/" + std::string(to_string(s)) + "/" + std::string(to_string(space)) +
                                 (order ? "/with_derivatives" : "/value");
        benchmark::RegisterBenchmark(name.c_str(), curve_samples, s, space, order);
      }
    }
  }
}

void min_accel_solve(benchmark::State& state) {
  const std::vector<Quatd> keys = walk(std::size_t(state.range(0)), 0.6);
  for (auto _ : state) {
    const MinAccelResult<double> r = min_accel_spline(std::span<const Quatd>(keys), {}, false, 0.0);
    benchmark::DoNotOptimize(r.energy);
  }
}
BENCHMARK(min_accel_solve)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  register_curves();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
