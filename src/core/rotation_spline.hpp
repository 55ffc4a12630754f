#pragma once
// The C2 interpolating rotation spline (SplineScheme::kRotationSpline, as scipy's RotationSpline):
// on segment k, q(x) = q_k exp(θ_k(τ)/2) with τ = x − x_k and θ_k the cubic rotation vector
// ((c0 τ + c1) τ + c2) τ through θ_k(0) = 0 and θ_k(h_k) = r_k = 2 log(q_k⁻¹ q_{k+1}); the angular
// rates at the inner keys are solved so that the angular acceleration is continuous there (a
// block-tridiagonal system in the rates, its nonlinear term iterated to 1e-9, at most 10 times);
// the end keys take their segment's mean rate r/h. Source: scipy.spatial.transform.RotationSpline
// (the same equations, written here from their derivation: θ̇ = A(θ) ω, θ̈ = A(θ) ω̇ + the
// nonlinear term of the derivative of ω = A(θ)⁻¹ θ̇).

#include <array>
#include <span>
#include <vector>

#include "quatviz/core/quat.hpp"
#include "quatviz/core/vec.hpp"

namespace qv::detail {

/// Per segment k of keys q_0 … q_{n−1} at knots x_0 < … < x_{n−1} (n ≥ 2): {c0, c1, c2}.
template <class T>
std::vector<std::array<Vec3<T>, 3>> rotation_spline_cubics(std::span<const Quat<T>> keys, std::span<const T> knots);

}  // namespace qv::detail
