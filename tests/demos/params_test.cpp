#include "quatviz/demos/params.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "../support/errors.hpp"

namespace qv::demos {
namespace {

std::vector<ParamSpec> specs() {
  return {ParamSpec::number("theta", 0, 4 * std::numbers::pi, 1.0, "an angle"),
          ParamSpec::integer("keys", 2, 50, 10, "how many"), ParamSpec::toggle("trail", true, "draw it"),
          ParamSpec::choice("scheme", {"slerp", "bezier"}, "slerp", "which"),
          ParamSpec::color("tint", Rgba{{1, 0, 0, 1}}, "colour")};
}

using test::error_of;

TEST(Params, StartAtTheirDefaults) {
  const Params p(specs());
  EXPECT_EQ(p.number("theta"), 1.0);
  EXPECT_EQ(p.integer("keys"), 10);
  EXPECT_TRUE(p.toggle("trail"));
  EXPECT_EQ(p.choice("scheme"), "slerp");
  EXPECT_EQ(p.color("tint"), (Rgba{{1, 0, 0, 1}}));
}

TEST(Params, TextIsParsedPerKind) {
  Params p(specs());
  p.set_text("theta", "pi/2");
  EXPECT_DOUBLE_EQ(p.number("theta"), std::numbers::pi / 2);
  p.set_text("theta", "3pi/2");
  EXPECT_DOUBLE_EQ(p.number("theta"), 1.5 * std::numbers::pi);
  p.set_text("theta", "0.25");
  EXPECT_EQ(p.number("theta"), 0.25);
  p.assign("keys=42");
  EXPECT_EQ(p.integer("keys"), 42);
  p.assign("trail=off");
  EXPECT_FALSE(p.toggle("trail"));
  p.assign("trail=yes");
  EXPECT_TRUE(p.toggle("trail"));
  p.assign("scheme=bezier");
  EXPECT_EQ(p.choice("scheme"), "bezier");
  p.assign("tint=#00ff80");
  EXPECT_NEAR(p.color("tint")[1], 1.0f, 1e-6);
  EXPECT_NEAR(p.color("tint")[2], 128 / 255.0f, 1e-6);
  p.assign("tint=0.1, 0.2, 0.3");
  EXPECT_NEAR(p.color("tint")[2], 0.3f, 1e-6);
  EXPECT_EQ(p.color("tint")[3], 1.0f);
}

TEST(Params, TextRoundTrips) {
  Params p(specs());
  p.assign("theta=0.1");
  p.assign("tint=0.1,0.2,0.3,0.4");
  for (const auto& s : p.specs()) {
    Params q(specs());
    q.set_text(s.name, p.text(s.name));
    EXPECT_EQ(q.value(s.name), p.value(s.name)) << s.name;
  }
}

// A key's quaternion is any finite non-zero one, kept as its direction: from a subnormal length
// (whose reciprocal overflows) to one whose length overflows.
TEST(Params, KeysOfAnyLengthAreTheirDirections) {
  const std::vector<ParamSpec> spec{
      ParamSpec::keys("keys", 2, 10, KeyList{{0, Quatd{1, 0, 0, 0}}, {1, Quatd{0, 1, 0, 0}}}, "the keys")};
  Params p(spec);
  p.set_text("keys", "0:1e-310,0,0,0;1:0,0,5e-324,0;2:1e308,-1e308,1e308,-1e308");
  const KeyList& k = p.keys("keys");
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k[0].q, (Quatd{1, 0, 0, 0}));
  EXPECT_EQ(k[1].q, (Quatd{0, 0, 1, 0}));
  EXPECT_NEAR(k[2].q.w, 0.5, 1e-15);
  EXPECT_NEAR(k[2].q.x, -0.5, 1e-15);
  EXPECT_NEAR(k[2].q.z, -0.5, 1e-15);
  const std::string e = error_of([&] { p.set_text("keys", "0:1,0,0,0;1:0,-0,0,0"); });
  EXPECT_NE(e.find("key 2 needs a finite time and a non-zero finite quaternion"), std::string::npos) << e;
}

TEST(Params, ErrorsNameTheParameterAndTheProblem) {
  Params p(specs());
  std::string e = error_of([&] { p.assign("theta=13"); });
  EXPECT_NE(e.find("'theta'"), std::string::npos) << e;
  EXPECT_NE(e.find("outside [0, 12.566"), std::string::npos) << e;
  e = error_of([&] { p.assign("theta=abc"); });
  EXPECT_NE(e.find("'abc' is not a number"), std::string::npos) << e;
  e = error_of([&] { p.assign("keys=3.5"); });
  EXPECT_NE(e.find("not an integer"), std::string::npos) << e;
  e = error_of([&] { p.assign("keys=1"); });
  EXPECT_NE(e.find("outside [2, 50]"), std::string::npos) << e;
  e = error_of([&] { p.assign("scheme=squad"); });
  EXPECT_NE(e.find("'squad' is not one of slerp, bezier"), std::string::npos) << e;
  e = error_of([&] { p.assign("trail=maybe"); });
  EXPECT_NE(e.find("not on/off"), std::string::npos) << e;
  e = error_of([&] { p.assign("tint=#12345"); });
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
  e = error_of([&] { p.assign("tint=2,0,0"); });
  EXPECT_NE(e.find("outside [0, 1]"), std::string::npos) << e;
  e = error_of([&] { p.assign("speed=2"); });
  EXPECT_NE(e.find("unknown parameter 'speed'"), std::string::npos) << e;
  EXPECT_NE(e.find("theta, keys, trail, scheme, tint"), std::string::npos) << e;
  e = error_of([&] { p.assign("theta"); });
  EXPECT_NE(e.find("NAME=VALUE"), std::string::npos) << e;
  e = error_of([&] { p.set("theta", std::numeric_limits<double>::quiet_NaN()); });
  EXPECT_NE(e.find("outside"), std::string::npos) << e;
  e = error_of([&] { p.set("trail", 1.0); });
  EXPECT_NE(e.find("takes a toggle, not a number"), std::string::npos) << e;
  e = error_of([&] { (void)p.number("trail"); });
  EXPECT_NE(e.find("is a toggle, not a number"), std::string::npos) << e;
  // A failed set leaves the value as it was.
  EXPECT_EQ(p.number("theta"), 1.0);
}

TEST(Params, BadDeclarationsAreCaught) {
  std::vector<ParamSpec> twice{ParamSpec::toggle("a", true, ""), ParamSpec::toggle("a", false, "")};
  EXPECT_NE(error_of([&] { Params p(twice); }).find("declared twice"), std::string::npos);
  std::vector<ParamSpec> out_of_range{ParamSpec::number("a", 0, 1, 2, "")};
  EXPECT_NE(error_of([&] { Params p(out_of_range); }).find("the default of parameter 'a'"), std::string::npos);
}

}  // namespace
}  // namespace qv::demos
