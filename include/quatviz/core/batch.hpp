#pragma once
/// @file
/// Batched kernels over spans, behind the same names as the scalar code: slerp of many pairs,
/// rotation of many vectors, many quaternion products. The hot loops are compiled for AVX-512
/// (with FMA), AVX2 (with FMA) and baseline x86-64 (SSE2, no FMA) and the widest the processor
/// has is chosen at run time, so a default build with no -march flag still runs the wide code;
/// set_batch_isa forces a narrower one (tests run every path, benchmarks compare them).
///
/// Slerp, both modes Eberly's polynomial ("A Fast and Accurate Algorithm for Computing SLERP",
/// JGT 2011): sin(tθ)/sin θ = t(1 + b₁(1 + b₂(… (1 + b_N)))), b_i = (t²/(i(2i+1)) − i/(2i+1))(cos θ − 1),
/// q = c(1−t) a + c(t) b, on pieces of the arc cut at exact midpoints (e₀ + e₁)/(2 cos(φ/2)):
///  - kExact: float one cut and 8 terms (≤ 4e-7 rad), double two cuts and 10 terms (≤ 2e-15 rad);
///  - kFast: no cut, 8 terms with Eberly's μ (≤ 2e-5 rad).
/// Valid for cos θ ≥ 0 and t ∈ [0, 1]; elements outside that (a raw path across the equator,
/// extrapolation) are computed by the scalar slerp of sphere.hpp. Bounds measured against long
/// double in tests/core/batch_test.cpp.
///
#include <span>
#include <string_view>

#include "quatviz/core/quat.hpp"
#include "quatviz/core/sphere.hpp"
#include "quatviz/core/vec.hpp"

namespace qv {

/// The instruction sets the kernels are compiled for.
enum class BatchIsa { kBaseline, kAvx2, kAvx512 };

/// The instruction set the kernels use now.
BatchIsa batch_isa() noexcept;
/// The widest this processor has.
BatchIsa best_batch_isa() noexcept;
/// Uses `isa` from now on (process-wide). Errors (qv::Error): one the processor does not have.
void set_batch_isa(BatchIsa isa);
/// "baseline", "avx2", "avx512".
std::string_view to_string(BatchIsa isa) noexcept;

/// How batched slerp evaluates.
enum class SlerpMode { kExact, kFast };

/// out[i] = slerp(a[i], b[i], t[i], path). All four spans the same size (qv::Error otherwise);
/// out may not overlap the inputs. Preconditions: unit inputs.
void slerp(std::span<const Quatf> a, std::span<const Quatf> b, std::span<const float> t, std::span<Quatf> out,
           QuatPath path, SlerpMode mode = SlerpMode::kExact);
/// The double overload.
void slerp(std::span<const Quatd> a, std::span<const Quatd> b, std::span<const double> t, std::span<Quatd> out,
           QuatPath path, SlerpMode mode = SlerpMode::kExact);

/// out[i] = rotate(q[i], v[i]) (the 15-multiply form); spans of one size. Precondition: unit q.
void rotate(std::span<const Quatf> q, std::span<const Vec3<float>> v, std::span<Vec3<float>> out);
/// The double overload.
void rotate(std::span<const Quatd> q, std::span<const Vec3<double>> v, std::span<Vec3<double>> out);

/// out[i] = a[i] * b[i] (Hamilton); spans of one size.
void multiply(std::span<const Quatf> a, std::span<const Quatf> b, std::span<Quatf> out);
/// The double overload.
void multiply(std::span<const Quatd> a, std::span<const Quatd> b, std::span<Quatd> out);

}  // namespace qv
