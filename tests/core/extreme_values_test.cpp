// The contract for extreme finite input (docs/conventions.md, "Extreme values"): every function
// of the core either returns a finite, correct result or throws qv::Error naming the value.
// Inputs span the whole range of the type: components from the smallest subnormal to near the
// largest finite value, −0.0, and unit quaternions whose vector part is subnormal; each law is
// checked for float and double, scalar and batched, on every instruction set the processor has.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "../support/errors.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/core.hpp"

namespace qv {
namespace {

QV_FLOATING_TEST_SUITE(ExtremeValues);

template <class T>
bool finite(const Quat<T>& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

template <class T, std::size_t N>
bool finite(const Vec<T, N>& v) {
  for (T c : v)
    if (!std::isfinite(c)) return false;
  return true;
}

template <class T>
std::string show(const Quat<T>& q) {
  return to_string(quat_cast<double>(q));
}

template <class T>
std::string show(const Vec3<T>& v) {
  return to_string(Quat<double>::pure(Vec3<double>{{double(v[0]), double(v[1]), double(v[2])}}));
}

// Magnitudes from the smallest subnormal to near the largest finite value.
template <class T>
std::vector<T> magnitudes() {
  using L = std::numeric_limits<T>;
  std::vector<T> m{L::denorm_min(), L::denorm_min() * T(3), L::min() / T(1024), L::min(), L::min() * T(7)};
  for (int e = L::min_exponent10 + 1; e < L::max_exponent10; e += 17) m.push_back(T(std::pow(10.0L, e)));
  m.push_back(L::max() / T(8));
  m.push_back(L::max() / T(2));
  return m;
}

// Non-zero quaternions whose components span the range: one, two and four equal components,
// mixed scales, and −0.0 in the zero slots.
template <class T>
std::vector<Quat<T>> wide_quaternions() {
  std::vector<Quat<T>> qs;
  const T z = -T(0);
  for (T s : magnitudes<T>()) {
    qs.push_back({s, z, z, z});
    qs.push_back({z, -s, T(0), z});
    qs.push_back({s, s, z, T(0)});
    qs.push_back({s, -s, s, -s});
    qs.push_back({-s, T(0.5) * s, z, T(0.25) * s});
    qs.push_back({s, std::numeric_limits<T>::denorm_min(), z, z});
  }
  return qs;
}

// Unit quaternions with a subnormal or tiny vector part near both poles, and the poles.
template <class T>
std::vector<Quat<T>> tiny_angle_units() {
  std::vector<Quat<T>> qs;
  for (T s : {std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::min() / T(1024),
              std::numeric_limits<T>::min(), T(1e-20)}) {
    for (T w : {T(1), T(-1)}) {
      qs.push_back({w, s, T(0), T(0)});
      qs.push_back({w, -T(0), s, -s});
    }
  }
  qs.push_back({-T(1), -T(0), -T(0), -T(0)});
  qs.push_back({T(1), -T(0), T(0), -T(0)});
  return qs;
}

// normalized and norm accept every finite non-zero quaternion: the result is unit within a few
// eps and points the same way (each component is the input's divided by the norm, within 4 eps).
TYPED_TEST(ExtremeValues, NormalizeAcceptsEveryFiniteNonZeroQuaternion) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  for (const Quat<T>& q : wide_quaternions<T>()) {
    const T n = norm(q);
    ASSERT_TRUE(std::isfinite(n) && n > T(0)) << show(q);
    const Quat<T> u = normalized(q);
    ASSERT_TRUE(finite(u)) << show(q);
    EXPECT_NEAR(norm(u), T(1), 4 * eps) << show(q);
    // The direction: the largest component keeps its share of the norm.
    const long double m = std::max({std::abs((long double)q.w), std::abs((long double)q.x),
                                    std::abs((long double)q.y), std::abs((long double)q.z)});
    const long double r[4] = {q.w / m, q.x / m, q.y / m, q.z / m};
    const long double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    const T want[4] = {T(r[0] / rn), T(r[1] / rn), T(r[2] / rn), T(r[3] / rn)};
    const T got[4] = {u.w, u.x, u.y, u.z};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], 4 * eps) << show(q) << " component " << i;
  }
  EXPECT_THROW(normalized(Quat<T>{T(0), -T(0), T(0), T(0)}), Error);
  EXPECT_THROW(normalized(Quat<T>{std::numeric_limits<T>::infinity(), T(0), T(0), T(0)}), Error);
}

// The inverse of any finite non-zero quaternion whose inverse is representable.
TYPED_TEST(ExtremeValues, InverseOfTinyAndHugeQuaternions) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  for (T s : {T(1e-30), T(1e30), std::numeric_limits<T>::min() * T(4), std::numeric_limits<T>::max() / T(16)}) {
    const Quat<T> q{s, T(0), T(0), T(0)};
    const Quat<T> i = inverse(q);
    ASSERT_TRUE(finite(i)) << show(q);
    EXPECT_NEAR(i.w * s, T(1), 4 * eps) << show(q);
  }
  // Every wide quaternion whose inverse does not overflow: q⁻¹ q = 1 within 8 eps, also where |q|
  // itself overflows and q⁻¹ is subnormal (compared in long double, where it is normal).
  for (const Quat<T>& q : wide_quaternions<T>()) {
    const long double w = q.w, x = q.x, y = q.y, z = q.z, n2 = w * w + x * x + y * y + z * z;
    if (1 / std::sqrt(n2) > (long double)std::numeric_limits<T>::max()) continue;
    const Quat<T> i = inverse(q);
    ASSERT_TRUE(finite(i)) << show(q);
    const long double want[4] = {w / n2, -x / n2, -y / n2, -z / n2}, got[4] = {i.w, i.x, i.y, i.z};
    const long double scale = 1 / std::sqrt(n2);
    for (int k = 0; k < 4; ++k) {
      // A subnormal inverse keeps the absolute precision of its type's smallest step.
      const long double tol = std::max<long double>(8 * eps * scale, std::numeric_limits<T>::denorm_min());
      EXPECT_NEAR(got[k], want[k], tol) << show(q) << " component " << k;
    }
  }
  // 1/denorm_min overflows: refused with a message that says so, not an infinity.
  const std::string e = test::error_of([] { inverse(Quat<T>{std::numeric_limits<T>::denorm_min(), T(0), T(0), T(0)}); });
  EXPECT_NE(e.find("its inverse overflows"), std::string::npos) << e;
  EXPECT_THROW(inverse(Quat<T>{T(0), -T(0), T(0), T(0)}), Error);
}

// to_matrix(q) of any finite non-zero q is the rotation of q/|q|: orthonormal within 8 eps.
TYPED_TEST(ExtremeValues, MatrixOfAnyNonZeroQuaternionIsARotation) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  for (const Quat<T>& q : wide_quaternions<T>()) {
    const Mat3<T> m = to_matrix(q);
    const Mat3<T> want = to_matrix(normalized(q));
    for (std::size_t i = 0; i < 9; ++i) {
      ASSERT_TRUE(std::isfinite(m.e[i])) << show(q);
      EXPECT_NEAR(m.e[i], want.e[i], 8 * eps) << show(q);
    }
    EXPECT_NEAR(determinant(m), T(1), 16 * eps) << show(q);
  }
}

// The conversions that take any non-zero q (to_axis_angle, to_rotation_vector, to_mrp, to_euler,
// and log's angle and axis) give for every scale of q what they give for q/|q|: the angles within 8 eps, the unit axis within
// 8 eps. A q whose largest component is near the type's largest value or its smallest subnormal
// has a squared norm that overflows or underflows, so dividing by a norm taken naively fails.
TYPED_TEST(ExtremeValues, ConversionsOfAnyNonZeroQuaternionAreThoseOfItsDirection) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const EulerSequence zyx = EulerSequence::parse("ZYX"), xzx = EulerSequence::parse("xzx");
  for (const Quat<T>& q : wide_quaternions<T>()) {
    const Quat<T> u = normalized(q);
    const AxisAngle<T> aa = to_axis_angle(q), want_aa = to_axis_angle(u);
    ASSERT_TRUE(std::isfinite(aa.angle) && finite(aa.axis)) << show(q);
    EXPECT_NEAR(aa.angle, want_aa.angle, 8 * eps) << show(q);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(aa.axis[k], want_aa.axis[k], 8 * eps) << show(q) << " axis " << k;
    const Vec3<T> rv = to_rotation_vector(q), want_rv = to_rotation_vector(u);
    const Vec3<T> mrp = to_mrp(q), want_mrp = to_mrp(u);
    ASSERT_TRUE(finite(rv) && finite(mrp)) << show(q);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(rv[k], want_rv[k], 8 * eps * std::numbers::pi_v<T>) << show(q) << " rotation vector " << k;
      EXPECT_NEAR(mrp[k], want_mrp[k], 8 * eps) << show(q) << " mrp " << k;
    }
    // log: ln|q| (taken in long double, whose range holds every float and double square) and
    // the vector part of the direction's logarithm.
    const Quat<T> l = log(q);
    const Vec3<T> want_l = log_map(u);
    const long double w = q.w, x = q.x, y = q.y, z = q.z;
    const long double ln_norm = 0.5L * std::log(w * w + x * x + y * y + z * z);
    ASSERT_TRUE(finite(l)) << show(q);
    EXPECT_NEAR(l.w, T(ln_norm), 4 * eps * std::max(T(1), T(std::abs(ln_norm)))) << show(q);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(l.vec()[k], want_l[k], 8 * eps * std::numbers::pi_v<T>) << show(q) << " log " << k;
    for (const EulerSequence& seq : {zyx, xzx}) {
      const Vec3<T> e = to_euler(q, seq).angles, want_e = to_euler(u, seq).angles;
      ASSERT_TRUE(finite(e)) << show(q);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], want_e[k], 8 * eps * std::numbers::pi_v<T>) << show(q) << " euler " << k;
    }
  }
}

// The chordal mean of one rotation, and a dual quaternion's normalization, at every scale of
// the quaternion: the rotation of q/|q| (the mean canonicalized), within 4 eps.
TYPED_TEST(ExtremeValues, MeansAndDualQuaternionsOfAnyScale) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  for (const Quat<T>& q : wide_quaternions<T>()) {
    const Quat<T> u = normalized(q), c = canonicalize(u);
    const Quat<T> mean = rotation_mean(std::span<const Quat<T>>(&q, 1));
    ASSERT_TRUE(finite(mean)) << show(q);
    const T m[4] = {mean.w, mean.x, mean.y, mean.z}, want[4] = {c.w, c.x, c.y, c.z};
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(m[k], want[k], 4 * eps) << show(q) << " mean " << k;
    const DualQuat<T> d = normalized(DualQuat<T>{q, Quat<T>{T(0), T(0), T(0), T(0)}});
    ASSERT_TRUE(finite(d.real) && finite(d.dual)) << show(q);
    const T r[4] = {d.real.w, d.real.x, d.real.y, d.real.z}, ur[4] = {u.w, u.x, u.y, u.z};
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(r[k], ur[k], 4 * eps) << show(q) << " dual quaternion " << k;
  }
  // A dual part that the real part's subnormal length cannot divide: refused, saying so.
  const T tiny = std::numeric_limits<T>::denorm_min();
  const std::string e = test::error_of([&] {
    normalized(DualQuat<T>{Quat<T>{tiny, T(0), T(0), T(0)}, Quat<T>{T(0), T(1), T(0), T(0)}});
  });
  EXPECT_NE(e.find("overflows"), std::string::npos) << e;
}

// rotate turns vectors of any finite length whose image is representable: components from
// max/8 (where 2 q⃗ × v would overflow) to max, against the rotation in long double (whose
// range holds them), within 8 eps of |v|; the batched rotate the same on every instruction set.
TYPED_TEST(ExtremeValues, RotateVectorsOfAnySize) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon(), big = std::numeric_limits<T>::max();
  const Quat<T> q = normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)});
  const long double w = q.w, x = q.x, y = q.y, z = q.z;
  const long double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                               {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                               {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  std::vector<Vec3<T>> vs;
  for (const T s : {big / T(7), big / T(2), big, std::numeric_limits<T>::denorm_min(), T(1)})
    for (const Vec3<T>& dir : {Vec3<T>{{T(1), T(0), T(0)}}, Vec3<T>{{T(0), T(-0.5), T(0.5)}}, Vec3<T>{{T(0.4), T(-0.3), T(0.5)}}})
      vs.push_back(dir * s);
  // Enough copies for the wide kernels' full vectors as well as their tails.
  for (std::size_t k = vs.size(); k < 64; ++k) vs.push_back(vs[k % 15]);
  auto check = [&](const Vec3<T>& v, const Vec3<T>& r, const std::string& where) {
    ASSERT_TRUE(finite(r)) << where;
    const long double len = std::sqrt((long double)v[0] * v[0] + (long double)v[1] * v[1] + (long double)v[2] * v[2]);
    for (int i = 0; i < 3; ++i) {
      const long double want = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
      EXPECT_NEAR((long double)r[i], want, std::max<long double>(8 * eps * len, std::numeric_limits<T>::denorm_min()))
          << where << " component " << i;
    }
  };
  for (const Vec3<T>& v : vs) check(v, rotate(q, v), "scalar, v = " + show(v));
  const std::vector<Quat<T>> qs(vs.size(), q);
  const BatchIsa original = batch_isa();
  for (BatchIsa isa : {BatchIsa::kBaseline, BatchIsa::kAvx2, BatchIsa::kAvx512}) {
    if (int(isa) > int(best_batch_isa())) continue;
    set_batch_isa(isa);
    std::vector<Vec3<T>> out(vs.size());
    rotate(std::span<const Quat<T>>(qs), std::span<const Vec3<T>>(vs), std::span<Vec3<T>>(out));
    for (std::size_t k = 0; k < vs.size(); ++k) check(vs[k], out[k], std::string(to_string(isa)) + ", v = " + show(vs[k]));
  }
  set_batch_isa(original);
}

// log, log_map and pow of unit quaternions with subnormal vector parts are finite, and exp
// takes them back.
TYPED_TEST(ExtremeValues, LogarithmsOfTinyAnglesAreFinite) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  for (const Quat<T>& q : tiny_angle_units<T>()) {
    const Vec3<T> v = log_map(q);
    ASSERT_TRUE(finite(v)) << show(q);
    EXPECT_LE(norm(v), std::numbers::pi_v<T> * (1 + eps)) << show(q);
    const Quat<T> back = exp_map(v);
    EXPECT_NEAR(back.w, q.w, 4 * eps) << show(q);
    const Quat<T> l = log(q);
    ASSERT_TRUE(finite(l)) << show(q);
    for (T t : {T(0.5), T(2), T(-1)}) {
      const Quat<T> p = pow(q, t);
      ASSERT_TRUE(finite(p)) << show(q) << " t=" << t;
      EXPECT_NEAR(norm(p), T(1), 4 * eps) << show(q) << " t=" << t;
    }
  }
  // A huge finite real part: log is ln|q| and the angle, finite.
  const Quat<T> huge{std::numeric_limits<T>::max() / T(2), std::numeric_limits<T>::max() / T(4), T(0), T(0)};
  EXPECT_TRUE(finite(log(huge)));
  EXPECT_TRUE(finite(log(Quat<T>{std::numeric_limits<T>::denorm_min(), T(0), T(0), T(0)})));
}

// from_axis_angle normalizes any finite non-zero axis, however small or large.
TYPED_TEST(ExtremeValues, AxisAngleWithTinyOrHugeAxis) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const Quat<T> want = from_axis_angle(Vec3<T>{{T(1), T(0), T(0)}}, T(1));
  for (T s : magnitudes<T>()) {
    const Quat<T> q = from_axis_angle(Vec3<T>{{s, T(0), -T(0)}}, T(1));
    ASSERT_TRUE(finite(q)) << "axis scale " << s;
    EXPECT_NEAR(q.w, want.w, 2 * eps);
    EXPECT_NEAR(q.x, want.x, 2 * eps) << "axis scale " << s;
    EXPECT_EQ(q.y, T(0));
  }
}

// from_matrix with the nearest-rotation repair accepts any finite proper matrix: s·I for every
// scale is the identity, diag(1, 1, tiny) is the identity, a scaled rotation is that rotation.
TYPED_TEST(ExtremeValues, NearestRotationOfScaledAndDegenerateMatrices) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const Quat<T> r = normalized(Quat<T>{T(0.8), T(0.1), T(-0.5), T(0.3)});
  const Mat3<T> rm = to_matrix(r);
  for (T s : magnitudes<T>()) {
    if (s < std::numeric_limits<T>::min()) continue;  // s³ of a subnormal s is no rotation's scale
    Mat3<T> m{}, sr{};
    for (std::size_t i = 0; i < 9; ++i) sr.e[i] = rm.e[i] * s;
    m(0, 0) = m(1, 1) = m(2, 2) = s;
    const Quat<T> q = from_matrix(m, MatrixRepair::kNearestRotation);
    ASSERT_TRUE(finite(q)) << "s=" << s;
    EXPECT_NEAR(q.w, T(1), 4 * eps) << "s=" << s;
    const Quat<T> back = from_matrix(sr, MatrixRepair::kNearestRotation);
    EXPECT_LE(geodesic_distance(canonicalize(back), canonicalize(r)), 64 * eps) << "s=" << s;
  }
  Mat3<T> flat{};
  flat(0, 0) = flat(1, 1) = T(1);
  flat(2, 2) = std::numeric_limits<T>::min() * T(64);
  const Quat<T> q = from_matrix(flat, MatrixRepair::kNearestRotation);
  ASSERT_TRUE(finite(q));
  EXPECT_NEAR(q.w, T(1), 4 * eps);
}

// Batched slerp, rotate and multiply on unit quaternions with subnormal vector parts and −0.0
// give finite results that agree with the scalar functions, on every instruction set.
TYPED_TEST(ExtremeValues, BatchedKernelsOnTinyAngles) {
  using T = TypeParam;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const std::vector<Quat<T>> units = tiny_angle_units<T>();
  std::vector<Quat<T>> a, b;
  for (const Quat<T>& p : units)
    for (const Quat<T>& q : units) a.push_back(p), b.push_back(q);
  std::vector<T> t(a.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = T(i % 5) / T(4);
  std::vector<Vec3<T>> v(a.size(), Vec3<T>{{T(1), T(-2), T(0.5)}});
  const BatchIsa original = batch_isa();
  for (BatchIsa isa : {BatchIsa::kBaseline, BatchIsa::kAvx2, BatchIsa::kAvx512}) {
    if (int(isa) > int(best_batch_isa())) continue;
    set_batch_isa(isa);
    for (SlerpMode mode : {SlerpMode::kExact, SlerpMode::kFast}) {
      std::vector<Quat<T>> out(a.size());
      slerp(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<const T>(t), std::span<Quat<T>>(out),
            QuatPath::kShortest, mode);
      for (std::size_t i = 0; i < out.size(); ++i) {
        ASSERT_TRUE(finite(out[i])) << to_string(isa) << " " << show(a[i]) << " " << show(b[i]);
        const Quat<T> want = slerp(a[i], b[i], t[i], QuatPath::kShortest);
        EXPECT_LE(geodesic_distance(out[i], want), mode == SlerpMode::kExact ? T(64) * eps : T(1e-3))
            << to_string(isa) << " " << show(a[i]) << " " << show(b[i]);
      }
    }
    std::vector<Vec3<T>> rotated(a.size());
    rotate(std::span<const Quat<T>>(a), std::span<const Vec3<T>>(v), std::span<Vec3<T>>(rotated));
    std::vector<Quat<T>> products(a.size());
    multiply(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<Quat<T>>(products));
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(finite(rotated[i]) && finite(products[i])) << to_string(isa);
      const Vec3<T> want = rotate(a[i], v[i]);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(rotated[i][c], want[c], 8 * eps);
    }
  }
  set_batch_isa(original);
}

// A curve through keys with subnormal vector parts, and one through keys at the far ends of the
// time axis, sample finite values (or refuse the times with a message).
TYPED_TEST(ExtremeValues, CurvesThroughExtremeKeysAreFinite) {
  using T = TypeParam;
  const std::vector<Quat<T>> keys{{T(1), T(0), T(0), T(0)},
                                  {T(-1), std::numeric_limits<T>::denorm_min(), T(0), T(0)},
                                  {T(0), T(1), T(0), T(0)},
                                  {T(1), -T(0), std::numeric_limits<T>::min(), T(0)}};
  for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kEuclid, CurveSpace::kExpMap, CurveSpace::kExpMapBase}) {
    for (bool keep_signs : {false, true}) {
      QuatCurveOptions<T> o;
      o.space = space;
      o.keep_signs = keep_signs;
      o.spline.scheme = SplineScheme::kCatmullRom;
      o.spline.ends = SplineEnds::kExtrapolate;
      const QuatCurve<T> c(std::span<const Quat<T>>(keys), o);
      for (int i = 0; i <= 60; ++i) {
        const CurveSample<T> s = c.evaluate(c.domain_begin() + (c.domain_end() - c.domain_begin()) * T(i) / T(60));
        ASSERT_TRUE(finite(s.q) && finite(s.velocity) && finite(s.acceleration))
            << to_string(space) << " keep_signs=" << keep_signs << " i=" << i;
      }
    }
  }
  // Times whose span overflows the type are refused with a message naming them.
  const std::vector<Quat<T>> two{{T(1), T(0), T(0), T(0)}, {T(0), T(1), T(0), T(0)}};
  const std::vector<T> far{-std::numeric_limits<T>::max(), std::numeric_limits<T>::max()};
  QuatCurveOptions<T> o;
  o.spline.scheme = SplineScheme::kSlerp;
  try {
    const QuatCurve<T> c(std::span<const Quat<T>>(two), o, std::span<const T>(far));
    ADD_FAILURE() << "times spanning the whole range were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("overflows"), std::string::npos) << e.what();
  }
  // Huge but representable times work: a span of 1e30 around 1e30 in float, 1e300 in double.
  const T big = sizeof(T) == 4 ? T(1e30) : T(1e300);
  const std::vector<T> late{big, big * T(1.5)};
  const QuatCurve<T> c(std::span<const Quat<T>>(two), o, std::span<const T>(late));
  const Quat<T> mid = c(big * T(1.25));
  EXPECT_TRUE(finite(mid));
  EXPECT_NEAR(geodesic_distance(mid, slerp(two[0], two[1], T(0.5), QuatPath::kShortest)), T(0), T(1e-5));
}

}  // namespace
}  // namespace qv
