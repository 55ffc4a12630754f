// json.hpp: string literals and numbers that JSON parsers read back as written.

#include "quatviz/scene/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace qv {
namespace {

TEST(Json, QuotedEscapesWhatJsonRequires) {
  EXPECT_EQ(json::quoted("plain"), "\"plain\"");
  EXPECT_EQ(json::quoted("say \"q\" \\ end"), "\"say \\\"q\\\" \\\\ end\"");
  EXPECT_EQ(json::quoted("a\nb\tc"), "\"a\\nb\\tc\"");
  EXPECT_EQ(json::quoted(std::string("x\x01y", 3)), "\"x\\u0001y\"");
  EXPECT_EQ(json::quoted("|\u03C9| \u2192"), "\"|\u03C9| \u2192\"");  // UTF-8 kept as it is
}

TEST(Json, NumbersReadBackAndAreNeverNanOrMinusZero) {
  EXPECT_EQ(json::number(0.0), "0");
  EXPECT_EQ(json::number(-0.0), "0");
  EXPECT_EQ(json::number(0.1), "0.1");
  EXPECT_EQ(json::number(-2.5e-300), "-2.5e-300");
  EXPECT_EQ(std::stod(json::number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(json::number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(json::number(std::numeric_limits<double>::infinity()), "null");
}

}  // namespace
}  // namespace qv
