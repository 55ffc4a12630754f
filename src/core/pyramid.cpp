#include "quatviz/core/pyramid.hpp"

#include <array>
#include <vector>

namespace qv {

namespace {

// L(a, b, f) = a + f (b − a) on jets, by the product rule.
template <class T>
Jet<T> lerp_jet(const Jet<T>& a, const Jet<T>& b, const Jet<T>& f) noexcept {
  const T dv = b.v - a.v, d1 = b.d1 - a.d1, d2 = b.d2 - a.d2;
  return Jet<T>{a.v + f.v * dv, a.d1 + f.d1 * dv + f.v * d1, a.d2 + f.d2 * dv + T(2) * f.d1 * d1 + f.v * d2};
}

// Node j of a level as a vector of m weight jets, stored at [j m, (j + 1) m).
template <class T>
void lerp_weights(const Jet<T>* a, const Jet<T>* b, const Jet<T>& f, std::size_t m, Jet<T>* out) noexcept {
  for (std::size_t i = 0; i < m; ++i) out[i] = lerp_jet(a[i], b[i], f);
}

}  // namespace

template <class T>
void pyramid_weights(const Pyramid<T>& pyramid, T s, std::span<Jet<T>> out) {
  const std::size_t m = pyramid.point_count();
  if (out.size() != m)
    throw Error("pyramid_weights: the output needs " + std::to_string(m) + " weights, got " + std::to_string(out.size()));
  auto f_jet = [&](int level, int j) {
    const auto n = pyramid.node(level, j);
    const T inv = T(1) / (n.b - n.a);
    return Jet<T>{(s - n.a) * inv, inv, T(0)};
  };
  // Cubic segments (the common case) work in a stack buffer; higher degrees allocate.
  std::array<Jet<T>, 16> small{};
  std::vector<Jet<T>> large;
  Jet<T>* level = small.data();
  if (m > 4) {
    large.resize(m * m);
    level = large.data();
  }
  for (std::size_t j = 0; j < m; ++j) level[j * m + j] = Jet<T>{T(1), T(0), T(0)};
  if (pyramid.kind() == Pyramid<T>::Kind::kSquad) {
    const Jet<T> t = f_jet(1, 0);
    const Jet<T> g{T(2) * t.v * (T(1) - t.v), T(2) * (T(1) - T(2) * t.v) * t.d1, T(-4) * t.d1 * t.d1};
    std::array<Jet<T>, 4> a, b;
    lerp_weights(&level[0], &level[3 * m], t, m, a.data());
    lerp_weights(&level[1 * m], &level[2 * m], t, m, b.data());
    lerp_weights(a.data(), b.data(), g, m, out.data());
    return;
  }
  const int degree = pyramid.degree();
  for (int r = 1; r <= degree; ++r)
    for (int j = 0; j <= degree - r; ++j)
      lerp_weights(&level[std::size_t(j) * m], &level[std::size_t(j + 1) * m], f_jet(r, j), m,
                   &level[std::size_t(j) * m]);
  for (std::size_t i = 0; i < m; ++i) out[i] = level[i];
}

template void pyramid_weights(const Pyramid<float>&, float, std::span<Jet<float>>);
template void pyramid_weights(const Pyramid<double>&, double, std::span<Jet<double>>);
template void pyramid_weights(const Pyramid<long double>&, long double, std::span<Jet<long double>>);

}  // namespace qv
