#pragma once
/// @file
/// The many faces of one rotation: the frame (3×3 matrix) of a quaternion and back, axis and
/// angle, the rotation vector, and Euler angles in all 12 sequences. The notes' "Visualize
/// Quaternion Rotations": q = (cos θ/2, n̂ sin θ/2) is the frame R(θ, n̂) applied to the
/// identity. Conventions (signs, orders, ranges) are in docs/conventions.md.

#include <array>
#include <string>
#include <string_view>

#include "quatviz/core/mat3.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/vec.hpp"

namespace qv {

/// The frame of q: the rotation matrix R with R v = rotate(q, v); its columns are the
/// rotated x̂, ŷ, ẑ. Any non-zero q is accepted and gives the rotation of q/|q| (the matrix
/// uses 2/|q|²); q and −q give the same matrix. Precondition q != 0.
template <class T>
Mat3<T> to_matrix(const Quat<T>& q) noexcept;

/// What from_matrix does with a matrix that is not orthonormal within the tolerance.
enum class MatrixRepair {
  kReject,           ///< throw qv::Error naming the orthonormality error
  kNearestRotation,  ///< use the nearest rotation in the Frobenius norm (the orthogonal polar factor)
};

/// The default tolerance on orthonormality_error(m) below which from_matrix accepts m as it is:
/// 1e-4 for float, 1e-6 for double and wider (a matrix printed with 7 significant digits passes).
template <class T>
constexpr T default_orthonormality_tolerance() noexcept {
  return sizeof(T) <= sizeof(float) ? T(1e-4) : T(1e-6);
}

/// The unit quaternion of the rotation matrix m, canonicalized (w ≥ 0; see canonicalize).
/// Shepperd's method: the largest of trace, m00, m11, m22 picks which component is found by
/// a square root, the others from off-diagonal sums, so no branch divides by less than 1/2.
/// Errors (qv::Error, message names the value): a non-finite entry; det(m) ≤ 0 (a reflection
/// or a singular matrix is never a rotation); orthonormality_error(m) > tolerance with
/// MatrixRepair::kReject. With kNearestRotation m is replaced by its orthogonal polar factor
/// (Newton's iteration R ← (R + R⁻ᵀ)/2, Higham 1986, to round-off), the rotation closest to m
/// in the Frobenius norm. Source: Shepperd, J. Guidance and Control 1(3), 1978.
template <class T>
Quat<T> from_matrix(const Mat3<T>& m, MatrixRepair repair = MatrixRepair::kReject,
                    T tolerance = default_orthonormality_tolerance<T>());

/// The orthogonal polar factor of m: the rotation nearest to m in the Frobenius norm.
/// Errors (qv::Error): non-finite entries, det(m) ≤ 0, or no convergence in 100 steps.
template <class T>
Mat3<T> nearest_rotation(const Mat3<T>& m);

/// A rotation by `angle` radians (right-handed) about the unit vector `axis`.
template <class T>
struct AxisAngle {
  Vec3<T> axis{{T(1), T(0), T(0)}};
  T angle{0};
};

/// q = (cos θ/2, n̂ sin θ/2) with n̂ = axis/|axis|: the notes' rotation by θ about n̂.
/// θ is any real (θ and θ + 4π give the same q; θ + 2π gives −q). Errors (qv::Error): a
/// non-finite input; a zero axis with θ != 0 (θ = 0 with a zero axis gives the identity).
template <class T>
Quat<T> from_axis_angle(const Vec3<T>& axis, T angle);

/// The axis and angle of q, keeping the sign of q: θ = 2 atan2(|q⃗|, q0) ∈ [0, 2π] and
/// n̂ = q⃗/|q⃗|, so from_axis_angle(to_axis_angle(q)) = q/|q| exactly in exact arithmetic, and
/// q and −q give (n̂, θ) and (−n̂, 2π − θ). When q⃗ = 0 (the angle is 0 or 2π) the axis is x̂.
/// Precondition q != 0; any non-zero q is accepted (the angle uses atan2, never acos).
template <class T>
AxisAngle<T> to_axis_angle(const Quat<T>& q) noexcept;

/// The rotation of the rotation vector r = θ n̂ (full angle): exp_map(r / 2).
template <class T>
Quat<T> from_rotation_vector(const Vec3<T>& r) noexcept;

/// The rotation vector θ n̂ of q, sign-blind: q is first canonicalized, so θ ∈ [0, π] and q,
/// −q give the same vector (at θ = π exactly, the canonical sign picks one of ±π n̂).
template <class T>
Vec3<T> to_rotation_vector(const Quat<T>& q) noexcept;

/// The modified Rodrigues parameters p = tan(θ/4) n̂ of q (scipy's as_mrp): p = q⃗/(1 + w) after
/// canonicalizing (w ≥ 0), so |p| ≤ 1 and θ ∈ [0, π]. This is the notes' polar projection
/// (stereographic_project) of the canonical q: the rotations fill the unit ball, the half
/// turns on its sphere. Sign-blind; any non-zero q (normalized first).
template <class T>
Vec3<T> to_mrp(const Quat<T>& q) noexcept;

/// The rotation of the modified Rodrigues parameters p: q = (1 − |p|², 2p)/(1 + |p|²), the inverse
/// stereographic projection; any finite p (|p| > 1, the shadow parameters, gives the same rotation
/// as p/|p|² with the other sign, w < 0). Errors (qv::Error): a non-finite component.
template <class T>
Quat<T> from_mrp(const Vec3<T>& p);

/// An Euler-angle convention, named as scipy names them: three letters from x, y, z with no
/// two neighbours equal; upper case ("XYZ") is intrinsic (about the moving axes), lower case
/// ("xyz") extrinsic (about the fixed axes). 6 Tait-Bryan ("XYZ"...) and 6 proper ("ZXZ"...)
/// sequences, each both ways: the 12 sequences, 24 conventions.
struct EulerSequence {
  std::array<int, 3> axes{0, 1, 2};  ///< 0 = x, 1 = y, 2 = z, in the order the name lists them
  bool intrinsic = true;

  /// Parses "XYZ", "zxz", ...; throws qv::Error naming the string when it is not one of the 24.
  static EulerSequence parse(std::string_view name);
  /// The name, as parse reads it.
  std::string name() const;
  /// Whether the first and last axes agree (proper Euler angles, "ZXZ"), not Tait-Bryan.
  bool is_proper() const noexcept { return axes[0] == axes[2]; }

  friend bool operator==(const EulerSequence&, const EulerSequence&) = default;
};

/// All 24 conventions: the 12 sequences, intrinsic then extrinsic.
std::array<EulerSequence, 24> all_euler_sequences();

/// The rotation of the angles (a1, a2, a3) in radians about the axes of seq.
/// Intrinsic "XYZ": q = qx(a1) qy(a2) qz(a3) (about x, then the new y, then the newer z).
/// Extrinsic "xyz": q = qz(a3) qy(a2) qx(a1) (about the fixed x, then y, then z).
template <class T>
Quat<T> from_euler(const EulerSequence& seq, const Vec3<T>& angles) noexcept;

/// Euler angles with the gimbal-lock report.
template <class T>
struct EulerAngles {
  Vec3<T> angles{};          ///< (a1, a2, a3) in the order of the sequence's name
  bool gimbal_lock = false;  ///< the middle angle is at a singularity: a1 and a3 are not unique
};

/// The default distance (radians) of the middle angle from its singular value (0 or π for
/// proper sequences, ±π/2 for Tait-Bryan) below which to_euler reports gimbal lock:
/// 1e-3 for float, 1e-7 for double (scipy's threshold). Below it the split of the free angle
/// between a1 and a3 loses more than about eps/threshold radians.
template <class T>
constexpr T default_gimbal_lock_threshold() noexcept {
  return sizeof(T) <= sizeof(float) ? T(1e-3) : T(1e-7);
}

/// The Euler angles of q in the sequence seq. Ranges: a1, a3 ∈ [−π, π]; a2 ∈ [0, π]
/// (proper) or [−π/2, π/2] (Tait-Bryan). When the middle angle is within `threshold` of a
/// singularity, gimbal_lock is set, a3 is set to 0 and a1 carries the whole free rotation, so
/// from_euler(seq, angles) still reproduces q's rotation (to the accuracy the threshold
/// allows). Sign-blind (q and −q give the same angles); any non-zero q. Source: Bernardes and
/// Viollet, "Quaternion to Euler angles conversion", PLOS ONE 17(11), 2022 (as in scipy).
template <class T>
EulerAngles<T> to_euler(const Quat<T>& q, const EulerSequence& seq,
                        T threshold = default_gimbal_lock_threshold<T>()) noexcept;

#define QV_DECLARE_ROTATION(T)                                                             \
  extern template Mat3<T> to_matrix(const Quat<T>&) noexcept;                              \
  extern template Quat<T> from_matrix(const Mat3<T>&, MatrixRepair, T);                    \
  extern template Mat3<T> nearest_rotation(const Mat3<T>&);                                \
  extern template Quat<T> from_axis_angle(const Vec3<T>&, T);                              \
  extern template AxisAngle<T> to_axis_angle(const Quat<T>&) noexcept;                     \
  extern template Quat<T> from_rotation_vector(const Vec3<T>&) noexcept;                   \
  extern template Vec3<T> to_rotation_vector(const Quat<T>&) noexcept;                     \
  extern template Vec3<T> to_mrp(const Quat<T>&) noexcept;                                 \
  extern template Quat<T> from_mrp(const Vec3<T>&);                                        \
  extern template Quat<T> from_euler(const EulerSequence&, const Vec3<T>&) noexcept;       \
  extern template EulerAngles<T> to_euler(const Quat<T>&, const EulerSequence&, T) noexcept;
QV_DECLARE_ROTATION(float)
QV_DECLARE_ROTATION(double)
QV_DECLARE_ROTATION(long double)
#undef QV_DECLARE_ROTATION

}  // namespace qv
