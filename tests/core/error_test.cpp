// qv::Error's helpers: numbers quoted in messages, names parsed with the valid ones listed, and
// numbers read from text as C++'s strtod and Python's float() read them.

#include "quatviz/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <cstdlib>
#include <string>

namespace qv {
namespace {

TEST(ParseNumber, ReadsWhatStrtodAndPythonRead) {
  struct Case {
    const char* text;
    double value;
  };
  for (const Case& c : {Case{"1", 1.0}, Case{"+1", 1.0}, Case{"-2.5", -2.5}, Case{"+.5", 0.5}, Case{"1e3", 1000.0},
                        Case{"1E-3", 0.001}, Case{"-0", -0.0}, Case{"1.7976931348623157e308", 1.7976931348623157e308},
                        Case{"4.9406564584124654e-324", 4.9406564584124654e-324}, Case{"1e-400", 0.0},
                        Case{"-1e-400", -0.0}, Case{"2.5e-320", 2.5e-320}}) {
    double v = 7;
    EXPECT_EQ(parse_number(c.text, v), NumberText::kFinite) << c.text;
    EXPECT_EQ(v, c.value) << c.text;
    EXPECT_EQ(std::signbit(v), std::signbit(c.value)) << c.text;
    EXPECT_EQ(v, std::strtod(c.text, nullptr)) << c.text;  // the same value as strtod
  }
}

TEST(ParseNumber, RefusesWhatIsNoFiniteNumber) {
  for (const char* text : {"", "+", "-", "++1", "+-1", "1,5", "1 ", " 1", "0x10", "one", "1e", "1.2.3", "--1"}) {
    double v = 7;
    EXPECT_EQ(parse_number(text, v), NumberText::kNotANumber) << "'" << text << "'";
    EXPECT_EQ(v, 7) << text;
  }
  for (const char* text : {"nan", "NaN", "-nan", "inf", "-inf", "+inf", "Infinity", "INF"}) {
    double v = 7;
    EXPECT_EQ(parse_number(text, v), NumberText::kNotFinite) << text;
  }
  for (const char* text : {"1e400", "-1e309", "+2e308"}) {
    double v = 7;
    EXPECT_EQ(parse_number(text, v), NumberText::kOutOfRange) << text;
  }
  EXPECT_EQ(parse_finite_number("+0.25", "--bias"), 0.25);
  for (const auto& [text, message] : {std::pair{"nan", "--tension: 'nan' is not finite"},
                                       std::pair{"1e999", "--tension: '1e999' is out of range"},
                                       std::pair{"x", "--tension: 'x' is not a number"}}) {
    try {
      parse_finite_number(text, "--tension");
      ADD_FAILURE() << text << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
}

TEST(ErrorHelpers, FormatAndParseNames) {
  // The shortest digits that read back exactly: short where the value is, all 17 where needed.
  EXPECT_EQ(detail::format_number(0.1), "0.1");
  EXPECT_EQ(detail::format_number(1e-6), "1e-06");
  EXPECT_EQ(detail::format_number(-1e308), "-1e+308");
  EXPECT_EQ(detail::format_number(0.1 + 0.2), "0.30000000000000004");
  for (double v : {1.0 / 3, -2.718281828459045, 5e-324, 1.7976931348623157e308})
    EXPECT_EQ(std::strtod(detail::format_number(v).c_str(), nullptr), v) << detail::format_number(v);
  const std::string_view names[] = {"open", "closed"};
  EXPECT_EQ(detail::parse_name(names, "closed", "ends"), 1u);
  try {
    detail::parse_name(names, "shut", "ends");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown ends 'shut' (use one of open, closed)");
  }
}

}  // namespace
}  // namespace qv
