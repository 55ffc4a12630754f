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
/// `v` with 17 significant digits ("%.17g"), the form error messages quote values in.
std::string format_number(double v);
/// The index of `name` in `names`; otherwise throws qv::Error "unknown WHAT 'NAME' (use one of …)".
std::size_t parse_name(std::span<const std::string_view> names, std::string_view name, const char* what);
}  // namespace detail

}  // namespace qv
