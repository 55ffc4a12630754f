// min_accel.hpp: the optimizing spline of Barr et al. solved directly — the samples keep the keys,
// the energy drops from its Catmull-Rom start, the parameters are the keys' and between them,
// closed loops wrap, and bad input is refused by name.

#include "quatviz/core/min_accel.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv {
namespace {

std::vector<Quatd> keys(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Quatd> q{Quatd::identity()};
  while (q.size() < n) {
    const Quatd next = q.back() * from_axis_angle(Vec3<double>{{g(rng), g(rng), g(rng)}}, 1.0);
    q.push_back(dot(next, q.back()) < 0 ? -next : next);
  }
  return q;
}

TEST(MinAccel, KeepsTheKeysAndLowersTheEnergy) {
  const std::vector<Quatd> k = keys(7, 3);
  for (bool closed : {false, true}) {
    for (bool timed : {false, true}) {
      std::vector<double> times;
      if (timed)
        for (std::size_t i = 0; i < k.size(); ++i) times.push_back(0.5 * double(i) + 0.1 * double(i * i));
      const double period = timed ? times.back() - times.front() + 1.0 : double(k.size());
      MinAccelOptions<double> o;
      o.samples_per_segment = 8;
      const MinAccelResult<double> r = min_accel_spline(k, times, closed, period, o);
      const std::size_t segments = closed ? k.size() : k.size() - 1;
      ASSERT_EQ(r.samples.size(), segments * 8 + (closed ? 0 : 1));
      ASSERT_EQ(r.params.size(), r.samples.size());
      for (std::size_t i = 0; i < k.size(); ++i) {
        EXPECT_EQ(r.samples[i * 8], k[i]) << "key " << i;  // keys are fixed, bit for bit
        EXPECT_EQ(r.params[i * 8], timed ? times[i] : double(i));
      }
      for (std::size_t i = 1; i < r.params.size(); ++i) EXPECT_GT(r.params[i], r.params[i - 1]);
      for (const Quatd& q : r.samples) EXPECT_NEAR(norm(q), 1.0, 1e-12);
      EXPECT_TRUE(r.converged) << closed << timed;
      EXPECT_LT(r.energy, r.initial_energy) << closed << timed;
    }
  }
}

TEST(MinAccel, RefusesBadInputByName) {
  const std::vector<Quatd> k = keys(4, 5);
  MinAccelOptions<double> o;
  o.samples_per_segment = 1;
  EXPECT_THROW(min_accel_spline(k, {}, false, 0.0, o), Error);
  EXPECT_THROW(min_accel_spline(std::vector<Quatd>{Quatd::identity()}, {}, false, 0.0), Error);
  EXPECT_THROW(min_accel_spline(std::vector<Quatd>(k.begin(), k.begin() + 2), {}, true, 2.0), Error);
  const std::vector<double> bad{0, 1, 1, 2};
  EXPECT_THROW(min_accel_spline(k, bad, false, 0.0), Error);
}

}  // namespace
}  // namespace qv
