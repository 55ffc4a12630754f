// Memory a curve takes per key: the peak heap bytes while building it and the bytes it keeps,
// both divided by the key count, for the global schemes (min-accel, decasteljau) that hold every
// key and for a local one (Catmull-Rom in the exp-map form) beside them. Heap use is counted by
// this program's own operator new / delete (malloc_usable_size), so only the curve's allocations
// in the measured scope are seen. Keys are independent random rotations, fresh for each pass.

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "quatviz/core/core.hpp"

namespace {

std::atomic<long long> live_bytes{0}, peak_bytes{0};

void count(long long delta) {
  const long long now = live_bytes.fetch_add(delta) + delta;
  long long peak = peak_bytes.load();
  while (now > peak && !peak_bytes.compare_exchange_weak(peak, now)) {
  }
}

}  // namespace

void* operator new(std::size_t size) {
  void* p = std::malloc(size ? size : 1);
  if (!p) throw std::bad_alloc();
  count((long long)malloc_usable_size(p));
  return p;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  count(-(long long)malloc_usable_size(p));
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

namespace {

std::vector<qv::Quatd> random_keys(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<qv::Quatd> keys;
  keys.reserve(n);
  for (std::size_t i = 0; i < n; ++i) keys.push_back(qv::normalized(qv::Quatd{g(rng), g(rng), g(rng), g(rng)}));
  return keys;
}

void curve_memory(benchmark::State& state, qv::SplineScheme scheme, qv::CurveSpace space) {
  const auto n = std::size_t(state.range(0));
  qv::QuatCurveOptions<double> o;
  o.spline.scheme = scheme;
  o.space = space;
  double peak_per_key = 0, kept_per_key = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    state.PauseTiming();
    const std::vector<qv::Quatd> keys = random_keys(n, seed++);
    const long long base = live_bytes.load();
    peak_bytes.store(base);
    state.ResumeTiming();
    const qv::QuatCurve<double> curve(std::span<const qv::Quatd>(keys), o);
    benchmark::DoNotOptimize(curve.domain_end());
    state.PauseTiming();
    peak_per_key = double(peak_bytes.load() - base) / double(n);
    kept_per_key = double(live_bytes.load() - base) / double(n);
    state.ResumeTiming();
  }
  state.counters["peak_bytes_per_key"] = peak_per_key;
  state.counters["kept_bytes_per_key"] = kept_per_key;
  state.SetLabel("isa-independent (memory)");
}

}  // namespace

BENCHMARK_CAPTURE(curve_memory, min_accel, qv::SplineScheme::kMinAccel, qv::CurveSpace::kExpMap)
    ->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(curve_memory, decasteljau, qv::SplineScheme::kDeCasteljau, qv::CurveSpace::kSphere)
    ->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(curve_memory, catmull_rom_expmap, qv::SplineScheme::kCatmullRom, qv::CurveSpace::kExpMap)
    ->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(curve_memory, catmull_rom_sphere, qv::SplineScheme::kCatmullRom, qv::CurveSpace::kSphere)
    ->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_MAIN();
