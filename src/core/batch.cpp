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
static_assert(sizeof(Vec3<float>) == 3 * sizeof(float), "the rotate kernel reads vectors as three packed scalars");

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

// Batches from this many bytes of output are far larger than the caches: their kernels prefetch
// the inputs, and the double ones write with non-temporal stores (batch_slerp_kernels.inl's slerp_span).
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

// Shepperd's method (rotation.cpp's shepperd) with every branch a select, for matrices that pass
// from_matrix's checks without scaling: ok[i] = 0 sends the element to the scalar path.
template <class T>
[[gnu::always_inline]] inline void from_matrix_loop(const Mat3<T>* m, Quat<T>* out, unsigned char* ok, std::size_t n, T tolerance) {
  constexpr T kLow = T(1) / T(4294967296.0), kHigh = T(4294967296.0);
  for (std::size_t i = 0; i < n; ++i) {
    const T* e = m[i].e.data();
    const T m00 = e[0], m01 = e[1], m02 = e[2], m10 = e[3], m11 = e[4], m12 = e[5], m20 = e[6], m21 = e[7], m22 = e[8];
    T largest = T(0);
    for (int k = 0; k < 9; ++k) largest = std::max(largest, std::abs(e[k]));
    // A NaN entry makes det NaN (each entry is in it), an infinite one makes largest > kHigh.
    const T det = m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20);
    // MᵀM − I: the three diagonal and three off-diagonal entries.
    const T g00 = m00 * m00 + m10 * m10 + m20 * m20 - T(1), g11 = m01 * m01 + m11 * m11 + m21 * m21 - T(1),
            g22 = m02 * m02 + m12 * m12 + m22 * m22 - T(1);
    const T g01 = m00 * m01 + m10 * m11 + m20 * m21, g02 = m00 * m02 + m10 * m12 + m20 * m22,
            g12 = m01 * m02 + m11 * m12 + m21 * m22;
    const T error = std::max({std::abs(g00), std::abs(g11), std::abs(g22), std::abs(g01), std::abs(g02), std::abs(g12)});
    const T trace = m00 + m11 + m22;
    const bool c0 = trace >= m00 && trace >= m11 && trace >= m22;
    const bool c1 = !c0 && m00 >= m11 && m00 >= m22;
    const bool c2 = !c0 && !c1 && m11 >= m22;
    const T d = c0 ? T(1) + trace : c1 ? T(1) + m00 - m11 - m22 : c2 ? T(1) - m00 + m11 - m22 : T(1) - m00 - m11 + m22;
    const T r = std::sqrt(std::max(d, T(0.25)));
    const T f = T(0.5) / r, h = T(0.5) * r;
    const T s0 = (m21 - m12) * f, s1 = (m02 - m20) * f, s2 = (m10 - m01) * f;
    const T p01 = (m01 + m10) * f, p02 = (m02 + m20) * f, p12 = (m12 + m21) * f;
    Quat<T> q = c0 ? Quat<T>{h, s0, s1, s2} : c1 ? Quat<T>{s0, h, p01, p02} : c2 ? Quat<T>{s1, p01, h, p12} : Quat<T>{s2, p02, p12, h};
    const T inv = T(1) / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    const T sign = q.w < T(0) ? -inv : inv;
    out[i] = Quat<T>{q.w * sign + T(0), q.x * sign + T(0), q.y * sign + T(0), q.z * sign + T(0)};
    ok[i] = (largest >= kLow) & (largest <= kHigh) & (det > T(0)) & (error <= tolerance) & (q.w != T(0));
  }
}
QV_DISPATCHED(from_matrix_f, (const Mat3<float>* m, Quatf* out, unsigned char* ok, std::size_t n, float tolerance),
              (m, out, ok, n, tolerance), from_matrix_loop(m, out, ok, n, tolerance);)
QV_DISPATCHED(from_matrix_d, (const Mat3<double>* m, Quatd* out, unsigned char* ok, std::size_t n, double tolerance),
              (m, out, ok, n, tolerance), from_matrix_loop(m, out, ok, n, tolerance);)

// Blocks of the branch-free loop, then the scalar from_matrix on the elements it set aside (which
// throws the scalar's error, renamed with the element's index).
template <class T, class Loop>
void from_matrix_batch(std::span<const Mat3<T>> m, std::span<Quat<T>> out, MatrixRepair repair, T tolerance, Loop loop) {
  if (m.size() != out.size())
    throw Error("from_matrix: " + std::to_string(m.size()) + " matrices for " + std::to_string(out.size()) + " outputs");
  constexpr std::size_t kBlock = 512;
  unsigned char ok[kBlock];
  for (std::size_t start = 0; start < m.size(); start += kBlock) {
    const std::size_t n = std::min(kBlock, m.size() - start);
    loop(m.data() + start, out.data() + start, ok, n, tolerance);
    for (std::size_t i = 0; i < n; ++i) {
      if (ok[i]) continue;
      try {
        out[start + i] = qv::from_matrix(m[start + i], repair, tolerance);
      } catch (const Error& e) {
        std::string what = e.what();
        const std::string prefix = "from_matrix: ";
        if (what.starts_with(prefix)) what.erase(0, prefix.size());
        throw Error(prefix + "matrix " + std::to_string(start + i) + ": " + what);
      }
    }
  }
}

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
  with_active_isa([&](auto entry) {
    entry.rotate(reinterpret_cast<const float*>(q.data()), reinterpret_cast<const float*>(v.data()),
                 reinterpret_cast<float*>(out.data()), q.size());
  });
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

void from_matrix(std::span<const Mat3<float>> m, std::span<Quatf> out, MatrixRepair repair, float tolerance) {
  from_matrix_batch<float>(m, out, repair, tolerance, from_matrix_f);
}

void from_matrix(std::span<const Mat3<double>> m, std::span<Quatd> out, MatrixRepair repair, double tolerance) {
  from_matrix_batch<double>(m, out, repair, tolerance, from_matrix_d);
}

}  // namespace qv
