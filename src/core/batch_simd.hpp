#pragma once
// The vector types the batched kernels are written against (private to src/core): one small
// struct per instruction set and scalar type, all with the same static functions, so a kernel
// template written once over `S` compiles to AVX-512, AVX2 + FMA, SSE2 or plain scalar code.
//
// Every struct holds quaternions as four vectors (w, x, y, z) of S::kLanes lanes each:
// load_quats / store_quats transpose kLanes array-of-structures quaternions in and out of that
// layout in registers; per-element scalars load with load in the same lane order, and bits reads
// a lane mask back in the array's order (AVX-512 float keeps the cheaper in-lane order).
// The float structs also read and write three-component vectors (load_vec3s / store_vec3s:
// kLanes array-of-structures triples into x, y, z vectors in the lanes' order of load_quats).
// The AVX2 and AVX-512 structs add the array-of-structures slerp primitives (dot_quats,
// load_dot_order, dot_order_bits, combine_quats; batch_slerp_kernels.inl's kHasAosSlerp), whose lane
// order may be their own; Avx2Float also stores quaternions held in that order with whole-register
// stores (store_quats_in_lane_order). kCutBySqrt picks how a slerp takes the cosine of a half angle,
// for its series and its cut (batch_slerp_kernels.inl's half_angle).
//
// The AVX-512 and AVX2 structs are defined in regions compiled for those sets
// (QV_SIMD_BEGIN_TARGET), and so must be every function that uses them: batch.cpp includes
// batch_kernels.inl once per set inside such a region.

#include <cmath>
#include <cstddef>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define QV_SIMD_X86 1
#include <immintrin.h>
#else
#define QV_SIMD_X86 0
#endif

#define QV_SIMD_INLINE inline __attribute__((always_inline))

#if defined(__clang__)
#define QV_SIMD_PRAGMA(x) _Pragma(#x)
#define QV_SIMD_BEGIN_TARGET(isa) \
  QV_SIMD_PRAGMA(clang attribute push(__attribute__((target(isa))), apply_to = function))
#define QV_SIMD_END_TARGET QV_SIMD_PRAGMA(clang attribute pop)
#else
#define QV_SIMD_PRAGMA(x) _Pragma(#x)
#define QV_SIMD_BEGIN_TARGET(isa) QV_SIMD_PRAGMA(GCC push_options) QV_SIMD_PRAGMA(GCC target(isa))
#define QV_SIMD_END_TARGET QV_SIMD_PRAGMA(GCC pop_options)
#endif

namespace qv::simd {

// One lane: the portable fallback where no x86 vector set exists.
template <class Scalar>
struct ScalarLanes {
  using T = Scalar;
  using V = Scalar;
  using M = bool;
  static constexpr int kLanes = 1;
  static constexpr bool kHasFma = false;
  // The arc cuts by a square root and a division, which the divider does beside the FMA pipes.
  static constexpr bool kCutBySqrt = true;
  static QV_SIMD_INLINE V sqrt(V v) { return std::sqrt(v); }
  static QV_SIMD_INLINE V set1(T v) { return v; }
  static QV_SIMD_INLINE V load(const T* p) { return *p; }
  static QV_SIMD_INLINE void store(T* p, V v) { *p = v; }
  static QV_SIMD_INLINE V fma(V a, V b, V c) { return a * b + c; }
  static QV_SIMD_INLINE V fms(V a, V b, V c) { return a * b - c; }
  static QV_SIMD_INLINE V min(V a, V b) { return b < a ? b : a; }
  static QV_SIMD_INLINE V max(V a, V b) { return a < b ? b : a; }
  static QV_SIMD_INLINE M lt(V a, V b) { return a < b; }
  static QV_SIMD_INLINE M gt(V a, V b) { return a > b; }
  static QV_SIMD_INLINE M unordered(V a, V b) { return a != a || b != b; }
  static QV_SIMD_INLINE M lor(M a, M b) { return a || b; }
  static QV_SIMD_INLINE unsigned bits(M m) { return m ? 1u : 0u; }
  static QV_SIMD_INLINE V select(M m, V if_true, V if_false) { return m ? if_true : if_false; }
  static QV_SIMD_INLINE V negate_where_negative(V v, V sign_source) { return sign_source < T(0) ? -v : v; }
  static QV_SIMD_INLINE V abs(V v) { return v < T(0) ? -v : v; }
  static QV_SIMD_INLINE void load_quats(const T* p, V& w, V& x, V& y, V& z) { w = p[0], x = p[1], y = p[2], z = p[3]; }
  static QV_SIMD_INLINE void load_vec3s(const T* p, V& x, V& y, V& z) { x = p[0], y = p[1], z = p[2]; }
  static QV_SIMD_INLINE void store_vec3s(T* p, V x, V y, V z) { p[0] = x, p[1] = y, p[2] = z; }
  static constexpr std::size_t kStreamAlign = 0;  // no streaming stores
  static QV_SIMD_INLINE void stream_fence() {}
  template <bool Stream = false>
  static QV_SIMD_INLINE void store_quats(T* p, V w, V x, V y, V z) {
    p[0] = w, p[1] = x, p[2] = y, p[3] = z;
  }
};

#if QV_SIMD_X86

// ---- SSE2 (every x86-64): 4 floats, 2 doubles, no fused multiply-add ----

struct Sse2Float {
  using T = float;
  using V = __m128;
  using M = __m128;
  static constexpr int kLanes = 4;
  static constexpr bool kHasFma = false;
  // The arc cuts by a square root and a division, which the divider does beside the FMA pipes.
  static constexpr bool kCutBySqrt = true;
  static QV_SIMD_INLINE V sqrt(V v) { return _mm_sqrt_ps(v); }
  static QV_SIMD_INLINE V set1(T v) { return _mm_set1_ps(v); }
  static QV_SIMD_INLINE V load(const T* p) { return _mm_loadu_ps(p); }
  static QV_SIMD_INLINE void store(T* p, V v) { _mm_storeu_ps(p, v); }
  static QV_SIMD_INLINE V fma(V a, V b, V c) { return _mm_add_ps(_mm_mul_ps(a, b), c); }
  static QV_SIMD_INLINE V fms(V a, V b, V c) { return _mm_sub_ps(_mm_mul_ps(a, b), c); }
  static QV_SIMD_INLINE V min(V a, V b) { return _mm_min_ps(a, b); }
  static QV_SIMD_INLINE V max(V a, V b) { return _mm_max_ps(a, b); }
  static QV_SIMD_INLINE M lt(V a, V b) { return _mm_cmplt_ps(a, b); }
  static QV_SIMD_INLINE M gt(V a, V b) { return _mm_cmpgt_ps(a, b); }
  static QV_SIMD_INLINE M unordered(V a, V b) { return _mm_cmpunord_ps(a, b); }
  static QV_SIMD_INLINE M lor(M a, M b) { return _mm_or_ps(a, b); }
  static QV_SIMD_INLINE unsigned bits(M m) { return unsigned(_mm_movemask_ps(m)); }
  static QV_SIMD_INLINE V select(M m, V if_true, V if_false) {
    return _mm_or_ps(_mm_and_ps(m, if_true), _mm_andnot_ps(m, if_false));
  }
  static QV_SIMD_INLINE V negate_where_negative(V v, V sign_source) {
    return _mm_xor_ps(v, _mm_and_ps(sign_source, _mm_set1_ps(-0.0f)));
  }
  static QV_SIMD_INLINE V abs(V v) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), v); }
  static QV_SIMD_INLINE void load_quats(const T* p, V& w, V& x, V& y, V& z) {
    w = _mm_loadu_ps(p), x = _mm_loadu_ps(p + 4), y = _mm_loadu_ps(p + 8), z = _mm_loadu_ps(p + 12);
    _MM_TRANSPOSE4_PS(w, x, y, z);
  }
  // A plain store, or with Stream a non-temporal one (p aligned to kStreamAlign bytes).
  static constexpr std::size_t kStreamAlign = 16;
  template <bool Stream>
  static QV_SIMD_INLINE void put(T* p, V v) {
    if constexpr (Stream)
      _mm_stream_ps(p, v);
    else
      _mm_storeu_ps(p, v);
  }
  static QV_SIMD_INLINE void stream_fence() { _mm_sfence(); }
  template <bool Stream = false>
  static QV_SIMD_INLINE void store_quats(T* p, V w, V x, V y, V z) {
    _MM_TRANSPOSE4_PS(w, x, y, z);
    put<Stream>(p, w), put<Stream>(p + 4, x), put<Stream>(p + 8, y), put<Stream>(p + 12, z);
  }
  // Four triples a = x0 y0 z0 x1, b = y1 z1 x2 y2, c = z2 x3 y3 z3 into x, y, z: five shuffles.
  static QV_SIMD_INLINE void load_vec3s(const T* p, V& x, V& y, V& z) {
    const V a = _mm_loadu_ps(p), b = _mm_loadu_ps(p + 4), c = _mm_loadu_ps(p + 8);
    const V t0 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 2, 1));  // y0 z0 y1 z1
    const V t1 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 1, 3, 2));  // x2 y2 x3 y3
    x = _mm_shuffle_ps(a, t1, _MM_SHUFFLE(2, 0, 3, 0));
    y = _mm_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 1, 2, 0));
    z = _mm_shuffle_ps(t0, c, _MM_SHUFFLE(3, 0, 3, 1));
  }
  // The inverse: six shuffles.
  static QV_SIMD_INLINE void store_vec3s(T* p, V x, V y, V z) {
    const V t0 = _mm_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0));  // x0 x2 y0 y2
    const V t1 = _mm_shuffle_ps(y, z, _MM_SHUFFLE(3, 1, 3, 1));  // y1 y3 z1 z3
    const V t2 = _mm_shuffle_ps(z, x, _MM_SHUFFLE(3, 1, 2, 0));  // z0 z2 x1 x3
    _mm_storeu_ps(p, _mm_shuffle_ps(t0, t2, _MM_SHUFFLE(2, 0, 2, 0)));
    _mm_storeu_ps(p + 4, _mm_shuffle_ps(t1, t0, _MM_SHUFFLE(3, 1, 2, 0)));
    _mm_storeu_ps(p + 8, _mm_shuffle_ps(t2, t1, _MM_SHUFFLE(3, 1, 3, 1)));
  }
};

struct Sse2Double {
  using T = double;
  using V = __m128d;
  using M = __m128d;
  static constexpr int kLanes = 2;
  static constexpr bool kHasFma = false;
  // The arc cuts by a square root and a division, which the divider does beside the FMA pipes.
  static constexpr bool kCutBySqrt = true;
  static QV_SIMD_INLINE V sqrt(V v) { return _mm_sqrt_pd(v); }
  static QV_SIMD_INLINE V set1(T v) { return _mm_set1_pd(v); }
  static QV_SIMD_INLINE V load(const T* p) { return _mm_loadu_pd(p); }
  static QV_SIMD_INLINE void store(T* p, V v) { _mm_storeu_pd(p, v); }
  static QV_SIMD_INLINE V fma(V a, V b, V c) { return _mm_add_pd(_mm_mul_pd(a, b), c); }
  static QV_SIMD_INLINE V fms(V a, V b, V c) { return _mm_sub_pd(_mm_mul_pd(a, b), c); }
  static QV_SIMD_INLINE V min(V a, V b) { return _mm_min_pd(a, b); }
  static QV_SIMD_INLINE V max(V a, V b) { return _mm_max_pd(a, b); }
  static QV_SIMD_INLINE M lt(V a, V b) { return _mm_cmplt_pd(a, b); }
  static QV_SIMD_INLINE M gt(V a, V b) { return _mm_cmpgt_pd(a, b); }
  static QV_SIMD_INLINE M unordered(V a, V b) { return _mm_cmpunord_pd(a, b); }
  static QV_SIMD_INLINE M lor(M a, M b) { return _mm_or_pd(a, b); }
  static QV_SIMD_INLINE unsigned bits(M m) { return unsigned(_mm_movemask_pd(m)); }
  static QV_SIMD_INLINE V select(M m, V if_true, V if_false) {
    return _mm_or_pd(_mm_and_pd(m, if_true), _mm_andnot_pd(m, if_false));
  }
  static QV_SIMD_INLINE V negate_where_negative(V v, V sign_source) {
    return _mm_xor_pd(v, _mm_and_pd(sign_source, _mm_set1_pd(-0.0)));
  }
  static QV_SIMD_INLINE V abs(V v) { return _mm_andnot_pd(_mm_set1_pd(-0.0), v); }
  static QV_SIMD_INLINE void load_quats(const T* p, V& w, V& x, V& y, V& z) {
    const V a0 = _mm_loadu_pd(p), a1 = _mm_loadu_pd(p + 2), b0 = _mm_loadu_pd(p + 4), b1 = _mm_loadu_pd(p + 6);
    w = _mm_unpacklo_pd(a0, b0), x = _mm_unpackhi_pd(a0, b0), y = _mm_unpacklo_pd(a1, b1), z = _mm_unpackhi_pd(a1, b1);
  }
  // A plain store, or with Stream a non-temporal one (p aligned to kStreamAlign bytes).
  static constexpr std::size_t kStreamAlign = 16;
  template <bool Stream>
  static QV_SIMD_INLINE void put(T* p, V v) {
    if constexpr (Stream)
      _mm_stream_pd(p, v);
    else
      _mm_storeu_pd(p, v);
  }
  static QV_SIMD_INLINE void stream_fence() { _mm_sfence(); }
  template <bool Stream = false>
  static QV_SIMD_INLINE void store_quats(T* p, V w, V x, V y, V z) {
    put<Stream>(p, _mm_unpacklo_pd(w, x)), put<Stream>(p + 2, _mm_unpacklo_pd(y, z));
    put<Stream>(p + 4, _mm_unpackhi_pd(w, x)), put<Stream>(p + 6, _mm_unpackhi_pd(y, z));
  }
};

// ---- AVX2 with FMA: 8 floats, 4 doubles ----
QV_SIMD_BEGIN_TARGET("avx2,fma")

struct Avx2Float {
  using T = float;
  using V = __m256;
  using M = __m256;
  static constexpr int kLanes = 8;
  static constexpr bool kHasFma = true;
  // The arc cuts by a square root and a division, which the divider does beside the FMA pipes.
  static constexpr bool kCutBySqrt = true;
  // Batched slerps in cache run in blocks of 32 vectors, two passes each (slerp_block).
  static constexpr int kSlerpBlockVectors = 32;
  static QV_SIMD_INLINE V sqrt(V v) { return _mm256_sqrt_ps(v); }
  static QV_SIMD_INLINE V set1(T v) { return _mm256_set1_ps(v); }
  static QV_SIMD_INLINE V load(const T* p) { return _mm256_loadu_ps(p); }
  static QV_SIMD_INLINE void store(T* p, V v) { _mm256_storeu_ps(p, v); }
  static QV_SIMD_INLINE V fma(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
  static QV_SIMD_INLINE V fms(V a, V b, V c) { return _mm256_fmsub_ps(a, b, c); }
  static QV_SIMD_INLINE V min(V a, V b) { return _mm256_min_ps(a, b); }
  static QV_SIMD_INLINE V max(V a, V b) { return _mm256_max_ps(a, b); }
  static QV_SIMD_INLINE M lt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static QV_SIMD_INLINE M gt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  static QV_SIMD_INLINE M unordered(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_UNORD_Q); }
  static QV_SIMD_INLINE M lor(M a, M b) { return _mm256_or_ps(a, b); }
  static QV_SIMD_INLINE unsigned bits(M m) { return unsigned(_mm256_movemask_ps(m)); }
  static QV_SIMD_INLINE V select(M m, V if_true, V if_false) { return _mm256_blendv_ps(if_false, if_true, m); }
  static QV_SIMD_INLINE V negate_where_negative(V v, V sign_source) {
    return _mm256_xor_ps(v, _mm256_and_ps(sign_source, _mm256_set1_ps(-0.0f)));
  }
  static QV_SIMD_INLINE V abs(V v) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), v); }
  // In-lane 4×4 transposes of rows regrouped so that lane 0 holds quaternions 0–3, lane 1 4–7.
  static QV_SIMD_INLINE void transpose_lanes(V& a, V& b, V& c, V& d) {
    const V t0 = _mm256_unpacklo_ps(a, b), t1 = _mm256_unpacklo_ps(c, d);
    const V t2 = _mm256_unpackhi_ps(a, b), t3 = _mm256_unpackhi_ps(c, d);
    a = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t1)));
    b = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t1)));
    c = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t2), _mm256_castps_pd(t3)));
    d = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t2), _mm256_castps_pd(t3)));
  }
  static QV_SIMD_INLINE void load_quats(const T* p, V& w, V& x, V& y, V& z) {
    const V r0 = _mm256_loadu_ps(p), r1 = _mm256_loadu_ps(p + 8), r2 = _mm256_loadu_ps(p + 16),
            r3 = _mm256_loadu_ps(p + 24);
    w = _mm256_permute2f128_ps(r0, r2, 0x20);  // q0 | q4
    x = _mm256_permute2f128_ps(r0, r2, 0x31);  // q1 | q5
    y = _mm256_permute2f128_ps(r1, r3, 0x20);  // q2 | q6
    z = _mm256_permute2f128_ps(r1, r3, 0x31);  // q3 | q7
    transpose_lanes(w, x, y, z);
  }
  // A plain store, or with Stream a non-temporal one (p aligned to kStreamAlign bytes).
  static constexpr std::size_t kStreamAlign = 32;
  template <bool Stream>
  static QV_SIMD_INLINE void put(T* p, V v) {
    if constexpr (Stream)
      _mm256_stream_ps(p, v);
    else
      _mm256_storeu_ps(p, v);
  }
  static QV_SIMD_INLINE void stream_fence() { _mm_sfence(); }
  template <bool Stream = false>
  static QV_SIMD_INLINE void store_quats(T* p, V w, V x, V y, V z) {
    transpose_lanes(w, x, y, z);  // w = q0 | q4, x = q1 | q5, y = q2 | q6, z = q3 | q7
    put<Stream>(p, _mm256_permute2f128_ps(w, x, 0x20));
    put<Stream>(p + 8, _mm256_permute2f128_ps(y, z, 0x20));
    put<Stream>(p + 16, _mm256_permute2f128_ps(w, x, 0x31));
    put<Stream>(p + 24, _mm256_permute2f128_ps(y, z, 0x31));
  }
  // The array-of-structures slerp (batch_slerp_kernels.inl's slerp_vectors). Products of the pairs as
  // loaded (two quaternions a register) summed by two rounds of horizontal adds leave the dots
  // in the lane order 0, 2, 4, 6 | 1, 3, 5, 7.
  static QV_SIMD_INLINE V dot_quats(const T* a, const T* b) {
    V p[4];
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) p[k] = _mm256_mul_ps(_mm256_loadu_ps(a + 8 * k), _mm256_loadu_ps(b + 8 * k));
    return _mm256_hadd_ps(_mm256_hadd_ps(p[0], p[1]), _mm256_hadd_ps(p[2], p[3]));
  }
  static QV_SIMD_INLINE V load_dot_order(const T* p) {
    return _mm256_permutevar8x32_ps(_mm256_loadu_ps(p), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7));
  }
  // Lanes 0–3 hold the even elements, 4–7 the odd ones.
  static QV_SIMD_INLINE unsigned dot_order_bits(M m) {
    const unsigned lanes = unsigned(_mm256_movemask_ps(m));
    if (__builtin_expect(lanes == 0, 1)) return 0;
    unsigned bits = 0;
    for (unsigned j = 0; j < 4; ++j) bits |= ((lanes >> j) & 1u) << (2 * j) | ((lanes >> (4 + j)) & 1u) << (2 * j + 1);
    return bits;
  }
  // out = αa + βb, register k (quaternions 2k and 2k + 1) taking α and β from position k of each
  // 128-bit lane: an in-lane broadcast.
  template <bool Stream>
  static QV_SIMD_INLINE void combine_quats(T* out, const T* a, const T* b, V alpha, V beta) {
    combine_pair<0, Stream>(out, a, b, alpha, beta), combine_pair<1, Stream>(out, a, b, alpha, beta);
    combine_pair<2, Stream>(out, a, b, alpha, beta), combine_pair<3, Stream>(out, a, b, alpha, beta);
  }
  template <int K, bool Stream>
  static QV_SIMD_INLINE void combine_pair(T* out, const T* a, const T* b, V alpha, V beta) {
    const V ak = _mm256_permute_ps(alpha, 0x55 * K), bk = _mm256_permute_ps(beta, 0x55 * K);
    put<Stream>(out + 8 * K, _mm256_fmadd_ps(bk, _mm256_loadu_ps(b + 8 * K), _mm256_mul_ps(ak, _mm256_loadu_ps(a + 8 * K))));
  }
  // Eight quaternions whose lanes are in load_dot_order's order (0, 2, 4, 6 | 1, 3, 5, 7): after
  // the in-lane transpose each register holds two consecutive ones, stored whole.
  static QV_SIMD_INLINE void store_quats_in_lane_order(T* p, V w, V x, V y, V z) {
    transpose_lanes(w, x, y, z);
    _mm256_storeu_ps(p, w), _mm256_storeu_ps(p + 8, x), _mm256_storeu_ps(p + 16, y), _mm256_storeu_ps(p + 24, z);
  }
  static QV_SIMD_INLINE V load_halves(const T* lo, const T* hi) {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(lo)), _mm_loadu_ps(hi), 1);
  }
  // Eight triples: 128-bit loads put triples 0–3 in the low lanes and 4–7 in the high ones, then
  // Sse2Float's shuffles, which _mm256_shuffle_ps does in each lane.
  static QV_SIMD_INLINE void load_vec3s(const T* p, V& x, V& y, V& z) {
    const V a = load_halves(p, p + 12), b = load_halves(p + 4, p + 16), c = load_halves(p + 8, p + 20);
    const V t0 = _mm256_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 2, 1));
    const V t1 = _mm256_shuffle_ps(b, c, _MM_SHUFFLE(2, 1, 3, 2));
    x = _mm256_shuffle_ps(a, t1, _MM_SHUFFLE(2, 0, 3, 0));
    y = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 1, 2, 0));
    z = _mm256_shuffle_ps(t0, c, _MM_SHUFFLE(3, 0, 3, 1));
  }
  static QV_SIMD_INLINE void store_vec3s(T* p, V x, V y, V z) {
    const V t0 = _mm256_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0));
    const V t1 = _mm256_shuffle_ps(y, z, _MM_SHUFFLE(3, 1, 3, 1));
    const V t2 = _mm256_shuffle_ps(z, x, _MM_SHUFFLE(3, 1, 2, 0));
    const V a = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(2, 0, 2, 0));
    const V b = _mm256_shuffle_ps(t1, t0, _MM_SHUFFLE(3, 1, 2, 0));
    const V c = _mm256_shuffle_ps(t2, t1, _MM_SHUFFLE(3, 1, 3, 1));
    _mm_storeu_ps(p, _mm256_castps256_ps128(a)), _mm_storeu_ps(p + 4, _mm256_castps256_ps128(b));
    _mm_storeu_ps(p + 8, _mm256_castps256_ps128(c)), _mm_storeu_ps(p + 12, _mm256_extractf128_ps(a, 1));
    _mm_storeu_ps(p + 16, _mm256_extractf128_ps(b, 1)), _mm_storeu_ps(p + 20, _mm256_extractf128_ps(c, 1));
  }
};

struct Avx2Double {
  using T = double;
  using V = __m256d;
  using M = __m256d;
  static constexpr int kLanes = 4;
  static constexpr bool kHasFma = true;
  // The arc cuts by a square root and a division, which the divider does beside the FMA pipes.
  static constexpr bool kCutBySqrt = true;
  // Batched slerps in cache run in blocks of 32 vectors, two passes each (slerp_block).
  static constexpr int kSlerpBlockVectors = 32;
  static QV_SIMD_INLINE V sqrt(V v) { return _mm256_sqrt_pd(v); }
  static QV_SIMD_INLINE V set1(T v) { return _mm256_set1_pd(v); }
  static QV_SIMD_INLINE V load(const T* p) { return _mm256_loadu_pd(p); }
  static QV_SIMD_INLINE void store(T* p, V v) { _mm256_storeu_pd(p, v); }
  static QV_SIMD_INLINE V fma(V a, V b, V c) { return _mm256_fmadd_pd(a, b, c); }
  static QV_SIMD_INLINE V fms(V a, V b, V c) { return _mm256_fmsub_pd(a, b, c); }
  static QV_SIMD_INLINE V min(V a, V b) { return _mm256_min_pd(a, b); }
  static QV_SIMD_INLINE V max(V a, V b) { return _mm256_max_pd(a, b); }
  static QV_SIMD_INLINE M lt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static QV_SIMD_INLINE M gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static QV_SIMD_INLINE M unordered(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_UNORD_Q); }
  static QV_SIMD_INLINE M lor(M a, M b) { return _mm256_or_pd(a, b); }
  static QV_SIMD_INLINE unsigned bits(M m) { return unsigned(_mm256_movemask_pd(m)); }
  static QV_SIMD_INLINE V select(M m, V if_true, V if_false) { return _mm256_blendv_pd(if_false, if_true, m); }
  static QV_SIMD_INLINE V negate_where_negative(V v, V sign_source) {
    return _mm256_xor_pd(v, _mm256_and_pd(sign_source, _mm256_set1_pd(-0.0)));
  }
  static QV_SIMD_INLINE V abs(V v) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), v); }
  // The array-of-structures slerp (batch_slerp_kernels.inl's slerp_vectors): one quaternion's products
  // a register; horizontal adds pair them within 128-bit lanes ([q0 wx, q1 wx | q0 yz, q1 yz]) and
  // the halves are added across, leaving the dots in array order.
  static QV_SIMD_INLINE V dot_quats(const T* a, const T* b) {
    V p[4];
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) p[k] = _mm256_mul_pd(_mm256_loadu_pd(a + 4 * k), _mm256_loadu_pd(b + 4 * k));
    const V h01 = _mm256_hadd_pd(p[0], p[1]), h23 = _mm256_hadd_pd(p[2], p[3]);
    return _mm256_add_pd(_mm256_permute2f128_pd(h01, h23, 0x20), _mm256_permute2f128_pd(h01, h23, 0x31));
  }
  static QV_SIMD_INLINE V load_dot_order(const T* p) { return _mm256_loadu_pd(p); }
  static QV_SIMD_INLINE unsigned dot_order_bits(M m) { return unsigned(_mm256_movemask_pd(m)); }
  // out = αa + βb, quaternion k taking α and β from lane k.
  template <bool Stream>
  static QV_SIMD_INLINE void combine_quats(T* out, const T* a, const T* b, V alpha, V beta) {
    combine_one<0, Stream>(out, a, b, alpha, beta), combine_one<1, Stream>(out, a, b, alpha, beta);
    combine_one<2, Stream>(out, a, b, alpha, beta), combine_one<3, Stream>(out, a, b, alpha, beta);
  }
  template <int K, bool Stream>
  static QV_SIMD_INLINE void combine_one(T* out, const T* a, const T* b, V alpha, V beta) {
    const V ak = _mm256_permute4x64_pd(alpha, 0x55 * K), bk = _mm256_permute4x64_pd(beta, 0x55 * K);
    put<Stream>(out + 4 * K, _mm256_fmadd_pd(bk, _mm256_loadu_pd(b + 4 * K), _mm256_mul_pd(ak, _mm256_loadu_pd(a + 4 * K))));
  }
  static QV_SIMD_INLINE void load_quats(const T* p, V& w, V& x, V& y, V& z) {
    const V r0 = _mm256_loadu_pd(p), r1 = _mm256_loadu_pd(p + 4), r2 = _mm256_loadu_pd(p + 8),
            r3 = _mm256_loadu_pd(p + 12);
    const V t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);  // w0 w1 | y0 y1, x0 x1 | z0 z1
    const V t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
    w = _mm256_permute2f128_pd(t0, t2, 0x20), y = _mm256_permute2f128_pd(t0, t2, 0x31);
    x = _mm256_permute2f128_pd(t1, t3, 0x20), z = _mm256_permute2f128_pd(t1, t3, 0x31);
  }
  // A plain store, or with Stream a non-temporal one (p aligned to kStreamAlign bytes).
  static constexpr std::size_t kStreamAlign = 32;
  template <bool Stream>
  static QV_SIMD_INLINE void put(T* p, V v) {
    if constexpr (Stream)
      _mm256_stream_pd(p, v);
    else
      _mm256_storeu_pd(p, v);
  }
  static QV_SIMD_INLINE void stream_fence() { _mm_sfence(); }
  template <bool Stream = false>
  static QV_SIMD_INLINE void store_quats(T* p, V w, V x, V y, V z) {
    const V t0 = _mm256_permute2f128_pd(w, y, 0x20), t2 = _mm256_permute2f128_pd(w, y, 0x31);
    const V t1 = _mm256_permute2f128_pd(x, z, 0x20), t3 = _mm256_permute2f128_pd(x, z, 0x31);
    put<Stream>(p, _mm256_unpacklo_pd(t0, t1)), put<Stream>(p + 4, _mm256_unpackhi_pd(t0, t1));
    put<Stream>(p + 8, _mm256_unpacklo_pd(t2, t3)), put<Stream>(p + 12, _mm256_unpackhi_pd(t2, t3));
  }
};

QV_SIMD_END_TARGET

// ---- AVX-512 (F) with FMA: 16 floats, 8 doubles ----
QV_SIMD_BEGIN_TARGET("avx512f,fma")

struct Avx512Float {
  using T = float;
  using V = __m512;
  using M = __mmask16;
  static constexpr int kLanes = 16;
  static constexpr bool kHasFma = true;
  // The arc cuts by rsqrt14 and Newton steps (no faster than a square root and a division here).
  static constexpr bool kCutBySqrt = false;
  static QV_SIMD_INLINE V set1(T v) { return _mm512_set1_ps(v); }
  // Lanes hold quaternions in the order of the in-lane transpose (load_quats): lane 4k + i is
  // element 4i + k; per-element scalars load through the same permutation and masks read back
  // through the inverse one, so callers see elements in array order.
  static QV_SIMD_INLINE V load(const T* p) {
    return _mm512_permutexvar_ps(_mm512_setr_epi32(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15),
                                 _mm512_loadu_ps(p));
  }
  static QV_SIMD_INLINE void store(T* p, V v) { _mm512_storeu_ps(p, v); }
  // The lanes of p[0 … 16) outside [lo, hi] (a NaN is), in array order: a plain load and two
  // unordered compares (the range scan has no use for load()'s lane order).
  static QV_SIMD_INLINE unsigned lanes_outside(const T* p, V lo, V hi) {
    const V v = _mm512_loadu_ps(p);
    return unsigned(_mm512_cmp_ps_mask(v, lo, _CMP_NGE_UQ) | _mm512_cmp_ps_mask(v, hi, _CMP_NLE_UQ));
  }
  static QV_SIMD_INLINE V fma(V a, V b, V c) { return _mm512_fmadd_ps(a, b, c); }
  static QV_SIMD_INLINE V fms(V a, V b, V c) { return _mm512_fmsub_ps(a, b, c); }
  static QV_SIMD_INLINE V min(V a, V b) { return _mm512_min_ps(a, b); }
  static QV_SIMD_INLINE V max(V a, V b) { return _mm512_max_ps(a, b); }
  static QV_SIMD_INLINE M lt(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
  static QV_SIMD_INLINE M gt(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
  static QV_SIMD_INLINE M unordered(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_UNORD_Q); }
  static QV_SIMD_INLINE M lor(M a, M b) { return M(a | b); }
  // The 4×4 bit-matrix transpose of the lane order.
  static QV_SIMD_INLINE unsigned bits(M m) {
    unsigned x = m;
    if (__builtin_expect(x == 0, 1)) return 0;
    unsigned t = (x ^ (x >> 3)) & 0x0A0Au;
    x ^= t ^ (t << 3);
    t = (x ^ (x >> 6)) & 0x00CCu;
    return x ^ t ^ (t << 6);
  }
  static QV_SIMD_INLINE V select(M m, V if_true, V if_false) { return _mm512_mask_blend_ps(m, if_false, if_true); }
  static QV_SIMD_INLINE V negate_where_negative(V v, V sign_source) {
    const __m512i sign = _mm512_and_si512(_mm512_castps_si512(sign_source), _mm512_set1_epi32(int(0x80000000u)));
    return _mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(v), sign));
  }
  static QV_SIMD_INLINE V abs(V v) { return _mm512_abs_ps(v); }
  // rsqrt14 is good to 2⁻¹⁴; one Newton step takes it to 1.5·2⁻²⁸.
  static QV_SIMD_INLINE V rsqrt(V v) {
    const V y = _mm512_rsqrt14_ps(v);
    return _mm512_mul_ps(
        y, _mm512_fnmadd_ps(_mm512_mul_ps(_mm512_mul_ps(v, _mm512_set1_ps(0.5f)), y), y, _mm512_set1_ps(1.5f)));
  }
  // A plain store, or with Stream a non-temporal one (p aligned to kStreamAlign bytes).
  static constexpr std::size_t kStreamAlign = 64;
  template <bool Stream>
  static QV_SIMD_INLINE void put(T* p, V v) {
    if constexpr (Stream)
      _mm512_stream_ps(p, v);
    else
      _mm512_storeu_ps(p, v);
  }
  static QV_SIMD_INLINE void stream_fence() { _mm_sfence(); }
  // Four 4×4 transposes, one in each 128-bit lane (in-lane unpacks only): after it register c
  // lane k position i holds component c of quaternion 4i + k, and the same steps undo it.
  static QV_SIMD_INLINE void transpose_lanes(V& a, V& b, V& c, V& d) {
    const V t0 = _mm512_unpacklo_ps(a, b), t1 = _mm512_unpackhi_ps(a, b);
    const V t2 = _mm512_unpacklo_ps(c, d), t3 = _mm512_unpackhi_ps(c, d);
    a = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
    b = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
    c = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
    d = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
  }
  // The array-of-structures slerp (batch_slerp_kernels.inl's slerp_vectors): the pairs' products as
  // loaded (four quaternions a register) through the in-lane transpose and summed leave the dots
  // in load_quats' lane order, which load and bits already use.
  static QV_SIMD_INLINE V dot_quats(const T* a, const T* b) {
    V p[4];
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) p[k] = _mm512_mul_ps(_mm512_loadu_ps(a + 16 * k), _mm512_loadu_ps(b + 16 * k));
    transpose_lanes(p[0], p[1], p[2], p[3]);
    return _mm512_add_ps(_mm512_add_ps(p[0], p[1]), _mm512_add_ps(p[2], p[3]));
  }
  static QV_SIMD_INLINE V load_dot_order(const T* p) { return load(p); }
  static QV_SIMD_INLINE unsigned dot_order_bits(M m) { return bits(m); }
  // out = αa + βb: register k holds elements 4k … 4k + 3, one a 128-bit lane, whose α and β sit at
  // position k of that lane (lane 4i + k holds element 4k + i): an in-lane broadcast.
  template <bool Stream>
  static QV_SIMD_INLINE void combine_quats(T* out, const T* a, const T* b, V alpha, V beta) {
    combine_four<0, Stream>(out, a, b, alpha, beta), combine_four<1, Stream>(out, a, b, alpha, beta);
    combine_four<2, Stream>(out, a, b, alpha, beta), combine_four<3, Stream>(out, a, b, alpha, beta);
  }
  template <int K, bool Stream>
  static QV_SIMD_INLINE void combine_four(T* out, const T* a, const T* b, V alpha, V beta) {
    const V ak = _mm512_permute_ps(alpha, 0x55 * K), bk = _mm512_permute_ps(beta, 0x55 * K);
    put<Stream>(out + 16 * K, _mm512_fmadd_ps(bk, _mm512_loadu_ps(b + 16 * K), _mm512_mul_ps(ak, _mm512_loadu_ps(a + 16 * K))));
  }
  static QV_SIMD_INLINE void load_quats(const T* p, V& w, V& x, V& y, V& z) {
    w = _mm512_loadu_ps(p), x = _mm512_loadu_ps(p + 16), y = _mm512_loadu_ps(p + 32), z = _mm512_loadu_ps(p + 48);
    transpose_lanes(w, x, y, z);
  }
  template <bool Stream = false>
  static QV_SIMD_INLINE void store_quats(T* p, V w, V x, V y, V z) {
    transpose_lanes(w, x, y, z);
    put<Stream>(p, w), put<Stream>(p + 16, x), put<Stream>(p + 32, y), put<Stream>(p + 48, z);
  }
  // Sixteen triples (48 floats in three registers) in load_quats' lane order: lane j holds element
  // e(j) = 4(j mod 4) + ⌊j/4⌋, and e is its own inverse. Each component is one two-register
  // permute for the floats below 32 and a masked one from the third register for the rest; the
  // store takes each output register from x and y by a two-register permute and from z by a
  // masked one.
  struct Vec3Permutes {
    int load[3][16];    // the float of p[0 … 48) that lane j of component c holds
    unsigned high[3];   // the lanes of load[c] at 32 or above (from the third register)
    int store[3][16];   // for output register r, float i: lane of x (0–15) or of y (16–31), or of z
    unsigned from_z[3]; // the floats of store[r] that come from z
  };
  static constexpr Vec3Permutes vec3_permutes() {
    Vec3Permutes t{};
    for (int j = 0; j < 16; ++j) {
      const int e = 4 * (j % 4) + j / 4;
      for (int c = 0; c < 3; ++c) {
        t.load[c][j] = 3 * e + c;
        if (3 * e + c >= 32) t.high[c] |= 1u << j;
      }
    }
    for (int r = 0; r < 3; ++r)
      for (int i = 0; i < 16; ++i) {
        const int g = 16 * r + i, e = g / 3, c = g % 3, lane = 4 * (e % 4) + e / 4;
        t.store[r][i] = c == 1 ? 16 + lane : lane;
        if (c == 2) t.from_z[r] |= 1u << i;
      }
    return t;
  }
  static QV_SIMD_INLINE void load_vec3s(const T* p, V& x, V& y, V& z) {
    static constexpr Vec3Permutes kP = vec3_permutes();
    const V r0 = _mm512_loadu_ps(p), r1 = _mm512_loadu_ps(p + 16), r2 = _mm512_loadu_ps(p + 32);
    V* out[3] = {&x, &y, &z};
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
      const __m512i idx = _mm512_loadu_si512(kP.load[c]);
      *out[c] = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(r0, idx, r1), __mmask16(kP.high[c]), idx, r2);
    }
  }
  static QV_SIMD_INLINE void store_vec3s(T* p, V x, V y, V z) {
    static constexpr Vec3Permutes kP = vec3_permutes();
#pragma GCC unroll 3
    for (int r = 0; r < 3; ++r) {
      const __m512i idx = _mm512_loadu_si512(kP.store[r]);
      _mm512_storeu_ps(p + 16 * r, _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(x, idx, y),
                                                               __mmask16(kP.from_z[r]), idx, z));
    }
  }
};

struct Avx512Double {
  using T = double;
  using V = __m512d;
  using M = __mmask8;
  static constexpr int kLanes = 8;
  static constexpr bool kHasFma = true;
  // The arc cuts by rsqrt14 and Newton steps (no faster than a square root and a division here).
  static constexpr bool kCutBySqrt = false;
  static QV_SIMD_INLINE V set1(T v) { return _mm512_set1_pd(v); }
  static QV_SIMD_INLINE V load(const T* p) { return _mm512_loadu_pd(p); }
  static QV_SIMD_INLINE void store(T* p, V v) { _mm512_storeu_pd(p, v); }
  static QV_SIMD_INLINE V fma(V a, V b, V c) { return _mm512_fmadd_pd(a, b, c); }
  static QV_SIMD_INLINE V fms(V a, V b, V c) { return _mm512_fmsub_pd(a, b, c); }
  static QV_SIMD_INLINE V min(V a, V b) { return _mm512_min_pd(a, b); }
  static QV_SIMD_INLINE V max(V a, V b) { return _mm512_max_pd(a, b); }
  static QV_SIMD_INLINE M lt(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  static QV_SIMD_INLINE M gt(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
  static QV_SIMD_INLINE M unordered(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_UNORD_Q); }
  static QV_SIMD_INLINE M lor(M a, M b) { return M(a | b); }
  static QV_SIMD_INLINE unsigned bits(M m) { return unsigned(m); }
  static QV_SIMD_INLINE V select(M m, V if_true, V if_false) { return _mm512_mask_blend_pd(m, if_false, if_true); }
  static QV_SIMD_INLINE V negate_where_negative(V v, V sign_source) {
    const __m512i sign =
        _mm512_and_si512(_mm512_castpd_si512(sign_source), _mm512_set1_epi64((long long)(0x8000000000000000ull)));
    return _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(v), sign));
  }
  static QV_SIMD_INLINE V abs(V v) { return _mm512_abs_pd(v); }
  // rsqrt14 is good to 2⁻¹⁴; two Newton steps take it to about 2⁻⁵⁴ before rounding.
  static QV_SIMD_INLINE V rsqrt(V v) {
    const V half_v = _mm512_mul_pd(v, _mm512_set1_pd(0.5)), three_halves = _mm512_set1_pd(1.5);
    V y = _mm512_rsqrt14_pd(v);
    y = _mm512_mul_pd(y, _mm512_fnmadd_pd(_mm512_mul_pd(half_v, y), y, three_halves));
    return _mm512_mul_pd(y, _mm512_fnmadd_pd(_mm512_mul_pd(half_v, y), y, three_halves));
  }
  // The array-of-structures slerp (batch_slerp_kernels.inl's slerp_vectors): the pairs' products as
  // loaded (two quaternions a register) through load_quats' transpose and summed leave the dots
  // in array order.
  static QV_SIMD_INLINE V dot_quats(const T* a, const T* b) {
    V p[4];
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) p[k] = _mm512_mul_pd(_mm512_loadu_pd(a + 8 * k), _mm512_loadu_pd(b + 8 * k));
    V w, x, y, z;
    transpose_quats(p[0], p[1], p[2], p[3], w, x, y, z);
    return _mm512_add_pd(_mm512_add_pd(w, x), _mm512_add_pd(y, z));
  }
  static QV_SIMD_INLINE V load_dot_order(const T* p) { return load(p); }
  static QV_SIMD_INLINE unsigned dot_order_bits(M m) { return bits(m); }
  // out = αa + βb, register k (elements 2k and 2k + 1) taking α and β from lanes 2k and 2k + 1.
  template <bool Stream>
  static QV_SIMD_INLINE void combine_quats(T* out, const T* a, const T* b, V alpha, V beta) {
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) {
      const __m512i lanes = _mm512_setr_epi64(2 * k, 2 * k, 2 * k, 2 * k, 2 * k + 1, 2 * k + 1, 2 * k + 1, 2 * k + 1);
      const V ak = _mm512_permutexvar_pd(lanes, alpha), bk = _mm512_permutexvar_pd(lanes, beta);
      put<Stream>(out + 8 * k, _mm512_fmadd_pd(bk, _mm512_loadu_pd(b + 8 * k), _mm512_mul_pd(ak, _mm512_loadu_pd(a + 8 * k))));
    }
  }
  // Eight quaternions in four registers (two each, as stored) into their components.
  static QV_SIMD_INLINE void transpose_quats(V r0, V r1, V r2, V r3, V& w, V& x, V& y, V& z) {
    const __m512i wx = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13), yz = _mm512_setr_epi64(2, 6, 10, 14, 3, 7, 11, 15);
    const V a = _mm512_permutex2var_pd(r0, wx, r1), b = _mm512_permutex2var_pd(r0, yz, r1);  // [w0-3 x0-3], [y0-3 z0-3]
    const V c = _mm512_permutex2var_pd(r2, wx, r3), d = _mm512_permutex2var_pd(r2, yz, r3);
    w = _mm512_shuffle_f64x2(a, c, 0x44), x = _mm512_shuffle_f64x2(a, c, 0xEE);
    y = _mm512_shuffle_f64x2(b, d, 0x44), z = _mm512_shuffle_f64x2(b, d, 0xEE);
  }
  static QV_SIMD_INLINE void load_quats(const T* p, V& w, V& x, V& y, V& z) {
    transpose_quats(_mm512_loadu_pd(p), _mm512_loadu_pd(p + 8), _mm512_loadu_pd(p + 16), _mm512_loadu_pd(p + 24), w, x,
                    y, z);
  }
  // A plain store, or with Stream a non-temporal one (p aligned to kStreamAlign bytes).
  static constexpr std::size_t kStreamAlign = 64;
  template <bool Stream>
  static QV_SIMD_INLINE void put(T* p, V v) {
    if constexpr (Stream)
      _mm512_stream_pd(p, v);
    else
      _mm512_storeu_pd(p, v);
  }
  static QV_SIMD_INLINE void stream_fence() { _mm_sfence(); }
  template <bool Stream = false>
  static QV_SIMD_INLINE void store_quats(T* p, V w, V x, V y, V z) {
    const __m512i lo = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13), hi = _mm512_setr_epi64(2, 6, 10, 14, 3, 7, 11, 15);
    const V a = _mm512_shuffle_f64x2(w, x, 0x44), c = _mm512_shuffle_f64x2(w, x, 0xEE);
    const V b = _mm512_shuffle_f64x2(y, z, 0x44), d = _mm512_shuffle_f64x2(y, z, 0xEE);
    put<Stream>(p, _mm512_permutex2var_pd(a, lo, b)), put<Stream>(p + 8, _mm512_permutex2var_pd(a, hi, b));
    put<Stream>(p + 16, _mm512_permutex2var_pd(c, lo, d)), put<Stream>(p + 24, _mm512_permutex2var_pd(c, hi, d));
  }
};

QV_SIMD_END_TARGET

#endif  // QV_SIMD_X86

}  // namespace qv::simd
