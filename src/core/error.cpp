// Out-of-line throw helpers, so that the inline hot paths carry only a call on their cold
// branch, and the message formatting lives in one place.

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cctype>
#include <limits>
#include <string>
#include <system_error>

#include "quatviz/core/error.hpp"
#include "quatviz/core/projection.hpp"
#include "quatviz/core/quat.hpp"
#include "quatviz/core/sphere.hpp"

namespace qv {

std::string to_string(const Quat<double>& q) {
  return "(" + detail::format_number(q.w) + ", " + detail::format_number(q.x) + ", " + detail::format_number(q.y) + ", " +
         detail::format_number(q.z) + ")";
}

namespace detail {

// libc++ before LLVM 17 (emscripten's) has no floating-point to_chars or from_chars: there the
// shortest digits are searched with snprintf and strtod, which give the same text.
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
#define QV_FLOAT_CHARCONV 1
#endif

template <class T>
std::string shortest_text(T v) {
  char buf[48];
#ifdef QV_FLOAT_CHARCONV
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, ec == std::errc() ? end : buf);
#else
  for (int digits = 1; digits <= std::numeric_limits<T>::max_digits10; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, double(v));
    if (T(std::strtod(buf, nullptr)) == v || !std::isfinite(v)) break;
  }
  return buf;
#endif
}

std::string format_number(double v) {
  // The shortest digits that read back as v (1e-06, not 9.9999999999999995e-07).
  return shortest_text(v);
}

std::string format_float(float v) { return shortest_text(v); }

std::size_t parse_name(std::span<const std::string_view> names, std::string_view name, const char* what) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  std::string list;
  for (std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  throw Error("unknown " + std::string(what) + " '" + std::string(name) + "' (use one of " + list + ")");
}

void throw_not_invertible(const char* what, double w, double x, double y, double z) {
  throw Error(std::string("cannot ") + what + " the quaternion " + to_string(Quat<double>{w, x, y, z}) +
              ": its norm is zero or not finite");
}

void throw_inverse_overflows(double w, double x, double y, double z) {
  const Quat<double> q{w, x, y, z};
  throw Error("cannot invert the quaternion " + to_string(q) + ": its inverse overflows (|q| = " +
              format_number(norm(q)) + " is below 1/max)");
}

void throw_size_mismatch(const char* function, std::size_t a, std::size_t b) {
  throw Error(std::string(function) + ": sizes differ (" + std::to_string(a) + " and " + std::to_string(b) + ")");
}

void throw_lift_outside_ball(const char* function, double length) {
  throw Error(std::string(function) + ": the vector part has length " + format_number(length) +
              " > 1, so no point of the unit sphere projects there");
}

void throw_not_finite(const char* function) {
  throw Error(std::string(function) + ": an input component is NaN or infinite");
}

}  // namespace detail

NumberText parse_number(std::string_view text, double& out) noexcept {
  std::string_view t = text;
  // from_chars takes no '+': one is allowed before the digits, as strtod and float() allow.
  if (!t.empty() && t.front() == '+') {
    t.remove_prefix(1);
    if (!t.empty() && (t.front() == '+' || t.front() == '-')) return NumberText::kNotANumber;
  }
  if (t.empty()) return NumberText::kNotANumber;
  double v = 0;
#ifdef QV_FLOAT_CHARCONV
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
#else
  // strtod, held to from_chars' grammar: no leading space, no hexadecimal, the whole text.
  std::errc ec{};
  const char* end = t.data();
  {
    char buf[512];
    if (t.size() >= sizeof buf || std::isspace(static_cast<unsigned char>(t.front())) ||
        t.find_first_of("xX") != std::string_view::npos)
      return NumberText::kNotANumber;
    t.copy(buf, t.size());
    buf[t.size()] = '\0';
    char* stop = nullptr;
    errno = 0;
    v = std::strtod(buf, &stop);
    end = t.data() + (stop - buf);
    if (stop == buf) ec = std::errc::invalid_argument;
    else if (errno == ERANGE) ec = std::errc::result_out_of_range;
  }
#endif
  if (end != t.data() + t.size()) return NumberText::kNotANumber;
  if (ec == std::errc::invalid_argument) return NumberText::kNotANumber;
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves v alone out of range; strtod tells an underflow (a tiny result) from an
    // overflow (±HUGE_VAL).
    char buf[512];
    if (t.size() >= sizeof buf) return NumberText::kOutOfRange;
    t.copy(buf, t.size());
    buf[t.size()] = '\0';
    errno = 0;
    const double r = std::strtod(buf, nullptr);
    if (std::isinf(r)) return NumberText::kOutOfRange;
    out = r;
    return NumberText::kFinite;
  }
  if (!std::isfinite(v)) return NumberText::kNotFinite;
  out = v;
  return NumberText::kFinite;
}

double parse_finite_number(std::string_view text, std::string_view what) {
  double v = 0;
  switch (parse_number(text, v)) {
    case NumberText::kFinite:
      return v;
    case NumberText::kNotFinite:
      throw Error(std::string(what) + ": '" + std::string(text) + "' is not finite (give a finite number)");
    case NumberText::kOutOfRange:
      throw Error(std::string(what) + ": '" + std::string(text) + "' is out of range (beyond ±1.8e308)");
    case NumberText::kNotANumber:
      break;
  }
  throw Error(std::string(what) + ": '" + std::string(text) + "' is not a number");
}

}  // namespace qv
