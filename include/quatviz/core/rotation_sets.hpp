#pragma once
/// @file
/// Sets of rotations as data: uniform random rotations, the mean of many, and the rotation that
/// best aligns two sets of vectors (scipy's Rotation.random, Rotation.mean and align_vectors).
/// The mean and the alignment are the largest eigenvector of a symmetric 4×4 matrix (a cyclic
/// Jacobi iteration in double, to round-off); conventions as docs/conventions.md.

#include <cstddef>
#include <cstdint>
#include <span>

#include "quatviz/core/quat.hpp"
#include "quatviz/core/vec.hpp"

namespace qv {

/// A stream of rotations uniformly distributed on SO(3) (q uniform on S^3) from a 64-bit seed,
/// the same sequence on every platform: SplitMix64 (Steele, Lea and Flood 2014) gives three
/// uniform u ∈ [0, 1) (53 bits each), Shoemake's map (Graphics Gems III, 1992) makes them
/// q = (√u₁ cos 2πu₃, √(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃). Signs are as they come
/// (q and −q equally likely).
class RandomRotations {
 public:
  explicit RandomRotations(std::uint64_t seed) noexcept : state_(seed) {}
  /// The next rotation.
  Quat<double> next() noexcept;

 private:
  double uniform() noexcept;
  std::uint64_t state_;
};

/// rotation_mean one rotation at a time, in constant memory (a data file of any length): the
/// sums of M = Σ wᵢ qᵢ qᵢᵀ, then its largest eigenvector. Errors as rotation_mean's, from add
/// (the rotation, its weight, naming its index) and from mean (none added, not unique).
class ChordalMean {
 public:
  /// Adds q (any non-zero finite quaternion, normalized here) with weight w (finite, ≥ 0).
  void add(const Quat<double>& q, double weight = 1);
  /// The mean so far, canonicalized (w ≥ 0).
  Quat<double> mean() const;
  /// How many rotations were added.
  std::size_t count() const noexcept { return count_; }

 private:
  double m_[4][4] = {};
  double total_ = 0;
  std::size_t count_ = 0;
};

/// The chordal L2 mean of rotations (Markley, Cheng, Crassidis and Oshman, "Averaging
/// Quaternions", J. Guidance, Control and Dynamics 30(4), 2007): the unit eigenvector of
/// M = Σ wᵢ qᵢ qᵢᵀ for its largest eigenvalue, the rotation minimizing Σ wᵢ ‖R − Rᵢ‖²_F.
/// Sign-blind (qᵢ and −qᵢ count alike), canonicalized (w ≥ 0). `weights` empty means all 1.
/// Errors (qv::Error naming the index or the values): no rotations; a zero or non-finite
/// quaternion; as many weights as rotations, each finite and ≥ 0, not all 0; a mean that is not
/// unique (the two largest eigenvalues within 1e-10 of each other relative to their sum, as for
/// two rotations a half turn apart).
template <class T>
Quat<T> rotation_mean(std::span<const Quat<T>> rotations, std::span<const T> weights = {});

/// What align_vectors found.
template <class T>
struct VectorAlignment {
  Quat<T> rotation;  ///< R with a ≈ R b, canonicalized (w ≥ 0)
  T rssd = T(0);     ///< √(Σ wᵢ |aᵢ − R bᵢ|²), scipy's rssd
  T rmsd = T(0);     ///< √(Σ wᵢ |aᵢ − R bᵢ|² / Σ wᵢ)
};

/// The rotation R that best maps the vectors b onto a, minimizing Σ wᵢ |aᵢ − R bᵢ|² (Wahba's
/// problem; scipy's align_vectors(a, b)), by Horn's quaternion form of it ("Closed-form solution
/// of absolute orientation using unit quaternions", JOSA A 4(4), 1987): the largest eigenvector
/// of the 4×4 matrix built from B = Σ wᵢ bᵢ aᵢᵀ. Where all pairs are parallel (one pair, or
/// several along one line) the rotation about the line is free: the shortest arc from b to a is
/// taken, as scipy does for one pair. The a's, the b's and the weights are each scaled by a power
/// of two first (the rotation does not change), so sets of any finite magnitude align. Errors
/// (qv::Error): no pairs; a and b of different sizes; weights not one per pair, finite, ≥ 0 and
/// not all 0; a non-finite or zero vector; sets that leave the rotation undetermined otherwise
/// (b's parallel but a's not within 1e-10); a residual beyond the largest finite value.
template <class T>
VectorAlignment<T> align_vectors(std::span<const Vec3<T>> a, std::span<const Vec3<T>> b,
                                 std::span<const T> weights = {});

#define QV_DECLARE_ROTATION_SETS(T)                                                               \
  extern template Quat<T> rotation_mean(std::span<const Quat<T>>, std::span<const T>);            \
  extern template VectorAlignment<T> align_vectors(std::span<const Vec3<T>>, std::span<const Vec3<T>>, \
                                                   std::span<const T>);
QV_DECLARE_ROTATION_SETS(float)
QV_DECLARE_ROTATION_SETS(double)
#undef QV_DECLARE_ROTATION_SETS

}  // namespace qv
