#pragma once
// A small parser for `--name value` and `--flag` arguments of the quatviz subcommands: every
// argument must be known, every value must parse, and the errors name the argument.

#include <charconv>
#include <map>
#include <set>
#include <span>
#include <string>
#include <string_view>

#include "quatviz/core/error.hpp"

namespace qv::app {

class Args {
 public:
  // `valued` take a value, `flags` do not; anything else is an error naming it.
  Args(std::string_view command, std::span<const std::string_view> args, std::set<std::string_view> valued,
       std::set<std::string_view> flags)
      : command_(command) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string_view a = args[i];
      if (valued.count(a)) {
        if (i + 1 >= args.size()) throw Error(std::string(a) + " needs a value");
        values_[a] = args[++i];
      } else if (flags.count(a)) {
        flags_.insert(a);
      } else {
        throw Error("unknown argument '" + std::string(a) + "' (see 'quatviz " + std::string(command_) + " --help')");
      }
    }
  }

  bool has(std::string_view name) const { return values_.count(name) || flags_.count(name); }

  std::string_view text(std::string_view name, std::string_view fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }

  // A finite number (an optional sign, an underflow read as a number); NaN, infinities and
  // text are errors naming the option.
  double number(std::string_view name, double fallback) const {
    auto it = values_.find(name);
    if (it == values_.end()) return fallback;
    return parse_finite_number(it->second, name);
  }

  // A finite number in [min, max]; errors name the option, the value and the range.
  double number(std::string_view name, double fallback, double min, double max) const {
    const double v = number(name, fallback);
    if (v < min || v > max)
      throw Error(std::string(name) + ": " + detail::format_number(v) + " is outside [" + detail::format_number(min) +
                  ", " + detail::format_number(max) + "]");
    return v;
  }

  long integer(std::string_view name, long fallback, long min, long max) const {
    auto it = values_.find(name);
    if (it == values_.end()) return fallback;
    std::string_view t = it->second;
    if (t.size() > 1 && t.front() == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
    long v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range)
      throw Error(std::string(name) + ": " + std::string(it->second) + " is outside [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
    if (ec != std::errc() || end != t.data() + t.size())
      throw Error(std::string(name) + ": '" + std::string(it->second) + "' is not an integer");
    if (v < min || v > max)
      throw Error(std::string(name) + ": " + std::to_string(v) + " is outside [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
    return v;
  }

 private:
  std::string_view command_;
  std::map<std::string_view, std::string_view> values_;
  std::set<std::string_view> flags_;
};

}  // namespace qv::app
