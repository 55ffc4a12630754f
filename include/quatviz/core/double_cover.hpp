#pragma once
/// @file
/// The double cover S^3 → SO(3): q and −q are two points of S^3 and one rotation. Here are
/// the functions that choose between them (canonicalize, unflip) and the two distances that
/// differ exactly in whether they care (rotation_angle: sign-blind; geodesic_distance:
/// sign-sensitive). The notes' "north/south ambiguity" is the same pair seen in projection.

#include <cmath>
#include <span>

#include "quatviz/core/quat.hpp"
#include "quatviz/core/sphere.hpp"

namespace qv {

/// The representative of ±q with w > 0; when w = 0 (either sign of zero) the first non-zero
/// of x, y, z decides, so the result is unique for every q. Zeros come back as +0.0, so
/// canonicalize(q) == canonicalize(−q) holds bit for bit. Sign-flipping by design.
template <class T>
constexpr Quat<T> canonicalize(const Quat<T>& q) noexcept {
  bool negate = false;
  if (q.w != T(0)) negate = q.w < T(0);
  else if (q.x != T(0)) negate = q.x < T(0);
  else if (q.y != T(0)) negate = q.y < T(0);
  else negate = q.z < T(0);
  const Quat<T> r = negate ? -q : q;
  // Adding +0.0 turns −0.0 into +0.0 and leaves every other value as it is.
  return Quat<T>{r.w + T(0), r.x + T(0), r.y + T(0), r.z + T(0)};
}

/// Makes a sequence sign-continuous in place: each q[i] is negated when its dot with the
/// (already processed) q[i−1] is negative, so neighbours take the short way round. q[0] is
/// kept. A dot of exactly 0 keeps the sign. Sign-flipping by design; the rotations are unchanged.
template <class T>
void unflip(std::span<Quat<T>> qs) noexcept {
  for (std::size_t i = 1; i < qs.size(); ++i)
    if (dot(qs[i - 1], qs[i]) < T(0)) qs[i] = -qs[i];
}

/// The geodesic distance between unit quaternions a and b on S^3, in [0, π]: sign-sensitive,
/// so geodesic_distance(q, −q) = π. Computed as sphere_angle.
template <class T>
T geodesic_distance(const Quat<T>& a, const Quat<T>& b) noexcept {
  return sphere_angle(a.to_vec4(), b.to_vec4());
}

/// The angle of the rotation that takes orientation a to orientation b, in [0, π]:
/// sign-blind (rotation_angle(a, −b) = rotation_angle(a, b)); 2 atan2(|r⃗|, |r0|) with
/// r = a* b, accurate at 0 and at π. Preconditions: a and b unit.
template <class T>
T rotation_angle(const Quat<T>& a, const Quat<T>& b) noexcept {
  const Quat<T> r = conjugate(a) * b;
  return T(2) * std::atan2(stable_norm(r.vec()), std::abs(r.w));
}

}  // namespace qv
