// Batched kernels against their peers on identical inputs: slerp (float, double; QuatViz exact
// and fast, Eigen 3.4, GLM), vector rotation and quaternion products. Cache-resident batches of
// 4096; each benchmark reports ns per element (time / items) and, for slerp, its largest error
// in radians against a long-double evaluation of the same inputs (counter max_err_rad). Also the
// compiled tracks' sampling and compile cost. One file over 600 lines: every row must run in one
// binary, on the same inputs, for scripts/bench's ratios.

#include <benchmark/benchmark.h>
#include <immintrin.h>

#include <Eigen/Geometry>
#include <glm/gtc/quaternion.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <limits>
#include <random>
#include <vector>

#include "quatviz/core/batch.hpp"
#include "quatviz/core/compiled_curve.hpp"
#include "quatviz/core/core.hpp"

namespace {

using namespace qv;
constexpr std::size_t kN = 4096;

template <class T>
struct Data {
  std::vector<Quat<T>> a, b, out;
  std::vector<T> t;
  std::vector<Vec3<T>> v, rv;
  Data() : a(kN), b(kN), out(kN), t(kN), v(kN), rv(kN) {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < kN; ++i) {
      auto unit = [&] {
        Quat<double> q{g(rng), g(rng), g(rng), g(rng)};
        q = normalized(q);
        return Quat<T>{T(q.w), T(q.x), T(q.y), T(q.z)};
      };
      a[i] = unit();
      b[i] = unit();
      t[i] = T(u(rng));
      v[i] = Vec3<T>{{T(g(rng)), T(g(rng)), T(g(rng))}};
    }
  }
};

// Times `body` (one batch of n elements) and reports items per second.
template <class F>
void run_batch(benchmark::State& state, std::size_t n, F&& body) {
  for (auto _ : state) {
    body();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations() * n));
}

template <class T>
Data<T>& data() {
  static Data<T> d;
  return d;
}

// The same quaternions in Eigen's type (its constructor is scalar-first too).
template <class T>
std::vector<Eigen::Quaternion<T>> to_eigen(const std::vector<Quat<T>>& qs) {
  std::vector<Eigen::Quaternion<T>> out;
  out.reserve(qs.size());
  for (const Quat<T>& q : qs) out.emplace_back(q.w, q.x, q.y, q.z);
  return out;
}

// The largest rotation-angle error of `out` against long-double shortest-path slerp.
template <class T>
double max_error(const Data<T>& d, const std::vector<Quat<T>>& out) {
  long double worst = 0;
  for (std::size_t i = 0; i < kN; ++i) {
    const Quat<long double> a{d.a[i].w, d.a[i].x, d.a[i].y, d.a[i].z}, b{d.b[i].w, d.b[i].x, d.b[i].y, d.b[i].z};
    const Quat<long double> want = slerp(a, b, (long double)d.t[i], QuatPath::kShortest);
    const Quat<long double> got{out[i].w, out[i].x, out[i].y, out[i].z};
    worst = std::max(worst, rotation_angle(normalized(got), want));
  }
  return double(worst);
}

// The small-angle set: pairs 1e-6 to 0.5 rad apart (log-uniform) and identical pairs, t uniform
// in [0, 1]; each implementation's largest error on it is the counter max_err_small_rad (NaN
// where an implementation returns NaN).
template <class T>
struct SmallAngles {
  std::vector<Quat<T>> a, b, out;
  std::vector<T> t;
  SmallAngles() {
    std::mt19937_64 rng(6);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < 1024; ++i) {
      const Quat<double> p = normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)});
      const Vec3<double> axis = normalized(Vec3<double>{{g(rng), g(rng), g(rng)}});
      const double angle = i % 16 == 0 ? 0.0 : 1e-6 * std::pow(0.5 / 1e-6, u(rng));
      const Quat<double> q = normalized(p * from_axis_angle(axis, angle));
      a.push_back(Quat<T>{T(p.w), T(p.x), T(p.y), T(p.z)});
      b.push_back(i % 16 == 0 ? a.back() : Quat<T>{T(q.w), T(q.x), T(q.y), T(q.z)});
      t.push_back(T(u(rng)));
    }
    out.resize(a.size());
  }
};

template <class T>
SmallAngles<T>& small_angles() {
  static SmallAngles<T> s;
  return s;
}

// The largest error over the small-angle set of `run(a, b, t) → Quat<T>`, one pair at a time.
template <class T, class F>
double small_angle_error(F run) {
  const SmallAngles<T>& s = small_angles<T>();
  long double worst = 0;
  for (std::size_t i = 0; i < s.a.size(); ++i) {
    const Quat<long double> a{s.a[i].w, s.a[i].x, s.a[i].y, s.a[i].z}, b{s.b[i].w, s.b[i].x, s.b[i].y, s.b[i].z};
    const Quat<long double> want = slerp(a, b, (long double)s.t[i], QuatPath::kShortest);
    const Quat<T> q = run(s.a[i], s.b[i], s.t[i]);
    const Quat<long double> got{q.w, q.x, q.y, q.z};
    const long double e = rotation_angle(normalized(got), want);
    if (!(e == e)) return std::numeric_limits<double>::quiet_NaN();
    worst = std::max(worst, e);
  }
  return double(worst);
}

template <class T>
void quatviz_slerp(benchmark::State& state, SlerpMode mode) {
  auto& d = data<T>();
  run_batch(state, kN, [&] {
    slerp(std::span<const Quat<T>>(d.a), std::span<const Quat<T>>(d.b), std::span<const T>(d.t), std::span<Quat<T>>(d.out),
          QuatPath::kShortest, mode);
    benchmark::DoNotOptimize(d.out.data());
  });
  state.counters["max_err_rad"] = max_error(d, d.out);
  // The small-angle set as one batch, as it would be used.
  SmallAngles<T>& s = small_angles<T>();
  slerp(std::span<const Quat<T>>(s.a), std::span<const Quat<T>>(s.b), std::span<const T>(s.t), std::span<Quat<T>>(s.out),
        QuatPath::kShortest, mode);
  std::size_t i = 0;
  state.counters["max_err_small_rad"] = small_angle_error<T>([&](const Quat<T>&, const Quat<T>&, T) { return s.out[i++]; });
}

template <class T>
void eigen_slerp(benchmark::State& state) {
  auto& d = data<T>();
  const auto a = to_eigen(d.a), b = to_eigen(d.b);
  std::vector<Eigen::Quaternion<T>> out(kN);
  run_batch(state, kN, [&] {
    for (std::size_t i = 0; i < kN; ++i) out[i] = a[i].slerp(d.t[i], b[i]);
    benchmark::DoNotOptimize(out.data());
  });
  std::vector<Quat<T>> back(kN);
  for (std::size_t i = 0; i < kN; ++i) back[i] = Quat<T>{out[i].w(), out[i].x(), out[i].y(), out[i].z()};
  state.counters["max_err_rad"] = max_error(d, back);
  state.counters["max_err_small_rad"] = small_angle_error<T>([](const Quat<T>& p, const Quat<T>& q, T t) {
    const Eigen::Quaternion<T> r = Eigen::Quaternion<T>(p.w, p.x, p.y, p.z).slerp(t, Eigen::Quaternion<T>(q.w, q.x, q.y, q.z));
    return Quat<T>{r.w(), r.x(), r.y(), r.z()};
  });
}

template <class T>
void glm_slerp(benchmark::State& state) {
  auto& d = data<T>();
  using Q = glm::qua<T, glm::defaultp>;
  std::vector<Q> a(kN), b(kN), out(kN);
  for (std::size_t i = 0; i < kN; ++i) {
    a[i] = Q(d.a[i].w, d.a[i].x, d.a[i].y, d.a[i].z);
    b[i] = Q(d.b[i].w, d.b[i].x, d.b[i].y, d.b[i].z);
  }
  run_batch(state, kN, [&] {
    for (std::size_t i = 0; i < kN; ++i) out[i] = glm::slerp(a[i], b[i], d.t[i]);
    benchmark::DoNotOptimize(out.data());
  });
  std::vector<Quat<T>> back(kN);
  for (std::size_t i = 0; i < kN; ++i) back[i] = Quat<T>{out[i].w, out[i].x, out[i].y, out[i].z};
  state.counters["max_err_rad"] = max_error(d, back);
  state.counters["max_err_small_rad"] = small_angle_error<T>([](const Quat<T>& p, const Quat<T>& q, T t) {
    const Q r = glm::slerp(Q(p.w, p.x, p.y, p.z), Q(q.w, q.x, q.y, q.z), t);
    return Quat<T>{r.w, r.x, r.y, r.z};
  });
}

template <class T>
void quatviz_rotate(benchmark::State& state) {
  auto& d = data<T>();
  run_batch(state, kN, [&] {
    rotate(std::span<const Quat<T>>(d.a), std::span<const Vec3<T>>(d.v), std::span<Vec3<T>>(d.rv));
    benchmark::DoNotOptimize(d.rv.data());
  });
}

template <class T>
void eigen_rotate(benchmark::State& state) {
  auto& d = data<T>();
  using V = Eigen::Matrix<T, 3, 1>;
  const auto q = to_eigen(d.a);
  std::vector<V> v(kN), out(kN);
  for (std::size_t i = 0; i < kN; ++i) v[i] = V(d.v[i][0], d.v[i][1], d.v[i][2]);
  run_batch(state, kN, [&] {
    for (std::size_t i = 0; i < kN; ++i) out[i] = q[i] * v[i];
    benchmark::DoNotOptimize(out.data());
  });
}

template <class T>
void quatviz_multiply(benchmark::State& state) {
  auto& d = data<T>();
  run_batch(state, kN, [&] {
    multiply(std::span<const Quat<T>>(d.a), std::span<const Quat<T>>(d.b), std::span<Quat<T>>(d.out));
    benchmark::DoNotOptimize(d.out.data());
  });
}

template <class T>
void eigen_multiply(benchmark::State& state) {
  auto& d = data<T>();
  const auto a = to_eigen(d.a), b = to_eigen(d.b);
  std::vector<Eigen::Quaternion<T>> out(kN);
  run_batch(state, kN, [&] {
    for (std::size_t i = 0; i < kN; ++i) out[i] = a[i] * b[i];
    benchmark::DoNotOptimize(out.data());
  });
}

// The same kernels forced onto the narrower paths: AVX2 with FMA (what a processor without
// AVX-512 gets) and the baseline (SSE2, no FMA: without AVX2). Skipped where the processor lacks
// the set.
template <class T>
void quatviz_slerp_on(benchmark::State& state, BatchIsa isa, SlerpMode mode) {
  if (int(isa) > int(best_batch_isa())) {
    state.SkipWithError("this processor lacks the instruction set");
    return;
  }
  const BatchIsa saved = batch_isa();
  set_batch_isa(isa);
  quatviz_slerp<T>(state, mode);
  set_batch_isa(saved);
}
void slerp_float_exact_baseline(benchmark::State& s) { quatviz_slerp_on<float>(s, BatchIsa::kBaseline, SlerpMode::kExact); }
void slerp_double_exact_baseline(benchmark::State& s) { quatviz_slerp_on<double>(s, BatchIsa::kBaseline, SlerpMode::kExact); }
void slerp_float_exact_avx2(benchmark::State& s) { quatviz_slerp_on<float>(s, BatchIsa::kAvx2, SlerpMode::kExact); }
void slerp_float_fast_avx2(benchmark::State& s) { quatviz_slerp_on<float>(s, BatchIsa::kAvx2, SlerpMode::kFast); }
void slerp_double_exact_avx2(benchmark::State& s) { quatviz_slerp_on<double>(s, BatchIsa::kAvx2, SlerpMode::kExact); }
BENCHMARK(slerp_float_exact_baseline)->Name("slerp/float/quatviz_exact_sse2");
BENCHMARK(slerp_float_exact_avx2)->Name("slerp/float/quatviz_exact_avx2");
BENCHMARK(slerp_float_fast_avx2)->Name("slerp/float/quatviz_fast_avx2");
BENCHMARK(slerp_double_exact_baseline)->Name("slerp/double/quatviz_exact_sse2");
BENCHMARK(slerp_double_exact_avx2)->Name("slerp/double/quatviz_exact_avx2");
// The branch-free peer, written the way real-time math libraries write slerp: one quaternion in
// one 128-bit register, the shortest path by a sign mask, acos by Abramowitz and Stegun's
// polynomial (4.4.46, 2e-8), the three sines as one 4-lane polynomial (Taylor to y^11 on
// [0, π/2]), lerp where sin θ is below 1e-6 by a blend: no data-dependent branch.
inline Quatf branch_free_slerp(const Quatf& p, const Quatf& q, float t) {
  const __m128 a = _mm_set_ps(p.z, p.y, p.x, p.w), b0 = _mm_set_ps(q.z, q.y, q.x, q.w);
  __m128 d = _mm_mul_ps(a, b0);
  d = _mm_add_ps(d, _mm_shuffle_ps(d, d, _MM_SHUFFLE(2, 3, 0, 1)));
  d = _mm_add_ps(d, _mm_shuffle_ps(d, d, _MM_SHUFFLE(1, 0, 3, 2)));  // the dot in every lane
  const __m128 sign = _mm_and_ps(d, _mm_set1_ps(-0.0f));
  const __m128 b = _mm_xor_ps(b0, sign);
  const __m128 c = _mm_min_ps(_mm_andnot_ps(_mm_set1_ps(-0.0f), d), _mm_set1_ps(1.0f));
  __m128 poly = _mm_set1_ps(-0.0012624911f);
  for (float k : {0.0066700901f, -0.0170881256f, 0.0308918810f, -0.0501743046f, 0.0889789874f, -0.2145988016f,
                  1.5707963050f})
    poly = _mm_add_ps(_mm_mul_ps(poly, c), _mm_set1_ps(k));
  const __m128 theta = _mm_mul_ps(_mm_sqrt_ps(_mm_sub_ps(_mm_set1_ps(1.0f), c)), poly);
  // Lanes: θ, (1 − t)θ, tθ, 0.
  const __m128 y = _mm_mul_ps(theta, _mm_set_ps(0.0f, t, 1.0f - t, 1.0f));
  const __m128 y2 = _mm_mul_ps(y, y);
  __m128 sp = _mm_set1_ps(-1.0f / 39916800.0f);
  for (float k : {1.0f / 362880.0f, -1.0f / 5040.0f, 1.0f / 120.0f, -1.0f / 6.0f, 1.0f}) sp = _mm_add_ps(_mm_mul_ps(sp, y2), _mm_set1_ps(k));
  const __m128 sines = _mm_mul_ps(sp, y);
  const __m128 sin_theta = _mm_shuffle_ps(sines, sines, _MM_SHUFFLE(0, 0, 0, 0));
  const __m128 weights = _mm_div_ps(sines, _mm_max_ps(sin_theta, _mm_set1_ps(1e-30f)));
  const __m128 lerp = _mm_set_ps(0.0f, t, 1.0f - t, 1.0f);
  const __m128 small = _mm_cmplt_ps(sin_theta, _mm_set1_ps(1e-6f));
  const __m128 w = _mm_or_ps(_mm_and_ps(small, lerp), _mm_andnot_ps(small, weights));
  const __m128 r = _mm_add_ps(_mm_mul_ps(a, _mm_shuffle_ps(w, w, _MM_SHUFFLE(1, 1, 1, 1))),
                              _mm_mul_ps(b, _mm_shuffle_ps(w, w, _MM_SHUFFLE(2, 2, 2, 2))));
  alignas(16) float o[4];
  _mm_store_ps(o, r);
  return Quatf{o[0], o[1], o[2], o[3]};
}

void branch_free_slerp_bench(benchmark::State& state) {
  auto& d = data<float>();
  run_batch(state, kN, [&] {
    for (std::size_t i = 0; i < kN; ++i) d.out[i] = branch_free_slerp(d.a[i], d.b[i], d.t[i]);
    benchmark::DoNotOptimize(d.out.data());
  });
  state.counters["max_err_rad"] = max_error(d, d.out);
  state.counters["max_err_small_rad"] = small_angle_error<float>(branch_free_slerp);
}

// Pair sets users have besides random pairs: a mix (random pairs, identical pairs, pairs 1e-7 to
// 1e-3 rad apart, near-antipodal pairs within 1e-4 of −a, pairs about π apart in rotation, a
// fifth each, shuffled; one batch repeated, so a branch predictor may learn the branchy peers'
// paths through it), fresh batches (64 batches of random pairs cycled, so that none learns one
// batch) and the mix in 64 fresh batches.
template <class T>
struct PairSet {
  std::vector<Data<T>> batches;
  explicit PairSet(bool mix, std::size_t count) {
    std::mt19937_64 rng(mix ? 71 : 72);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t b = 0; b < count; ++b) {
      Data<T> d;
      for (std::size_t i = 0; i < kN; ++i) {
        const Quat<double> p = normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)});
        Quat<double> q = normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)});
        const Vec3<double> axis = normalized(Vec3<double>{{g(rng), g(rng), g(rng)}});
        switch (mix ? i % 5 : 0) {
          case 1: q = p; break;
          case 2: q = normalized(p * from_axis_angle(axis, 1e-7 * std::pow(1e4, u(rng)))); break;
          case 3: q = normalized(-p * from_axis_angle(axis, 1e-4 * u(rng))); break;
          case 4: q = normalized(p * from_axis_angle(axis, 3.14159265358979 - 1e-3 * u(rng))); break;
          default: break;
        }
        d.a[i] = quat_cast<T>(p), d.b[i] = quat_cast<T>(q), d.t[i] = T(u(rng));
      }
      if (mix) {
        std::vector<std::size_t> order(kN);
        for (std::size_t i = 0; i < kN; ++i) order[i] = i;
        std::shuffle(order.begin(), order.end(), rng);
        Data<T> shuffled = d;
        for (std::size_t i = 0; i < kN; ++i) shuffled.a[i] = d.a[order[i]], shuffled.b[i] = d.b[order[i]], shuffled.t[i] = d.t[order[i]];
        d = shuffled;
      }
      batches.push_back(std::move(d));
    }
  }
};
enum class PairKind { kMix, kFresh, kFreshMix };
// Each set built on its first use only (the fresh ones are 64 batches).
template <class T>
PairSet<T>& pair_set(PairKind kind) {
  switch (kind) {
    case PairKind::kMix: {
      static PairSet<T> mix(true, 1);
      return mix;
    }
    case PairKind::kFresh: {
      static PairSet<T> fresh(false, 64);
      return fresh;
    }
    case PairKind::kFreshMix: break;
  }
  static PairSet<T> fresh_mix(true, 64);
  return fresh_mix;
}

// impl 0: QuatViz exact, 1: Eigen, 2: the branch-free peer (float).
template <class T>
void pair_set_bench(benchmark::State& state, PairKind kind, int impl) {
  PairSet<T>& set = pair_set<T>(kind);
  std::vector<Eigen::Quaternion<T>> ea, eb, eo(kN);
  std::size_t next = 0;
  for (auto _ : state) {
    Data<T>& d = set.batches[next];
    next = (next + 1) % set.batches.size();
    if (impl == 0) {
      slerp(std::span<const Quat<T>>(d.a), std::span<const Quat<T>>(d.b), std::span<const T>(d.t), std::span<Quat<T>>(d.out),
            QuatPath::kShortest, SlerpMode::kExact);
    } else if (impl == 1) {
      for (std::size_t i = 0; i < kN; ++i) {
        const Eigen::Quaternion<T> p(d.a[i].w, d.a[i].x, d.a[i].y, d.a[i].z), q(d.b[i].w, d.b[i].x, d.b[i].y, d.b[i].z);
        const Eigen::Quaternion<T> r = p.slerp(d.t[i], q);
        d.out[i] = Quat<T>{r.w(), r.x(), r.y(), r.z()};
      }
    } else if constexpr (std::is_same_v<T, float>) {
      for (std::size_t i = 0; i < kN; ++i) d.out[i] = branch_free_slerp(d.a[i], d.b[i], d.t[i]);
    }
    benchmark::DoNotOptimize(d.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations() * kN));
  double worst = 0;
  for (const Data<T>& d : set.batches) worst = std::max(worst, max_error(d, d.out));
  state.counters["max_err_rad"] = worst;
}

const bool pair_sets_registered = [] {
  for (PairKind kind : {PairKind::kMix, PairKind::kFresh, PairKind::kFreshMix}) {
    const std::string set = kind == PairKind::kMix     ? "slerp-mix"
                            : kind == PairKind::kFresh ? "slerp-fresh"
                                                       : "slerp-fresh-mix";
    benchmark::RegisterBenchmark((set + "/float/quatviz_exact").c_str(), pair_set_bench<float>, kind, 0);
    benchmark::RegisterBenchmark((set + "/float/eigen").c_str(), pair_set_bench<float>, kind, 1);
    benchmark::RegisterBenchmark((set + "/float/branch_free").c_str(), pair_set_bench<float>, kind, 2);
    benchmark::RegisterBenchmark((set + "/double/quatviz_exact").c_str(), pair_set_bench<double>, kind, 0);
    benchmark::RegisterBenchmark((set + "/double/eigen").c_str(), pair_set_bench<double>, kind, 1);
  }
  return true;
}();

void slerp_float_exact(benchmark::State& s) { quatviz_slerp<float>(s, SlerpMode::kExact); }
void slerp_float_fast(benchmark::State& s) { quatviz_slerp<float>(s, SlerpMode::kFast); }
void slerp_double_exact(benchmark::State& s) { quatviz_slerp<double>(s, SlerpMode::kExact); }
void slerp_double_fast(benchmark::State& s) { quatviz_slerp<double>(s, SlerpMode::kFast); }
BENCHMARK(slerp_float_exact)->Name("slerp/float/quatviz_exact");
BENCHMARK(slerp_float_fast)->Name("slerp/float/quatviz_fast");
BENCHMARK(eigen_slerp<float>)->Name("slerp/float/eigen");
BENCHMARK(glm_slerp<float>)->Name("slerp/float/glm");
BENCHMARK(branch_free_slerp_bench)->Name("slerp/float/branch_free");
BENCHMARK(slerp_double_exact)->Name("slerp/double/quatviz_exact");
BENCHMARK(slerp_double_fast)->Name("slerp/double/quatviz_fast");
BENCHMARK(eigen_slerp<double>)->Name("slerp/double/eigen");
BENCHMARK(glm_slerp<double>)->Name("slerp/double/glm");
// The machine's fused multiply-add peak for floats, measured in this binary so that a kernel's
// share of it comes from the same run: 12 independent chains of FMAs (enough to hide the FMA
// latency) on the widest vectors the processor has, AVX-512 (16 lanes) or AVX2 (8), 2 flops per
// lane per FMA. Reported as flops per second (items) and the counter gflops.
constexpr int kChains = 12;

__attribute__((target("avx512f"))) float fma_chains_avx512(std::int64_t rounds) {
  __m512 acc[kChains];
  for (int k = 0; k < kChains; ++k) acc[k] = _mm512_set1_ps(float(k) * 1e-3f);
  const __m512 m = _mm512_set1_ps(0.99999f), a = _mm512_set1_ps(1e-6f);
  for (std::int64_t r = 0; r < rounds; ++r)
    for (int k = 0; k < kChains; ++k) acc[k] = _mm512_fmadd_ps(acc[k], m, a);
  __m512 sum = acc[0];
  for (int k = 1; k < kChains; ++k) sum = _mm512_add_ps(sum, acc[k]);
  alignas(64) float lanes[16];
  _mm512_store_ps(lanes, sum);
  float total = 0;
  for (float x : lanes) total += x;
  return total;
}

__attribute__((target("avx2,fma"))) float fma_chains_avx2(std::int64_t rounds) {
  __m256 acc[kChains];
  for (int k = 0; k < kChains; ++k) acc[k] = _mm256_set1_ps(float(k) * 1e-3f);
  const __m256 m = _mm256_set1_ps(0.99999f), a = _mm256_set1_ps(1e-6f);
  for (std::int64_t r = 0; r < rounds; ++r)
    for (int k = 0; k < kChains; ++k) acc[k] = _mm256_fmadd_ps(acc[k], m, a);
  __m256 sum = acc[0];
  for (int k = 1; k < kChains; ++k) sum = _mm256_add_ps(sum, acc[k]);
  alignas(32) float lanes[8];
  _mm256_store_ps(lanes, sum);
  float total = 0;
  for (float x : lanes) total += x;
  return total;
}

void fma_peak(benchmark::State& state) {
  // The peak of the instruction set the kernels run on (a forced AVX2 run counts against AVX2's).
  const bool wide = __builtin_cpu_supports("avx512f") && batch_isa() == BatchIsa::kAvx512;
  if (!wide && !__builtin_cpu_supports("fma")) {
    state.SkipWithError("the processor has no FMA");
    return;
  }
  constexpr std::int64_t kRounds = 1 << 16;
  const int lanes = wide ? 16 : 8;
  for (auto _ : state) {
    std::int64_t rounds = kRounds;
    benchmark::DoNotOptimize(rounds);  // a fresh count each time, so no call can be hoisted or folded
    benchmark::DoNotOptimize(wide ? fma_chains_avx512(rounds) : fma_chains_avx2(rounds));
  }
  const double flops = double(state.iterations()) * kRounds * kChains * lanes * 2;
  state.SetItemsProcessed(std::int64_t(flops));
  state.counters["gflops"] = benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsRate);
  state.SetLabel(wide ? "avx512" : "avx2");
}
BENCHMARK(fma_peak)->Name("peak/float/fma");

// Streaming: batches of 10^7 elements, far beyond the caches, against a copy of the same bytes
// measured in the same run (the bandwidth a kernel that reads a, b, t and writes out can reach).
constexpr std::size_t kStream = 10000000;

template <class T>
struct StreamData {
  std::vector<Quat<T>> a, b, out;
  std::vector<T> t;
  StreamData() : a(kStream), b(kStream), out(kStream), t(kStream) {
    const auto& d = data<T>();
    for (std::size_t i = 0; i < kStream; ++i) {
      a[i] = d.a[i % kN];
      b[i] = d.b[(i * 7) % kN];
      t[i] = d.t[(i * 13) % kN];
    }
  }
};
template <class T>
StreamData<T>& stream_data() {
  static StreamData<T> d;
  return d;
}

// Copies the bytes the streaming slerp moves: reads a, b and t, writes out.
template <class T>
void stream_copy(benchmark::State& state) {
  auto& d = stream_data<T>();
  run_batch(state, kStream, [&] {
    for (std::size_t i = 0; i < kStream; ++i) {
      const Quat<T> x = d.a[i], y = d.b[i];
      d.out[i] = Quat<T>{x.w + y.w, x.x + y.x, x.y + y.y, x.z + d.t[i]};
    }
    benchmark::DoNotOptimize(d.out.data());
  });
  state.SetBytesProcessed(std::int64_t(state.iterations() * kStream * (3 * sizeof(Quat<T>) + sizeof(T))));
}
BENCHMARK(stream_copy<float>)->Name("stream/float/copy_same_bytes")->Unit(benchmark::kMillisecond);
BENCHMARK(stream_copy<double>)->Name("stream/double/copy_same_bytes")->Unit(benchmark::kMillisecond);

template <class T>
void stream_slerp(benchmark::State& state) {
  auto& d = stream_data<T>();
  run_batch(state, kStream, [&] {
    slerp(std::span<const Quat<T>>(d.a), std::span<const Quat<T>>(d.b), std::span<const T>(d.t),
          std::span<Quat<T>>(d.out), QuatPath::kShortest, SlerpMode::kExact);
    benchmark::DoNotOptimize(d.out.data());
  });
  state.SetBytesProcessed(std::int64_t(state.iterations() * kStream * (3 * sizeof(Quat<T>) + sizeof(T))));
}
BENCHMARK(stream_slerp<float>)->Name("stream/float/quatviz_exact")->Unit(benchmark::kMillisecond);
BENCHMARK(stream_slerp<double>)->Name("stream/double/quatviz_exact")->Unit(benchmark::kMillisecond);

// Eigen stores x, y, z, w: the inputs are converted once, outside the timing.
template <class T>
void stream_eigen(benchmark::State& state) {
  auto& d = stream_data<T>();
  std::vector<Eigen::Quaternion<T>> ea(kStream), eb(kStream), eo(kStream);
  for (std::size_t i = 0; i < kStream; ++i) {
    ea[i] = Eigen::Quaternion<T>(d.a[i].w, d.a[i].x, d.a[i].y, d.a[i].z);
    eb[i] = Eigen::Quaternion<T>(d.b[i].w, d.b[i].x, d.b[i].y, d.b[i].z);
  }
  run_batch(state, kStream, [&] {
    for (std::size_t i = 0; i < kStream; ++i) eo[i] = ea[i].slerp(d.t[i], eb[i]);
    benchmark::DoNotOptimize(eo.data());
  });
}
BENCHMARK(stream_eigen<float>)->Name("stream/float/eigen")->Unit(benchmark::kMillisecond);
BENCHMARK(stream_eigen<double>)->Name("stream/double/eigen")->Unit(benchmark::kMillisecond);

// A uniform Catmull-Rom on S^3 through 31 keys, 4096 sorted samples: the batched sampling, the
// per-sample evaluation, and the notes' Schlag construction written with six Eigen slerps.
struct CubicData {
  std::vector<Quatf> keys;
  std::vector<float> xs;
  std::vector<float> shuffled;  // the same samples in a fixed random order
  std::vector<Quatf> out;
  explicit CubicData(int key_count = 31) : xs(kN), out(kN) {
    const auto& d = data<float>();
    Quatf q = Quatf::identity();
    for (int i = 0; i < key_count; ++i) {
      keys.push_back(q);
      q = normalized(q * normalized(Quatf{1.0f, 0.2f * d.a[std::size_t(i)].x, 0.2f * d.a[std::size_t(i)].y, 0.2f * d.a[std::size_t(i)].z}));
    }
    for (std::size_t i = 0; i < kN; ++i) xs[i] = float(key_count - 3) * float(i) / float(kN);
    shuffled = xs;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
  }
};
CubicData& cubic_data() {
  static CubicData d;
  return d;
}
// 1027 keys: the 4096 shuffled samples fall about four to a segment.
CubicData& sparse_data() {
  static CubicData d(1027);
  return d;
}

// The operations a sample of a fitted segment costs, by a hand count of batch_kernels.inl's
// poly_vectors (an FMA counts 2, a multiply, min or max 1, compares 0): the clamp 2, x − x_begin
// 1, t 2, the powers t², t⁴, … Estrin's scheme takes (one a level past the first), its FMAs 2 a
// term and component.
// The levels Estrin's scheme takes to evaluate n terms, ⌈log₂ n⌉ (one power of t a level).
constexpr int estrin_levels(int n) { return n <= 1 ? 0 : 1 + estrin_levels((n + 1) / 2); }
int fitted_flops(int degree) { return 5 + (estrin_levels(degree + 1) - 1) + 8 * degree; }

// The "flops" counter scripts/bench reads: the mean of fitted_flops over the samples xs of a
// float curve, left out where a segment they fall in has no fit. (scripts/bench gives the rows
// of samples in no order no share of the peak: their time goes to the grouping.)
// The same for an evenly spaced sample (CompiledCurve::sample_uniform, poly_uniform_span):
// t is its lane's index plus the vector's 1 and one FMA 2 — no clamp and no x − x_begin.
int fitted_uniform_flops(int degree) { return 3 + (estrin_levels(degree + 1) - 1) + 8 * degree; }

void count_fitted_flops(benchmark::State& state, const CompiledCurve<float>& track, const std::vector<float>& xs,
                        int (*flops)(int) = fitted_flops) {
  const QuatCurve<float>& curve = track.curve();
  double total = 0;
  const std::size_t last = curve.segment_count() - 1;
  for (float x : xs) {
    std::size_t k = 0;
    while (k < last && x > curve.segment_span(k).second) ++k;
    const int degree = track.fitted_degree(k);
    if (degree == 0) return;
    total += flops(degree);
  }
  state.counters["flops"] = total / double(xs.size());
}

void cubic_quatviz(benchmark::State& state, bool batched, SlerpMode mode, bool scattered = false,
                   CubicData& d = cubic_data(), bool fit = true) {
  QuatCurveOptions<float> o;
  o.spline.scheme = SplineScheme::kCatmullRom;
  const QuatCurve<float> curve(d.keys, o);
  const CompiledCurve<float> track(curve, CompileOptions{mode, fit});
  CurveSampleScratch<float> scratch;
  const std::vector<float>& xs = scattered ? d.shuffled : d.xs;
  run_batch(state, kN, [&] {
    if (batched) track.sample(xs, d.out, scratch);
    else curve.sample(std::span<const float>(xs), std::span<Quatf>(d.out));
    benchmark::DoNotOptimize(d.out.data());
  });
  if (batched && fit) count_fitted_flops(state, track, xs);
}
// The same samples as evenly spaced ones, x_i = 28·i/4096: sample_uniform(0, 28·4095/4096).
void cubic_uniform(benchmark::State& state) {
  CubicData& d = cubic_data();
  QuatCurveOptions<float> o;
  o.spline.scheme = SplineScheme::kCatmullRom;
  const CompiledCurve<float> track{QuatCurve<float>(d.keys, o)};
  const float end = d.xs.back();
  run_batch(state, kN, [&] {
    track.sample_uniform(0.0f, end, d.out);
    benchmark::DoNotOptimize(d.out.data());
  });
  count_fitted_flops(state, track, d.xs, fitted_uniform_flops);
}
void cubic_batched_exact(benchmark::State& s) { cubic_quatviz(s, true, SlerpMode::kExact); }
void cubic_pyramid_exact(benchmark::State& s) { cubic_quatviz(s, true, SlerpMode::kExact, false, cubic_data(), false); }
void cubic_pyramid_fast(benchmark::State& s) { cubic_quatviz(s, true, SlerpMode::kFast, false, cubic_data(), false); }
void cubic_scalar(benchmark::State& s) { cubic_quatviz(s, false, SlerpMode::kExact); }
// quatviz_exact: the curve's fitted segment polynomials (the default); quatviz_pyramid and
// quatviz_pyramid_fast: the same curve built without them, through the fused pyramid kernel.
BENCHMARK(cubic_batched_exact)->Name("cubic/float/quatviz_exact");
BENCHMARK(cubic_uniform)->Name("cubic/float/quatviz_uniform");
BENCHMARK(cubic_pyramid_exact)->Name("cubic/float/quatviz_pyramid");
BENCHMARK(cubic_pyramid_fast)->Name("cubic/float/quatviz_pyramid_fast");
BENCHMARK(cubic_scalar)->Name("cubic/float/quatviz_per_sample");

// The same samples in a random order (look-ups at arbitrary times): consecutive samples rarely
// share a segment.
void scattered_batched(benchmark::State& s) { cubic_quatviz(s, true, SlerpMode::kExact, true); }
void scattered_scalar(benchmark::State& s) { cubic_quatviz(s, false, SlerpMode::kExact, true); }
BENCHMARK(scattered_batched)->Name("scattered/float/quatviz_exact");
BENCHMARK(scattered_scalar)->Name("scattered/float/quatviz_per_sample");
// Shuffled samples over 1024 segments, a handful to each: each segment's share is less than a
// vector.
void sparse_batched(benchmark::State& s) { cubic_quatviz(s, true, SlerpMode::kExact, true, sparse_data()); }
void sparse_scalar(benchmark::State& s) { cubic_quatviz(s, false, SlerpMode::kExact, true, sparse_data()); }
BENCHMARK(sparse_batched)->Name("scattered-sparse/float/quatviz_exact");
BENCHMARK(sparse_scalar)->Name("scattered-sparse/float/quatviz_per_sample");

void cubic_eigen_over(benchmark::State& state, const std::vector<float>& xs, CubicData& d = cubic_data()) {
  using Q = Eigen::Quaternionf;
  std::vector<Q> k;
  for (const Quatf& q : d.keys) k.emplace_back(q.w, q.x, q.y, q.z);
  std::vector<Q> out(kN);
  run_batch(state, kN, [&] {
    for (std::size_t i = 0; i < kN; ++i) {
      const float u = xs[i];
      const std::size_t s = std::min<std::size_t>(std::size_t(u), k.size() - 4);
      const float t = u - float(s);
      const Q& x1 = k[s];
      const Q& x2 = k[s + 1];
      const Q& x3 = k[s + 2];
      const Q& x4 = k[s + 3];
      const Q l23 = x2.slerp(t, x3);
      out[i] = x1.slerp(t + 1, x2).slerp((t + 1) / 2, l23).slerp(t, l23.slerp(t / 2, x3.slerp(t - 1, x4)));
    }
    benchmark::DoNotOptimize(out.data());
  });
}
void cubic_eigen(benchmark::State& s) { cubic_eigen_over(s, cubic_data().xs); }
void scattered_eigen(benchmark::State& s) { cubic_eigen_over(s, cubic_data().shuffled); }
void sparse_eigen(benchmark::State& s) { cubic_eigen_over(s, sparse_data().shuffled, sparse_data()); }
BENCHMARK(cubic_eigen)->Name("cubic/float/eigen");
BENCHMARK(scattered_eigen)->Name("scattered/float/eigen");
BENCHMARK(sparse_eigen)->Name("scattered-sparse/float/eigen");

// The same 31 keys as a timed track (times 0.25–1.25 s apart, the key search included) and in
// the exponential-map spaces (the cumulative form of Kim, Kim and Shin, and expmap-base):
// batched sampling against per-sample evaluation, 4096 sorted samples over the track.
void curve_quatviz(benchmark::State& state, CurveSpace space, bool timed, bool batched, bool fit = true,
                   bool uniform = false) {
  auto& d = cubic_data();
  QuatCurveOptions<float> o;
  o.spline.scheme = SplineScheme::kCatmullRom;
  o.space = space;
  std::vector<float> times;
  for (std::size_t i = 0; i < d.keys.size(); ++i) times.push_back(times.empty() ? 3.0f : times.back() + 0.25f + 0.1f * float(i % 11));
  const QuatCurve<float> curve(d.keys, o, timed ? std::span<const float>(times) : std::span<const float>());
  const CompiledCurve<float> track(curve, CompileOptions{SlerpMode::kExact, fit});
  CurveSampleScratch<float> scratch;
  std::vector<float> xs(kN);
  const float a = curve.domain_begin(), b = curve.domain_end();
  for (std::size_t i = 0; i < kN; ++i) xs[i] = a + (b - a) * float(i) / float(kN - 1);
  run_batch(state, kN, [&] {
    if (uniform) track.sample_uniform(a, b, d.out);
    else if (batched) track.sample(xs, d.out, scratch);
    else curve.sample(std::span<const float>(xs), std::span<Quatf>(d.out));
    benchmark::DoNotOptimize(d.out.data());
  });
  if (batched && fit) count_fitted_flops(state, track, xs, uniform ? fitted_uniform_flops : fitted_flops);
}
void track_batched(benchmark::State& s) { curve_quatviz(s, CurveSpace::kSphere, true, true); }
void track_unfitted(benchmark::State& s) { curve_quatviz(s, CurveSpace::kSphere, true, true, false); }
// The same samples of the track as a fixed rate: sample_uniform over its domain.
void track_uniform(benchmark::State& s) { curve_quatviz(s, CurveSpace::kSphere, true, true, true, true); }
void expmap_unfitted(benchmark::State& s) { curve_quatviz(s, CurveSpace::kExpMap, false, true, false); }
void expmap_base_unfitted(benchmark::State& s) { curve_quatviz(s, CurveSpace::kExpMapBase, false, true, false); }
void track_per_sample(benchmark::State& s) { curve_quatviz(s, CurveSpace::kSphere, true, false); }
void expmap_batched(benchmark::State& s) { curve_quatviz(s, CurveSpace::kExpMap, false, true); }
void expmap_per_sample(benchmark::State& s) { curve_quatviz(s, CurveSpace::kExpMap, false, false); }
void expmap_base_batched(benchmark::State& s) { curve_quatviz(s, CurveSpace::kExpMapBase, false, true); }
void expmap_base_per_sample(benchmark::State& s) { curve_quatviz(s, CurveSpace::kExpMapBase, false, false); }
// quatviz_unfitted: the same curves built without their segment fits (the fused kernels of the
// construction).
BENCHMARK(track_batched)->Name("track/float/quatviz_exact");
BENCHMARK(track_unfitted)->Name("track/float/quatviz_unfitted");
BENCHMARK(track_uniform)->Name("track/float/quatviz_uniform");
BENCHMARK(track_per_sample)->Name("track/float/quatviz_per_sample");
BENCHMARK(expmap_batched)->Name("expmap/float/quatviz_exact");
BENCHMARK(expmap_unfitted)->Name("expmap/float/quatviz_unfitted");
BENCHMARK(expmap_per_sample)->Name("expmap/float/quatviz_per_sample");
BENCHMARK(expmap_base_batched)->Name("expmap-base/float/quatviz_exact");
BENCHMARK(expmap_base_unfitted)->Name("expmap-base/float/quatviz_unfitted");
BENCHMARK(expmap_base_per_sample)->Name("expmap-base/float/quatviz_per_sample");

// What compiling a track costs, per segment, on the same 31 keys (28 segments): the curve alone
// (QuatCurve's construction, quatviz_curve), then compiled with its fits (quatviz_fitted) and
// without (quatviz_unfitted), in the sphere and expmap spaces. Read against the rows above: a
// compile is repaid once the track is sampled that many times faster than per-sample evaluation.
void compile_quatviz(benchmark::State& state, CurveSpace space, int what) {
  auto& d = cubic_data();
  QuatCurveOptions<float> o;
  o.spline.scheme = SplineScheme::kCatmullRom;
  o.space = space;
  const std::size_t segments = QuatCurve<float>(d.keys, o).segment_count();
  for (auto _ : state) {
    QuatCurve<float> curve(d.keys, o);
    if (what == 0) {
      benchmark::DoNotOptimize(curve.segment_count());
    } else {
      const CompiledCurve<float> track(std::move(curve), CompileOptions{SlerpMode::kExact, what == 1});
      benchmark::DoNotOptimize(track.fitted_degree(0));
    }
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(segments));
}
void compile_curve(benchmark::State& s) { compile_quatviz(s, CurveSpace::kSphere, 0); }
void compile_fitted(benchmark::State& s) { compile_quatviz(s, CurveSpace::kSphere, 1); }
void compile_unfitted(benchmark::State& s) { compile_quatviz(s, CurveSpace::kSphere, 2); }
void compile_expmap_curve(benchmark::State& s) { compile_quatviz(s, CurveSpace::kExpMap, 0); }
void compile_expmap_fitted(benchmark::State& s) { compile_quatviz(s, CurveSpace::kExpMap, 1); }
void compile_expmap_unfitted(benchmark::State& s) { compile_quatviz(s, CurveSpace::kExpMap, 2); }
BENCHMARK(compile_curve)->Name("compile/float/quatviz_curve");
BENCHMARK(compile_fitted)->Name("compile/float/quatviz_fitted");
BENCHMARK(compile_unfitted)->Name("compile/float/quatviz_unfitted");
BENCHMARK(compile_expmap_curve)->Name("compile-expmap/float/quatviz_curve");
BENCHMARK(compile_expmap_fitted)->Name("compile-expmap/float/quatviz_fitted");
BENCHMARK(compile_expmap_unfitted)->Name("compile-expmap/float/quatviz_unfitted");

// Three key sets users have, 64 float keys each, 4096 sorted samples over a uniform Catmull-Rom
// on S^3: a smooth walk (steps 0.2–0.8 rad of rotation), large steps (0.8–2.0 rad: 46°–115°, the
// common case in keyframed animation) and independent random keys. Rows per set: the compiled
// track (parameters, evenly spaced), per-sample evaluation (QuatCurve::sample over the array, two
// samples at a time, and one call a sample), and Schlag's six slerps with Eigen —
// on the library's raw S^3 path at every node (eigen_raw: Eigen's formula without its sign flip)
// and with Eigen's own shortest-path nodes (eigen), which is a different curve where a node's
// ends are more than a quarter turn apart.
struct KeySet {
  std::vector<Quatf> keys;
  std::vector<float> xs;
  std::vector<Quatf> out;
  KeySet(double lo, double hi, bool independent, std::uint64_t seed) : xs(kN), out(kN) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(lo, hi);
    Quat<double> q = normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)});
    for (int i = 0; i < 64; ++i) {
      keys.push_back(quat_cast<float>(q));
      if (independent) {
        q = normalized(Quat<double>{g(rng), g(rng), g(rng), g(rng)});
      } else {
        const Vec3<double> axis = normalized(Vec3<double>{{g(rng), g(rng), g(rng)}});
        q = normalized(q * from_axis_angle(axis, u(rng)));
      }
    }
    for (std::size_t i = 0; i < kN; ++i) xs[i] = 61.0f * float(i) / float(kN);
  }
};
KeySet& key_set(int which) {
  static KeySet walk(0.2, 0.8, false, 31), large(0.8, 2.0, false, 32), random_keys(0, 0, true, 33);
  return which == 0 ? walk : which == 1 ? large : random_keys;
}

void key_set_quatviz(benchmark::State& state, int which, int how) {
  KeySet& d = key_set(which);
  QuatCurveOptions<float> o;
  o.spline.scheme = SplineScheme::kCatmullRom;
  const QuatCurve<float> curve(d.keys, o);
  if (how == 3) {
    // Compiling the track, per segment (the curve built beforehand).
    for (auto _ : state) {
      const CompiledCurve<float> compiled(curve);
      benchmark::DoNotOptimize(compiled.fitted_degree(0));
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(curve.segment_count()));
    return;
  }
  const CompiledCurve<float> track(curve);
  CurveSampleScratch<float> scratch;
  run_batch(state, kN, [&] {
    if (how == 0) track.sample(d.xs, d.out, scratch);
    else if (how == 1) track.sample_uniform(d.xs.front(), d.xs.back(), d.out);
    else if (how == 2) curve.sample(std::span<const float>(d.xs), std::span<Quatf>(d.out));
    else
      for (std::size_t i = 0; i < kN; ++i) d.out[i] = curve(d.xs[i]);
    benchmark::DoNotOptimize(d.out.data());
  });
  std::size_t fitted = 0;
  for (std::size_t k = 0; k < curve.segment_count(); ++k) fitted += track.segment_path(k) == SegmentPath::kFitted;
  state.counters["fitted_segments"] = double(fitted);
  state.counters["segments"] = double(curve.segment_count());
  // The largest rotation angle from the double curve on the same keys (the construction in double).
  if (how < 2) {
    std::vector<Quatd> dkeys;
    for (const Quatf& k : d.keys) dkeys.push_back(quat_cast<double>(k));
    QuatCurveOptions<double> od;
    od.spline.scheme = SplineScheme::kCatmullRom;
    const QuatCurve<double> exact(dkeys, od);
    double worst = 0;
    const double a = d.xs.front(), b = d.xs.back();
    for (std::size_t i = 0; i < kN; ++i) {
      const double x = how == 1 ? (i + 1 == kN ? b : a + (b - a) * double(i) / double(kN - 1)) : double(d.xs[i]);
      worst = std::max(worst, rotation_angle(quat_cast<double>(d.out[i]), exact(x)));
    }
    state.counters["max_err_rad"] = worst;
  }
}

// Eigen's slerp formula without its shortest-path flip: the library's raw path at a node.
Eigen::Quaternionf eigen_raw_slerp(const Eigen::Quaternionf& a, float t, const Eigen::Quaternionf& b) {
  const float d = a.dot(b);
  float s0 = 1 - t, s1 = t;
  if (std::abs(d) < 1 - 1e-6f) {
    const float theta = std::acos(d), inv = 1 / std::sin(theta);
    s0 = std::sin((1 - t) * theta) * inv;
    s1 = std::sin(t * theta) * inv;
  }
  return Eigen::Quaternionf(s0 * a.coeffs() + s1 * b.coeffs());
}

void key_set_eigen(benchmark::State& state, int which, bool raw) {
  KeySet& d = key_set(which);
  using Q = Eigen::Quaternionf;
  // The library's control points: unflipped so each key's dot with the last is ≥ 0.
  std::vector<Q> k;
  Quatf last = d.keys.front();
  for (Quatf q : d.keys) {
    if (dot(q, last) < 0) q = -q;
    k.emplace_back(q.w, q.x, q.y, q.z);
    last = q;
  }
  std::vector<Q> out(kN);
  auto slerp_node = [raw](const Q& a, float t, const Q& b) { return raw ? eigen_raw_slerp(a, t, b) : a.slerp(t, b); };
  run_batch(state, kN, [&] {
    for (std::size_t i = 0; i < kN; ++i) {
      const float u = d.xs[i];
      const std::size_t s = std::min<std::size_t>(std::size_t(u), k.size() - 4);
      const float t = u - float(s);
      const Q l1 = slerp_node(k[s], t + 1, k[s + 1]), l2 = slerp_node(k[s + 1], t, k[s + 2]),
              l3 = slerp_node(k[s + 2], t - 1, k[s + 3]);
      out[i] = slerp_node(slerp_node(l1, (t + 1) / 2, l2), t, slerp_node(l2, t / 2, l3));
    }
    benchmark::DoNotOptimize(out.data());
  });
}

const bool key_sets_registered = [] {
  const char* names[] = {"walk", "large", "random"};
  for (int which = 0; which < 3; ++which) {
    const std::string set = std::string("keys-") + names[which] + "/float/";
    benchmark::RegisterBenchmark((set + "quatviz_exact").c_str(), key_set_quatviz, which, 0);
    benchmark::RegisterBenchmark((set + "quatviz_uniform").c_str(), key_set_quatviz, which, 1);
    benchmark::RegisterBenchmark((set + "quatviz_per_sample").c_str(), key_set_quatviz, which, 2);
    benchmark::RegisterBenchmark((set + "quatviz_one_call_a_sample").c_str(), key_set_quatviz, which, 4);
    benchmark::RegisterBenchmark((set + "quatviz_compile").c_str(), key_set_quatviz, which, 3);
    benchmark::RegisterBenchmark((set + "eigen_raw").c_str(), key_set_eigen, which, true);
    benchmark::RegisterBenchmark((set + "eigen").c_str(), key_set_eigen, which, false);
  }
  return true;
}();

BENCHMARK(quatviz_rotate<float>)->Name("rotate/float/quatviz");
BENCHMARK(eigen_rotate<float>)->Name("rotate/float/eigen");
BENCHMARK(quatviz_multiply<float>)->Name("multiply/float/quatviz");
BENCHMARK(eigen_multiply<float>)->Name("multiply/float/eigen");

}  // namespace

// QUATVIZ_BENCH_ISA=baseline|avx2|avx512 runs every unsuffixed row on that instruction set (an
// AVX2 table on an AVX-512 machine: the code an AVX2 laptop runs, timed on this processor); the
// set every row ran on is in the output's context as batch_isa.
int main(int argc, char** argv) {
  if (const char* isa = std::getenv("QUATVIZ_BENCH_ISA")) {
    const std::string name = isa;
    const BatchIsa wanted = name == "avx512" ? BatchIsa::kAvx512 : name == "avx2" ? BatchIsa::kAvx2 : BatchIsa::kBaseline;
    if (name != "avx512" && name != "avx2" && name != "baseline") {
      std::fprintf(stderr, "QUATVIZ_BENCH_ISA: '%s' is not baseline, avx2 or avx512\n", isa);
      return 2;
    }
    try {
      set_batch_isa(wanted);
    } catch (const Error& e) {
      std::fprintf(stderr, "QUATVIZ_BENCH_ISA: %s\n", e.what());
      return 2;
    }
  }
  benchmark::AddCustomContext("batch_isa", std::string(to_string(batch_isa())));
  benchmark::AddCustomContext("best_batch_isa", std::string(to_string(best_batch_isa())));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
