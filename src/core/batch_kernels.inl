// The batched kernels, written once over a vector struct S of batch_simd.hpp. batch.cpp includes
// this file once per instruction set, inside that set's namespace and a region compiled for it,
// after `using F = <its float struct>; using D = <its double struct>;` — so there is no include
// guard, and nothing here may be used from outside the region but the Entry struct at the end.
// One file over 600 lines because every kernel must be compiled once per instruction set from
// this one include.

// The scale μ of the series' last term that minimizes its largest error over the pieces it is
// applied to (θ ≤ π/2 with no cut, ≤ π/4 after one, ≤ π/8 after two), found by a search over μ
// against long double (bench/eberly_mu.cpp prints this table); the errors in the comments are
// those maxima of |c − sin(tθ)/sin θ|, t in [0, 1]. No cut and 8 terms is Eberly's own μ (JGT 2011).
constexpr double eberly_mu(int splits, int terms) {
  if (splits == 0 && terms == 8) return 1.85298109240830;  // 1.9e-5
  if (splits == 1 && terms == 3) return 1.1351872;         // 6.2e-6
  if (splits == 1 && terms == 4) return 1.1421056;         // 6.5e-7
  if (splits == 1 && terms == 5) return 1.1468032;         // 7.2e-8
  if (splits == 1 && terms == 6) return 1.1502016;         // 8.3e-9
  if (splits == 2 && terms == 9) return 1.0364;            // 1.8e-17
  return 0.0;                                                // not searched: refused below
}

// cos(π/2^(k+1)): the largest piece the series takes after k cuts.
constexpr double kPieceCos[4] = {0.0, 0.70710678118654752440, 0.92387953251128675613, 0.98078528040323044913};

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

// Eberly's series for both coefficients at once: c1 = sin(sθ)/sin θ, c0 = sin((1−s)θ)/sin θ,
// from y = cos θ − 1: s·B₁ with B_i = 1 + b_i B_{i+1}, B_{N+1} = 1, b_i = (u_i s² − v_i) y,
// u_i = 1/(i(2i+1)), v_i = i/(2i+1), the last term scaled by μ (eberly_mu), which balances the
// truncation error over the angles the series sees. Since v_i = i² u_i, b_i = g_i (w − z_i) with
// w = s² y, z_i = i² y and g_i = u_i (μ u_N for the last); the Horner chain is run on
// E_i = k_i B_i, k_1 = 1, k_{i+1} = k_i g_i, which makes each step E_i = k_i + (w − z_i) E_{i+1}:
// a subtraction and a fused multiply-add a series, z_i shared by the two series (b_i as written
// takes two fused operations a series and a shared product). U independent vectors are stepped
// together so that their chains overlap in the pipeline.
template <class S, int Splits, int N, int U>
QV_SIMD_INLINE void eberly_coefficients(const typename S::V (&s)[U], const typename S::V (&xm1)[U],
                                        typename S::V (&c0)[U], typename S::V (&c1)[U]) {
  using T = typename S::T;
  using V = typename S::V;
  constexpr double kMu = eberly_mu(Splits, N);
  static_assert(kMu > 0, "no last-term scale searched for this (cuts, terms): run bench/eberly_mu.cpp");
  // k_i for i = 1 … N + 1 in double, each rounded once to T where it is used.
  constexpr auto k = [] {
    struct Scales {
      double v[N + 2];
    } out{};
    out.v[1] = 1.0;
    for (int i = 1; i <= N; ++i) out.v[i + 1] = out.v[i] * (i == N ? kMu : 1.0) / double(i * (2 * i + 1));
    return out;
  }();
  const V one = S::set1(T(1));
  V r[U], ws[U], wr[U], a[U], b[U];
#pragma GCC unroll 8
  for (int j = 0; j < U; ++j) {
    r[j] = one - s[j];
    ws[j] = (s[j] * s[j]) * xm1[j], wr[j] = (r[j] * r[j]) * xm1[j];
    a[j] = b[j] = S::set1(T(k.v[N + 1]));
  }
#pragma GCC unroll 16
  for (int i = N; i >= 1; --i) {
    const V ki = S::set1(T(k.v[i])), i2 = S::set1(T(i * i));
#pragma GCC unroll 8
    for (int j = 0; j < U; ++j) {
      const V z = i2 * xm1[j];
      b[j] = S::fma(ws[j] - z, b[j], ki);
      a[j] = S::fma(wr[j] - z, a[j], ki);
    }
  }
#pragma GCC unroll 8
  for (int j = 0; j < U; ++j) c1[j] = s[j] * b[j], c0[j] = r[j] * a[j];
}

// From h2 = (1 + cos φ)/2 = cos²(φ/2) ∈ [1/2, 1]: cos(φ/2) and 1/(2 cos(φ/2)), the scale of the
// midpoint (e₀ + e₁)/(2 cos(φ/2)). Where S::kCutBySqrt, one square root and one division (the
// divider runs beside the multiply-add pipes); else a reciprocal square root (S::rsqrt) and two
// products.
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

// The end of a one-cut slerp (the float modes): with Cut, the arc is cut at its midpoint
// m = inv·(a + b), inv = 1/(2 cos(θ/2)), and the series applied on the half holding s, whose
// coefficients on a and b are then, for the lower half [a, m], α = c0 + c1·inv, β = c1·inv and
// for the upper [m, b], α = c0·inv, β = c0·inv + c1; without, the series on the whole arc. Two
// instantiations rather than one body with selects, so that the uncut one (nearby keys: the
// curves' levels 2 and 3) keeps no cut state live across the series.
template <class S, int N, int U, bool Cut>
QV_SIMD_INLINE void slerp_one_cut(typename S::V (&s)[U], typename S::V (&c)[U], const typename S::V (&dot_ab)[U],
                                  bool shortest, typename S::V (&alpha_out)[U], typename S::V (&beta_out)[U]) {
  using T = typename S::T;
  using V = typename S::V;
  const V zero = S::set1(T(0)), one = S::set1(T(1)), half = S::set1(T(0.5));
  V xm1[U], c0[U], c1[U], cut_inv[U];
  typename S::M cut_lower[U];
  if constexpr (Cut) {
#pragma GCC unroll 8
    for (int k = 0; k < U; ++k) {
      half_angle<S>(S::fma(c[k], half, half), c[k], cut_inv[k]);
      cut_lower[k] = S::lt(s[k], half);
      s[k] = (s[k] + s[k]) - S::select(cut_lower[k], zero, one);
    }
  }
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) xm1[k] = c[k] - one;
  eberly_coefficients<S, 1, N, U>(s, xm1, c0, c1);
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) {
    V alpha = c0[k], beta = c1[k];
    if constexpr (Cut) {
      const V g = S::select(cut_lower[k], c1[k], c0[k]) * cut_inv[k];
      alpha = g + S::select(cut_lower[k], c0[k], zero);
      beta = g + S::select(cut_lower[k], zero, c1[k]);
    }
    if (shortest) beta = S::negate_where_negative(beta, dot_ab[k]);
    alpha_out[k] = alpha, beta_out[k] = beta;
  }
}

// U vectors of slerps by the polynomial: the arc from a to b (θ ≤ π/2 after the shortest-path
// flip) is cut at exact midpoints `Splits` times — m = (e₀ + e₁)/(2 cos(φ/2)) bisects an arc of
// angle φ, cos(φ/2) = sqrt((1 + cos φ)/2) — and the series of N terms is applied on the piece
// holding s. Pieces of θ/2 ≤ π/4 make 8 terms good to 1.4e-8, pieces of θ/4 ≤ π/8 make 10 terms
// good to 2e-17, over a whole quarter circle 8 terms are good to 1.9e-5 (measured in long
// double). The piece's end points are kept as their coefficients on a and b (e₀ = p₀₀a + p₀₁b,
// e₁ = p₁₀a + p₁₁b: four scalars a lane, not eight), so the result is one combination αa + βb:
// this computes α and β from the dot products a·b and s. Sets outside[k] on the lanes the series
// cannot do (a raw path across the equator, s outside [0, 1]).
template <class S, int Splits, int N, int U>
QV_SIMD_INLINE void slerp_coefficients(const typename S::V (&dot_ab)[U], typename S::V (&s)[U], bool shortest,
                                       typename S::V (&alpha)[U], typename S::V (&beta)[U],
                                       typename S::M (&outside)[U]) {
  using T = typename S::T;
  using V = typename S::V;
  const V zero = S::set1(T(0)), one = S::set1(T(1)), half = S::set1(T(0.5));
  V c[U];
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) {
    // The shortest path's flip of b is kept as the sign of b's coefficient (applied at the end).
    typename S::M out_of_range = S::lor(S::lt(s[k], zero), S::gt(s[k], one));
    V d = dot_ab[k];
    if (shortest) {
      d = S::abs(d);
    } else {
      out_of_range = S::lor(out_of_range, S::lt(d, zero));
    }
    outside[k] = out_of_range;
    c[k] = S::min(S::max(d, zero), one);  // cos of the current piece
  }
  // Once every lane's piece is within the series' reach (θ ≤ π/2^(Splits+1)), further cuts
  // change nothing but the rounding: stop (smooth curves' nearby keys rarely need one).
  const V reach = S::set1(T(kPieceCos[Splits]));
  if constexpr (Splits == 1) {
    if (any_lane_below<S, U>(c, reach)) {
      slerp_one_cut<S, N, U, true>(s, c, dot_ab, shortest, alpha, beta);
    } else {
      slerp_one_cut<S, N, U, false>(s, c, dot_ab, shortest, alpha, beta);
    }
  } else {
    V p00[U], p01[U], p10[U], p11[U], xm1[U], c0[U], c1[U];
#pragma GCC unroll 8
    for (int k = 0; k < U; ++k) p00[k] = one, p01[k] = zero, p10[k] = zero, p11[k] = one;
#pragma GCC unroll 8
    for (int split = 0; split < Splits; ++split) {
      if (!any_lane_below<S, U>(c, reach)) break;
#pragma GCC unroll 8
      for (int k = 0; k < U; ++k) {
        V inv;
        half_angle<S>(S::fma(c[k], half, half), c[k], inv);
        const V m0 = (p00[k] + p10[k]) * inv, m1 = (p01[k] + p11[k]) * inv;
        const typename S::M lower = S::lt(s[k], half);
        p00[k] = S::select(lower, p00[k], m0), p01[k] = S::select(lower, p01[k], m1);
        p10[k] = S::select(lower, m0, p10[k]), p11[k] = S::select(lower, m1, p11[k]);
        s[k] = (s[k] + s[k]) - S::select(lower, zero, one);
      }
    }
#pragma GCC unroll 8
    for (int k = 0; k < U; ++k) xm1[k] = c[k] - one;
    eberly_coefficients<S, Splits, N, U>(s, xm1, c0, c1);
#pragma GCC unroll 8
    for (int k = 0; k < U; ++k) {
      alpha[k] = S::fma(c1[k], p10[k], c0[k] * p00[k]);
      beta[k] = S::fma(c1[k], p11[k], c0[k] * p01[k]);
      if (shortest) beta[k] = S::negate_where_negative(beta[k], dot_ab[k]);
    }
  }
}

// U vectors of slerps of quaternions held as lanes (slerp_coefficients on their dot products,
// then αa + βb); outside[k] as there, read back as bits in array order.
template <class S, int Splits, int N, int U>
QV_SIMD_INLINE void slerp_lanes(const Lanes4<S> (&a)[U], const Lanes4<S> (&b)[U], typename S::V (&s)[U], bool shortest,
                                Lanes4<S> (&out)[U], unsigned (&outside)[U]) {
  typename S::V dot_ab[U], alpha[U], beta[U];
  typename S::M range[U];
#pragma GCC unroll 8
  for (int k = 0; k < U; ++k) dot_ab[k] = dot_lanes(a[k], b[k]);
  slerp_coefficients<S, Splits, N, U>(dot_ab, s, shortest, alpha, beta, range);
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
template <class S, int Splits, int N, int W, bool NonTemporal>
QV_SIMD_INLINE void slerp_vectors(const typename S::T* a, const typename S::T* b, const typename S::T* t,
                                  typename S::T* out, bool shortest, unsigned (&outside)[W]) {
  constexpr std::size_t L = S::kLanes;
  using V = typename S::V;
  if constexpr (kHasAosSlerp<S>) {
    V d[W], s[W], alpha[W], beta[W];
    typename S::M range[W];
#pragma GCC unroll 8
    for (int k = 0; k < W; ++k) d[k] = S::dot_quats(a + 4 * k * L, b + 4 * k * L), s[k] = S::load_dot_order(t + k * L);
    slerp_coefficients<S, Splits, N, W>(d, s, shortest, alpha, beta, range);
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
    slerp_lanes<S, Splits, N, W>(qa, qb, s, shortest, q, outside);
#pragma GCC unroll 8
    for (int k = 0; k < W; ++k) S::template store_quats<NonTemporal>(out + 4 * k * L, q[k].w, q[k].x, q[k].y, q[k].z);
  }
}

// out[i] = slerp(a[i], b[i], t[i]) for n elements (quaternions as 4 scalars each); the elements
// left for the scalar slerp are marked in the bitmap `fallback`. Four vectors a step, then one;
// partial vectors (the tail, and with non-temporal stores the head up to the first aligned
// element) run on padded copies. Stream is for batches far larger than the caches: the inputs
// are prefetched, and with NonTemporal the output is written with non-temporal stores (no read
// of the lines written; off when out is not aligned to whole elements): the double kernels do,
// the float ones keep plain stores, which were the faster on the processors measured
// (docs/performance.md).
template <class S, int Splits, int N, bool Stream, bool NonTemporal = Stream>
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
    slerp_vectors<S, Splits, N, 1, false>(pa, pb, pt, po, shortest, bits);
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
        slerp_vectors<S, Splits, N, U, true>(a + 4 * i, b + 4 * i, t + i, out + 4 * i, shortest, bits);
      else
        slerp_vectors<S, Splits, N, U, false>(a + 4 * i, b + 4 * i, t + i, out + 4 * i, shortest, bits);
    } else {
      slerp_vectors<S, Splits, N, U, false>(a + 4 * i, b + 4 * i, t + i, out + 4 * i, shortest, bits);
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
template <class S, int Splits, int N, int B>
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
  slerp_lanes<S, Splits, N, 2 * B>(a2, b2, s2, g.shortest, q2, bits2);
  Lanes4<S> a3[B], b3[B];
#pragma GCC unroll 8
  for (int v = 0; v < B; ++v) a3[v] = q2[2 * v], b3[v] = q2[2 * v + 1];
  slerp_lanes<S, Splits, N, B>(a3, b3, s3, g.shortest, result, bits3);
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

template <class S, int Splits, int N>
QV_SIMD_INLINE bool cubic_span(const kernels::CubicSegmentConstants<typename S::T>& g, const typename S::T* xs,
                               typename S::T* out, std::size_t n, std::uint64_t* fallback) {
  return segment_span<S, 2>(xs, out, n, fallback,
                            [&]<int W>(const typename S::V (&x)[W], Lanes4<S> (&q)[W], unsigned (&bits)[W])
                                __attribute__((always_inline)) {
                              cubic_vectors<S, Splits, N, W>(g, x, q, bits);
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

// The entry points batch.cpp dispatches to: exact float one cut and 6 terms, exact double two
// cuts and 9 terms, fast both one cut and 3 terms.
// The number of leading elements of x[0 … n) within [lo, hi] (NaN is not): a vector at a time,
// the first failing lane from the mask.
template <class S>
QV_SIMD_INLINE std::size_t run_length_within(const typename S::T* x, std::size_t n, typename S::T lo,
                                             typename S::T hi) {
  constexpr std::size_t L = S::kLanes;
  const typename S::V vlo = S::set1(lo), vhi = S::set1(hi);
  auto outside = [&](std::size_t at) {
    if constexpr (requires { S::lanes_outside(x, vlo, vhi); }) {
      return S::lanes_outside(x + at, vlo, vhi);
    } else {
      const typename S::V v = S::load(x + at);
      return S::bits(S::lor(S::unordered(v, v), S::lor(S::lt(v, vlo), S::gt(v, vhi))));
    }
  };
  std::size_t i = 0;
  // Two vectors a test: a sorted run is long, and its end is found once.
  for (; i + 2 * L <= n; i += 2 * L) {
    const unsigned a = outside(i), b = outside(i + L);
    if ((a | b) != 0) return i + std::size_t(a != 0 ? __builtin_ctz(a) : L + std::size_t(__builtin_ctz(b)));
  }
  for (; i + L <= n; i += L) {
    const unsigned out = outside(i);
    if (out != 0) return i + std::size_t(__builtin_ctz(out));
  }
  while (i < n && x[i] >= lo && x[i] <= hi) ++i;
  return i;
}

// The sorted sweep of sample_poly_sweep (batch.hpp): from segment k, runs of samples within a
// segment's run bounds, each through its fitted polynomial with no marks (the scan has found
// them within the segment, or past a clamped end, and not NaN); after
// a run the next sample is looked for in the neighbouring segments. Stops at a segment with no
// fit, a run shorter than min_run, or a sample in neither neighbour; returns the samples done.
template <class S>
QV_SIMD_INLINE std::size_t poly_sweep_runs(std::span<const kernels::PolySegmentConstants<typename S::T>> segments,
                                           std::size_t& k, const typename S::T* xs, typename S::T* out, std::size_t n,
                                           std::size_t min_run) {
  using T = typename S::T;
  auto holds = [&](std::size_t s, T x) { return x >= segments[s].run_lo && x <= segments[s].run_hi; };
  std::size_t i = 0;
  while (i < n && k < segments.size() && segments[k].degree != 0) {
    if (!holds(k, xs[i])) {
      if (k + 1 < segments.size() && holds(k + 1, xs[i])) {
        ++k;
      } else if (k > 0 && holds(k - 1, xs[i])) {
        --k;
      } else {
        break;
      }
      continue;
    }
    const kernels::PolySegmentConstants<T>& g = segments[k];
    const std::size_t m = 1 + run_length_within<S>(xs + i + 1, n - i - 1, g.run_lo, g.run_hi);
    if (m < min_run) break;
    poly_span_any<S>(g, xs + i, out + 4 * i, m);
    i += m;
  }
  return i;
}

struct Entry {
  static void slerp(const float* a, const float* b, const float* t, float* out, std::size_t n, bool shortest,
                    SlerpMode mode, bool stream, std::uint64_t* fallback) {
    if (mode == SlerpMode::kExact) {
      if (stream)
        slerp_span<F, 1, 6, true, false>(a, b, t, out, n, shortest, fallback);
      else
        slerp_span<F, 1, 6, false>(a, b, t, out, n, shortest, fallback);
    } else {
      if (stream)
        slerp_span<F, 1, 3, true, false>(a, b, t, out, n, shortest, fallback);
      else
        slerp_span<F, 1, 3, false>(a, b, t, out, n, shortest, fallback);
    }
  }
  static void slerp(const double* a, const double* b, const double* t, double* out, std::size_t n, bool shortest,
                    SlerpMode mode, bool stream, std::uint64_t* fallback) {
    if (mode == SlerpMode::kExact) {
      if (stream)
        slerp_span<D, 2, 9, true>(a, b, t, out, n, shortest, fallback);
      else
        slerp_span<D, 2, 9, false>(a, b, t, out, n, shortest, fallback);
    } else {
      if (stream)
        slerp_span<D, 1, 3, true>(a, b, t, out, n, shortest, fallback);
      else
        slerp_span<D, 1, 3, false>(a, b, t, out, n, shortest, fallback);
    }
  }
  static void rotate(const float* q, const float* v, float* out, std::size_t n) { rotate_span<F>(q, v, out, n); }
  // The cubic's exact float slerps take 5 terms (series error 7e-8): with the rounding of its three
  // levels that stays inside the curve's 1e-6 rad (tests), and a slerp's sixth term is 7 flops.
  static bool cubic(const kernels::CubicSegmentConstants<float>& g, const float* x, float* out, std::size_t n,
                    SlerpMode mode, std::uint64_t* fallback) {
    return mode == SlerpMode::kExact ? cubic_span<F, 1, 5>(g, x, out, n, fallback) : cubic_span<F, 1, 3>(g, x, out, n, fallback);
  }
  static bool cubic(const kernels::CubicSegmentConstants<double>& g, const double* x, double* out, std::size_t n,
                    SlerpMode mode, std::uint64_t* fallback) {
    return mode == SlerpMode::kExact ? cubic_span<D, 2, 9>(g, x, out, n, fallback) : cubic_span<D, 1, 3>(g, x, out, n, fallback);
  }
  static bool poly(const kernels::PolySegmentConstants<float>& g, const float* x, float* out, std::size_t n,
                   std::uint64_t* fallback) {
    poly_span_any<F>(g, x, out, n);
    return poly_marks<F>(g, x, n, fallback);
  }
  static std::size_t poly_sweep(std::span<const kernels::PolySegmentConstants<float>> segments, std::size_t& k,
                                const float* x, float* out, std::size_t n, std::size_t min_run) {
    return poly_sweep_runs<F>(segments, k, x, out, n, min_run);
  }
  static std::size_t poly_uniform_sweep(std::span<const kernels::PolySegmentConstants<float>> segments, std::size_t& k,
                                        double a, double h, std::size_t first, std::size_t last, float* out) {
    return poly_uniform_sweep_runs<F>(segments, k, a, h, first, last, out);
  }
  static std::size_t run_length(const float* x, std::size_t n, float lo, float hi) {
    return run_length_within<F>(x, n, lo, hi);
  }
  static std::size_t run_length(const double* x, std::size_t n, double lo, double hi) {
    return run_length_within<D>(x, n, lo, hi);
  }
  static bool exp(const kernels::ExpSegmentConstants<float>& g, const float* x, float* out, std::size_t n,
                  std::uint64_t* fallback) {
    return g.cumulative ? exp_span<F, true>(g, x, out, n, fallback) : exp_span<F, false>(g, x, out, n, fallback);
  }
  static bool exp(const kernels::ExpSegmentConstants<double>& g, const double* x, double* out, std::size_t n,
                  std::uint64_t* fallback) {
    return g.cumulative ? exp_span<D, true>(g, x, out, n, fallback) : exp_span<D, false>(g, x, out, n, fallback);
  }
};
