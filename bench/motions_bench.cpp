// Pose sampling per sample: decoupled Eigen (slerp + lerp) against QuatViz's decoupled, screw and
// rational motions on the same keys, and the decoupled motion through the batched kernels (the
// rotation's compiled slerp track plus a lerp loop). 64 keys, smooth (0.4 rad apart) and far
// (2.2 rad); each pass samples one of 16 fresh sets of 4096 sorted times. Each row names the
// instruction set it ran on: "scalar" for plain C++ built with the project's flags, the batched
// kernels' set for the track.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "quatviz/core/batch.hpp"
#include "quatviz/core/compiled_curve.hpp"
#include "quatviz/core/dual_quat.hpp"
#include "quatviz/core/rigid_motion.hpp"
#include "quatviz/core/rotation.hpp"

namespace {

using qv::Pose;
using qv::Quatd;
using V3 = qv::Vec3<double>;

constexpr std::size_t kKeys = 64, kSamples = 4096, kSets = 16;

struct Fixture {
  std::vector<Pose<double>> keys;
  std::vector<std::vector<double>> times;  // kSets sorted sets in [0, kKeys − 1]
};

const Fixture& fixture(double step) {
  static std::vector<std::pair<double, Fixture>> made;
  for (auto& [s, f] : made)
    if (s == step) return f;
  std::mt19937_64 rng(std::uint64_t(step * 1000));
  std::normal_distribution<double> g;
  Fixture f;
  f.keys.push_back({qv::normalized(Quatd{g(rng), g(rng), g(rng), g(rng)}), V3{}});
  while (f.keys.size() < kKeys) {
    const V3 axis = qv::normalized(V3{{g(rng), g(rng), g(rng)}});
    f.keys.push_back({f.keys.back().rotation * qv::from_axis_angle(axis, step), f.keys.back().translation + V3{{g(rng), g(rng), g(rng)}} * 0.5});
  }
  std::uniform_real_distribution<double> u(0, double(kKeys - 1));
  for (std::size_t s = 0; s < kSets; ++s) {
    std::vector<double> t(kSamples);
    for (double& x : t) x = u(rng);
    std::sort(t.begin(), t.end());
    f.times.push_back(std::move(t));
  }
  made.emplace_back(step, std::move(f));
  return made.back().second;
}

std::size_t segment_of(double t) { return std::min<std::size_t>(std::size_t(t), kKeys - 2); }

void eigen_decoupled(benchmark::State& state, double step) {
  const Fixture& f = fixture(step);
  std::vector<Eigen::Quaterniond> q;
  std::vector<Eigen::Vector3d> p;
  for (const auto& k : f.keys) {
    q.emplace_back(k.rotation.w, k.rotation.x, k.rotation.y, k.rotation.z);
    p.emplace_back(k.translation[0], k.translation[1], k.translation[2]);
  }
  std::vector<Eigen::Quaterniond> out_q(kSamples);
  std::vector<Eigen::Vector3d> out_p(kSamples);
  std::size_t set = 0;
  for (auto _ : state) {
    const auto& ts = f.times[set++ % kSets];
    for (std::size_t i = 0; i < kSamples; ++i) {
      const std::size_t k = segment_of(ts[i]);
      const double u = ts[i] - double(k);
      out_q[i] = q[k].slerp(u, q[k + 1]);
      out_p[i] = p[k] + (p[k + 1] - p[k]) * u;
    }
    benchmark::DoNotOptimize(out_q.data());
    benchmark::DoNotOptimize(out_p.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations() * kSamples));
  state.SetLabel("scalar");
}

template <class Sample>
void quatviz_rows(benchmark::State& state, double step, Sample&& sample) {
  const Fixture& f = fixture(step);
  std::vector<Pose<double>> out(kSamples);
  std::size_t set = 0;
  for (auto _ : state) {
    const auto& ts = f.times[set++ % kSets];
    for (std::size_t i = 0; i < kSamples; ++i) out[i] = sample(f.keys, ts[i]);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations() * kSamples));
  state.SetLabel("scalar");
}

void quatviz_decoupled(benchmark::State& state, double step) {
  quatviz_rows(state, step, [](const std::vector<Pose<double>>& k, double t) {
    const std::size_t s = segment_of(t);
    return qv::decoupled_interpolate(k[s], k[s + 1], t - double(s));
  });
}

void quatviz_screw(benchmark::State& state, double step) {
  quatviz_rows(state, step, [](const std::vector<Pose<double>>& k, double t) {
    const std::size_t s = segment_of(t);
    return qv::sclerp(k[s], k[s + 1], t - double(s));
  });
}

void quatviz_screw_motion(benchmark::State& state, double step) {
  const qv::ScrewMotion<double> m(fixture(step).keys);
  quatviz_rows(state, step, [&m](const std::vector<Pose<double>>&, double t) { return m.pose(t); });
}

void quatviz_rational(benchmark::State& state, double step) {
  const qv::RationalMotion<double> m(fixture(step).keys);
  quatviz_rows(state, step, [&m](const std::vector<Pose<double>>&, double t) { return m.pose(t); });
}

// The decoupled motion through the batched kernels: the rotations from the compiled slerp track
// of the keys, the translations by a lerp loop.
void quatviz_decoupled_track(benchmark::State& state, double step, qv::BatchIsa isa) {
  if (int(isa) > int(qv::best_batch_isa())) {
    state.SkipWithError("this processor lacks the instruction set");
    return;
  }
  const qv::BatchIsa saved = qv::batch_isa();
  qv::set_batch_isa(isa);
  const Fixture& f = fixture(step);
  std::vector<Quatd> q;
  std::vector<V3> p;
  for (const auto& k : f.keys) q.push_back(k.rotation), p.push_back(k.translation);
  qv::QuatCurveOptions<double> o;
  o.spline.scheme = qv::SplineScheme::kSlerp;
  const qv::CompiledCurve<double> track(qv::QuatCurve<double>(std::span<const Quatd>(q), o));
  qv::CurveSampleScratch<double> scratch;
  std::vector<Quatd> out_q(kSamples);
  std::vector<V3> out_p(kSamples);
  std::size_t set = 0;
  for (auto _ : state) {
    const auto& ts = f.times[set++ % kSets];
    track.sample(ts, out_q, scratch);
    for (std::size_t i = 0; i < kSamples; ++i) {
      const std::size_t k = segment_of(ts[i]);
      out_p[i] = p[k] + (p[k + 1] - p[k]) * (ts[i] - double(k));
    }
    benchmark::DoNotOptimize(out_q.data());
    benchmark::DoNotOptimize(out_p.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations() * kSamples));
  state.SetLabel(std::string(qv::to_string(qv::batch_isa())));
  qv::set_batch_isa(saved);
}

}  // namespace

#define QV_MOTION_ROWS(keys, step)                                                                           \
  BENCHMARK_CAPTURE(eigen_decoupled, keys, step)->Name("pose/" #keys "/eigen_decoupled");                   \
  BENCHMARK_CAPTURE(quatviz_decoupled, keys, step)->Name("pose/" #keys "/quatviz_decoupled");               \
  BENCHMARK_CAPTURE(quatviz_decoupled_track, keys, step, qv::BatchIsa::kAvx512)                            \
      ->Name("pose/" #keys "/quatviz_decoupled_track");                                                     \
  BENCHMARK_CAPTURE(quatviz_decoupled_track, keys, step, qv::BatchIsa::kAvx2)                              \
      ->Name("pose/" #keys "/quatviz_decoupled_track_avx2");                                                \
  BENCHMARK_CAPTURE(quatviz_screw, keys, step)->Name("pose/" #keys "/quatviz_sclerp");                      \
  BENCHMARK_CAPTURE(quatviz_screw_motion, keys, step)->Name("pose/" #keys "/quatviz_screw_motion");         \
  BENCHMARK_CAPTURE(quatviz_rational, keys, step)->Name("pose/" #keys "/quatviz_rational");
QV_MOTION_ROWS(smooth, 0.4)
QV_MOTION_ROWS(far, 2.2)

BENCHMARK_MAIN();
