// src/core/batch_simd.hpp and batch_kernels.inl (with the two it includes): the one-lane
// ScalarLanes struct is the whole batched path on processors without x86 vector sets. Compiled here on x86 as well, it must
// give what the dispatched kernels give, within the modes' bounds, on the same hard inputs.

#include "../../src/core/batch_simd.hpp"
#include "../../src/core/batch_kernels.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "../support/generators.hpp"
#include "../support/typed.hpp"
#include "quatviz/core/batch.hpp"
#include "quatviz/core/double_cover.hpp"

namespace qv {
namespace scalar_lanes {
using F = simd::ScalarLanes<float>;
using D = simd::ScalarLanes<double>;
#include "../../src/core/batch_kernels.inl"
}  // namespace scalar_lanes

namespace {

QV_FLOATING_TEST_SUITE(BatchSimdTest);

// Random, nearly identical, identical, nearly antipodal and antipodal pairs, t in [−0.25, 1.25]
// (the ends outside the polynomial's domain marked for the scalar slerp), both paths.
TYPED_TEST(BatchSimdTest, ScalarLanesMatchTheDispatchedKernels) {
  using T = TypeParam;
  std::vector<Quat<T>> a, b;
  std::vector<T> t;
  std::mt19937_64 rng(131);
  std::uniform_real_distribution<double> u(-0.25, 1.25);
  for (const auto& [p, q] : test::unit_pairs<T>()) a.push_back(p), b.push_back(q), t.push_back(T(u(rng)));
  const std::size_t n = a.size();
  for (QuatPath path : {QuatPath::kShortest, QuatPath::kRaw}) {
    for (SlerpMode mode : {SlerpMode::kExact, SlerpMode::kFast}) {
      std::vector<Quat<T>> lanes(n), dispatched(n);
      std::vector<std::uint64_t> marks((n + 63) / 64);
      scalar_lanes::Entry::slerp(&a[0].w, &b[0].w, t.data(), &lanes[0].w, n, path == QuatPath::kShortest, mode, false,
                                 marks.data());
      std::size_t marked = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const bool mark = (marks[i / 64] >> (i % 64)) & 1u;
        // Marked exactly where the polynomial cannot go: t outside [0, 1], or a raw path across
        // the equator.
        const bool outside = t[i] < T(0) || t[i] > T(1) || (path == QuatPath::kRaw && dot(a[i], b[i]) < T(0));
        EXPECT_EQ(mark, outside) << i;
        if (mark) lanes[i] = slerp(a[i], b[i], t[i], path), ++marked;
      }
      EXPECT_GT(marked, 0u);
      slerp(std::span<const Quat<T>>(a), std::span<const Quat<T>>(b), std::span<const T>(t),
            std::span<Quat<T>>(dispatched), path, mode);
      const double bound = mode == SlerpMode::kFast ? 4e-5 : (sizeof(T) == 4 ? 8e-7 : 4e-15);
      for (std::size_t i = 0; i < n; ++i) {
        // At a·b within rounding of 0 the two may take opposite arcs, both shortest.
        if (std::abs(double(dot(a[i], b[i]))) < 8 * double(test::kEps<T>)) continue;
        EXPECT_LE(double(rotation_angle(lanes[i], dispatched[i])), bound) << i;
        EXPECT_NEAR(double(norm(lanes[i])), 1.0, bound);
      }
    }
  }
}

// The float rotate kernel on one lane (the path off x86) against the dispatched one, at every
// length through a few vectors of the widest set, huge vectors included.
TEST(BatchSimdRotate, ScalarLanesMatchTheDispatchedKernel) {
  std::mt19937_64 rng(132);
  std::vector<Quatf> q(40);
  std::vector<Vec3<float>> v(40);
  for (std::size_t i = 0; i < q.size(); ++i) {
    q[i] = test::random_unit<float>(rng);
    v[i] = test::random_unit_vec3<float>(rng) * (i % 5 == 0 ? 1e38f : 3.0f);
  }
  for (std::size_t n = 0; n <= q.size(); ++n) {
    std::vector<Vec3<float>> lanes(n), dispatched(n);
    scalar_lanes::Entry::rotate(&q[0].w, v[0].data(), lanes.empty() ? nullptr : lanes[0].data(), n);
    rotate(std::span<const Quatf>(q).first(n), std::span<const Vec3<float>>(v).first(n), std::span<Vec3<float>>(dispatched));
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(double(lanes[i][c]), double(dispatched[i][c]), 8e-7 * (i % 5 == 0 ? 1e38 : 3.0)) << n << " " << i;
  }
}

}  // namespace
}  // namespace qv
