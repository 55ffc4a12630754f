#pragma once
// Decimal output of the data tools: a double to `precision` significant digits, exactly as
// printf("%.*g") and std::to_chars(general, precision) write it (correctly rounded, ties to
// even, trailing zeros dropped), in a third of their time on the magnitudes rotation data has.
#include <cstddef>

namespace qv::app {

/// The longest text write_general can produce (sign, 17 digits, point, exponent).
inline constexpr std::size_t kGeneralNumberMaxChars = 32;

/// Writes v with `precision` significant digits in %g style at out; returns the end.
/// Preconditions: v finite; 1 ≤ precision ≤ 17; out holds kGeneralNumberMaxChars.
/// Exact in 128-bit integers for 1e-16 ≤ |v| < 10^precision (v·10^p = m·5^p·2^(e+p) with
/// 5^p < 2^75); elsewhere (subnormal, huge, tiny) it hands over to std::to_chars.
char* write_general(char* out, double v, int precision);

}  // namespace qv::app
