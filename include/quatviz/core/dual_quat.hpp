#pragma once
/// @file
/// Rigid motions: poses (a unit quaternion and a translation) and dual quaternions, their
/// products, conjugates, norms, screw parameters, exp and log, and the interpolation of poses by
/// ScLERP, by dual quaternion linear blending and decoupled (slerp + lerp). Conventions as
/// docs/conventions.md; the motions, their formulas and sources in docs/motions.md.
///
/// A dual quaternion is q̂ = r + ε d with ε² = 0. A unit one (|r| = 1, r·d = 0) is the pose
/// x ↦ R(r) x + t with d = ½ t r (t as the pure quaternion (0, t)), so that q̂ₐ q̂_b applies b
/// first, as the quaternion product does. q̂ and −q̂ are the same pose.

#include <array>
#include <cstddef>
#include <span>

#include "quatviz/core/mat3.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/vec.hpp"

namespace qv {

/// A rigid motion x ↦ R(rotation) x + translation; `rotation` is a unit quaternion.
template <class T>
struct Pose {
  Quat<T> rotation{};
  Vec3<T> translation{};

  /// The identity motion.
  static constexpr Pose identity() noexcept { return Pose{}; }
  friend constexpr bool operator==(const Pose&, const Pose&) = default;
};

/// a ∘ b: b first, then a. Precondition: unit rotations.
template <class T>
constexpr Pose<T> operator*(const Pose<T>& a, const Pose<T>& b) noexcept {
  return Pose<T>{a.rotation * b.rotation, rotate(a.rotation, b.translation) + a.translation};
}

/// The motion that undoes p: x ↦ Rᵀ(x − t). Precondition: a unit rotation.
template <class T>
constexpr Pose<T> inverse(const Pose<T>& p) noexcept {
  const Quat<T> c = conjugate(p.rotation);
  return Pose<T>{c, rotate(c, p.translation) * T(-1)};
}

/// R x + t. Precondition: a unit rotation.
template <class T>
constexpr Vec3<T> transform_point(const Pose<T>& p, const Vec3<T>& x) noexcept {
  return rotate(p.rotation, x) + p.translation;
}

/// A 4×4 homogeneous matrix, row-major: m[4 r + c]; the last row (0, 0, 0, 1).
template <class T>
using Mat4 = std::array<T, 16>;

/// The pose's homogeneous matrix [R t; 0 1]. Precondition: a unit rotation.
template <class T>
Mat4<T> to_matrix(const Pose<T>& p) noexcept;

/// The pose of a homogeneous matrix. Errors (qv::Error) as from_matrix on its 3×3 block (not a
/// rotation within the tolerance), and a last row other than (0, 0, 0, 1) or a non-finite entry.
template <class T>
Pose<T> pose_from_matrix(const Mat4<T>& m);

/// r + ε d.
template <class T>
struct DualQuat {
  Quat<T> real{};
  Quat<T> dual{T(0), T(0), T(0), T(0)};

  /// The identity motion 1 + ε 0.
  static constexpr DualQuat identity() noexcept { return DualQuat{}; }
  friend constexpr bool operator==(const DualQuat&, const DualQuat&) = default;
};

/// A dual number a + ε b (the norm of a dual quaternion is one).
template <class T>
struct DualNumber {
  T real{};
  T dual{};
};

/// (r₁ + ε d₁)(r₂ + ε d₂) = r₁ r₂ + ε (r₁ d₂ + d₁ r₂): b first, then a, for unit ones.
template <class T>
constexpr DualQuat<T> operator*(const DualQuat<T>& a, const DualQuat<T>& b) noexcept {
  return DualQuat<T>{a.real * b.real, a.real * b.dual + a.dual * b.real};
}
/// Component-wise sum (blending; the sum of unit dual quaternions is not unit).
template <class T>
constexpr DualQuat<T> operator+(const DualQuat<T>& a, const DualQuat<T>& b) noexcept {
  return DualQuat<T>{a.real + b.real, a.dual + b.dual};
}
/// Both parts scaled by s.
template <class T>
constexpr DualQuat<T> operator*(const DualQuat<T>& a, T s) noexcept {
  return DualQuat<T>{a.real * s, a.dual * s};
}
/// −q̂: the same pose.
template <class T>
constexpr DualQuat<T> operator-(const DualQuat<T>& a) noexcept {
  return DualQuat<T>{-a.real, -a.dual};
}

/// The quaternion conjugate of both parts, r* + ε d*: the inverse motion for a unit q̂.
template <class T>
constexpr DualQuat<T> quaternion_conjugate(const DualQuat<T>& a) noexcept {
  return DualQuat<T>{conjugate(a.real), conjugate(a.dual)};
}
/// The dual conjugate r − ε d.
template <class T>
constexpr DualQuat<T> dual_conjugate(const DualQuat<T>& a) noexcept {
  return DualQuat<T>{a.real, a.dual * T(-1)};
}
/// Both conjugates, r* − ε d*: the one that transforms points, x̂' = q̂ (1 + ε x) q̂^‡.
template <class T>
constexpr DualQuat<T> combined_conjugate(const DualQuat<T>& a) noexcept {
  return DualQuat<T>{conjugate(a.real), conjugate(a.dual) * T(-1)};
}

/// The dual norm ‖q̂‖ = |r| + ε (r·d)/|r|; 1 + ε 0 for a unit dual quaternion.
/// Precondition: r ≠ 0.
template <class T>
DualNumber<T> dual_norm(const DualQuat<T>& a) noexcept;

/// The nearest unit dual quaternion: r/|r| + ε (d/|r| − r̂ (r̂·d/|r|)), the real part unit and the
/// dual part made orthogonal to it (the Study condition). Errors (qv::Error): r = 0 or a
/// non-finite component.
template <class T>
DualQuat<T> normalized(const DualQuat<T>& a);

/// The unit dual quaternion of a pose: r = rotation, d = ½ (0, t) r.
template <class T>
constexpr DualQuat<T> to_dual_quat(const Pose<T>& p) noexcept {
  return DualQuat<T>{p.rotation, Quat<T>::pure(p.translation) * p.rotation * T(0.5)};
}
/// The pose of a unit dual quaternion: rotation r, translation vec(2 d r*).
template <class T>
constexpr Pose<T> to_pose(const DualQuat<T>& a) noexcept {
  return Pose<T>{a.real, (a.dual * conjugate(a.real)).vec() * T(2)};
}

/// R x + t of the unit dual quaternion's pose, by the rotation and translation it holds.
template <class T>
constexpr Vec3<T> transform_point(const DualQuat<T>& a, const Vec3<T>& x) noexcept {
  return transform_point(to_pose(a), x);
}

/// A line in Plücker coordinates: a unit direction and its moment m = p × direction for any point
/// p on it.
template <class T>
struct PluckerLine {
  Vec3<T> direction{};
  Vec3<T> moment{};
};

/// The line moved by the pose: direction R l, moment R m + t × R l.
template <class T>
constexpr PluckerLine<T> transform_line(const Pose<T>& p, const PluckerLine<T>& line) noexcept {
  const Vec3<T> l = rotate(p.rotation, line.direction);
  return PluckerLine<T>{l, rotate(p.rotation, line.moment) + cross(p.translation, l)};
}

/// A screw motion (Chasles): a turn by `angle` about the line (direction l, moment m) and a slide
/// of `distance` along it. pitch = distance / angle where the angle is not 0.
template <class T>
struct Screw {
  Vec3<T> direction{{T(1), T(0), T(0)}};  ///< unit
  Vec3<T> moment{};                      ///< point × direction, orthogonal to it
  T angle = 0;                           ///< radians, in [0, 2π)
  T distance = 0;                        ///< along the direction
  /// The point of the axis nearest the origin, direction × moment.
  Vec3<T> point() const noexcept { return cross(direction, moment); }
};

/// The screw of a unit dual quaternion: q̂ = cos(θ̂/2) + ŝ sin(θ̂/2) with θ̂ = θ + ε distance and
/// ŝ = l + ε m, read from log_map's twist. Branches: a half angle φ ≥ 1e-12 (double; 1e-6 float)
/// takes the axis from r and the moment from the twist's dual part divided by φ; below it the
/// motion is taken as the translation t alone (the rotation dropped is under 2φ): direction
/// t/|t|, moment 0, angle 0, distance |t|; the identity gives direction x̂. The sign is chosen
/// with r.w ≥ 0, so angle ∈ [0, π].
/// Source: Daniilidis 1999, "Hand-eye calibration using dual quaternions", section 3.
template <class T>
Screw<T> to_screw(const DualQuat<T>& a) noexcept;

/// The unit dual quaternion of a screw: cos(θ̂/2) + ŝ sin(θ̂/2) expanded in its dual parts.
/// Precondition: a unit direction, moment ⟂ direction.
template <class T>
DualQuat<T> from_screw(const Screw<T>& s) noexcept;

/// A twist: the dual vector θ̂ ŝ / 2 = (θ/2) l + ε ((θ/2) m + (d/2) l), log's value.
template <class T>
struct Twist {
  Vec3<T> rotation{};     ///< (θ/2) l
  Vec3<T> translation{};  ///< (θ/2) m + (d/2) l
};

/// The unit dual quaternion exp(ξ): the screw motion of the twist. exp(log(q̂)) = ±q̂.
template <class T>
DualQuat<T> exp_map(const Twist<T>& xi) noexcept;

/// The twist of a unit dual quaternion (as to_screw: r.w ≥ 0, the shorter turn). For a pure
/// translation t it is (0, t/2).
template <class T>
Twist<T> log_map(const DualQuat<T>& a) noexcept;

/// q̂ raised to the power u along its screw: the same axis, angle and distance times u.
template <class T>
DualQuat<T> pow(const DualQuat<T>& a, T u) noexcept;

/// Screw linear interpolation a (a* b)^u: the screw motion from a to b at constant screw
/// velocity, the shorter way round (b's sign chosen with a.real·b.real ≥ 0). Every point's
/// trajectory is a helix about the screw axis of a* b moved by a. Precondition: unit a, b.
/// Source: Kavan et al. 2008, "Geometric skinning with approximate dual quaternion blending".
template <class T>
DualQuat<T> sclerp(const DualQuat<T>& a, const DualQuat<T>& b, T u) noexcept;

/// ScLERP of two poses.
template <class T>
Pose<T> sclerp(const Pose<T>& a, const Pose<T>& b, T u) noexcept;

/// Dual quaternion linear blending (Kavan et al. 2008): normalized(Σ wᵢ q̂ᵢ) with each q̂ᵢ's sign
/// chosen to agree with the first one's real part (q̂ᵢ·q̂₀ ≥ 0 in the real parts). Of two poses
/// with weights (1 − u, u) it is a screw motion about ScLERP's axis, reparametrized: the turn's
/// fraction f(Ω)/Ω (as nlerp's against slerp) and the slide's f'(Ω) = (u² + u(1−u) cos Ω) /
/// ((1−u)² + 2u(1−u) cos Ω + u²), with f(Ω) = atan2(u sin Ω, 1 − u + u cos Ω) and Ω half the
/// relative turn; so it equals ScLERP only where Ω = 0 (translations). Errors
/// (qv::Error): no poses, a count of weights other than the poses', a non-finite weight, or a
/// blend whose real part is 0 (weights that cancel).
template <class T>
DualQuat<T> dual_quaternion_blend(std::span<const DualQuat<T>> poses, std::span<const T> weights);

/// The decoupled interpolation: slerp of the rotations (shorter way) and lerp of the
/// translations. The origin of the moving body follows a straight line.
template <class T>
Pose<T> decoupled_interpolate(const Pose<T>& a, const Pose<T>& b, T u) noexcept;

#define QV_DUAL_QUAT_EXTERN(T)                                                                           \
  extern template Mat4<T> to_matrix(const Pose<T>&) noexcept;                                            \
  extern template Pose<T> pose_from_matrix(const Mat4<T>&);                                              \
  extern template DualNumber<T> dual_norm(const DualQuat<T>&) noexcept;                                  \
  extern template DualQuat<T> normalized(const DualQuat<T>&);                                            \
  extern template Screw<T> to_screw(const DualQuat<T>&) noexcept;                                        \
  extern template DualQuat<T> from_screw(const Screw<T>&) noexcept;                                      \
  extern template DualQuat<T> exp_map(const Twist<T>&) noexcept;                                         \
  extern template Twist<T> log_map(const DualQuat<T>&) noexcept;                                         \
  extern template DualQuat<T> pow(const DualQuat<T>&, T) noexcept;                                       \
  extern template DualQuat<T> sclerp(const DualQuat<T>&, const DualQuat<T>&, T) noexcept;                \
  extern template Pose<T> sclerp(const Pose<T>&, const Pose<T>&, T) noexcept;                            \
  extern template DualQuat<T> dual_quaternion_blend(std::span<const DualQuat<T>>, std::span<const T>);   \
  extern template Pose<T> decoupled_interpolate(const Pose<T>&, const Pose<T>&, T) noexcept;
QV_DUAL_QUAT_EXTERN(float)
QV_DUAL_QUAT_EXTERN(double)
#undef QV_DUAL_QUAT_EXTERN

}  // namespace qv
