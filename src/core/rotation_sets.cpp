#include "quatviz/core/rotation_sets.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/error.hpp"

namespace qv {

namespace {

using Matrix4 = std::array<std::array<double, 4>, 4>;

// The eigenvalues (descending) and unit eigenvectors (columns of `vectors`, in the same order)
// of a symmetric 4×4 matrix, by cyclic Jacobi rotations until the off-diagonal part is below
// round-off of the diagonal (Golub and Van Loan, §8.5): quadratic convergence, a few sweeps.
struct SymmetricEigen {
  std::array<double, 4> values{};
  Matrix4 vectors{};
};

SymmetricEigen symmetric_eigen(Matrix4 a) {
  SymmetricEigen r;
  for (int i = 0; i < 4; ++i) r.vectors[i][i] = 1;
  for (int sweep = 0; sweep < 64; ++sweep) {
    double off = 0, diag = 0;
    for (int i = 0; i < 4; ++i) {
      diag += a[i][i] * a[i][i];
      for (int j = i + 1; j < 4; ++j) off += a[i][j] * a[i][j];
    }
    if (off <= 1e-36 * diag || off == 0) break;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 4; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {
          const double vkp = r.vectors[k][p], vkq = r.vectors[k][q];
          r.vectors[k][p] = c * vkp - s * vkq;
          r.vectors[k][q] = s * vkp + c * vkq;
        }
      }
  }
  std::array<int, 4> order{0, 1, 2, 3};
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (a[order[j]][order[j]] > a[order[i]][order[i]]) std::swap(order[i], order[j]);
  SymmetricEigen sorted;
  for (int j = 0; j < 4; ++j) {
    sorted.values[j] = a[order[j]][order[j]];
    for (int k = 0; k < 4; ++k) sorted.vectors[k][j] = r.vectors[k][order[j]];
  }
  return sorted;
}

Quat<double> largest_eigenvector(const SymmetricEigen& e) {
  return canonicalize(normalized(Quat<double>{e.vectors[0][0], e.vectors[1][0], e.vectors[2][0], e.vectors[3][0]}));
}

// The weights as doubles (all 1 when empty), checked: one per item, finite, ≥ 0, not all 0.
template <class T>
std::vector<double> checked_weights(std::span<const T> weights, std::size_t count, const char* function) {
  std::vector<double> w(count, 1.0);
  if (weights.empty()) return w;
  if (weights.size() != count)
    throw Error(std::string(function) + ": " + std::to_string(weights.size()) + " weights for " + std::to_string(count) +
                " items: give one weight each, or none");
  double total = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double v = double(weights[i]);
    if (!std::isfinite(v) || v < 0)
      throw Error(std::string(function) + ": weight " + std::to_string(i) + " is " + detail::format_number(v) +
                  " (weights are finite and >= 0)");
    w[i] = v;
    total += v;
  }
  if (!(total > 0)) throw Error(std::string(function) + ": every weight is 0");
  return w;
}

template <class T>
Vec3<double> widened(const Vec3<T>& v) {
  return Vec3<double>{{double(v[0]), double(v[1]), double(v[2])}};
}

// The shortest arc from unit u to unit v; a half turn about an axis perpendicular to u when
// they are opposite.
Quat<double> shortest_arc(const Vec3<double>& u, const Vec3<double>& v) {
  const double c = dot(u, v);
  if (c < -1 + 1e-15) {
    const Vec3<double> trial = std::abs(u[0]) < 0.9 ? Vec3<double>{{1, 0, 0}} : Vec3<double>{{0, 1, 0}};
    return Quat<double>::from_scalar_vector(0, normalized(cross(u, trial)));
  }
  return canonicalize(normalized(Quat<double>::from_scalar_vector(1 + c, cross(u, v))));
}

}  // namespace

Quat<double> RandomRotations::next() noexcept {
  const double u1 = uniform(), u2 = uniform(), u3 = uniform();
  constexpr double kTwoPi = 2 * std::numbers::pi;
  const double r1 = std::sqrt(1 - u1), r2 = std::sqrt(u1);
  return Quat<double>{r2 * std::cos(kTwoPi * u3), r1 * std::sin(kTwoPi * u2), r1 * std::cos(kTwoPi * u2),
                      r2 * std::sin(kTwoPi * u3)};
}

double RandomRotations::uniform() noexcept {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * 0x1.0p-53;
}

void ChordalMean::add(const Quat<double>& q, double weight) {
  const bool finite = std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
  if (!finite || !(norm(q) > 0))
    throw Error("rotation_mean: rotation " + std::to_string(count_) + " " + to_string(q) + " is zero or not finite");
  if (!std::isfinite(weight) || weight < 0)
    throw Error("rotation_mean: weight " + std::to_string(count_) + " is " + detail::format_number(weight) +
                " (weights are finite and >= 0)");
  const Quat<double> u = normalized(q);  // any scale: |q| may overflow or be subnormal
  const double c[4] = {u.w, u.x, u.y, u.z};
  for (int r = 0; r < 4; ++r)
    for (int s = 0; s < 4; ++s) m_[r][s] += weight * c[r] * c[s];
  total_ += weight;
  ++count_;
}

Quat<double> ChordalMean::mean() const {
  if (count_ == 0) throw Error("rotation_mean: no rotations to average");
  if (!(total_ > 0)) throw Error("rotation_mean: every weight is 0");
  Matrix4 m{};
  for (int r = 0; r < 4; ++r)
    for (int s = 0; s < 4; ++s) m[r][s] = m_[r][s];
  const SymmetricEigen e = symmetric_eigen(m);
  if (e.values[0] - e.values[1] <= 1e-10 * (std::abs(e.values[0]) + std::abs(e.values[1])))
    throw Error("rotation_mean: the mean is not unique (the rotations are spread so that two directions of S^3 "
                "average alike, as two rotations a half turn apart do)");
  return largest_eigenvector(e);
}

template <class T>
Quat<T> rotation_mean(std::span<const Quat<T>> rotations, std::span<const T> weights) {
  if (!weights.empty() && weights.size() != rotations.size())
    throw Error("rotation_mean: " + std::to_string(weights.size()) + " weights for " + std::to_string(rotations.size()) +
                " items: give one weight each, or none");
  ChordalMean mean;
  for (std::size_t i = 0; i < rotations.size(); ++i)
    mean.add(quat_cast<double>(rotations[i]), weights.empty() ? 1.0 : double(weights[i]));
  return quat_cast<T>(mean.mean());
}

// The exponent e of the largest |component| over vs (0 when all are zero): scaling by 2^-e is
// exact and brings that component into [1, 2).
template <class V>
int largest_exponent(const V& vs) {
  double m = 0;
  for (const auto& v : vs)
    for (std::size_t k = 0; k < 3; ++k) m = std::max(m, std::abs(double(v[k])));
  return m > 0 ? std::ilogb(m) : 0;
}

Vec3<double> scaled(const Vec3<double>& v, int e) { return detail::scaled_by_power_of_two(v, -e); }

// The direction of a non-zero v of any magnitude.
Vec3<double> direction(const Vec3<double>& v) {
  return normalized(scaled(v, largest_exponent(std::array<Vec3<double>, 1>{v})));
}

template <class T>
VectorAlignment<T> align_vectors(std::span<const Vec3<T>> a, std::span<const Vec3<T>> b, std::span<const T> weights) {
  if (a.size() != b.size())
    throw Error("align_vectors: " + std::to_string(a.size()) + " vectors a but " + std::to_string(b.size()) +
                " vectors b: give them in pairs");
  if (a.empty()) throw Error("align_vectors: no vector pairs to align");
  std::vector<double> w = checked_weights(weights, a.size(), "align_vectors");
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const Vec3<T>* v : {&a[i], &b[i]}) {
      if (!std::isfinite((*v)[0]) || !std::isfinite((*v)[1]) || !std::isfinite((*v)[2]))
        throw Error("align_vectors: pair " + std::to_string(i) + " has a component that is NaN or infinite");
      if ((*v)[0] == T(0) && (*v)[1] == T(0) && (*v)[2] == T(0))
        throw Error("align_vectors: pair " + std::to_string(i) + " has a zero vector, which has no direction to align");
    }
  }
  // The best rotation maximizes Σ wᵢ aᵢ·R bᵢ, which scaling all a's, all b's or all weights by a
  // positive factor does not change: each is scaled by the power of two (exact) that brings its
  // largest component into [1, 2), so that no product below underflows or overflows; the
  // residuals are scaled back at the end.
  const int ea = largest_exponent(a), eb = largest_exponent(b);
  double w_max = 0;
  for (double v : w) w_max = std::max(w_max, v);
  const int ew = std::ilogb(w_max);
  for (double& v : w) v = std::scalbn(v, -ew);
  std::vector<Vec3<double>> as(a.size()), bs(b.size());
  for (std::size_t i = 0; i < a.size(); ++i) as[i] = scaled(widened(a[i]), ea), bs[i] = scaled(widened(b[i]), eb);
  std::array<std::array<double, 3>, 3> s{};
  std::size_t first = a.size();
  Vec3<double> u{};  // the direction of the first weighted b
  bool parallel = true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s[r][c] += w[i] * bs[i][r] * as[i][c];
    if (w[i] > 0) {
      if (first == a.size()) {
        first = i;
        u = direction(widened(b[i]));
      } else {
        parallel = parallel && norm(cross(u, direction(widened(b[i])))) <= 1e-10;
      }
    }
  }
  Quat<double> q;
  if (parallel) {
    // Rotations about the common line are free: R b̂ must point along d = Σ wᵢ (bᵢ·b̂) aᵢ.
    Vec3<double> d{};
    for (std::size_t i = 0; i < a.size(); ++i) d = d + as[i] * (w[i] * dot(bs[i], u));
    if (!(stable_norm(d) > 0))
      throw Error("align_vectors: the a vectors cancel out, so no rotation aligns the sets better than another");
    q = shortest_arc(u, direction(d));
  } else {
    const double sxx = s[0][0], sxy = s[0][1], sxz = s[0][2], syx = s[1][0], syy = s[1][1], syz = s[1][2],
                 szx = s[2][0], szy = s[2][1], szz = s[2][2];
    const Matrix4 n{{{sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
                     {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
                     {szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy},
                     {sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz}}};
    const SymmetricEigen e = symmetric_eigen(n);
    if (e.values[0] - e.values[1] <= 1e-10 * (std::abs(e.values[0]) + std::abs(e.values[1])))
      throw Error("align_vectors: the vectors do not determine the rotation (two rotations align them equally well)");
    q = largest_eigenvector(e);
  }
  VectorAlignment<T> r;
  r.rotation = quat_cast<T>(q);
  // The residuals at the inputs' own scale, halved (a − R b cannot overflow then) and scaled by
  // their largest component's exponent before squaring; Σ wᵢ |dᵢ|² = 4 · 2^(2g + ew) Σ w'ᵢ |d'ᵢ|².
  std::vector<Vec3<double>> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = widened(a[i]) * 0.5 - rotate(q, widened(b[i]) * 0.5);
  const int g = largest_exponent(d);
  double sum = 0, total = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec3<double> di = scaled(d[i], g);
    sum += w[i] * dot(di, di);
    total += w[i];
  }
  // √(4 · 2^(2g + ew) · sum): an odd ew leaves a factor √2.
  const int half = ew >= 0 ? ew / 2 : -((1 - ew) / 2);
  const double odd = ew - 2 * half == 1 ? std::numbers::sqrt2 : 1.0;
  const double rssd = std::scalbn(2 * std::sqrt(sum) * odd, g + half), rmsd = std::scalbn(2 * std::sqrt(sum / total), g);
  r.rssd = T(rssd);
  r.rmsd = T(rmsd);
  if (!std::isfinite(r.rssd) || !std::isfinite(r.rmsd))
    throw Error("align_vectors: the residual overflows (rssd about 2^" +
                std::to_string(int(std::log2(2 * std::sqrt(sum) * odd)) + g + half) +
                "): the vectors' and the weights' scales multiply beyond the largest finite value");
  return r;
}

#define QV_DEFINE_ROTATION_SETS(T)                                                     \
  template Quat<T> rotation_mean(std::span<const Quat<T>>, std::span<const T>);        \
  template VectorAlignment<T> align_vectors(std::span<const Vec3<T>>, std::span<const Vec3<T>>, std::span<const T>);
QV_DEFINE_ROTATION_SETS(float)
QV_DEFINE_ROTATION_SETS(double)
#undef QV_DEFINE_ROTATION_SETS

}  // namespace qv
