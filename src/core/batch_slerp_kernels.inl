// The slerp and rotate kernels and what they share with the segment kernels (the fallback marks,
// quaternions as lanes, the slerp series, the arc cuts), over a vector struct S of
// batch_simd.hpp. Included by batch_kernels.inl, once per instruction set: no include guard.

// How the batched slerp takes its coefficients (slerp_coefficients): Cuts exact midpoint cuts of
// the arc (0 or 1), then the half-angle series of half_angle_coefficients on the piece holding s,
// SinTerms terms for its part B and CosTerms for its part A. With one cut and DirectTerms > 0, a
// vector whose arcs are all within π/4 takes Eberly's series on the whole arc instead
// (direct_coefficients, DirectTerms terms): no square root on its latency chain, for the curve
// kernels' nearby arcs.
template <int Cuts, int SinTerms, int CosTerms, int DirectTerms = 0>
struct SlerpSeries {
  static_assert(Cuts == 0 || Cuts == 1, "the slerp kernels cut an arc at most once");
  static_assert(DirectTerms == 0 || Cuts == 1, "the direct series is the uncut branch of a one-cut series");
  static constexpr int kCuts = Cuts, kSinTerms = SinTerms, kCosTerms = CosTerms, kDirectTerms = DirectTerms;
};

// Where Cuts is 1, arcs wider than π/4 (cos θ below this) are cut.
constexpr double kCutBelowCos = 0.70710678118654752440;

// The fallback marks: an element bitmap, bit i of marks[i / 64].
QV_SIMD_INLINE void clear_marks(std::uint64_t* marks, std::size_t n) {
  for (std::size_t w = 0; w < (n + 63) / 64; ++w) marks[w] = 0;
}

// Marks elements first … first + count − 1 (count ≤ 32) where the low bits of `bits` are set.
QV_SIMD_INLINE void mark_lanes(std::uint64_t* marks, std::size_t first, unsigned bits, std::size_t count) {
  const std::uint64_t b = std::uint64_t(bits) & ((std::uint64_t(1) << count) - 1u);
  if (b == 0) return;
  marks[first / 64] |= b << (first % 64);
  if (first % 64 + count > 64) marks[first / 64 + 1] |= b >> (64 - first % 64);
}

// Fallback marks over n elements written only once one is marked, so that a run with none (the
// common case) costs no clearing and no scan; any says whether one was.
struct LazyMarks {
  std::uint64_t* marks;
  std::size_t n;
  bool any = false;
  QV_SIMD_INLINE void add(std::size_t first, unsigned bits, std::size_t count) {
    if (__builtin_expect(bits == 0, 1)) return;
    if (!any) clear_marks(marks, n);
    any = true;
    mark_lanes(marks, first, bits, count);
  }
};

template <class S>
struct Lanes4 {
  typename S::V w, x, y, z;
};

template <class S>
QV_SIMD_INLINE Lanes4<S> load_lanes4(const typename S::T* p) {
  Lanes4<S> q;
  S::load_quats(p, q.w, q.x, q.y, q.z);
  return q;
}

template <class S>
QV_SIMD_INLINE void store_lanes4(typename S::T* p, const Lanes4<S>& q) {
  S::store_quats(p, q.w, q.x, q.y, q.z);
}

template <class S>
QV_SIMD_INLINE typename S::V dot_lanes(const Lanes4<S>& a, const Lanes4<S>& b) {
  return S::fma(a.z, b.z, S::fma(a.y, b.y, S::fma(a.x, b.x, a.w * b.w)));
}

// c0 a + c1 b.
template <class S>
QV_SIMD_INLINE Lanes4<S> combine_lanes(typename S::V c0, const Lanes4<S>& a, typename S::V c1, const Lanes4<S>& b) {
  return {S::fma(c1, b.w, c0 * a.w), S::fma(c1, b.x, c0 * a.x), S::fma(c1, b.y, c0 * a.y), S::fma(c1, b.z, c0 * a.z)};
}

// Whether any lane of the U vectors c is below `limit` (one mask test, not one a vector).
template <class S, int U>
QV_SIMD_INLINE bool any_lane_below(const typename S::V (&c)[U], typename S::V limit) {
  typename S::M below = S::lt(c[0], limit);
#pragma GCC unroll 8
  for (int k = 1; k < U; ++k) below = S::lor(below, S::lt(c[k], limit));
  return S::bits(below) != 0;
}

// From h2 = (1 + cos φ)/2 = cos²(φ/2) ∈ [1/2, 1]: cos(φ/2) and 1/(2 cos(φ/2)). Where
// S::kCutBySqrt, one square root and one division (the divider runs beside the multiply-add
// pipes); else a reciprocal square root (S::rsqrt) and two products.
template <class S>
QV_SIMD_INLINE void half_angle(typename S::V h2, typename S::V& cos_half, typename S::V& inv_two_cos_half) {
  using T = typename S::T;
  if constexpr (S::kCutBySqrt) {
    cos_half = S::sqrt(h2);
    inv_two_cos_half = S::set1(T(0.5)) / cos_half;
  } else {
    const typename S::V r = S::rsqrt(h2);
    cos_half = h2 * r;
    inv_two_cos_half = r * S::set1(T(0.5));
  }
}

// Returns v as computed, through a register the compiler cannot see into: a product kept for
// several sums is then not contracted into each of them as a fused multiply-add (which would
// redo the product there, on the multiply pipes, instead of one product and cheaper additions).
template <class V>
QV_SIMD_INLINE V materialized(V v) {
#if QV_SIMD_X86
  __asm__("" : "+v"(v));
#elif defined(__aarch64__)
  __asm__("" : "+w"(v));
#endif
  return v;
}

// Both coefficients of U vectors of slerps, c1 = sin(sθ)/sin θ and c0 = sin((1 − s)θ)/sin θ, from
// c = cos θ of the piece (θ ≤ π/2, or π/4 after a cut) and s ∈ [0, 1], by the half angle φ = θ/2
// and v = 2s − 1: since sin((1 ± v)φ) = sin φ cos(vφ) ± cos φ sin(vφ),
//   c1, c0 = A ± B,  A = cos(vφ)/(2 cos φ),  B = sin(vφ)/(2 sin φ),
// both series in y = cos φ − 1 on d_j = (v² − j²)y, cos φ = sqrt((1 + c)/2) (half_angle):
//   B = (v/2)(1 + g₁d₁(1 + g₂d₂(…(1 + μ g_N d_N)))), g_i = 1/(i(2i + 1)) — Eberly's series for
//       sin(vφ)/sin φ (JGT 2011), N = SinTerms;
//   A = 1/2 + (d₁/(2 cos φ))·H, H = 1 + (d₀/6)(1 + h₂d₂(…(1 + μ h_M d_M))), h_n = 1/((n + 1)(2n + 1))
//       — cos(vφ) = Σ a_n yⁿ, a_{n+1} = a_n (v² − n²)/((n + 1)(2n + 1)) (Chebyshev's equation about
//       φ = 0), whose terms past 1 + y = cos φ carry the factor v² − 1; M = CosTerms;
// μ (sphere.hpp's detail::slerp_series_mu, the table the scalar slerp takes too) scaling each last
// term. The two share the d_j, one fused multiply-add each, and each step of a chain is one more
// on the scaled partial sums E_i = k_i + d_i E_{i+1} (detail::half_angle_scales): three
// operations a term for both series, where Eberly's pair of series on θ takes five. On the half
// angle they converge as on an arc cut in two, with no cut's selects. At s = 0 and 1 (v = ∓1)
// d₁ = 0, so the coefficients come out exactly 1, 0 and 0, 1; at s = 1/2, B = 0 and c0 = c1. U
// independent vectors are stepped together so that their chains overlap in the pipeline. This
// is the series from y and inv = 1/(2 cos φ) (half_angle_setup); half_angle_coefficients takes
// both from c.
template <class S, class Series, int U>
QV_SIMD_INLINE void half_angle_series(const typename S::V (&s)[U], const typename S::V (&y)[U],
                                      const typename S::V (&inv)[U], typename S::V (&c0)[U], typename S::V (&c1)[U]) {
  using T = typename S::T;
  using V = typename S::V;
  constexpr int kSin = Series::kSinTerms, kCos = Series::kCosTerms, kTerms = kSin > kCos ? kSin : kCos;
  // k_i for i = 1 … terms + 1 in double, each rounded once to T where it is used.
  constexpr auto ks = detail::half_angle_scales<Series::kCuts, kSin, kCos>();
  const V one = S::set1(T(1)), two = S::set1(T(2));
  V v[U], w[U], eb[U], ea[U], d1[U];
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) {
    v[k] = S::fms(s[k], two, one);
    w[k] = materialized((v[k] * v[k]) * y[k]);
    eb[k] = S::set1(T(ks.sin[kSin + 1])), ea[k] = S::set1(T(ks.cos[kCos + 1]));
  }
  // B's chain stops at E₂: B = v/2 + v d₁E₂, and its first term is taken with A's below.
#pragma GCC unroll 16
  for (int i = kTerms; i >= 1; --i) {
    const V minus_i2 = S::set1(T(-i * i));
#pragma GCC unroll 8
    for (int k = 0; k < U; ++k) {
      const V d = S::fma(minus_i2, y[k], w[k]);
      if (i >= 2 && i <= kSin) eb[k] = S::fma(d, eb[k], S::set1(T(ks.sin[i])));
      if (i <= kCos) ea[k] = S::fma(i == 1 ? w[k] : d, ea[k], S::set1(T(ks.cos[i])));
      if (i == 1) d1[k] = d;
    }
  }
  // c1 = s + (A − 1/2) + (B − v/2), c0 = (1 − s) + (A − 1/2) − (B − v/2): the exact linear part
  // plus two corrections of the order of y, so that a coefficient near 0 keeps its own precision
  // (A + B as such would leave it the rounding of two halves).
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) {
    const V a = (d1[k] * inv[k]) * ea[k], b = v[k] * (d1[k] * eb[k]);
    c1[k] = s[k] + (a + b), c0[k] = (one - s[k]) + (a - b);
  }
}

// From c = cos θ ∈ [0, 1] of the piece: y = cos φ − 1 and inv = 1/(2 cos φ), φ = θ/2 (half_angle).
template <class S>
QV_SIMD_INLINE void half_angle_setup(typename S::V c, typename S::V& y, typename S::V& inv) {
  using T = typename S::T;
  const typename S::V one = S::set1(T(1)), half = S::set1(T(0.5));
  typename S::V cos_half;
  half_angle<S>(S::fma(c, half, half), cos_half, inv);
  y = cos_half - one;
}

// half_angle_series on c = cos θ of the piece.
template <class S, class Series, int U>
QV_SIMD_INLINE void half_angle_coefficients(const typename S::V (&s)[U], const typename S::V (&c)[U],
                                            typename S::V (&c0)[U], typename S::V (&c1)[U]) {
  typename S::V y[U], inv[U];
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) half_angle_setup<S>(c[k], y[k], inv[k]);
  half_angle_series<S, Series, U>(s, y, inv, c0, c1);
}

// Eberly's series for both coefficients on the whole arc, for arcs θ ≤ π/4 (JGT 2011):
// c1 = s·(1 + b₁(1 + b₂(…(1 + μ b_N)))), b_i = (s² − i²)(cos θ − 1)/(i(2i + 1)), and c0 the same in
// 1 − s, the last term's μ that of B's series with no cut (detail::slerp_series_mu: the same
// function on the same range). Each step E_i = k_i + (w − z_i)E_{i+1} on w = s²(cos θ − 1), z_i = i²(cos θ − 1),
// z_i shared by the two series (detail::whole_arc_eberly_scales); sphere.hpp's eberly_pair is the
// same series one pair at a time.
template <class S, int N, int U>
QV_SIMD_INLINE void direct_coefficients(const typename S::V (&s)[U], const typename S::V (&c)[U],
                                        typename S::V (&c0)[U], typename S::V (&c1)[U]) {
  using T = typename S::T;
  using V = typename S::V;
  constexpr auto k = detail::whole_arc_eberly_scales<N, 0>();
  const V one = S::set1(T(1));
  V x[U], r[U], ws[U], wr[U], a[U], b[U];
#pragma GCC unroll 8
  for (int j = 0; j < U; ++j) {
    x[j] = c[j] - one;
    r[j] = one - s[j];
    ws[j] = (s[j] * s[j]) * x[j], wr[j] = (r[j] * r[j]) * x[j];
    a[j] = b[j] = S::set1(T(k.k[N + 1]));
  }
#pragma GCC unroll 16
  for (int i = N; i >= 1; --i) {
    const V ki = S::set1(T(k.k[i])), i2 = S::set1(T(i * i));
#pragma GCC unroll 8
    for (int j = 0; j < U; ++j) {
      const V z = i2 * x[j];
      b[j] = S::fma(ws[j] - z, b[j], ki);
      a[j] = S::fma(wr[j] - z, a[j], ki);
    }
  }
#pragma GCC unroll 8
  for (int j = 0; j < U; ++j) c1[j] = s[j] * b[j], c0[j] = r[j] * a[j];
}

// The end of a slerp with at most one cut: with Cut, the arc is cut at its midpoint
// m = inv·(a + b), inv = 1/(2 cos(θ/2)), and the series applied on the half holding s, whose
// coefficients on a and b are then, for the lower half [a, m], α = c0 + c1·inv, β = c1·inv and
// for the upper [m, b], α = c0·inv, β = c0·inv + c1; without, the series on the whole arc
// (Eberly's direct series where Series has DirectTerms, else the half-angle series). Two
// instantiations rather than one body with selects, so that the uncut one (nearby keys) keeps no
// cut state live across the series.
template <class S, class Series, int U, bool Cut>
QV_SIMD_INLINE void slerp_one_cut(typename S::V (&s)[U], typename S::V (&c)[U], const typename S::V (&dot_ab)[U],
                                  bool shortest, typename S::V (&alpha_out)[U], typename S::V (&beta_out)[U]) {
  using T = typename S::T;
  using V = typename S::V;
  const V zero = S::set1(T(0)), one = S::set1(T(1)), half = S::set1(T(0.5));
  V c0[U], c1[U], cut_inv[U];
  typename S::M cut_lower[U];
  if constexpr (Cut) {
#pragma GCC unroll 8
    for (int k = 0; k < U; ++k) {
      half_angle<S>(S::fma(c[k], half, half), c[k], cut_inv[k]);
      cut_lower[k] = S::lt(s[k], half);
      s[k] = (s[k] + s[k]) - S::select(cut_lower[k], zero, one);
    }
  }
  if constexpr (!Cut && Series::kDirectTerms > 0) {
    direct_coefficients<S, Series::kDirectTerms, U>(s, c, c0, c1);
  } else {
    half_angle_coefficients<S, Series, U>(s, c, c0, c1);
  }
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) {
    V alpha = c0[k], beta = c1[k];
    if constexpr (Cut) {
      const V g = materialized(S::select(cut_lower[k], c1[k], c0[k]) * cut_inv[k]);
      alpha = g + S::select(cut_lower[k], c0[k], zero);
      beta = g + S::select(cut_lower[k], zero, c1[k]);
    }
    if (shortest) beta = S::negate_where_negative(beta, dot_ab[k]);
    alpha_out[k] = alpha, beta_out[k] = beta;
  }
}

// cos θ of the arc the series takes, in [0, 1], from the dot products d = a·b and s; sets outside
// on the lanes the series cannot do (a raw path across the equator, s outside [0, 1]). The
// shortest path's flip of b is kept as the sign of b's coefficient (applied at the end).
template <class S>
QV_SIMD_INLINE typename S::V arc_cos_in_reach(typename S::V d, typename S::V s, bool shortest, typename S::M& outside) {
  using T = typename S::T;
  const typename S::V zero = S::set1(T(0)), one = S::set1(T(1));
  outside = S::lor(S::lt(s, zero), S::gt(s, one));
  if (shortest) {
    d = S::abs(d);
  } else {
    outside = S::lor(outside, S::lt(d, zero));
  }
  return S::min(S::max(d, zero), one);
}

// U vectors of slerps by the series: the arc from a to b (θ ≤ π/2 after the shortest-path flip)
// is cut at its exact midpoint where Series::kCuts is 1 and it is wider than π/4 — m = (a + b)/(2
// cos(θ/2)) bisects it, cos(θ/2) = sqrt((1 + cos θ)/2) — and the half-angle series
// (half_angle_coefficients) applied on the piece holding s; a one-cut series' vector with no arc
// wider than π/4 takes Eberly's on the whole arc where Series has DirectTerms. The piece's end
// points are kept as their coefficients on a and b, so the result is one combination αa + βb:
// this computes α and β from the dot products a·b and s. Sets outside[k] on the lanes the series
// cannot do (a raw path across the equator, s outside [0, 1]).
template <class S, class Series, int U>
QV_SIMD_INLINE void slerp_coefficients(const typename S::V (&dot_ab)[U], typename S::V (&s)[U], bool shortest,
                                       typename S::V (&alpha)[U], typename S::V (&beta)[U],
                                       typename S::M (&outside)[U]) {
  using T = typename S::T;
  using V = typename S::V;
  V c[U];
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) c[k] = arc_cos_in_reach<S>(dot_ab[k], s[k], shortest, outside[k]);
  // A cut changes nothing but the rounding once every lane's arc is within the series' reach
  // (θ ≤ π/4): skip it then (smooth curves' nearby keys rarely need one).
  if constexpr (Series::kCuts == 1) {
    if (any_lane_below<S, U>(c, S::set1(T(kCutBelowCos)))) {
      slerp_one_cut<S, Series, U, true>(s, c, dot_ab, shortest, alpha, beta);
      return;
    }
  }
  slerp_one_cut<S, Series, U, false>(s, c, dot_ab, shortest, alpha, beta);
}

// U vectors of slerps of quaternions held as lanes (slerp_coefficients on their dot products,
// then αa + βb); outside[k] as there, read back as bits in array order.
template <class S, class Series, int U>
QV_SIMD_INLINE void slerp_lanes(const Lanes4<S> (&a)[U], const Lanes4<S> (&b)[U], typename S::V (&s)[U], bool shortest,
                                Lanes4<S> (&out)[U], unsigned (&outside)[U]) {
  typename S::V dot_ab[U], alpha[U], beta[U];
  typename S::M range[U];
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) dot_ab[k] = dot_lanes(a[k], b[k]);
  slerp_coefficients<S, Series, U>(dot_ab, s, shortest, alpha, beta, range);
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) out[k] = combine_lanes<S>(alpha[k], a[k], beta[k], b[k]), outside[k] = S::bits(range[k]);
}

// Whether S has the array-of-structures slerp primitives: dot_quats (the dot products of kLanes
// quaternion pairs, in a lane order of its own), load_dot_order (per-element scalars in that
// order), combine_quats (αa + βb from α, β in that order, on the quaternions as stored) and
// dot_order_bits (a lane mask in array order).
template <class S>
constexpr bool kHasAosSlerp = requires(const typename S::T* p, typename S::T* o, typename S::V v, typename S::M m) {
  S::dot_quats(p, p);
  S::load_dot_order(p);
  S::template combine_quats<false>(o, p, p, v, v);
  S::dot_order_bits(m);
};

// W vectors of slerps (W·kLanes consecutive elements) from a, b, t into out, the lanes left for
// the scalar slerp set in outside[k] (array order); NonTemporal writes with streaming stores (out
// aligned to S::kStreamAlign). With the array-of-structures primitives, the dots come from the
// pairs' products as loaded and α, β are applied to the quaternions as loaded: no transposes of
// inputs or output, and no quaternion held in registers across the series. Otherwise through
// lanes (load_quats).
template <class S, class Series, int W, bool NonTemporal>
QV_SIMD_INLINE void slerp_vectors(const typename S::T* a, const typename S::T* b, const typename S::T* t,
                                  typename S::T* out, bool shortest, unsigned (&outside)[W]) {
  constexpr std::size_t L = S::kLanes;
  using V = typename S::V;
  if constexpr (kHasAosSlerp<S>) {
    V d[W], s[W], alpha[W], beta[W];
    typename S::M range[W];
#pragma GCC unroll 8
    for (int k = 0; k < W; ++k) d[k] = S::dot_quats(a + 4 * k * L, b + 4 * k * L), s[k] = S::load_dot_order(t + k * L);
    slerp_coefficients<S, Series, W>(d, s, shortest, alpha, beta, range);
#pragma GCC unroll 8
    for (int k = 0; k < W; ++k) {
      S::template combine_quats<NonTemporal>(out + 4 * k * L, a + 4 * k * L, b + 4 * k * L, alpha[k], beta[k]);
      outside[k] = S::dot_order_bits(range[k]);
    }
  } else {
    Lanes4<S> qa[W], qb[W], q[W];
    V s[W];
#pragma GCC unroll 8
    for (int k = 0; k < W; ++k)
      qa[k] = load_lanes4<S>(a + 4 * k * L), qb[k] = load_lanes4<S>(b + 4 * k * L), s[k] = S::load(t + k * L);
    slerp_lanes<S, Series, W>(qa, qb, s, shortest, q, outside);
#pragma GCC unroll 8
    for (int k = 0; k < W; ++k) S::template store_quats<NonTemporal>(out + 4 * k * L, q[k].w, q[k].x, q[k].y, q[k].z);
  }
}

// How many vectors a block of slerp_block takes on S: S::kSlerpBlockVectors where it says, else 0
// (no blocks).
template <class S>
constexpr int slerp_block_vectors() {
  if constexpr (requires { S::kSlerpBlockVectors; })
    return S::kSlerpBlockVectors;
  else
    return 0;
}

// K vectors of slerps (K·kLanes consecutive elements, from element `first` of the batch) by the
// uncut half-angle series, in two passes over the block on the array-of-structures primitives:
// the first takes each vector's dot products, fallback marks, y and 1/(2 cos φ) (its square root
// and division) into buffers; the second runs the series U vectors at a time on them and forms
// αa + βb on the quaternions as stored. Each pass's dependency chains are shorter than a whole
// slerp's and fewer values are live through the series, so that on sixteen vector registers
// (AVX2) fewer are spilled and more vectors are in flight. The same operations and roundings as
// slerp_vectors, so the same results (BatchTest.ResultsDoNotDependOnTheBatchLength).
template <class S, class Series, int K, int U>
QV_SIMD_INLINE void slerp_block(const typename S::T* a, const typename S::T* b, const typename S::T* t,
                                typename S::T* out, bool shortest, std::uint64_t* fallback, std::size_t first) {
  static_assert(Series::kCuts == 0 && K % U == 0, "blocks take the uncut series, U vectors at a time");
  using V = typename S::V;
  using T = typename S::T;
  constexpr std::size_t L = S::kLanes;
  alignas(64) T y_of[K * L], inv_of[K * L], dot_of[K * L];
#pragma GCC unroll 2
  for (int k = 0; k < K; ++k) {
    const V d = S::dot_quats(a + 4 * k * L, b + 4 * k * L);
    typename S::M outside;
    const V c = arc_cos_in_reach<S>(d, S::load_dot_order(t + k * L), shortest, outside);
    V y, inv;
    half_angle_setup<S>(c, y, inv);
    S::store(y_of + k * L, y), S::store(inv_of + k * L, inv), S::store(dot_of + k * L, d);
    mark_lanes(fallback, first + k * L, S::dot_order_bits(outside), L);
  }
  for (int k = 0; k < K; k += U) {
    V s[U], y[U], inv[U], c0[U], c1[U];
#pragma GCC unroll 8
    for (int j = 0; j < U; ++j)
      s[j] = S::load_dot_order(t + (k + j) * L), y[j] = S::load(y_of + (k + j) * L), inv[j] = S::load(inv_of + (k + j) * L);
    half_angle_series<S, Series, U>(s, y, inv, c0, c1);
#pragma GCC unroll 8
    for (int j = 0; j < U; ++j) {
      const std::size_t e = 4 * (k + j) * L;
      const V beta = shortest ? S::negate_where_negative(c1[j], S::load(dot_of + (k + j) * L)) : c1[j];
      S::template combine_quats<false>(out + e, a + e, b + e, c0[j], beta);
    }
  }
}

// out[i] = slerp(a[i], b[i], t[i]) for n elements (quaternions as 4 scalars each); the elements
// left for the scalar slerp are marked in the bitmap `fallback`. In cache, blocks of
// slerp_block first where the vector struct asks for them (AVX2); then four vectors a step, then
// one; partial vectors (the tail, and with non-temporal stores the head up to the first aligned
// element) run on padded copies. Stream is for batches far larger than the caches: the inputs
// are prefetched, and with NonTemporal the output is written with non-temporal stores (no read
// of the lines written; off when out is not aligned to whole elements): the double kernels do,
// the float ones keep plain stores, which were the faster on the processors measured
// (docs/performance.md).
template <class S, class Series, bool Stream, bool NonTemporal = Stream>
QV_SIMD_INLINE void slerp_span(const typename S::T* a, const typename S::T* b, const typename S::T* t,
                               typename S::T* out, std::size_t n, bool shortest, std::uint64_t* fallback) {
  using T = typename S::T;
  constexpr std::size_t L = S::kLanes;
  // Streaming on 16 lanes: one vector a step keeps the next loads in the window; on 8 lanes four,
  // as in cache (one 8-lane vector a step leaves the series' chains too short to hide their latency).
  constexpr int U = Stream && L >= 16 ? 1 : 4;
  clear_marks(fallback, n);
  // One vector from pa, pb, pt into po, its first `count` lanes marked from element `first` on.
  auto one_vector = [&](const T* pa, const T* pb, const T* pt, T* po, std::size_t first, std::size_t count) {
    unsigned bits[1];
    slerp_vectors<S, Series, 1, false>(pa, pb, pt, po, shortest, bits);
    mark_lanes(fallback, first, bits[0], count);
  };
  auto padded = [&](std::size_t i, std::size_t count) {
    T pa[4 * L], pb[4 * L], pt[L], po[4 * L];
    for (std::size_t j = 0; j < 4 * L; ++j) pa[j] = pb[j] = (j % 4 == 0) ? T(1) : T(0);
    for (std::size_t j = 0; j < L; ++j) pt[j] = T(0);
    for (std::size_t j = 0; j < 4 * count; ++j) pa[j] = a[4 * i + j], pb[j] = b[4 * i + j];
    for (std::size_t j = 0; j < count; ++j) pt[j] = t[i + j];
    one_vector(pa, pb, pt, po, i, count);
    for (std::size_t j = 0; j < 4 * count; ++j) out[4 * i + j] = po[j];
  };
  std::size_t i = 0;
  bool stream = false;
  if constexpr (Stream && NonTemporal && S::kStreamAlign > 0) {
    const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(out), element = 4 * sizeof(T);
    if (address % element == 0) {
      const std::size_t head = ((S::kStreamAlign - address % S::kStreamAlign) % S::kStreamAlign) / element;
      if (head > 0 && head < n) padded(0, head), i = head;
      stream = head < n;
    }
  }
  // In cache, where the vector struct asks for them, blocks of two passes first (slerp_block).
  constexpr int kBlock = !Stream && kHasAosSlerp<S> && Series::kCuts == 0 ? slerp_block_vectors<S>() : 0;
  if constexpr (kBlock > 0) {
    for (; i + kBlock * L <= n; i += kBlock * L)
      slerp_block<S, Series, kBlock, U>(a + 4 * i, b + 4 * i, t + i, out + 4 * i, shortest, fallback, i);
  }
  for (; i + U * L <= n; i += U * L) {
    unsigned bits[U];
    if constexpr (Stream) {
      // Streaming from memory: ask for the inputs kAhead elements on early, so that the misses
      // overlap the arithmetic of the elements before them (by address: a prefetch past the end
      // of the batch is harmless, a pointer there would not be).
      constexpr std::size_t kAhead = 256, kLine = 64;
      const std::uintptr_t pa = reinterpret_cast<std::uintptr_t>(a + 4 * i) + 4 * kAhead * sizeof(T),
                           pb = reinterpret_cast<std::uintptr_t>(b + 4 * i) + 4 * kAhead * sizeof(T),
                           pt = reinterpret_cast<std::uintptr_t>(t + i) + kAhead * sizeof(T);
#pragma GCC unroll 16
      for (std::size_t j = 0; j < 4 * U * L * sizeof(T); j += kLine) {
        __builtin_prefetch(reinterpret_cast<const void*>(pa + j));
        __builtin_prefetch(reinterpret_cast<const void*>(pb + j));
      }
#pragma GCC unroll 8
      for (std::size_t j = 0; j < U * L * sizeof(T); j += kLine)
        __builtin_prefetch(reinterpret_cast<const void*>(pt + j));
      if (stream)
        slerp_vectors<S, Series, U, true>(a + 4 * i, b + 4 * i, t + i, out + 4 * i, shortest, bits);
      else
        slerp_vectors<S, Series, U, false>(a + 4 * i, b + 4 * i, t + i, out + 4 * i, shortest, bits);
    } else {
      slerp_vectors<S, Series, U, false>(a + 4 * i, b + 4 * i, t + i, out + 4 * i, shortest, bits);
    }
#pragma GCC unroll 8
    for (int k = 0; k < U; ++k) mark_lanes(fallback, i + k * L, bits[k], L);
  }
  if (stream) S::stream_fence();
  for (; i + L <= n; i += L) one_vector(a + 4 * i, b + 4 * i, t + i, out + 4 * i, i, L);
  if (i < n) padded(i, n - i);
}

// out[i] = rotate(q[i], v[i]) for n elements, quaternions as 4 scalars and vectors as 3: quat.hpp's
// rotate lane by lane (on w = v/8: t = 2 u⃗ × w, taken as u⃗ × (v/4), then (w + q0 t + u⃗ × t)·8,
// so that its range holds here too), the vectors read and written as triples by load_vec3s /
// store_vec3s. The tail runs on padded copies.
template <class S>
QV_SIMD_INLINE void rotate_span(const typename S::T* q, const typename S::T* v, typename S::T* out, std::size_t n) {
  using T = typename S::T;
  using V = typename S::V;
  constexpr std::size_t L = S::kLanes;
  const V eighth = S::set1(T(0.125)), quarter = S::set1(T(0.25)), eight = S::set1(T(8));
  auto one_vector = [&](const T* pq, const T* pv, T* po) {
    V qw, ux, uy, uz, vx, vy, vz;
    S::load_quats(pq, qw, ux, uy, uz);
    S::load_vec3s(pv, vx, vy, vz);
    const V wx = vx * eighth, wy = vy * eighth, wz = vz * eighth;
    const V hx = vx * quarter, hy = vy * quarter, hz = vz * quarter;
    const V tx = S::fms(uy, hz, uz * hy), ty = S::fms(uz, hx, ux * hz), tz = S::fms(ux, hy, uy * hx);
    const V rx = S::fma(qw, tx, wx) + S::fms(uy, tz, uz * ty), ry = S::fma(qw, ty, wy) + S::fms(uz, tx, ux * tz),
            rz = S::fma(qw, tz, wz) + S::fms(ux, ty, uy * tx);
    S::store_vec3s(po, rx * eight, ry * eight, rz * eight);
  };
  std::size_t i = 0;
  for (; i + L <= n; i += L) one_vector(q + 4 * i, v + 3 * i, out + 3 * i);
  if (i < n) {
    T pq[4 * L], pv[3 * L], po[3 * L];
    for (std::size_t j = 0; j < 4 * L; ++j) pq[j] = (j % 4 == 0) ? T(1) : T(0);
    for (std::size_t j = 0; j < 3 * L; ++j) pv[j] = T(0);
    for (std::size_t j = 0; j < 4 * (n - i); ++j) pq[j] = q[4 * i + j];
    for (std::size_t j = 0; j < 3 * (n - i); ++j) pv[j] = v[3 * i + j];
    one_vector(pq, pv, po);
    for (std::size_t j = 0; j < 3 * (n - i); ++j) out[3 * i + j] = po[j];
  }
}
