#pragma once
/// @file
/// The one exception type of QuatViz: every precondition that a caller can break with data
/// (a reflection given as a rotation matrix, an unknown Euler sequence, a zero quaternion
/// passed to log) is reported by throwing qv::Error with a message that names the value.

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace qv {

/// An error in the caller's input, with a message that names the offending value.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
/// `v` in the shortest digits that read back as it (1e-06, 0.1), the form error messages quote
/// values in.
std::string format_number(double v);
/// The shortest digits that read back as the float v.
std::string format_float(float v);
/// The index of `name` in `names`; otherwise throws qv::Error "unknown WHAT 'NAME' (use one of …)".
std::size_t parse_name(std::span<const std::string_view> names, std::string_view name, const char* what);
}  // namespace detail

/// How a text reads as a number (parse_number).
enum class NumberText {
  kFinite,      ///< a finite number (an underflow reads as the nearest subnormal or ±0)
  kNotANumber,  ///< empty, partly numeric, or not a decimal number at all
  kNotFinite,   ///< "nan", "inf", "infinity" in any case, with any sign
  kOutOfRange,  ///< a decimal number beyond the largest finite double (1e400)
};

/// Reads the whole of `text` as a decimal double the way C++'s strtod and Python's float() do:
/// an optional sign (+ or −), digits with an optional point and exponent; an underflow such as
/// 1e-400 is a number (0, or the subnormal nearest it). Leading or trailing blanks are not part
/// of a number. `out` is set for kFinite only.
NumberText parse_number(std::string_view text, double& out) noexcept;

/// parse_number that throws qv::Error "WHAT: 'TEXT' is not a number" (or "is not finite", "is
/// out of range") unless the text is a finite number.
double parse_finite_number(std::string_view text, std::string_view what);

}  // namespace qv
