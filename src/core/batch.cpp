#include "quatviz/core/batch.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <string>
#include <type_traits>

#include "quatviz/core/error.hpp"
#include "batch_kernels.hpp"
#include "batch_simd.hpp"

// Each hot loop is compiled three times — baseline x86-64 (SSE2, no fused multiply-add), AVX2 with
// FMA, AVX-512 with FMA — and the widest the processor has is chosen at run time (or forced with
// set_batch_isa, for tests and benchmarks).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define QV_HAVE_ISA_VARIANTS 1
#define QV_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define QV_TARGET_AVX512 __attribute__((target("avx512f,fma")))
#else
#define QV_HAVE_ISA_VARIANTS 0
#define QV_TARGET_AVX2
#define QV_TARGET_AVX512
#endif

// Defines name_baseline, name_avx2, name_avx512 with the same body, and `name` dispatching on the
// active instruction set.
#define QV_DISPATCHED(name, params, args, ...)                      \
  void name##_baseline params { __VA_ARGS__ }                        \
  QV_TARGET_AVX2 void name##_avx2 params { __VA_ARGS__ }             \
  QV_TARGET_AVX512 void name##_avx512 params { __VA_ARGS__ }         \
  void name params {                                                \
    switch (active_isa()) {                                         \
      case BatchIsa::kAvx512: return name##_avx512 args;            \
      case BatchIsa::kAvx2: return name##_avx2 args;                \
      case BatchIsa::kBaseline: break;                              \
    }                                                               \
    name##_baseline args;                                           \
  }

namespace qv {

namespace {

BatchIsa detect_isa() noexcept {
#if QV_HAVE_ISA_VARIANTS
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma")) return BatchIsa::kAvx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return BatchIsa::kAvx2;
#endif
  return BatchIsa::kBaseline;
}

std::atomic<BatchIsa>& isa_slot() {
  static std::atomic<BatchIsa> slot{detect_isa()};
  return slot;
}

BatchIsa active_isa() noexcept { return isa_slot().load(std::memory_order_relaxed); }

void check_sizes(const char* what, std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
  if (a != b || a != c || a != d)
    throw Error(std::string(what) + ": spans of different sizes (" + std::to_string(a) + ", " + std::to_string(b) + ", " +
                std::to_string(c) + ", " + std::to_string(d) + ")");
}

// The slerp kernels, compiled once per instruction set from one source (batch_kernels.inl over
// the vector structs of batch_simd.hpp): baseline x86-64 (SSE2, no fused multiply-add), AVX2
// with FMA, AVX-512 with FMA; plain scalar code off x86.
#if QV_SIMD_X86
namespace baseline_isa {
using F = simd::Sse2Float;
using D = simd::Sse2Double;
#include "batch_kernels.inl"
}  // namespace baseline_isa
QV_SIMD_BEGIN_TARGET("avx2,fma")
namespace avx2_isa {
using F = simd::Avx2Float;
using D = simd::Avx2Double;
#include "batch_kernels.inl"
}  // namespace avx2_isa
QV_SIMD_END_TARGET
QV_SIMD_BEGIN_TARGET("avx512f,fma")
namespace avx512_isa {
using F = simd::Avx512Float;
using D = simd::Avx512Double;
#include "batch_kernels.inl"
}  // namespace avx512_isa
QV_SIMD_END_TARGET
#else
namespace baseline_isa {
using F = simd::ScalarLanes<float>;
using D = simd::ScalarLanes<double>;
#include "batch_kernels.inl"
}  // namespace baseline_isa
#endif

static_assert(sizeof(Quatf) == 4 * sizeof(float) && sizeof(Quatd) == 4 * sizeof(double),
              "the kernels read quaternions as four packed scalars");

// Calls f with the entry points (batch_kernels.inl's Entry) of the active instruction set.
template <class F>
decltype(auto) with_active_isa(F&& f) {
#if QV_SIMD_X86
  switch (active_isa()) {
    case BatchIsa::kAvx512: return f(avx512_isa::Entry{});
    case BatchIsa::kAvx2: return f(avx2_isa::Entry{});
    case BatchIsa::kBaseline: break;
  }
#endif
  return f(baseline_isa::Entry{});
}

// Calls fix(i) for every element marked in the bitmap of n elements.
template <class F>
void for_each_mark(const std::uint64_t* marks, std::size_t n, F&& fix) {
  for (std::size_t w = 0; w < (n + 63) / 64; ++w)
    for (std::uint64_t bits = marks[w]; bits != 0; bits &= bits - 1) fix(w * 64 + std::size_t(__builtin_ctzll(bits)));
}

// Batches from this many bytes of output are written with non-temporal stores: far larger than
// the caches, they would only evict the inputs still to be read.
constexpr std::size_t kStreamBytes = std::size_t(8) << 20;

template <class T>
void slerp_batch(std::span<const Quat<T>> a, std::span<const Quat<T>> b, std::span<const T> t, std::span<Quat<T>> out,
                 QuatPath path, SlerpMode mode) {
  check_sizes("slerp", a.size(), b.size(), t.size(), out.size());
  const std::size_t n = a.size();
  const bool shortest = path == QuatPath::kShortest;
  const bool stream = n * sizeof(Quat<T>) >= kStreamBytes;
  // Blocks keep the fallback marks in a small stack buffer.
  constexpr std::size_t kBlock = 1024;
  std::uint64_t fallback[kBlock / 64];
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t m = std::min(kBlock, n - start);
    const Quat<T>* pa = a.data() + start;
    const Quat<T>* pb = b.data() + start;
    const T* pt = t.data() + start;
    Quat<T>* po = out.data() + start;
    with_active_isa([&](auto entry) { entry.slerp(&pa->w, &pb->w, pt, &po->w, m, shortest, mode, stream, fallback); });
    for_each_mark(fallback, m, [&](std::size_t i) { po[i] = slerp(pa[i], pb[i], pt[i], path); });
  }
}

void check_chunk(const char* what, std::size_t n) {
  if (n > kernels::kCubicChunk)
    throw Error(std::string(what) + ": " + std::to_string(n) + " samples in one call, more than " +
                std::to_string(kernels::kCubicChunk));
}

template <class T>
[[gnu::always_inline]] inline void rotate_loop(const Quat<T>* q, const Vec3<T>* v, Vec3<T>* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = rotate(q[i], v[i]);
}
QV_DISPATCHED(rotate_f, (const Quatf* q, const Vec3<float>* v, Vec3<float>* out, std::size_t n), (q, v, out, n),
              rotate_loop(q, v, out, n);)
QV_DISPATCHED(rotate_d, (const Quatd* q, const Vec3<double>* v, Vec3<double>* out, std::size_t n), (q, v, out, n),
              rotate_loop(q, v, out, n);)

template <class T>
[[gnu::always_inline]] inline void multiply_loop(const Quat<T>* a, const Quat<T>* b, Quat<T>* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = a[i] * b[i];
}
QV_DISPATCHED(multiply_f, (const Quatf* a, const Quatf* b, Quatf* out, std::size_t n), (a, b, out, n),
              multiply_loop(a, b, out, n);)
QV_DISPATCHED(multiply_d, (const Quatd* a, const Quatd* b, Quatd* out, std::size_t n), (a, b, out, n),
              multiply_loop(a, b, out, n);)

}  // namespace

bool kernels::sample_cubic_segment(const CubicSegmentConstants<float>& seg, const float* x, float* out, std::size_t n,
                                  SlerpMode mode, std::uint64_t* fallback) {
  check_chunk("sample_cubic_segment", n);
  return with_active_isa([&](auto entry) { return entry.cubic(seg, x, out, n, mode, fallback); });
}

bool kernels::sample_cubic_segment(const CubicSegmentConstants<double>& seg, const double* x, double* out,
                                  std::size_t n, SlerpMode mode, std::uint64_t* fallback) {
  check_chunk("sample_cubic_segment", n);
  return with_active_isa([&](auto entry) { return entry.cubic(seg, x, out, n, mode, fallback); });
}

bool kernels::sample_exp_segment(const ExpSegmentConstants<float>& seg, const float* x, float* out, std::size_t n,
                                std::uint64_t* fallback) {
  check_chunk("sample_exp_segment", n);
  return with_active_isa([&](auto entry) { return entry.exp(seg, x, out, n, fallback); });
}

bool kernels::sample_exp_segment(const ExpSegmentConstants<double>& seg, const double* x, double* out, std::size_t n,
                                std::uint64_t* fallback) {
  check_chunk("sample_exp_segment", n);
  return with_active_isa([&](auto entry) { return entry.exp(seg, x, out, n, fallback); });
}

bool kernels::sample_poly_segment(const PolySegmentConstants<float>& seg, const float* x, float* out, std::size_t n,
                                 std::uint64_t* fallback) {
  check_chunk("sample_poly_segment", n);
  if (seg.degree < 3 || seg.degree > kPolyMaxDegree)
    throw Error("sample_poly_segment: no fit (degree " + std::to_string(seg.degree) + ", not 3 to " +
                std::to_string(kPolyMaxDegree) + ")");
  return with_active_isa([&](auto entry) { return entry.poly(seg, x, out, n, fallback); });
}

std::size_t kernels::sample_poly_uniform_sweep(std::span<const PolySegmentConstants<float>> segments, std::size_t& k,
                                              double a, double h, std::size_t first, std::size_t last, float* out) {
  if (!(h != 0.0) || !std::isfinite(a) || !std::isfinite(h))
    throw Error("sample_poly_uniform_sweep: the samples' start " + std::to_string(a) + " and step " + std::to_string(h) +
                " must be finite, the step nonzero");
  if (k >= segments.size())
    throw Error("sample_poly_uniform_sweep: segment " + std::to_string(k) + " of " + std::to_string(segments.size()));
  return with_active_isa([&](auto entry) { return entry.poly_uniform_sweep(segments, k, a, h, first, last, out); });
}

std::size_t kernels::sample_poly_sweep(std::span<const PolySegmentConstants<float>> segments, std::size_t& k,
                                      const float* x, float* out, std::size_t n, std::size_t min_run) {
  return with_active_isa([&](auto entry) { return entry.poly_sweep(segments, k, x, out, n, min_run); });
}

std::size_t kernels::run_length_within(const float* x, std::size_t n, float lo, float hi) noexcept {
  return with_active_isa([&](auto entry) { return entry.run_length(x, n, lo, hi); });
}

std::size_t kernels::run_length_within(const double* x, std::size_t n, double lo, double hi) noexcept {
  return with_active_isa([&](auto entry) { return entry.run_length(x, n, lo, hi); });
}

BatchIsa batch_isa() noexcept { return active_isa(); }

BatchIsa best_batch_isa() noexcept { return detect_isa(); }

void set_batch_isa(BatchIsa isa) {
  if (int(isa) > int(detect_isa()))
    throw Error(std::string("set_batch_isa: this processor has no ") + (isa == BatchIsa::kAvx512 ? "AVX-512" : "AVX2 with FMA"));
  isa_slot().store(isa, std::memory_order_relaxed);
}

std::string_view to_string(BatchIsa isa) noexcept {
  switch (isa) {
    case BatchIsa::kAvx512: return "avx512";
    case BatchIsa::kAvx2: return "avx2";
    case BatchIsa::kBaseline: break;
  }
  return "baseline";
}

void slerp(std::span<const Quatf> a, std::span<const Quatf> b, std::span<const float> t, std::span<Quatf> out, QuatPath path,
           SlerpMode mode) {
  slerp_batch<float>(a, b, t, out, path, mode);
}

void slerp(std::span<const Quatd> a, std::span<const Quatd> b, std::span<const double> t, std::span<Quatd> out,
           QuatPath path, SlerpMode mode) {
  slerp_batch<double>(a, b, t, out, path, mode);
}

void rotate(std::span<const Quatf> q, std::span<const Vec3<float>> v, std::span<Vec3<float>> out) {
  check_sizes("rotate", q.size(), v.size(), out.size(), out.size());
  rotate_f(q.data(), v.data(), out.data(), q.size());
}

void rotate(std::span<const Quatd> q, std::span<const Vec3<double>> v, std::span<Vec3<double>> out) {
  check_sizes("rotate", q.size(), v.size(), out.size(), out.size());
  rotate_d(q.data(), v.data(), out.data(), q.size());
}

void multiply(std::span<const Quatf> a, std::span<const Quatf> b, std::span<Quatf> out) {
  check_sizes("multiply", a.size(), b.size(), out.size(), out.size());
  multiply_f(a.data(), b.data(), out.data(), a.size());
}

void multiply(std::span<const Quatd> a, std::span<const Quatd> b, std::span<Quatd> out) {
  check_sizes("multiply", a.size(), b.size(), out.size(), out.size());
  multiply_d(a.data(), b.data(), out.data(), a.size());
}

}  // namespace qv
