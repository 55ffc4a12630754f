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

  double number(std::string_view name, double fallback) const {
    auto it = values_.find(name);
    if (it == values_.end()) return fallback;
    double v = 0;
    const auto [end, ec] = std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
    if (ec != std::errc() || end != it->second.data() + it->second.size())
      throw Error(std::string(name) + ": '" + std::string(it->second) + "' is not a number");
    return v;
  }

  long integer(std::string_view name, long fallback, long min, long max) const {
    auto it = values_.find(name);
    if (it == values_.end()) return fallback;
    long v = 0;
    const auto [end, ec] = std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
    if (ec != std::errc() || end != it->second.data() + it->second.size())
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
