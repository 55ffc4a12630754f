#include "quatviz/core/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"

namespace qv {

namespace {

template <class T>
bool all_finite(const Mat3<T>& m) noexcept {
  return std::all_of(m.e.begin(), m.e.end(), [](T v) { return std::isfinite(v); });
}

// m scaled by the power of two that brings its largest entry into [1, 2): exact, and neither
// the determinant nor the cofactors of the result overflow or underflow for any finite m whose
// smallest singular value is not far below its largest.
template <class T>
Mat3<T> scaled_to_unit_range(const Mat3<T>& m) noexcept {
  T largest = T(0);
  for (T v : m.e) largest = std::max(largest, std::abs(v));
  if (!(largest > T(0)) || !std::isfinite(largest)) return m;
  const int e = std::ilogb(largest);
  Mat3<T> r = m;
  for (T& v : r.e) v = std::scalbn(v, -e);
  return r;
}

template <class T>
void require_proper(const Mat3<T>& m, const char* function) {
  if (!all_finite(m)) throw Error(std::string(function) + ": the matrix has a NaN or infinite entry");
  // The sign of the determinant is that of the scaled matrix's (a positive scale). Entries of
  // magnitude 2^-32 to 2^32 (every rotation, and what is near one) need no scaling: the
  // determinant's products neither overflow nor lose its sign to underflow there.
  T largest = T(0);
  for (T v : m.e) largest = std::max(largest, std::abs(v));
  constexpr T kLow = T(1) / T(4294967296.0), kHigh = T(4294967296.0);
  const T det = largest >= kLow && largest <= kHigh ? determinant(m) : determinant(scaled_to_unit_range(m));
  if (!(det > T(0)))
    throw Error(std::string(function) + ": the matrix has determinant " + detail::format_number(double(det)) +
                (det < T(0) ? " < 0 (a reflection, not a rotation)" : " (singular, not a rotation)"));
}

// The transpose of the inverse, cofactor(m) / det(m).
template <class T>
Mat3<T> inverse_transpose(const Mat3<T>& m, T det) noexcept {
  Mat3<T> c;
  c(0, 0) = m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
  c(0, 1) = m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2);
  c(0, 2) = m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0);
  c(1, 0) = m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2);
  c(1, 1) = m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0);
  c(1, 2) = m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1);
  c(2, 0) = m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1);
  c(2, 1) = m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2);
  c(2, 2) = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  const T inv = T(1) / det;
  for (T& v : c.e) v *= inv;
  return c;
}

// The Frobenius norm without overflow or underflow: summed at unit scale (the polar
// iteration's inverse of a nearly singular matrix has entries near the largest finite value).
template <class T>
T frobenius(const Mat3<T>& m) noexcept {
  T largest = T(0);
  for (T v : m.e) largest = std::max(largest, std::abs(v));
  if (!(largest > T(0)) || !std::isfinite(largest)) return largest;
  const int e = std::ilogb(largest);
  T s = T(0);
  for (T v : m.e) s += std::scalbn(v, -e) * std::scalbn(v, -e);
  return std::scalbn(std::sqrt(s), e);
}

// Shepperd's method on a matrix already known to be (close to) a rotation.
template <class T>
Quat<T> shepperd(const Mat3<T>& m) noexcept {
  const T m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
  const T trace = m00 + m11 + m22;
  Quat<T> q;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const T r = std::sqrt(T(1) + trace);
    const T f = T(0.5) / r;
    q = {T(0.5) * r, (m(2, 1) - m(1, 2)) * f, (m(0, 2) - m(2, 0)) * f, (m(1, 0) - m(0, 1)) * f};
  } else if (m00 >= m11 && m00 >= m22) {
    const T r = std::sqrt(T(1) + m00 - m11 - m22);
    const T f = T(0.5) / r;
    q = {(m(2, 1) - m(1, 2)) * f, T(0.5) * r, (m(0, 1) + m(1, 0)) * f, (m(0, 2) + m(2, 0)) * f};
  } else if (m11 >= m22) {
    const T r = std::sqrt(T(1) - m00 + m11 - m22);
    const T f = T(0.5) / r;
    q = {(m(0, 2) - m(2, 0)) * f, (m(0, 1) + m(1, 0)) * f, T(0.5) * r, (m(1, 2) + m(2, 1)) * f};
  } else {
    const T r = std::sqrt(T(1) - m00 - m11 + m22);
    const T f = T(0.5) / r;
    q = {(m(1, 0) - m(0, 1)) * f, (m(0, 2) + m(2, 0)) * f, (m(1, 2) + m(2, 1)) * f, T(0.5) * r};
  }
  return canonicalize(q * (T(1) / norm(q)));
}

template <class T>
Quat<T> axis_quat(int axis, T angle) noexcept {
  const T h = angle / T(2);
  Quat<T> q{std::cos(h), T(0), T(0), T(0)};
  const T s = std::sin(h);
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
  return q;
}

template <class T>
T wrap_pi(T a) noexcept {
  constexpr T kPi = std::numbers::pi_v<T>;
  if (a < -kPi) return a + T(2) * kPi;
  if (a > kPi) return a - T(2) * kPi;
  return a;
}

}  // namespace

template <class T>
Mat3<T> to_matrix(const Quat<T>& in) noexcept {
  // Outside the safe range of |q|² the quaternion is brought to unit length first (scaled by a
  // power of two, then divided by its norm), so that 2/|q|² neither overflows nor underflows.
  Quat<T> q = in;
  if (!detail::squared_norm_is_safe(squared_norm(q))) [[unlikely]]
    q = detail::unit_direction(q);
  const T s = T(2) / squared_norm(q);
  const T xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return Mat3<T>{{T(1) - s * (yy + zz), s * (xy - wz), s * (xz + wy),  //
                  s * (xy + wz), T(1) - s * (xx + zz), s * (yz - wx),  //
                  s * (xz - wy), s * (yz + wx), T(1) - s * (xx + yy)}};
}

template <class T>
Mat3<T> nearest_rotation(const Mat3<T>& m) {
  require_proper(m, "nearest_rotation");
  // The polar factor of c·m is that of m for c > 0: work at unit scale.
  Mat3<T> x = scaled_to_unit_range(m);
  constexpr T kEps = std::numeric_limits<T>::epsilon();
  bool scale = true;
  for (int iteration = 0; iteration < 100; ++iteration) {
    // The scaled Newton step is invariant under scaling x, so it is taken from x at unit scale
    // (the iterates of a nearly singular m grow by up to 1/sqrt(σ_min) a step, and their
    // determinant would overflow); the change is measured against x itself.
    const Mat3<T> xs = scale ? scaled_to_unit_range(x) : x;
    const T det = determinant(xs);
    if (!(det > T(0)) || !std::isfinite(det))
      throw Error("nearest_rotation: the matrix is too close to singular for its nearest rotation to be determined");
    const Mat3<T> y = inverse_transpose(xs, det);
    // Higham's Frobenius-norm scaling speeds up the first steps of a far-off matrix; near
    // convergence it only adds round-off, so it is switched off.
    T g = T(1);
    if (scale) g = std::sqrt(frobenius(y) / frobenius(xs));
    Mat3<T> next;
    T change = T(0);
    for (std::size_t i = 0; i < 9; ++i) {
      next.e[i] = T(0.5) * (g * xs.e[i] + y.e[i] / g);
      change = std::max(change, std::abs(next.e[i] - x.e[i]));
    }
    x = next;
    if (change < T(1e-2)) scale = false;
    if (change <= T(8) * kEps) return x;
  }
  throw Error("nearest_rotation: the polar iteration did not converge in 100 steps (the matrix is nearly singular)");
}

template <class T>
Quat<T> from_matrix(const Mat3<T>& m, MatrixRepair repair, T tolerance) {
  require_proper(m, "from_matrix");
  const T error = orthonormality_error(m);
  if (error <= tolerance) return shepperd(m);
  if (repair == MatrixRepair::kReject)
    throw Error("from_matrix: the matrix is not orthonormal: max |(M^T M - I)_ij| = " + detail::format_number(double(error)) +
                " > tolerance " + detail::format_number(double(tolerance)) +
                " (pass MatrixRepair::kNearestRotation to use the nearest rotation)");
  return shepperd(nearest_rotation(m));
}

template <class T>
Quat<T> from_axis_angle(const Vec3<T>& axis, T angle) {
  if (!std::isfinite(angle) || !std::isfinite(axis[0]) || !std::isfinite(axis[1]) || !std::isfinite(axis[2]))
    throw Error("from_axis_angle: the axis or the angle is NaN or infinite");
  const T n = stable_norm(axis);
  if (n == T(0)) {
    if (angle == T(0)) return Quat<T>::identity();
    throw Error("from_axis_angle: the axis is the zero vector but the angle is " + detail::format_number(double(angle)));
  }
  const T h = angle / T(2);
  // The axis is made unit first: sin(h)/n would overflow for a subnormal axis.
  return Quat<T>::from_scalar_vector(std::cos(h), (axis / n) * std::sin(h));
}

template <class T>
AxisAngle<T> to_axis_angle(const Quat<T>& in) noexcept {
  // The angle and the axis are those of any scaled q: where |q|² is unsafe, q is first brought
  // to unit range (exact), and a q⃗ whose length is subnormal is scaled again for its direction,
  // so that neither |q⃗| nor q⃗/|q⃗| loses the digits a subnormal length has not got.
  const Quat<T> q = detail::scaled_if_unsafe(in);
  const T n = stable_norm(q.vec());
  AxisAngle<T> r;
  r.angle = T(2) * std::atan2(n, q.w);
  if (n >= std::numeric_limits<T>::min()) {
    r.axis = q.vec() / n;
  } else if (n > T(0)) {
    const Quat<T> v = detail::scaled_to_unit_range(Quat<T>{T(0), q.x, q.y, q.z});
    r.axis = v.vec() / norm(v.vec());
  }
  return r;
}

template <class T>
Quat<T> from_rotation_vector(const Vec3<T>& r) noexcept {
  return exp_map(r * T(0.5));
}

template <class T>
Vec3<T> to_rotation_vector(const Quat<T>& q) noexcept {
  return log_map(canonicalize(q)) * T(2);
}

EulerSequence EulerSequence::parse(std::string_view name) {
  auto fail = [&](const char* why) {
    throw Error("unknown Euler sequence \"" + std::string(name) + "\": " + why +
                " (use three of x, y, z with no two neighbours equal: upper case \"XYZ\" for intrinsic, "
                "lower case \"xyz\" for extrinsic)");
  };
  if (name.size() != 3) fail("it must have three letters");
  EulerSequence seq;
  const bool upper = name[0] >= 'X' && name[0] <= 'Z';
  seq.intrinsic = upper;
  for (std::size_t i = 0; i < 3; ++i) {
    const char c = name[i];
    const char base = upper ? 'X' : 'x';
    if (c < base || c > base + 2) fail("letters must be all x/y/z or all X/Y/Z");
    seq.axes[i] = c - base;
  }
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2]) fail("two neighbouring axes are equal");
  return seq;
}

std::string EulerSequence::name() const {
  std::string s(3, ' ');
  for (std::size_t i = 0; i < 3; ++i) s[i] = char((intrinsic ? 'X' : 'x') + axes[i]);
  return s;
}

std::array<EulerSequence, 24> all_euler_sequences() {
  constexpr std::array<std::array<int, 3>, 12> kAxes{{{0, 1, 2},
                                                       {0, 2, 1},
                                                       {1, 0, 2},
                                                       {1, 2, 0},
                                                       {2, 0, 1},
                                                       {2, 1, 0},
                                                       {0, 1, 0},
                                                       {0, 2, 0},
                                                       {1, 0, 1},
                                                       {1, 2, 1},
                                                       {2, 0, 2},
                                                       {2, 1, 2}}};
  std::array<EulerSequence, 24> all;
  for (std::size_t i = 0; i < 12; ++i) {
    all[i] = EulerSequence{kAxes[i], true};
    all[12 + i] = EulerSequence{kAxes[i], false};
  }
  return all;
}

template <class T>
Quat<T> from_euler(const EulerSequence& seq, const Vec3<T>& angles) noexcept {
  const Quat<T> q1 = axis_quat(seq.axes[0], angles[0]);
  const Quat<T> q2 = axis_quat(seq.axes[1], angles[1]);
  const Quat<T> q3 = axis_quat(seq.axes[2], angles[2]);
  return seq.intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
}

template <class T>
EulerAngles<T> to_euler(const Quat<T>& in, const EulerSequence& seq, T threshold) noexcept {
  // The angles are those of any scaled q; where |q|² is unsafe q is brought to unit range first.
  const Quat<T> q = detail::scaled_if_unsafe(in);
  // The method is stated for extrinsic sequences; an intrinsic sequence is the extrinsic one
  // with the axes (and so the angles) in reverse order.
  const bool extrinsic = !seq.intrinsic;
  int i = seq.axes[0], j = seq.axes[1], k = seq.axes[2];
  if (!extrinsic) std::swap(i, k);
  const bool symmetric = i == k;
  if (symmetric) k = 3 - i - j;
  const int sign = (i - j) * (j - k) * (k - i) / 2;  // +1 for an even permutation, −1 for odd
  const T v[3] = {q.x, q.y, q.z};
  T a, b, c, d;
  if (symmetric) {
    a = q.w;
    b = v[i];
    c = v[j];
    d = v[k] * T(sign);
  } else {
    a = q.w - v[j];
    b = v[i] + v[k] * T(sign);
    c = v[j] + q.w;
    d = v[k] * T(sign) - v[i];
  }
  constexpr T kPi = std::numbers::pi_v<T>;
  EulerAngles<T> r;
  Vec3<T>& angles = r.angles;
  angles[1] = T(2) * std::atan2(std::hypot(c, d), std::hypot(a, b));
  const bool at_zero = std::abs(angles[1]) <= threshold;
  const bool at_pi = std::abs(angles[1] - kPi) <= threshold;
  const T half_sum = std::atan2(b, a);
  const T half_diff = std::atan2(d, c);
  const int first = extrinsic ? 0 : 2, third = extrinsic ? 2 : 0;
  if (!at_zero && !at_pi) {
    angles[first] = half_sum - half_diff;
    angles[third] = half_sum + half_diff;
  } else {
    r.gimbal_lock = true;
    angles[2] = T(0);
    angles[0] = at_zero ? T(2) * half_sum : T(2) * half_diff * (extrinsic ? T(-1) : T(1));
  }
  if (!symmetric) {
    angles[third] *= T(sign);
    angles[1] -= kPi / T(2);
  }
  for (std::size_t n = 0; n < 3; ++n) angles[n] = wrap_pi(angles[n]);
  return r;
}

template <class T>
Vec3<T> to_mrp(const Quat<T>& q) noexcept {
  const Quat<T> c = canonicalize(detail::unit_direction(q));
  return c.vec() * (T(1) / (T(1) + c.w));
}

template <class T>
Quat<T> from_mrp(const Vec3<T>& p) {
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    throw Error("from_mrp: a component is NaN or infinite");
  // Scaled to unit range first, so that |p|² cannot overflow: q ∝ (1 − |p|², 2p) = s²((1/s)² − |p/s|², 2p/s²).
  const T scale = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2]), T(1)});
  const Vec3<T> u = p / scale;
  const T inv = T(1) / scale, n2 = dot(u, u);
  return normalized(Quat<T>::from_scalar_vector(inv * inv - n2, u * (T(2) * inv)));
}

#define QV_INSTANTIATE_ROTATION(T)                                                  \
  template Mat3<T> to_matrix(const Quat<T>&) noexcept;                              \
  template Quat<T> from_matrix(const Mat3<T>&, MatrixRepair, T);                    \
  template Mat3<T> nearest_rotation(const Mat3<T>&);                                \
  template Quat<T> from_axis_angle(const Vec3<T>&, T);                              \
  template AxisAngle<T> to_axis_angle(const Quat<T>&) noexcept;                     \
  template Quat<T> from_rotation_vector(const Vec3<T>&) noexcept;                   \
  template Vec3<T> to_rotation_vector(const Quat<T>&) noexcept;                     \
  template Vec3<T> to_mrp(const Quat<T>&) noexcept;                                 \
  template Quat<T> from_mrp(const Vec3<T>&);                                        \
  template Quat<T> from_euler(const EulerSequence&, const Vec3<T>&) noexcept;       \
  template EulerAngles<T> to_euler(const Quat<T>&, const EulerSequence&, T) noexcept;
QV_INSTANTIATE_ROTATION(float)
QV_INSTANTIATE_ROTATION(double)
QV_INSTANTIATE_ROTATION(long double)

}  // namespace qv
