#pragma once
/// @file
/// The optimizing spline of Barr, Currin, Gabriel and Hughes, "Smooth interpolation of
/// orientations with angular velocity constraints using quaternions" (SIGGRAPH 1992): the curve
/// on S^3 through given keys that minimizes ∫ |angular acceleration|², the quaternion analogue
/// of the vanishing fourth derivative of Euclidean cubic splines (the notes' "Even More
/// Quaternion Interpolations").
///
/// Discretisation: each key interval is cut into M samples; with ω_j = 2 log(q_j⁻¹ q_{j+1})/h_j
/// the angular velocity over interval j (h_j its length), the energy is
///   E = Σ_j |(ω_j − ω_{j−1}) / m_j|² m_j,  m_j = (h_{j−1} + h_j)/2,
/// over interior samples (open curves: natural ends, no term at the ends) or all samples (closed).
/// Keys are fixed. Each step linearizes q_j → q_j exp(δ_j) (ω_j ≈ ω̄_j + 2(δ_{j+1} − δ_j)/h_j),
/// solves the Gauss–Newton normal equations — a pentadiagonal system, by banded LDLᵀ; a closed
/// curve's one wrap-around coupling by the Woodbury identity — and takes the step with
/// backtracking, so E never increases. It starts from the exp-map Catmull-Rom through the keys
/// and stops when E falls by less than `relative_tolerance` of itself.

#include <span>
#include <vector>

#include "quatviz/core/quat.hpp"

namespace qv {

/// Options of min_accel_spline.
template <class T>
struct MinAccelOptions {
  int samples_per_segment = 16;  ///< M ≥ 2
  int max_iterations = 50;
  T relative_tolerance = T(1e-12);
};

/// The optimized samples and how the solve went.
template <class T>
struct MinAccelResult {
  std::vector<Quat<T>> samples;  ///< sign-continuous; samples[k·M] is key k
  std::vector<T> params;         ///< the parameter (u or time) of each sample
  int iterations = 0;
  T initial_energy = 0;  ///< E of the Catmull-Rom start
  T energy = 0;          ///< E at the end
  bool converged = false;
};

/// Solves the optimizing spline through `keys` (unit, unflipped; at least 2, closed at least 3).
/// `times`: empty (keys at u = 0, 1, …) or one strictly increasing time per key. Closed curves
/// wrap back to the first key at times[0] + period (or u = n without times). Errors (qv::Error):
/// too few keys, M < 2, times as for Spline, a closed timed curve without a long enough period.
/// Solved in double; the float overload converts in and out, and optimizes the samples at their
/// parameters rounded to float (so the float spline through them uses the very parameters they
/// were optimized at: late in a track, rounding them after the solve moved the curve 1e-3 rad).
MinAccelResult<double> min_accel_spline(std::span<const Quat<double>> keys, std::span<const double> times, bool closed,
                                        double period, const MinAccelOptions<double>& options = {});
/// The float overload of min_accel_spline.
MinAccelResult<float> min_accel_spline(std::span<const Quat<float>> keys, std::span<const float> times, bool closed,
                                       float period, const MinAccelOptions<float>& options = {});

}  // namespace qv
