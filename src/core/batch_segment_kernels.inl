// The segment kernels of the compiled curves (the fused cubic pyramid, the exponential-map ones,
// the fitted polynomials and their sweeps), over a vector struct S of batch_simd.hpp, after
// batch_slerp_kernels.inl. Included by batch_kernels.inl, once per instruction set: no include
// guard.

// (−1)^(k/2)/k!, the Taylor coefficient of u^k in sin u (k odd) or cos u (k even).
constexpr double taylor_coefficient(int k) {
  double factorial = 1;
  for (int i = 2; i <= k; ++i) factorial *= i;
  return ((k / 2) % 2 ? -1.0 : 1.0) / factorial;
}

// sin u and cos u for |u| ≤ π/4 by their Taylor series: float to u⁹ and u¹⁰ (truncation below
// 2e-9 and 2e-10), double to u¹⁷ and u¹⁶ (below 1e-19 and 3e-18).
template <class S>
QV_SIMD_INLINE void sincos_quarter_turn(typename S::V u, typename S::V& sn, typename S::V& cs) {
  using T = typename S::T;
  using V = typename S::V;
  constexpr int kSinTerms = sizeof(T) == 4 ? 5 : 9, kCosTerms = sizeof(T) == 4 ? 6 : 9;
  const V u2 = u * u;
  V ps = S::set1(T(taylor_coefficient(2 * kSinTerms - 1)));
#pragma GCC unroll 16
  for (int k = kSinTerms - 2; k >= 0; --k) ps = S::fma(ps, u2, S::set1(T(taylor_coefficient(2 * k + 1))));
  V pc = S::set1(T(taylor_coefficient(2 * kCosTerms - 2)));
#pragma GCC unroll 16
  for (int k = kCosTerms - 2; k >= 0; --k) pc = S::fma(pc, u2, S::set1(T(taylor_coefficient(2 * k))));
  sn = ps * u;
  cs = pc;
}

// The fused cubic kernel (batch.hpp, CubicSegmentConstants): vectors of samples through the
// whole pyramid in registers — six node parameters, three level-1 arcs by sin and cos about
// their midpoints, then the level-2 slerps together and the level-3 ones by the polynomial of
// slerp_lanes. B vectors are stepped together so that the three levels' latency chains overlap.
template <class S, class Series, int B>
QV_SIMD_INLINE void cubic_vectors(const kernels::CubicSegmentConstants<typename S::T>& g, const typename S::V (&xin)[B],
                                  Lanes4<S> (&result)[B], unsigned (&fallback)[B]) {
  using T = typename S::T;
  using V = typename S::V;
  const V zero = S::set1(T(0)), one = S::set1(T(1)), x_lo = S::set1(g.x_lo), x_hi = S::set1(g.x_hi);
  Lanes4<S> a2[2 * B], b2[2 * B], q2[2 * B];
  V s2[2 * B], s3[B];
  unsigned unusable[B], bits2[2 * B], bits3[B];
#pragma GCC unroll 8
  for (int v = 0; v < B; ++v) {
    typename S::M bad = S::unordered(xin[v], xin[v]);
    const V x = S::min(S::max(xin[v], x_lo), x_hi) - S::set1(g.x_begin);
    V f[6];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) f[j] = S::fma(x, S::set1(g.scale[j]), S::set1(g.shift[j]));
    Lanes4<S> l1[3];
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) {
      bad = S::lor(bad, S::lor(S::lt(f[j], zero), S::gt(f[j], one)));
      V sn, cs;
      sincos_quarter_turn<S>(S::fma(f[j], S::set1(g.angle[j]), S::set1(T(-0.5) * g.angle[j])), sn, cs);
      const T* m = g.mid[j];
      const T* p = g.perp[j];
      l1[j] = {S::fma(sn, S::set1(p[0]), cs * S::set1(m[0])), S::fma(sn, S::set1(p[1]), cs * S::set1(m[1])),
               S::fma(sn, S::set1(p[2]), cs * S::set1(m[2])), S::fma(sn, S::set1(p[3]), cs * S::set1(m[3]))};
    }
    unusable[v] = S::bits(bad);
    a2[2 * v] = l1[0], b2[2 * v] = l1[1], s2[2 * v] = f[3];
    a2[2 * v + 1] = l1[1], b2[2 * v + 1] = l1[2], s2[2 * v + 1] = f[4];
    s3[v] = f[5];
  }
  slerp_lanes<S, Series, 2 * B>(a2, b2, s2, g.shortest, q2, bits2);
  Lanes4<S> a3[B], b3[B];
#pragma GCC unroll 8
  for (int v = 0; v < B; ++v) a3[v] = q2[2 * v], b3[v] = q2[2 * v + 1];
  slerp_lanes<S, Series, B>(a3, b3, s3, g.shortest, result, bits3);
#pragma GCC unroll 8
  for (int v = 0; v < B; ++v) fallback[v] = unusable[v] | bits2[2 * v] | bits2[2 * v + 1] | bits3[v];
}

// The driver of the segment kernels (the fused cubic, the exp-map ones, the fitted polynomials):
// `vectors` evaluates W vectors of parameters (W = B, or 1), called as vectors(x, q, bits) with
// arrays of W; this runs it over xs[0 … n) into out, B vectors a step, then single vectors, the
// last one ending at n and overlapping samples already done (the same values again, cheaper
// than copying the tail to a padded buffer); a call shorter than one vector runs on a padded
// copy. Returns whether any sample was marked, the marks written only then (LazyMarks).
// `vectors` is to be forced inline: GCC left the single-vector one a call.
template <class S, int B, class Vectors>
QV_SIMD_INLINE bool segment_span(const typename S::T* xs, typename S::T* out, std::size_t n, std::uint64_t* fallback,
                                 Vectors&& vectors) {
  using T = typename S::T;
  using V = typename S::V;
  constexpr std::size_t L = S::kLanes;
  LazyMarks marks{fallback, n};
  // W vectors from xs + at into out + 4·at (GCC had left this a call where not forced inline).
  auto step = [&]<int W>(std::integral_constant<int, W>, std::size_t at) __attribute__((always_inline)) {
    V x[W];
    Lanes4<S> q[W];
    unsigned bits[W];
#pragma GCC unroll 8
    for (int v = 0; v < W; ++v) x[v] = S::load(xs + at + v * L);
    vectors(x, q, bits);
#pragma GCC unroll 8
    for (int v = 0; v < W; ++v) {
      store_lanes4<S>(out + 4 * (at + v * L), q[v]);
      marks.add(at + v * L, bits[v], L);
    }
  };
  std::size_t i = 0;
  for (; i + B * L <= n; i += B * L) step(std::integral_constant<int, B>{}, i);
  if (n >= L) {
    for (; i + L <= n; i += L) step(std::integral_constant<int, 1>{}, i);
    if (i < n) step(std::integral_constant<int, 1>{}, n - L);
    return marks.any;
  }
  if (n == 0) return false;
  T padded[L], po[4 * L];
  for (std::size_t j = 0; j < L; ++j) padded[j] = xs[j < n ? j : 0];
  V x[1] = {S::load(padded)};
  Lanes4<S> q[1];
  unsigned bits[1];
  vectors(x, q, bits);
  store_lanes4<S>(po, q[0]);
  for (std::size_t j = 0; j < 4 * n; ++j) out[j] = po[j];
  marks.add(0, bits[0], n);
  return marks.any;
}

template <class S, class Series>
QV_SIMD_INLINE bool cubic_span(const kernels::CubicSegmentConstants<typename S::T>& g, const typename S::T* xs,
                               typename S::T* out, std::size_t n, std::uint64_t* fallback) {
  return segment_span<S, 2>(xs, out, n, fallback,
                            [&]<int W>(const typename S::V (&x)[W], Lanes4<S> (&q)[W], unsigned (&bits)[W])
                                __attribute__((always_inline)) {
                              cubic_vectors<S, Series, W>(g, x, q, bits);
                            });
}

// Estrin's scheme on N terms a[0 … N) of a polynomial, the first level's variable being
// powers[0] and each next level's the square of the one before (powers[l] = t^(2^l)): pairs
// a[2j] + a[2j + 1]·t are taken, then pairs of those with t², and so on. The same N − 1 fused
// multiply-adds as Horner's rule, in chains ⌈log₂ N⌉ deep instead of N − 1, for one multiply a
// level (the powers, shared by the four components).
template <class S, int N, int P, int Level = 0>
QV_SIMD_INLINE typename S::V estrin_terms(const typename S::V (&a)[N], const typename S::V (&powers)[P]) {
  if constexpr (N == 1) {
    return a[0];
  } else {
    constexpr int M = (N + 1) / 2;
    typename S::V b[M];
#pragma GCC unroll 8
    for (int j = 0; j < N / 2; ++j) b[j] = S::fma(a[2 * j + 1], powers[Level], a[2 * j]);
    if constexpr (N % 2 == 1) b[M - 1] = a[N - 1];
    return estrin_terms<S, M, P, Level + 1>(b, powers);
  }
}

// The fitted segment polynomials (batch.hpp, PolySegmentConstants): x clamped onto [x_lo, x_hi]
// (±∞ away from a clamped curve's ends: no change), t from x, then the four components by
// Estrin's scheme (estrin_terms), B vectors at a time. No lane is marked here: poly_marks finds
// the samples outside the segment, where the caller needs them. One instantiation a degree,
// shared by the sweep and the per-segment kernel, clamping every sample (separate marked and
// unclamped instantiations multiply the kernels' compile time).
// A fitted segment's t ∈ [−1, 1] at x, x clamped onto [x_lo, x_hi] first.
template <class S>
QV_SIMD_INLINE typename S::V poly_t(const kernels::PolySegmentConstants<typename S::T>& g, typename S::V x) {
  using T = typename S::T;
  return S::fms(S::min(S::max(x, S::set1(g.x_lo)), S::set1(g.x_hi)) - S::set1(g.x_begin), S::set1(g.scale),
                S::set1(T(1)));
}

// The four components at t (B vectors of t ∈ [−1, 1]), by Estrin's scheme.
template <class S, int D, int B>
QV_SIMD_INLINE void poly_vectors_at(const kernels::PolySegmentConstants<typename S::T>& g, const typename S::V (&t)[B],
                                    Lanes4<S> (&result)[B]) {
  using V = typename S::V;
  constexpr int kLevels = kernels::estrin_levels(D + 1);
  V powers[B][kLevels];
#pragma GCC unroll 8
  for (int v = 0; v < B; ++v) {
    powers[v][0] = t[v];
#pragma GCC unroll 8
    for (int l = 1; l < kLevels; ++l) powers[v][l] = powers[v][l - 1] * powers[v][l - 1];
  }
  V p[4][B];
#pragma GCC unroll 4
  for (int i = 0; i < 4; ++i) {
    V a[D + 1];
#pragma GCC unroll 16
    for (int k = 0; k <= D; ++k) a[k] = S::set1(g.coef[i][k]);
#pragma GCC unroll 8
    for (int v = 0; v < B; ++v) p[i][v] = estrin_terms<S, D + 1, kLevels>(a, powers[v]);
  }
#pragma GCC unroll 8
  for (int v = 0; v < B; ++v) result[v] = {p[0][v], p[1][v], p[2][v], p[3][v]};
}

template <class S, int D, int B>
QV_SIMD_INLINE void poly_vectors(const kernels::PolySegmentConstants<typename S::T>& g, const typename S::V (&xin)[B],
                                 Lanes4<S> (&result)[B], unsigned (&fallback)[B]) {
  typename S::V t[B];
#pragma GCC unroll 8
  for (int v = 0; v < B; ++v) t[v] = poly_t<S>(g, xin[v]), fallback[v] = 0;
  poly_vectors_at<S, D, B>(g, t, result);
}

template <class S, int D>
QV_SIMD_INLINE void poly_span(const kernels::PolySegmentConstants<typename S::T>& g, const typename S::T* xs,
                              typename S::T* out, std::size_t n) {
  segment_span<S, 2>(xs, out, n, nullptr,
                     [&]<int W>(const typename S::V (&x)[W], Lanes4<S> (&q)[W], unsigned (&bits)[W])
                         __attribute__((always_inline)) { poly_vectors<S, D, W>(g, x, q, bits); });
}

// poly_span at the segment's own degree (the fits choose theirs, 3 … kPolyMaxDegree). Not
// inlined: the sweep and the per-segment kernel share its one copy of the nine (inlined into
// both, they had doubled batch.cpp's compile time; a call a run costs nothing measurable).
template <class S>
__attribute__((noinline)) void poly_span_any(const kernels::PolySegmentConstants<typename S::T>& g,
                                             const typename S::T* xs, typename S::T* out, std::size_t n) {
  static_assert(kernels::kPolyMaxDegree == 11, "one case a degree below");
  switch (g.degree) {
    case 3: return poly_span<S, 3>(g, xs, out, n);
    case 4: return poly_span<S, 4>(g, xs, out, n);
    case 5: return poly_span<S, 5>(g, xs, out, n);
    case 6: return poly_span<S, 6>(g, xs, out, n);
    case 7: return poly_span<S, 7>(g, xs, out, n);
    case 8: return poly_span<S, 8>(g, xs, out, n);
    case 9: return poly_span<S, 9>(g, xs, out, n);
    case 10: return poly_span<S, 10>(g, xs, out, n);
    default: return poly_span<S, 11>(g, xs, out, n);
  }
}

// The fitted segment at evenly spaced parameters t_j = t0 + j·dt, j = 0 … n, into out (no
// parameters to load, no clamp, no marks: sample_poly_uniform's caller keeps every t_j within
// the segment). Each vector's t is one fused multiply-add of its lanes' j (exact in T below
// 2^24: the caller's runs are shorter) with dt and t0 — lane j in the order of S::load, so the
// stores' transposes put it at element j, or where S has store_quats_in_lane_order in the order
// that store wants (AVX2: one in-lane transpose and whole-register stores). B vectors a step,
// then single vectors, the last one ending at n and overlapping samples already done, as
// segment_span does.
template <class S, int D>
QV_SIMD_INLINE void poly_uniform_span(const kernels::PolySegmentConstants<typename S::T>& g, typename S::T t0,
                                      typename S::T dt, typename S::T* out, std::size_t n) {
  using T = typename S::T;
  using V = typename S::V;
  constexpr std::size_t L = S::kLanes;
  constexpr int B = 2;
  // From memory the stores have not just written (a vector load of scalar stores stalls).
  alignas(64) static constexpr T kIota[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  static_assert(L <= 16);
  constexpr bool kLaneOrder = requires(T* p, V v) {
    S::store_quats_in_lane_order(p, v, v, v, v);
    S::load_dot_order(p);
  };
  const V lane = [&] {
    if constexpr (kLaneOrder)
      return S::load_dot_order(kIota);
    else
      return S::load(kIota);
  }();
  const V vdt = S::set1(dt), vt0 = S::set1(t0);
  auto step = [&]<int W>(std::integral_constant<int, W>, std::size_t at, T* to) __attribute__((always_inline)) {
    V t[W];
    Lanes4<S> q[W];
#pragma GCC unroll 8
    for (int v = 0; v < W; ++v) t[v] = S::fma(lane + S::set1(T(at + v * L)), vdt, vt0);
    poly_vectors_at<S, D, W>(g, t, q);
#pragma GCC unroll 8
    for (int v = 0; v < W; ++v) {
      if constexpr (kLaneOrder)
        S::store_quats_in_lane_order(to + 4 * (v * L), q[v].w, q[v].x, q[v].y, q[v].z);
      else
        store_lanes4<S>(to + 4 * (v * L), q[v]);
    }
  };
  std::size_t i = 0;
  for (; i + B * L <= n; i += B * L) step(std::integral_constant<int, B>{}, i, out + 4 * i);
  if (n >= L) {
    for (; i + L <= n; i += L) step(std::integral_constant<int, 1>{}, i, out + 4 * i);
    if (i < n) step(std::integral_constant<int, 1>{}, n - L, out + 4 * (n - L));
    return;
  }
  if (n == 0) return;
  alignas(64) T padded[4 * L];
  step(std::integral_constant<int, 1>{}, 0, padded);
  for (std::size_t j = 0; j < 4 * n; ++j) out[j] = padded[j];
}

// The evenly spaced sweep of sample_poly_uniform_sweep (batch.hpp): each segment's run through
// poly_uniform_span at its own degree. The next run's bounds and t are worked out before this
// run's vectors (scalar work the vector loop hides), so that they are ready when its loop
// exits. Runs longer than 2^16 go in pieces (the kernel's index is exact in T below 2^24, and
// t0 + j·dt stays near the double value).
template <class S>
__attribute__((noinline)) std::size_t poly_uniform_sweep_runs(
    std::span<const kernels::PolySegmentConstants<typename S::T>> segments, std::size_t& k, double a, double h,
    std::size_t first, std::size_t last, typename S::T* out) {
  using T = typename S::T;
  static_assert(kernels::kPolyMaxDegree == 11, "one case a degree below");
  constexpr std::size_t kRunChunk = std::size_t(1) << 16;
  struct Run {
    std::size_t segment, begin, end;  // samples begin … end − 1 (at most kRunChunk)
    std::size_t segment_end;          // one past the segment's last sample
    T t0, dt;
    int degree;
  };
  // The run from sample i in segment s, its end given (the rest of a segment cut in pieces).
  auto run_at = [&](std::size_t s, std::size_t i, std::size_t segment_end) {
    const kernels::PolySegmentConstants<T>& g = segments[s];
    return Run{s, i, std::min(segment_end, i + kRunChunk), segment_end,
               T((a + h * double(i) - double(g.x_begin)) * double(g.scale) - 1.0), T(h * double(g.scale)), g.degree};
  };
  auto segment_run = [&](std::size_t s, std::size_t i) {
    return run_at(s, i, kernels::uniform_run_end(segments, s, a, h, i, last));
  };
  Run run = segment_run(k, first);
  while (run.begin < last) {
    if (run.degree == 0 && run.end > run.begin) break;
    // The next run: the rest of this segment's, or the next segment's.
    const std::size_t next_segment = h > 0 ? run.segment + 1 : run.segment - 1;
    const Run next = run.end == last               ? Run{run.segment, last, last, last, T(0), T(0), 0}
                     : run.end < run.segment_end ? run_at(run.segment, run.end, run.segment_end)
                                                 : segment_run(next_segment, run.end);
    T* to = out + 4 * run.begin;
    const std::size_t m = run.end - run.begin;
    switch (run.degree) {
      case 0: break;  // no samples here (a segment with no fit the samples pass by)
      case 3: poly_uniform_span<S, 3>(segments[run.segment], run.t0, run.dt, to, m); break;
      case 4: poly_uniform_span<S, 4>(segments[run.segment], run.t0, run.dt, to, m); break;
      case 5: poly_uniform_span<S, 5>(segments[run.segment], run.t0, run.dt, to, m); break;
      case 6: poly_uniform_span<S, 6>(segments[run.segment], run.t0, run.dt, to, m); break;
      case 7: poly_uniform_span<S, 7>(segments[run.segment], run.t0, run.dt, to, m); break;
      case 8: poly_uniform_span<S, 8>(segments[run.segment], run.t0, run.dt, to, m); break;
      case 9: poly_uniform_span<S, 9>(segments[run.segment], run.t0, run.dt, to, m); break;
      case 10: poly_uniform_span<S, 10>(segments[run.segment], run.t0, run.dt, to, m); break;
      default: poly_uniform_span<S, 11>(segments[run.segment], run.t0, run.dt, to, m); break;
    }
    k = run.segment;
    if (run.end >= last) return last;
    run = next;
  }
  k = run.segment;
  return run.begin;
}

// The samples of xs[0 … n) the fitted segment cannot take: a NaN, or t (as poly_vectors takes
// it, x clamped first) beyond [−1, 1] by more than 2^−20 (outside the segment: extrapolation;
// within that, rounding at a segment's end, where the polynomial is good). Returns whether
// there are any, and clears and writes the marks only then.
template <class S>
QV_SIMD_INLINE bool poly_marks(const kernels::PolySegmentConstants<typename S::T>& g, const typename S::T* xs,
                               std::size_t n, std::uint64_t* fallback) {
  using T = typename S::T;
  using V = typename S::V;
  constexpr std::size_t L = S::kLanes;
  const V reach = S::set1(T(1) + T(1) / T(1 << 20)), low = S::set1(-(T(1) + T(1) / T(1 << 20)));
  auto outside = [&](V x) {
    const V t = poly_t<S>(g, x);
    return S::bits(S::lor(S::unordered(x, x), S::lor(S::gt(t, reach), S::lt(t, low))));
  };
  LazyMarks marks{fallback, n};
  std::size_t i = 0;
  for (; i + L <= n; i += L) marks.add(i, outside(S::load(xs + i)), L);
  if (i < n) {
    T padded[L];
    for (std::size_t j = 0; j < L; ++j) padded[j] = xs[i + (i + j < n ? j : 0)];
    marks.add(i, outside(S::load(padded)), n - i);
  }
  return marks.any;
}

// cos √y and sin √y / √y for 0 ≤ y ≤ 4 from the half angle: with h = y/4, S = sinc(√y/2) and
// C = cos(√y/2) by their series in h (float 6 terms each, truncation below 3e-9; double 10,
// below 5e-19), cos √y = 1 − 2hS² and sin √y / √y = S·C.
template <class S>
QV_SIMD_INLINE void exp_coefficients(typename S::V y, typename S::V& cos_root, typename S::V& sinc_root) {
  using T = typename S::T;
  using V = typename S::V;
  constexpr int kTerms = sizeof(T) == 4 ? 6 : 10;
  const V h = y * S::set1(T(0.25));
  V sn = S::set1(T(taylor_coefficient(2 * kTerms - 1))), cs = S::set1(T(taylor_coefficient(2 * kTerms - 2)));
#pragma GCC unroll 16
  for (int k = kTerms - 2; k >= 0; --k) {
    sn = S::fma(sn, h, S::set1(T(taylor_coefficient(2 * k + 1))));
    cs = S::fma(cs, h, S::set1(T(taylor_coefficient(2 * k))));
  }
  cos_root = S::fma(S::set1(T(-2)) * h, sn * sn, S::set1(T(1)));
  sinc_root = sn * cs;
}

template <class S>
QV_SIMD_INLINE typename S::V cubic_in(const typename S::T (&c)[4], typename S::V t) {
  return S::fma(S::fma(S::fma(S::set1(c[3]), t, S::set1(c[2])), t, S::set1(c[1])), t, S::set1(c[0]));
}

// The fused exponential-map kernel (batch.hpp, ExpSegmentConstants): one vector of samples.
template <class S, bool Cumulative>
QV_SIMD_INLINE Lanes4<S> exp_vector(const kernels::ExpSegmentConstants<typename S::T>& g, typename S::V x,
                                    unsigned& fallback) {
  using T = typename S::T;
  using V = typename S::V;
  const V zero = S::set1(T(0)), one = S::set1(T(1));
  typename S::M bad = S::unordered(x, x);
  x = S::min(S::max(x, S::set1(g.x_lo)), S::set1(g.x_hi));
  const V sigma = (x - S::set1(g.x_begin)) * S::set1(g.inv_span);
  bad = S::lor(bad, S::lor(S::lt(sigma, zero), S::gt(sigma, one)));
  fallback = S::bits(bad);
  if constexpr (Cumulative) {
    V c[3], sn[3];
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) {
      const V u = cubic_in<S>(g.poly[j], sigma);
      V cos_u, sinc_u;
      exp_coefficients<S>(u * u, cos_u, sinc_u);
      c[j] = cos_u, sn[j] = u * sinc_u;
    }
    const V pair[4] = {c[0] * c[1], c[0] * sn[1], sn[0] * c[1], sn[0] * sn[1]};
    Lanes4<S> q{zero, zero, zero, zero};
#pragma GCC unroll 8
    for (int abc = 0; abc < 8; ++abc) {
      const V w = pair[abc >> 1] * ((abc & 1) ? sn[2] : c[2]);
      const T* k = g.k[abc];
      q = {S::fma(w, S::set1(k[0]), q.w), S::fma(w, S::set1(k[1]), q.x), S::fma(w, S::set1(k[2]), q.y),
           S::fma(w, S::set1(k[3]), q.z)};
    }
    return q;
  } else {
    const V vx = cubic_in<S>(g.poly[0], sigma), vy = cubic_in<S>(g.poly[1], sigma), vz = cubic_in<S>(g.poly[2], sigma);
    V cos_v, sinc_v;
    exp_coefficients<S>(S::fma(vz, vz, S::fma(vy, vy, vx * vx)), cos_v, sinc_v);
    const V ew = cos_v, ex = sinc_v * vx, ey = sinc_v * vy, ez = sinc_v * vz;
    const V bw = S::set1(g.k[0][0]), bx = S::set1(g.k[0][1]), by = S::set1(g.k[0][2]), bz = S::set1(g.k[0][3]);
    // base * e (Hamilton).
    return {S::fma(bw, ew, S::fma(S::set1(T(-1)) * bx, ex, S::fms(S::set1(T(-1)) * by, ey, bz * ez))),
            S::fma(bw, ex, S::fma(bx, ew, S::fms(by, ez, bz * ey))),
            S::fma(bw, ey, S::fma(by, ew, S::fms(bz, ex, bx * ez))),
            S::fma(bw, ez, S::fma(bz, ew, S::fms(bx, ey, by * ex)))};
  }
}

template <class S, bool Cumulative>
QV_SIMD_INLINE bool exp_span(const kernels::ExpSegmentConstants<typename S::T>& g, const typename S::T* xs,
                             typename S::T* out, std::size_t n, std::uint64_t* fallback) {
  return segment_span<S, 1>(xs, out, n, fallback,
                            [&]<int W>(const typename S::V (&x)[W], Lanes4<S> (&q)[W], unsigned (&bits)[W])
                                __attribute__((always_inline)) {
#pragma GCC unroll 8
                              for (int v = 0; v < W; ++v) q[v] = exp_vector<S, Cumulative>(g, x[v], bits[v]);
                            });
}
