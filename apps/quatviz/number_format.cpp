#include "number_format.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace qv::app {
namespace {

__extension__ typedef unsigned __int128 U128;

constexpr std::array<std::uint64_t, 28> kPow5 = [] {
  std::array<std::uint64_t, 28> p{};
  p[0] = 1;
  for (std::size_t i = 1; i < p.size(); ++i) p[i] = p[i - 1] * 5;
  return p;
}();

constexpr std::array<std::uint64_t, 20> kPow10 = [] {
  std::array<std::uint64_t, 20> p{};
  p[0] = 1;
  for (std::size_t i = 1; i < p.size(); ++i) p[i] = p[i - 1] * 10;
  return p;
}();

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr int kMaxPow5 = 32;  // 5^32 < 2^75, so m·5^p < 2^128

U128 pow5(int p) {
  return p < int(kPow5.size()) ? U128(kPow5[std::size_t(p)]) : U128(kPow5[27]) * kPow5[std::size_t(p - 27)];
}

// round(m·2^e2·10^p), ties to even; false when it does not fit this exact scheme.
bool scaled_round(std::uint64_t m, int e2, int p, std::uint64_t& x) {
  if (p < 0 || p > kMaxPow5) return false;
  const U128 n = U128(m) * pow5(p);
  const int s = e2 + p;  // v·10^p = n·2^s
  if (s >= 0) {
    if (s >= 64 || (n >> (64 - s)) != 0) return false;
    x = std::uint64_t(n << s);
    return true;
  }
  const int shift = -s;
  if (shift >= 128) return false;
  const U128 q = n >> shift;
  const U128 rem = n - (q << shift);
  const U128 half = U128(1) << (shift - 1);
  U128 r = q;
  if (rem > half || (rem == half && (q & 1))) ++r;
  if (r >> 64) return false;
  x = std::uint64_t(r);
  return true;
}

// Writes the `count` ≤ 8 digits of x (zero-padded on the left) ending at end, in 32-bit steps.
void write_digits_32(char* end, std::uint32_t x, int count) {
  while (count >= 2) {
    const std::size_t d = std::size_t(x % 100) * 2;
    x /= 100;
    end -= 2;
    std::memcpy(end, kDigitPairs + d, 2);
    count -= 2;
  }
  if (count) *--end = char('0' + x % 10);
}

// Writes the `count` ≤ 19 digits of x (zero-padded on the left) ending at end: blocks of eight,
// whose digit chains are independent of one another.
void write_digits(char* end, std::uint64_t x, int count) {
  constexpr std::uint64_t kBlock = 100000000;
  while (count > 8) {
    // Eight digits as four independent pairs.
    const auto b = std::uint32_t(x % kBlock);
    const std::uint32_t hi = b / 10000, lo = b % 10000;
    std::memcpy(end - 8, kDigitPairs + std::size_t(hi / 100) * 2, 2);
    std::memcpy(end - 6, kDigitPairs + std::size_t(hi % 100) * 2, 2);
    std::memcpy(end - 4, kDigitPairs + std::size_t(lo / 100) * 2, 2);
    std::memcpy(end - 2, kDigitPairs + std::size_t(lo % 100) * 2, 2);
    x /= kBlock;
    end -= 8;
    count -= 8;
  }
  write_digits_32(end, std::uint32_t(x), count);
}

char* fallback(char* out, double v, int precision) {
  return std::to_chars(out, out + kGeneralNumberMaxChars, v, std::chars_format::general, precision).ptr;
}

}  // namespace

char* write_general(char* out, double v, int precision) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  const int biased = int((bits >> 52) & 0x7ff);
  if (biased == 0 || biased == 0x7ff) return fallback(out, v, precision);  // zero, subnormal, inf, nan
  const std::uint64_t m = (bits & ((std::uint64_t(1) << 52) - 1)) | (std::uint64_t(1) << 52);
  const int e2 = biased - 1075;  // |v| = m·2^e2, m in [2^52, 2^53)
  // k = floor(log10 |v|) is floor((e2 + 52)·log10 2) or one more; 78913/2^18 ≈ log10 2.
  int k = ((e2 + 52) * 78913) >> 18;
  std::uint64_t x;
  if (!scaled_round(m, e2, precision - 1 - k, x)) return fallback(out, v, precision);
  if (x >= kPow10[std::size_t(precision)]) {
    ++k;
    if (!scaled_round(m, e2, precision - 1 - k, x)) return fallback(out, v, precision);
  }
  if (x >= kPow10[std::size_t(precision)]) {  // rounding carried to the next power of ten
    x /= 10;
    ++k;
  }
  int digits = precision;
  while (digits > 1 && x % 10 == 0) x /= 10, --digits;

  char* p = out;
  if (bits >> 63) *p++ = '-';
  if (k < -4 || k >= precision) {  // scientific: d[.ddd]e±XX
    char buf[20];
    write_digits(buf + digits, x, digits);
    *p++ = buf[0];
    if (digits > 1) {
      *p++ = '.';
      std::memcpy(p, buf + 1, std::size_t(digits - 1));
      p += digits - 1;
    }
    *p++ = 'e';
    *p++ = k < 0 ? '-' : '+';
    const int a = k < 0 ? -k : k;
    const int width = a >= 100 ? 3 : 2;
    write_digits(p + width, std::uint64_t(a), width);
    return p + width;
  }
  if (k >= 0) {  // fixed, the point after k + 1 digits
    const int whole = k + 1;
    if (digits <= whole) {
      write_digits(p + digits, x, digits);
      std::memset(p + digits, '0', std::size_t(whole - digits));
      return p + whole;
    }
    char buf[20];
    write_digits(buf + digits, x, digits);
    std::memcpy(p, buf, std::size_t(whole));
    p += whole;
    *p++ = '.';
    std::memcpy(p, buf + whole, std::size_t(digits - whole));
    return p + (digits - whole);
  }
  // 0.000ddd
  *p++ = '0';
  *p++ = '.';
  const int zeros = -k - 1;
  std::memset(p, '0', std::size_t(zeros));
  p += zeros;
  write_digits(p + digits, x, digits);
  return p + digits;
}

}  // namespace qv::app
