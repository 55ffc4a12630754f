#pragma once
// Keys and options the curve tests share: random walks on S^3 in double and float, float keys
// widened, and a curve's options from its scheme, space and ends.

#include <cstdint>
#include <random>
#include <vector>

#include "generators.hpp"
#include "quatviz/core/quat_curve.hpp"

namespace qv::test {

/// A random walk on S^3 with steps of about `step` radians of rotation: smooth-ish keys.
inline std::vector<Quatd> walk(std::size_t n, double step, std::uint64_t seed = 101) {
  std::mt19937_64 rng(seed);
  std::vector<Quatd> q{random_unit<double>(rng)};
  while (q.size() < n) q.push_back(q.back() * rotation_about(random_unit_vec3<double>(rng), step));
  return q;
}

/// The same walk rounded to float (float curves' keys).
inline std::vector<Quatf> walk_float(std::size_t n, double step, std::uint64_t seed = 101) {
  std::vector<Quatf> q;
  for (const Quatd& k : walk(n, step, seed)) q.push_back(quat_cast<float>(k));
  return q;
}

/// Float keys widened to double: a double curve on the very values a float one is built from.
inline std::vector<Quatd> widened(const std::vector<Quatf>& keys) {
  std::vector<Quatd> q;
  for (const Quatf& k : keys) q.push_back(quat_cast<double>(k));
  return q;
}

/// A double curve's options: a scheme in a space with its ends.
inline QuatCurveOptions<double> options(SplineScheme scheme, CurveSpace space, SplineEnds ends = SplineEnds::kOpen) {
  QuatCurveOptions<double> o;
  o.spline.scheme = scheme;
  o.spline.ends = ends;
  o.space = space;
  return o;
}

}  // namespace qv::test
