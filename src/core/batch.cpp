#include "quatviz/core/batch.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "quatviz/core/error.hpp"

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

// The series sin(tθ)/sin θ = t(1 + b₁(1 + b₂(… (1 + b_N)))), b_i = (t²/(i(2i+1)) − i/(2i+1))(cos θ − 1)
// (Eberly 2011), Horner's scheme written out (a loop here would keep the outer loop from
// vectorizing). With N = 8 the last term is scaled by Eberly's μ = 1.85298109240830, which
// balances the truncation error.
template <class T, int N>
[[gnu::always_inline]] inline T eberly(T t, T xm1) {
  const T t2 = t * t;
  auto b = [&](int i) {
    const T scale = (N == 8 && i == N) ? T(1.85298109240830) : T(1);
    return (scale / T(i * (2 * i + 1)) * t2 - scale * T(i) / T(2 * i + 1)) * xm1;
  };
  T c = T(1);
  if constexpr (N >= 10) {
    c = T(1) + b(10) * c;
    c = T(1) + b(9) * c;
  }
  c = T(1) + b(8) * c;
  c = T(1) + b(7) * c;
  c = T(1) + b(6) * c;
  c = T(1) + b(5) * c;
  c = T(1) + b(4) * c;
  c = T(1) + b(3) * c;
  c = T(1) + b(2) * c;
  c = T(1) + b(1) * c;
  return t * c;
}

// The polynomial slerp loop. The arc from a to b (θ ≤ π/2 after the shortest-path flip) is cut
// at exact midpoints `Splits` times — m = (e₀ + e₁)/(2 cos(φ/2)) bisects an arc of angle φ on
// its great circle — and the series of N terms is applied on the piece holding t. Pieces of
// θ/2 ≤ π/4 make 8 terms good to 1.4e-8, pieces of θ/4 ≤ π/8 make 10 terms good to 2e-17, over
// a whole quarter circle 8 terms are good to 1.9e-5 (measured in long double). Elements the
// series cannot do (a raw path across the equator, t outside [0, 1]) are marked in `fallback`.
// Written component by component with selects, no branches and no struct copies, so that the
// loop if-converts and vectorizes.
template <class T, int Splits, int N>
[[gnu::always_inline]] inline void polynomial_slerp_loop(const Quat<T>* a, const Quat<T>* b, const T* t, Quat<T>* out,
                                                         std::size_t n, bool shortest, unsigned char* fallback) {
  const T flip = shortest ? T(-1) : T(1);
  for (std::size_t i = 0; i < n; ++i) {
    T w0 = a[i].w, x0 = a[i].x, y0 = a[i].y, z0 = a[i].z;
    T w1 = b[i].w, x1 = b[i].x, y1 = b[i].y, z1 = b[i].z;
    T s = t[i];
    T d = w0 * w1 + x0 * x1 + y0 * y1 + z0 * z1;
    const T sign = d < T(0) ? flip : T(1);
    d *= sign;
    w1 *= sign;
    x1 *= sign;
    y1 *= sign;
    z1 *= sign;
    fallback[i] = (d < T(0)) | (s < T(0)) | (s > T(1));
    T c = d < T(0) ? T(0) : (d > T(1) ? T(1) : d);  // cos of the current piece
    T xm1 = c - T(1);
    for (int k = 0; k < Splits; ++k) {
      // cos(φ/2) = sqrt((1 + cos φ)/2), and cos(φ/2) − 1 without cancellation.
      const T half = std::sqrt((T(1) + c) * T(0.5));
      xm1 = xm1 * T(0.5) / (half + T(1));
      c = half;
      const T inv = T(0.5) / half;
      const T mw = (w0 + w1) * inv, mx = (x0 + x1) * inv, my = (y0 + y1) * inv, mz = (z0 + z1) * inv;
      const bool lower = s < T(0.5);
      w0 = lower ? w0 : mw, x0 = lower ? x0 : mx, y0 = lower ? y0 : my, z0 = lower ? z0 : mz;
      w1 = lower ? mw : w1, x1 = lower ? mx : x1, y1 = lower ? my : y1, z1 = lower ? mz : z1;
      s = lower ? T(2) * s : T(2) * s - T(1);
    }
    const T c1 = eberly<T, N>(s, xm1), c0 = eberly<T, N>(T(1) - s, xm1);
    out[i].w = c0 * w0 + c1 * w1;
    out[i].x = c0 * x0 + c1 * x1;
    out[i].y = c0 * y0 + c1 * y1;
    out[i].z = c0 * z0 + c1 * z1;
  }
}

// Exact: float one split and 8 terms, double two splits and 10 terms; fast: no split, 8 terms.
#define QV_SLERP_PARAMS(T) (const Quat<T>* a, const Quat<T>* b, const T* t, Quat<T>* out, std::size_t n, bool shortest, unsigned char* fallback)
QV_DISPATCHED(exact_slerp_f, QV_SLERP_PARAMS(float), (a, b, t, out, n, shortest, fallback),
              polynomial_slerp_loop<float, 1, 8>(a, b, t, out, n, shortest, fallback);)
QV_DISPATCHED(exact_slerp_d, QV_SLERP_PARAMS(double), (a, b, t, out, n, shortest, fallback),
              polynomial_slerp_loop<double, 2, 10>(a, b, t, out, n, shortest, fallback);)
QV_DISPATCHED(fast_slerp_f, QV_SLERP_PARAMS(float), (a, b, t, out, n, shortest, fallback),
              polynomial_slerp_loop<float, 0, 8>(a, b, t, out, n, shortest, fallback);)
QV_DISPATCHED(fast_slerp_d, QV_SLERP_PARAMS(double), (a, b, t, out, n, shortest, fallback),
              polynomial_slerp_loop<double, 0, 8>(a, b, t, out, n, shortest, fallback);)
#undef QV_SLERP_PARAMS

template <class T>
void slerp_batch(std::span<const Quat<T>> a, std::span<const Quat<T>> b, std::span<const T> t, std::span<Quat<T>> out,
                 QuatPath path, SlerpMode mode) {
  check_sizes("slerp", a.size(), b.size(), t.size(), out.size());
  const std::size_t n = a.size();
  const bool shortest = path == QuatPath::kShortest;
  // Blocks keep the fallback flags in a small stack buffer.
  constexpr std::size_t kBlock = 1024;
  unsigned char fallback[kBlock];
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t m = std::min(kBlock, n - start);
    const Quat<T>* pa = a.data() + start;
    const Quat<T>* pb = b.data() + start;
    const T* pt = t.data() + start;
    Quat<T>* po = out.data() + start;
    if constexpr (sizeof(T) == 4) {
      if (mode == SlerpMode::kExact) exact_slerp_f(pa, pb, pt, po, m, shortest, fallback);
      else fast_slerp_f(pa, pb, pt, po, m, shortest, fallback);
    } else {
      if (mode == SlerpMode::kExact) exact_slerp_d(pa, pb, pt, po, m, shortest, fallback);
      else fast_slerp_d(pa, pb, pt, po, m, shortest, fallback);
    }
    for (std::size_t i = 0; i < m; ++i)
      if (fallback[i]) po[i] = slerp(pa[i], pb[i], pt[i], path);
  }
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
