#pragma once
/// @file
/// Rational spline motions through keyframe poses, after Jüttler 1994 ("Visualization of moving
/// objects using dual quaternion curves", Computers & Graphics 18(3)) and Jüttler & Wagner 1996
/// ("Computer-aided design with spatial rational B-spline motions", J. Mech. Design 118): a
/// piecewise-cubic curve of dual quaternions Â(t) = A(t) + ε B(t) interpolating the keys' unit
/// dual quaternions gives the motion
///
///   x ↦ (A x Ā + 2 vec(B Ā)) / (A Ā),
///
/// whose rotation A x Ā / (A Ā) is exactly orthogonal at every t without normalizing or any
/// trigonometry, and whose point trajectories are rational curves of degree 6 (twice the
/// spline's), given here exactly as rational Bezier curves. Also the pose tracks of a space
/// curve's frames. docs/motions.md compares the motion kinds.

#include <cstddef>
#include <span>
#include <vector>

#include "quatviz/core/dual_quat.hpp"
#include "quatviz/core/frames.hpp"

namespace qv {

/// How smooth the rational motion is at its keys.
enum class MotionContinuity {
  kC1,  ///< Hermite segments with the non-uniform Catmull-Rom (Bessel) tangents: local
  kC2,  ///< the interpolating cubic spline with natural ends (a tridiagonal solve): global
};

/// A rational Bezier curve Σ wₖ Bₖⁿ(u) Pₖ / Σ wₖ Bₖⁿ(u) over the parameter range [begin, end].
template <class T>
struct RationalBezier {
  std::vector<Vec3<T>> points;  ///< Pₖ (where wₖ = 0, the homogeneous numerator's direction)
  std::vector<T> weights;       ///< wₖ; all positive when neighbouring control quaternions are within 90°
  T begin = 0, end = 1;

  /// The degree n (points.size() − 1).
  std::size_t degree() const noexcept { return points.size() - 1; }
  /// The point at parameter t ∈ [begin, end], by de Casteljau on the homogeneous points.
  Vec3<T> evaluate(T t) const noexcept;
};

/// The motion's velocity at a time: ω, the space-frame angular velocity, and the velocity of the
/// moving frame's origin, per unit time; a body point at x moves at ω × (R x) + origin_velocity.
template <class T>
struct MotionVelocity {
  Vec3<T> angular{};
  Vec3<T> origin{};
};

/// A rational spline motion through key poses at key times.
template <class T>
class RationalMotion {
 public:
  /// The motion through `keys` at `times` (strictly increasing; empty: 0, 1, …, n − 1). Keys'
  /// quaternions are sign-aligned, each to the one before (q and −q are one rotation). Errors
  /// (qv::Error): fewer than 2 keys, times of another count, not increasing or not finite, a
  /// non-unit key rotation (1e-6), a non-finite translation, or a spline that passes through
  /// A = 0 (found on 64 samples a segment; keys nearly opposite to their neighbours' tangents),
  /// where no rotation is defined.
  RationalMotion(std::span<const Pose<T>> keys, std::span<const T> times = {},
                 MotionContinuity continuity = MotionContinuity::kC2);

  std::size_t segment_count() const noexcept { return times_.size() - 1; }
  T domain_begin() const noexcept { return times_.front(); }
  T domain_end() const noexcept { return times_.back(); }
  std::span<const T> times() const noexcept { return times_; }

  /// The pose at time t (clamped to the domain): rotation A/|A| (unit), translation
  /// 2 vec(B Ā)/(A Ā).
  Pose<T> pose(T t) const noexcept;
  /// The rotation matrix A x Ā / (A Ā) itself, from the polynomial without normalizing it.
  Mat3<T> rotation_matrix(T t) const noexcept;
  /// Where the body point x is at time t.
  Vec3<T> transform_point(T t, const Vec3<T>& x) const noexcept;
  /// ω and the origin's velocity at t, from the derivatives of A and B (no differences).
  MotionVelocity<T> velocity(T t) const noexcept;
  /// The velocity of the body point x at time t.
  Vec3<T> point_velocity(T t, const Vec3<T>& x) const noexcept;

  /// The trajectory of the body point x over segment k as an exact rational Bezier curve of
  /// degree 6 over [times[k], times[k+1]].
  RationalBezier<T> trajectory(std::size_t k, const Vec3<T>& x) const;
  /// All segments' trajectories of x, in order.
  std::vector<RationalBezier<T>> trajectory(const Vec3<T>& x) const;

  /// Segment k's cubic Bezier control dual quaternions (4 of them).
  std::span<const DualQuat<T>> controls(std::size_t k) const noexcept {
    return std::span<const DualQuat<T>>(controls_).subspan(4 * k, 4);
  }

 private:
  std::size_t locate(T t, T& u) const noexcept;
  std::vector<T> times_;
  std::vector<DualQuat<T>> controls_;  // 4 a segment
};

/// The piecewise screw motion through key poses: ScLERP between consecutive keys at key times,
/// each segment's relative twist ξₖ = log(q̂ₖ* q̂ₖ₊₁) (the shorter way) found once, so a sample is
/// q̂ₖ exp(u ξₖ): one sine and one cosine. C0 at the keys (the velocity jumps there).
template <class T>
class ScrewMotion {
 public:
  /// Errors (qv::Error) as RationalMotion's for the keys and times.
  ScrewMotion(std::span<const Pose<T>> keys, std::span<const T> times = {});
  T domain_begin() const noexcept { return times_.front(); }
  T domain_end() const noexcept { return times_.back(); }
  /// The pose at t (clamped to the domain).
  Pose<T> pose(T t) const noexcept;
  /// ω and the origin's velocity at t: the segment's constant body twist, 2 R W/h and 2 R V/h.
  MotionVelocity<T> velocity(T t) const noexcept;

 private:
  std::size_t locate(T t, T& u) const noexcept;
  std::vector<T> times_;
  std::vector<DualQuat<T>> starts_;
  std::vector<Twist<T>> twists_;
};

/// Checks key poses as every motion through them needs them, naming the key: at least 2; times
/// (empty: 0, 1, …, n − 1) one a key, finite, strictly increasing and with finite intervals;
/// unit rotations (within 1e-6); finite translations whose consecutive differences are finite
/// (the motion between two keys moves by them). Errors (qv::Error) begin with `who`. Returns the
/// times. RationalMotion and ScrewMotion check their keys with it.
template <class T>
std::vector<T> check_key_poses(const char* who, std::span<const Pose<T>> keys, std::span<const T> times);

/// The frames of a space curve (frames.hpp: Frenet, parallel transport, rotation-minimizing) as
/// poses: the frame's rotation and the curve's point, one a sample (a camera flying along the
/// curve looks along the frame's first axis, the tangent).
template <class T>
std::vector<Pose<T>> pose_track(const FrameFamily<T>& family);

extern template struct RationalBezier<float>;
extern template struct RationalBezier<double>;
extern template class RationalMotion<float>;
extern template class RationalMotion<double>;
extern template class ScrewMotion<float>;
extern template class ScrewMotion<double>;
extern template std::vector<float> check_key_poses(const char*, std::span<const Pose<float>>, std::span<const float>);
extern template std::vector<double> check_key_poses(const char*, std::span<const Pose<double>>, std::span<const double>);
extern template std::vector<Pose<float>> pose_track(const FrameFamily<float>&);
extern template std::vector<Pose<double>> pose_track(const FrameFamily<double>&);

}  // namespace qv
