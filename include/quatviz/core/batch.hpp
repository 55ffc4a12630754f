#pragma once
/// @file
/// Batched kernels over spans, behind the same names as the scalar code: slerp of many pairs,
/// rotation of many vectors, many quaternion products (the curve kernels behind CompiledCurve
/// are private to the library: src/core/batch_kernels.hpp). These kernels are written once over small
/// vector structs (src/core/batch_simd.hpp: AVX-512, AVX2 with FMA, SSE2, plain scalar off x86)
/// and compiled for each; rotation and products are plain loops compiled for each set. The
/// widest set the processor has is chosen at run time, so a default build with no -march flag
/// still runs the wide code; set_batch_isa forces a narrower one (tests run every path,
/// benchmarks compare them).
///
/// Slerp, both modes by the half angle φ = θ/2 and v = 2t − 1: c(t) = sin(tθ)/sin θ and
/// c(1 − t) are A ± B, A = cos(vφ)/(2 cos φ) and B = sin(vφ)/(2 sin φ), B by Eberly's polynomial
/// ("A Fast and Accurate Algorithm for Computing SLERP", JGT 2011),
/// sin(vφ)/sin φ = v(1 + b₁(1 + b₂(… (1 + b_N)))), b_i = (v² − i²)(cos φ − 1)/(i(2i+1)), and A by
/// the companion series of cos(vφ) in the same products, each last term scaled by the μ that
/// minimizes its largest error; q = c(1−t) a + c(t) b, exactly a at t = 0 and b at t = 1:
///  - kExact: float 6 + 5 terms (series error 5e-9; ≤ 4e-7 rad with rounding), double 15 + 13
///    terms (7e-17; ≤ 2e-15 rad);
///  - kFast: 4 + 2 terms (2e-6; ≤ 2e-5 rad, measured 2.7e-6).
/// (The curve kernels' slerps cut arcs wider than π/4 once at their exact midpoint first, and take
/// Eberly's series on the whole arc when every lane of a vector is nearer, so there a sample's
/// last bits may depend on its neighbours, always within the bound.) Quaternions are read as
/// array-of-structures: on AVX2 and AVX-512 the dot products come from the pairs' products summed
/// in registers and the result is αa + βb on the quaternions as stored (on AVX2, batches in cache
/// run in blocks of 32 vectors: their dots and half angles first, then the series and the
/// combination, with the same results); on SSE2 they are transposed in registers. Batches of 8 MB
/// of output or more prefetch their inputs, and double ones are written with non-temporal stores.
/// Valid for cos θ ≥ 0 and t ∈ [0, 1]; elements outside that (a raw path across the equator,
/// extrapolation) are computed by the scalar slerp of sphere.hpp. Bounds measured against long double in
/// tests/core/batch_test.cpp, on every instruction set.
///
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "quatviz/core/mat3.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/rotation.hpp"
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

/// out[i] = rotate(q[i], v[i]) (the scalar rotate, vectorized: products on v/8, so any finite v
/// whose image is representable); spans of one size. Preconditions: unit q.
void rotate(std::span<const Quatf> q, std::span<const Vec3<float>> v, std::span<Vec3<float>> out);
/// The double overload.
void rotate(std::span<const Quatd> q, std::span<const Vec3<double>> v, std::span<Vec3<double>> out);

/// out[i] = a[i] * b[i] (Hamilton); spans of one size.
void multiply(std::span<const Quatf> a, std::span<const Quatf> b, std::span<Quatf> out);
/// The double overload.
void multiply(std::span<const Quatd> a, std::span<const Quatd> b, std::span<Quatd> out);

/// out[i] = from_matrix(m[i], repair, tolerance) for every i, to rounding (the fused
/// multiply-adds of the wide sets may change the last bit). Matrices whose entries all lie in
/// 2^-32..2^32, with det > 0, within the tolerance and not a half turn with w = 0 exactly are
/// converted by a branch-free Shepperd loop compiled for each instruction set; the others (and
/// every repair) go through the scalar from_matrix. Spans of one size. Errors (qv::Error): the
/// scalar's, for the first matrix that fails, as "from_matrix: matrix i: …".
void from_matrix(std::span<const Mat3<float>> m, std::span<Quatf> out, MatrixRepair repair = MatrixRepair::kReject,
                 float tolerance = default_orthonormality_tolerance<float>());
/// The double overload.
void from_matrix(std::span<const Mat3<double>> m, std::span<Quatd> out, MatrixRepair repair = MatrixRepair::kReject,
                 double tolerance = default_orthonormality_tolerance<double>());

}  // namespace qv
