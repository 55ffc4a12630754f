// The batched kernels, written once over a vector struct S of batch_simd.hpp. batch.cpp includes
// this file once per instruction set, inside that set's namespace and a region compiled for it,
// after `using F = <its float struct>; using D = <its double struct>;` — so there is no include
// guard, and nothing here may be used from outside the region but the plain functions at the end.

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

template <class S>
QV_SIMD_INLINE Lanes4<S> select_lanes(typename S::M m, const Lanes4<S>& if_true, const Lanes4<S>& if_false) {
  return {S::select(m, if_true.w, if_false.w), S::select(m, if_true.x, if_false.x), S::select(m, if_true.y, if_false.y),
          S::select(m, if_true.z, if_false.z)};
}

// Eberly's series for both coefficients at once: c1 = sin(sθ)/sin θ, c0 = sin((1−s)θ)/sin θ,
// from xm1 = cos θ − 1: t(1 + b₁(1 + b₂(… (1 + b_N)))), b_i = (u_i t² − v_i)(cos θ − 1),
// u_i = 1/(i(2i+1)), v_i = i/(2i+1); with N = 8 the last term is scaled by Eberly's
// μ = 1.85298109240830, which balances the truncation error. The products u_i·xm1, v_i·xm1 are
// shared by the two series.
template <class S, int N>
QV_SIMD_INLINE void eberly_coefficients(typename S::V s, typename S::V xm1, typename S::V& c0, typename S::V& c1) {
  using T = typename S::T;
  using V = typename S::V;
  const V one = S::set1(T(1));
  const V r = one - s;
  const V s2 = s * s, r2 = r * r;
  V a = one, b = one;
#pragma GCC unroll 16
  for (int i = N; i >= 1; --i) {
    const T scale = (N == 8 && i == N) ? T(1.85298109240830) : T(1);
    const V u = S::set1(scale / T(i * (2 * i + 1))) * xm1;
    const V v = S::set1(scale * T(i) / T(2 * i + 1)) * xm1;
    b = S::fma(S::fms(u, s2, v), b, one);
    a = S::fma(S::fms(u, r2, v), a, one);
  }
  c1 = s * b;
  c0 = r * a;
}

// One vector of slerps by the polynomial: the arc from a to b (θ ≤ π/2 after the shortest-path
// flip) is cut at exact midpoints `Splits` times — m = (e₀ + e₁)/(2 cos(φ/2)) bisects an arc of
// angle φ, cos(φ/2) = sqrt((1 + cos φ)/2) — and the series of N terms is applied on the piece
// holding s. Pieces of θ/2 ≤ π/4 make 8 terms good to 1.4e-8, pieces of θ/4 ≤ π/8 make 10 terms
// good to 2e-17, over a whole quarter circle 8 terms are good to 1.9e-5 (measured in long
// double). Returns the lanes the series cannot do: a raw path across the equator, s outside [0, 1].
template <class S, int Splits, int N>
QV_SIMD_INLINE typename S::M slerp_lanes(Lanes4<S> a, Lanes4<S> b, typename S::V s, bool shortest, Lanes4<S>& out) {
  using T = typename S::T;
  using V = typename S::V;
  const V zero = S::set1(T(0)), one = S::set1(T(1)), half = S::set1(T(0.5));
  V d = dot_lanes(a, b);
  typename S::M outside = S::lor(S::lt(s, zero), S::gt(s, one));
  if (shortest) {
    b = {S::negate_where_negative(b.w, d), S::negate_where_negative(b.x, d), S::negate_where_negative(b.y, d),
         S::negate_where_negative(b.z, d)};
    d = S::abs(d);
  } else {
    outside = S::lor(outside, S::lt(d, zero));
  }
  V c = S::min(S::max(d, zero), one);  // cos of the current piece
#pragma GCC unroll 4
  for (int k = 0; k < Splits; ++k) {
    const V h2 = S::fma(c, half, half);
    const V inv_half_angle_cos = S::rsqrt(h2);
    c = h2 * inv_half_angle_cos;
    const V inv = inv_half_angle_cos * half;
    const Lanes4<S> m{(a.w + b.w) * inv, (a.x + b.x) * inv, (a.y + b.y) * inv, (a.z + b.z) * inv};
    const typename S::M lower = S::lt(s, half);
    a = select_lanes<S>(lower, a, m);
    b = select_lanes<S>(lower, m, b);
    s = (s + s) - S::select(lower, zero, one);
  }
  V c0, c1;
  eberly_coefficients<S, N>(s, c - one, c0, c1);
  out = combine_lanes<S>(c0, a, c1, b);
  return outside;
}

// out[i] = slerp(a[i], b[i], t[i]) for n elements (quaternions as 4 scalars each); bit j of
// fallback[v] set marks element v·kLanes + j for the scalar slerp. A last partial vector runs on
// padded copies.
template <class S, int Splits, int N>
QV_SIMD_INLINE void slerp_span(const typename S::T* a, const typename S::T* b, const typename S::T* t,
                               typename S::T* out, std::size_t n, bool shortest, std::uint32_t* fallback) {
  using T = typename S::T;
  constexpr std::size_t L = S::kLanes;
  std::size_t i = 0;
  for (; i + L <= n; i += L) {
    Lanes4<S> q;
    const auto m = slerp_lanes<S, Splits, N>(load_lanes4<S>(a + 4 * i), load_lanes4<S>(b + 4 * i), S::load(t + i),
                                             shortest, q);
    store_lanes4<S>(out + 4 * i, q);
    fallback[i / L] = S::bits(m);
  }
  if (i < n) {
    T pa[4 * L], pb[4 * L], pt[L], po[4 * L];
    for (std::size_t j = 0; j < 4 * L; ++j) pa[j] = pb[j] = (j % 4 == 0) ? T(1) : T(0);
    for (std::size_t j = 0; j < L; ++j) pt[j] = T(0);
    for (std::size_t j = 0; j < 4 * (n - i); ++j) pa[j] = a[4 * i + j], pb[j] = b[4 * i + j];
    for (std::size_t j = 0; j < n - i; ++j) pt[j] = t[i + j];
    Lanes4<S> q;
    const auto m = slerp_lanes<S, Splits, N>(load_lanes4<S>(pa), load_lanes4<S>(pb), S::load(pt), shortest, q);
    store_lanes4<S>(po, q);
    for (std::size_t j = 0; j < 4 * (n - i); ++j) out[4 * i + j] = po[j];
    fallback[i / L] = S::bits(m) & ((1u << (n - i)) - 1u);
  }
}

// The entry points batch.cpp dispatches to: exact float one split and 8 terms, exact double two
// splits and 10 terms, fast both no split and 8 terms.
void slerp_exact(const float* a, const float* b, const float* t, float* out, std::size_t n, bool shortest,
                        std::uint32_t* fallback) {
  slerp_span<F, 1, 8>(a, b, t, out, n, shortest, fallback);
}
void slerp_fast(const float* a, const float* b, const float* t, float* out, std::size_t n, bool shortest,
                       std::uint32_t* fallback) {
  slerp_span<F, 0, 8>(a, b, t, out, n, shortest, fallback);
}
void slerp_exact(const double* a, const double* b, const double* t, double* out, std::size_t n, bool shortest,
                        std::uint32_t* fallback) {
  slerp_span<D, 2, 10>(a, b, t, out, n, shortest, fallback);
}
void slerp_fast(const double* a, const double* b, const double* t, double* out, std::size_t n, bool shortest,
                       std::uint32_t* fallback) {
  slerp_span<D, 0, 8>(a, b, t, out, n, shortest, fallback);
}
constexpr std::size_t kFloatLanes = F::kLanes;
constexpr std::size_t kDoubleLanes = D::kLanes;
