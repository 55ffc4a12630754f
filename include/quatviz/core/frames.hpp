#pragma once
/// @file
/// Families of frames along a space curve, and the quaternion curves they are (the notes'
/// "Quaternion Curves: Represent Families of Frames"; Hanson and Ma, "Quaternion Frame Approach
/// to Streamline Visualization", IEEE TVCG 1(2), 1995):
///  - Frenet (T, N, B): defined only where the curvature is not zero; flips at an inflection;
///  - parallel transport (Bishop) (T, U, V) in Hanson and Ma's quaternion form: each step
///    multiplies by the minimal rotation taking T_i to T_{i+1}, q_{i+1} = r_i q_i, here with a
///    Richardson refinement through the midpoint tangent that makes it fourth order;
///  - the double-reflection rotation-minimizing frame of Wang, Jüttler, Zheng and Liu (ACM TOG
///    27(1), 2008), the accuracy reference for parallel transport.
/// Each frame is a unit quaternion q whose matrix has the columns (T, N, B) or (T, U, V); the
/// family's quaternions are sign-continuous, so a closed curve's frames either close on S^3 or
/// end at −q_0 (the notes' "twice around").

#include <cstddef>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "quatviz/core/quat.hpp"
#include "quatviz/core/space_curve.hpp"
#include "quatviz/core/vec.hpp"

namespace qv {

/// Which frame family.
enum class FrameKind { kFrenet, kParallelTransport, kRotationMinimizing };

/// "frenet", "parallel", "rmf".
std::string_view to_string(FrameKind kind) noexcept;
/// Parses a frame name; throws qv::Error naming the string and listing the valid ones.
FrameKind parse_frame_kind(std::string_view name);

/// One frame of a family.
template <class T>
struct FrameSample {
  Vec3<T> position{};
  Quat<T> q{};          ///< columns of to_matrix(q): (T, N, B) for Frenet, (T, U, V) otherwise
  bool defined = true;  ///< Frenet only: false where κ ≈ 0 (the frame shown carries the last normal)
};

/// How the quaternion curve of a closed curve's frames ends.
enum class QuaternionClosure {
  kOpen,            ///< an open curve, or a frame that does not come back (uncorrected holonomy)
  kCloses,          ///< the frame comes back and its quaternion returns to q_0
  kEndsAtAntipode,  ///< the frame comes back but its quaternion ends at −q_0: it closes twice around
};

/// "open", "closes", "ends at -q0".
std::string_view to_string(QuaternionClosure closure) noexcept;

/// A family of frames along sampled curve.
template <class T>
struct FrameFamily {
  FrameKind kind = FrameKind::kFrenet;
  std::vector<FrameSample<T>> frames;
  bool closed_curve = false;
  /// Closed curves: the frame carried once around, back at sample 0, continuing the quaternion
  /// curve's sign (after the holonomy correction, when asked for).
  Quat<T> end_frame{};
  /// Closed curves, transported frames: the angle (radians, right-handed about T_0) from the
  /// start normal U_0 to the normal carried once around, before any correction. 0 for Frenet.
  T holonomy = 0;
  bool holonomy_corrected = false;
  QuaternionClosure closure = QuaternionClosure::kOpen;
  std::size_t undefined_count = 0;  ///< Frenet: samples with κ ≈ 0
  std::size_t normal_flips = 0;     ///< Frenet: consecutive defined normals more than 90° apart
};

/// Options of the transported frames.
template <class T>
struct FrameOptions {
  /// The start normal U_0 (projected perpendicular to T_0). Default: the Frenet normal at the
  /// first sample where it is defined, else the axis of x̂, ŷ, ẑ least aligned with T_0.
  std::optional<Vec3<T>> initial_normal;
  /// Closed curves: spread the holonomy evenly (a twist of −holonomy·i/n about T at sample i),
  /// so that the frame closes.
  bool close = false;
  /// Parallel transport: Richardson-refine each Hanson–Ma step through the midpoint tangent
  /// (fourth order; see frames.cpp). false: the plain minimal-rotation step of the paper, whose
  /// error is the area between the tangent indicatrix and its chords, ≈ h²/12 ∫ τκ² ds.
  bool refine = true;
};

/// The frames of `kind` along the samples. Frenet ignores the options. Errors (qv::Error): an
/// initial normal parallel to T_0 or not finite.
template <class T>
FrameFamily<T> compute_frames(const CurveSamples<T>& curve, FrameKind kind, const FrameOptions<T>& options = {});

/// Samples given one at a time, for curves too long to hold: at(i), i in [0, count), is asked
/// in increasing order within a pass, with a few neighbours either side (wrapping on closed
/// curves); a second pass starts again from 0 when the holonomy is to be spread.
template <class T>
struct FrameSource {
  std::size_t count = 0;
  bool closed = false;
  std::function<CurvePoint<T>(std::size_t)> at;
};

/// What a streamed frame computation reports at its end (as FrameFamily's fields).
template <class T>
struct FrameSummary {
  Quat<T> first_frame{}, end_frame{};
  T holonomy = 0;
  bool holonomy_corrected = false;
  QuaternionClosure closure = QuaternionClosure::kOpen;
  std::size_t undefined_count = 0, normal_flips = 0;
};

/// The frames of `kind` along the samples of `source`, handed to emit(i, frame) in order and not
/// kept: memory does not grow with the curve. The same frames as compute_frames, which is this
/// over samples in memory. Errors as compute_frames.
template <class T>
FrameSummary<T> stream_frames(const FrameSource<T>& source, FrameKind kind, const FrameOptions<T>& options,
                              const std::function<void(std::size_t, const FrameSample<T>&)>& emit);

/// Measures of a frame family.
template <class T>
struct FrameMeasures {
  T total_twist = 0;         ///< Σ turn about T_{i+1} from the transported frame i to frame i+1: ∫ τ ds for Frenet, ≈ 0 for transport
  T mean_angular_speed = 0;  ///< |rotation| per unit of chord length, averaged over the steps
  T max_angular_speed = 0;
  T quaternion_length = 0;   ///< the length of the quaternion curve on S^3 (closing step included)
};

/// Twist, angular speed and S^3 length of a family over its curve's samples.
template <class T>
FrameMeasures<T> measure_frames(const FrameFamily<T>& family, const CurveSamples<T>& curve);

extern template FrameSummary<float> stream_frames(const FrameSource<float>&, FrameKind, const FrameOptions<float>&,
                                                 const std::function<void(std::size_t, const FrameSample<float>&)>&);
extern template FrameSummary<double> stream_frames(const FrameSource<double>&, FrameKind, const FrameOptions<double>&,
                                                  const std::function<void(std::size_t, const FrameSample<double>&)>&);
extern template FrameFamily<float> compute_frames(const CurveSamples<float>&, FrameKind, const FrameOptions<float>&);
extern template FrameFamily<double> compute_frames(const CurveSamples<double>&, FrameKind, const FrameOptions<double>&);
extern template FrameMeasures<float> measure_frames(const FrameFamily<float>&, const CurveSamples<float>&);
extern template FrameMeasures<double> measure_frames(const FrameFamily<double>&, const CurveSamples<double>&);

}  // namespace qv
