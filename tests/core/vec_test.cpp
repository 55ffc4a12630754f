// vec.hpp and mat3.hpp: the small linear algebra the core is written in.

#include "quatviz/core/vec.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "quatviz/core/mat3.hpp"

namespace qv {
namespace {

TEST(Vec, ArithmeticAndCrossProductAreRightHanded) {
  const Vec3<double> x{{1, 0, 0}}, y{{0, 1, 0}}, z{{0, 0, 1}};
  EXPECT_EQ(cross(x, y), z);
  EXPECT_EQ(cross(y, z), x);
  EXPECT_EQ(cross(z, x), y);
  EXPECT_EQ(x + y - z, (Vec3<double>{{1, 1, -1}}));
  EXPECT_EQ(2.0 * (x + y) / 2.0, (Vec3<double>{{1, 1, 0}}));
  EXPECT_EQ(dot(Vec3<double>{{1, 2, 3}}, Vec3<double>{{4, 5, 6}}), 32.0);
  const Vec<double, 4> ones{{1, 1, 1, 1}};
  EXPECT_EQ(norm(ones), 2.0);
  EXPECT_EQ((Vec<double, 5>::size()), 5u);
}

TEST(Vec, StableNormSurvivesUnderflowAndOverflow) {
  const double tiny = std::numeric_limits<double>::denorm_min() * 3;
  EXPECT_EQ(norm(Vec3<double>{{tiny, 0, 0}}), 0.0);  // the plain norm underflows ...
  EXPECT_EQ(stable_norm(Vec3<double>{{tiny, 0, 0}}), tiny);  // ... the stable one does not
  EXPECT_NEAR(stable_norm(Vec3<double>{{3e-170, 4e-170, 0}}) / 5e-170, 1.0, 4e-16);
  EXPECT_NEAR(stable_norm(Vec3<double>{{3e200, 4e200, 0}}) / 5e200, 1.0, 4e-16);
  EXPECT_EQ(stable_norm(Vec3<double>{}), 0.0);
  EXPECT_TRUE(std::isnan(stable_norm(Vec3<double>{{std::numeric_limits<double>::quiet_NaN(), 1, 0}})));
  EXPECT_TRUE(std::isinf(stable_norm(Vec3<double>{{std::numeric_limits<double>::infinity(), 1, 0}})));
}

}  // namespace
}  // namespace qv
