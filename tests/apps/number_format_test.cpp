// write_general against std::to_chars(general, precision), the reference it must equal byte for
// byte: random doubles over every magnitude, decimal ties, values next to powers of ten, and
// every precision from 1 to 17.
#include "number_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace {

std::string reference(double v, int precision) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  return std::string(buf, r.ptr);
}

std::string ours(double v, int precision) {
  char buf[qv::app::kGeneralNumberMaxChars];
  return std::string(buf, qv::app::write_general(buf, v, precision));
}

void expect_same(double v, int precision) {
  ASSERT_EQ(ours(v, precision), reference(v, precision)) << "v bits " << std::bit_cast<std::uint64_t>(v) << ", precision " << precision;
}

TEST(WriteGeneral, MatchesToCharsOnRandomBitPatterns) {
  std::mt19937_64 rng(20261217);
  for (int i = 0; i < 400000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    expect_same(v, 17);
    expect_same(v, int(rng() % 17) + 1);
  }
}

TEST(WriteGeneral, MatchesToCharsOnRotationDataMagnitudes) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-20, 20);
  for (int i = 0; i < 400000; ++i) {
    const double v = unit(rng) * std::pow(10.0, exponent(rng));
    expect_same(v, 17);
    expect_same(v, 12);
    expect_same(v, int(rng() % 17) + 1);
  }
}

TEST(WriteGeneral, MatchesToCharsOnTiesAndPowerOfTenEdges) {
  // Exact binary ties at short precisions (2.5 → "2", 0.125 → "0.12"), powers of ten and their
  // neighbours (where the digit count and the fixed/scientific choice change), small integers.
  for (int precision = 1; precision <= 17; ++precision) {
    for (double v : {0.5, 1.5, 2.5, 0.125, 0.375, 1.0 / 1024, 12345.5, 0.0625, 9.5, 99.5, 999.5}) {
      expect_same(v, precision);
      expect_same(-v, precision);
    }
    for (int e = -30; e <= 30; ++e) {
      const double p = std::pow(10.0, e);
      for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300), p * 0.99999999999999994, p * 9.9999999999999995})
        expect_same(v, precision);
    }
    for (int n = 1; n < 2000; n += 7) expect_same(double(n), precision);
  }
  for (double v : {0.0, -0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 1e-16, 1e16, 1e17})
    for (int precision = 1; precision <= 17; ++precision) expect_same(v, precision);
}

}  // namespace
