#include "quatviz/core/batch.hpp"

#include <algorithm>
#include <string>

#include "quatviz/core/error.hpp"

#include <cmath>

// Function multiversioning: each hot loop is compiled for these targets and picked at load time.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define QV_MULTIVERSION __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define QV_MULTIVERSION
#endif

namespace qv {

namespace {

void check_sizes(const char* what, std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
  if (a != b || a != c || a != d)
    throw Error(std::string(what) + ": spans of different sizes (" + std::to_string(a) + ", " + std::to_string(b) + ", " +
                std::to_string(c) + ", " + std::to_string(d) + ")");
}

// Eberly's coefficient c(t) ≈ sin(tθ)/sin θ from xm1 = cos θ − 1 ≤ 0, Horner's scheme written
// out (a loop here would stop the outer loop from vectorizing).
template <class T>
[[gnu::always_inline]] inline T eberly(T t, T xm1) {
  constexpr T kMu = T(1.85298109240830);
  const T t2 = t * t;
  auto b = [&](T u, T v) { return (u * t2 - v) * xm1; };
  T c = T(1) + b(kMu / (8 * 17), kMu * 8 / 17);
  c = T(1) + b(T(1) / (7 * 15), T(7) / 15) * c;
  c = T(1) + b(T(1) / (6 * 13), T(6) / 13) * c;
  c = T(1) + b(T(1) / (5 * 11), T(5) / 11) * c;
  c = T(1) + b(T(1) / (4 * 9), T(4) / 9) * c;
  c = T(1) + b(T(1) / (3 * 7), T(3) / 7) * c;
  c = T(1) + b(T(1) / (2 * 5), T(2) / 5) * c;
  c = T(1) + b(T(1) / (1 * 3), T(1) / 3) * c;
  return t * c;
}

// The vector loop of the fast mode. The arc is split at its midpoint m = (a + b)/|a + b| (exact:
// the bisector of a and b on the great circle), so each half spans θ/2 ≤ π/4, where the
// polynomial is good to 1.4e-8 (over the whole quarter circle it would be 1.9e-5). Elements it
// cannot do are marked in `fallback`.
template <class T>
[[gnu::always_inline]] inline void fast_slerp_loop(const Quat<T>* a, const Quat<T>* b, const T* t, Quat<T>* out, std::size_t n, bool shortest,
                            unsigned char* fallback) {
  // Written component by component with selects, no branches and no struct copies, so that the
  // loop if-converts and vectorizes.
  const T flip = shortest ? T(-1) : T(1);
  for (std::size_t i = 0; i < n; ++i) {
    const T pw = a[i].w, px = a[i].x, py = a[i].y, pz = a[i].z;
    T qw = b[i].w, qx = b[i].x, qy = b[i].y, qz = b[i].z;
    const T ti = t[i];
    T d = pw * qw + px * qx + py * qy + pz * qz;
    const T sign = d < T(0) ? flip : T(1);
    d *= sign;
    qw *= sign;
    qx *= sign;
    qy *= sign;
    qz *= sign;
    fallback[i] = (d < T(0)) | (ti < T(0)) | (ti > T(1));
    d = d < T(0) ? T(0) : (d > T(1) ? T(1) : d);
    // cos(θ/2) = sqrt((1 + d)/2), and cos(θ/2) − 1 without cancellation.
    const T half = std::sqrt((T(1) + d) * T(0.5));
    const T xm1 = (d - T(1)) * T(0.5) / (half + T(1));
    const T inv = T(0.5) / half;
    const T mw = (pw + qw) * inv, mx = (px + qx) * inv, my = (py + qy) * inv, mz = (pz + qz) * inv;
    const bool first = ti < T(0.5);
    const T s = first ? T(2) * ti : T(2) * ti - T(1);
    const T c1 = eberly(s, xm1), c0 = eberly(T(1) - s, xm1);
    out[i].w = c0 * (first ? pw : mw) + c1 * (first ? mw : qw);
    out[i].x = c0 * (first ? px : mx) + c1 * (first ? mx : qx);
    out[i].y = c0 * (first ? py : my) + c1 * (first ? my : qy);
    out[i].z = c0 * (first ? pz : mz) + c1 * (first ? mz : qz);
  }
}

QV_MULTIVERSION void fast_slerp_f(const Quatf* a, const Quatf* b, const float* t, Quatf* out, std::size_t n, bool shortest,
                                  unsigned char* fallback) {
  fast_slerp_loop(a, b, t, out, n, shortest, fallback);
}

QV_MULTIVERSION void fast_slerp_d(const Quatd* a, const Quatd* b, const double* t, Quatd* out, std::size_t n, bool shortest,
                                  unsigned char* fallback) {
  fast_slerp_loop(a, b, t, out, n, shortest, fallback);
}

template <class T>
void slerp_batch(std::span<const Quat<T>> a, std::span<const Quat<T>> b, std::span<const T> t, std::span<Quat<T>> out,
                 QuatPath path, SlerpMode mode) {
  check_sizes("slerp", a.size(), b.size(), t.size(), out.size());
  const std::size_t n = a.size();
  if (mode == SlerpMode::kExact) {
    for (std::size_t i = 0; i < n; ++i) out[i] = slerp(a[i], b[i], t[i], path);
    return;
  }
  // Blocks keep the fallback flags in a small stack buffer.
  constexpr std::size_t kBlock = 1024;
  unsigned char fallback[kBlock];
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t m = std::min(kBlock, n - start);
    if constexpr (sizeof(T) == 4)
      fast_slerp_f(a.data() + start, b.data() + start, t.data() + start, out.data() + start, m, path == QuatPath::kShortest,
                   fallback);
    else
      fast_slerp_d(a.data() + start, b.data() + start, t.data() + start, out.data() + start, m, path == QuatPath::kShortest,
                   fallback);
    for (std::size_t i = 0; i < m; ++i)
      if (fallback[i]) out[start + i] = slerp(a[start + i], b[start + i], t[start + i], path);
  }
}

template <class T>
[[gnu::always_inline]] inline void rotate_loop(const Quat<T>* q, const Vec3<T>* v, Vec3<T>* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = rotate(q[i], v[i]);
}
QV_MULTIVERSION void rotate_f(const Quatf* q, const Vec3<float>* v, Vec3<float>* out, std::size_t n) { rotate_loop(q, v, out, n); }
QV_MULTIVERSION void rotate_d(const Quatd* q, const Vec3<double>* v, Vec3<double>* out, std::size_t n) { rotate_loop(q, v, out, n); }

template <class T>
[[gnu::always_inline]] inline void multiply_loop(const Quat<T>* a, const Quat<T>* b, Quat<T>* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = a[i] * b[i];
}
QV_MULTIVERSION void multiply_f(const Quatf* a, const Quatf* b, Quatf* out, std::size_t n) { multiply_loop(a, b, out, n); }
QV_MULTIVERSION void multiply_d(const Quatd* a, const Quatd* b, Quatd* out, std::size_t n) { multiply_loop(a, b, out, n); }

}  // namespace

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
