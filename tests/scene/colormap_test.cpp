#include "quatviz/scene/colormap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quatviz/core/error.hpp"

namespace qv {
namespace {

double luminance(const Rgba& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

TEST(Colormap, ViridisGetsBrighterAllTheWay) {
  double last = -1;
  for (int i = 0; i <= 100; ++i) {
    const double l = luminance(colormap(Colormap::kViridis, i / 100.0));
    EXPECT_GT(l, last) << i;
    last = l;
  }
}

TEST(Colormap, CoolwarmRunsBlueThroughGreyToRed) {
  const Rgba cold = colormap(Colormap::kCoolwarm, 0), mid = colormap(Colormap::kCoolwarm, 0.5),
             warm = colormap(Colormap::kCoolwarm, 1);
  EXPECT_GT(cold[2], cold[0]);
  EXPECT_GT(warm[0], warm[2]);
  EXPECT_NEAR(mid[0], mid[1], 1e-6);
  EXPECT_NEAR(mid[1], mid[2], 1e-6);
}

TEST(Colormap, ClampsAndSurvivesNaN) {
  for (Colormap m : {Colormap::kViridis, Colormap::kCoolwarm, Colormap::kRainbow}) {
    EXPECT_EQ(colormap(m, -5), colormap(m, 0));
    EXPECT_EQ(colormap(m, 7), colormap(m, 1));
    EXPECT_EQ(colormap(m, std::numeric_limits<double>::quiet_NaN()), colormap(m, 0));
    for (int i = 0; i <= 50; ++i)
      for (float c : colormap(m, i / 50.0)) EXPECT_TRUE(c >= 0 && c <= 1);
  }
}

TEST(Colormap, RainbowIsPeriodic) {
  const Rgba a = colormap(Colormap::kRainbow, 0), b = colormap(Colormap::kRainbow, 1);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-6);
}

TEST(Colormap, NamesRoundTripAndUnknownNamesAreListed) {
  for (Colormap m : {Colormap::kViridis, Colormap::kCoolwarm, Colormap::kRainbow})
    EXPECT_EQ(parse_colormap(to_string(m)), m);
  try {
    parse_colormap("jet");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("jet"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("viridis"), std::string::npos);
  }
}

TEST(HemisphereColor, FollowsTheSignBitOfQ0) {
  EXPECT_EQ(hemisphere_color(0.5), palette::kNorth);
  EXPECT_EQ(hemisphere_color(+0.0), palette::kNorth);
  EXPECT_EQ(hemisphere_color(-0.0), palette::kSouth);
  EXPECT_EQ(hemisphere_color(-1e-300), palette::kSouth);
  EXPECT_NE(palette::kNorth, palette::kSouth);
}

}  // namespace
}  // namespace qv
