#pragma once
/// @file
/// The one exception type of QuatViz: every precondition that a caller can break with data
/// (a reflection given as a rotation matrix, an unknown Euler sequence, a zero quaternion
/// passed to log) is reported by throwing qv::Error with a message that names the value.

#include <stdexcept>
#include <string>

namespace qv {

/// An error in the caller's input, with a message that names the offending value.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
/// `v` with 17 significant digits ("%.17g"), the form error messages quote values in.
std::string format_number(double v);
}  // namespace detail

}  // namespace qv
