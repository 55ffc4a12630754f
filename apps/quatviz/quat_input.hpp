#pragma once
// Reading quaternions (and optional times) from CSV for the data tools: the column names of the
// contract, the unit-length check (a small deviation is normalized with one warning, --strict
// makes any an error), strictly increasing times, and the default unflipping.

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "csv.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/quat.hpp"

namespace qv::app {

// How far |q| may be from 1 before it is an error rather than normalized with a warning, and
// (with --strict) before it is an error at all.
inline constexpr double kFarFromUnit = 1e-2;
inline constexpr double kStrictUnit = 1e-12;

struct QuatRow {
  Quatd q;
  double t = 0;
  std::size_t line = 0;
};

class QuatInput {
 public:
  // Columns w,x,y,z (x,y,z,w order with scalar_last, which only changes the expected order of
  // the names in messages), plus t when `times`.
  QuatInput(const std::string& path, bool times, bool strict, bool scalar_last, bool unflip)
      : QuatInput(path, path == "-" ? "<stdin>" : path, times, strict, scalar_last, unflip) {}
  // Reads `path` naming it `name` in messages (a spool of standard input is "<stdin>").
  QuatInput(const std::string& path, const std::string& name, bool times, bool strict, bool scalar_last,
            bool unflip = false)
      : reader_(path == "-" ? CsvReader(path) : CsvReader(path, name)), times_(times), strict_(strict), unflip_(unflip) {
    std::vector<std::string_view> cols = scalar_last ? std::vector<std::string_view>{"x", "y", "z", "w"}
                                                     : std::vector<std::string_view>{"w", "x", "y", "z"};
    if (times) cols.insert(cols.begin(), "t");
    reader_.select(cols);
    scalar_last_ = scalar_last;
  }

  // The next row, validated, normalized and (unless keep-signs) unflipped; nullopt at the end.
  std::optional<QuatRow> next() {
    double v[5];
    if (!reader_.next(std::span<double>(v, times_ ? 5 : 4))) return std::nullopt;
    const std::size_t o = times_ ? 1 : 0;
    QuatRow r;
    r.line = reader_.line();
    r.q = scalar_last_ ? Quatd{v[o + 3], v[o], v[o + 1], v[o + 2]} : Quatd{v[o], v[o + 1], v[o + 2], v[o + 3]};
    const double n = norm(r.q);
    const double off = std::abs(n - 1);
    if (off > kFarFromUnit || (strict_ && off > kStrictUnit))
      throw Error(reader_.where() + ": the quaternion " + to_string(r.q) + " has norm " + detail::format_number(n) +
                  (strict_ ? " (--strict allows no deviation from 1)" : ", too far from unit length to be a rotation"));
    // Within round-off of unit length the data are kept exactly as given.
    if (off > kStrictUnit) {
      if (normalized_ == 0) first_normalized_ = reader_.where();
      ++normalized_;
      worst_ = std::max(worst_, off);
      r.q = r.q * (1 / n);
    }
    if (times_) {
      r.t = v[0];
      if (count_ > 0 && !(r.t > previous_t_))
        throw Error(reader_.where(0) + ": times must increase strictly, but " + detail::format_number(r.t) +
                    " follows " + detail::format_number(previous_t_) + " on line " + std::to_string(previous_line_));
      previous_t_ = r.t;
      previous_line_ = r.line;
    }
    if (unflip_ && count_ > 0 && dot(previous_q_, r.q) < 0) r.q = -r.q;
    previous_q_ = r.q;
    ++count_;
    return r;
  }

  std::size_t count() const noexcept { return count_; }
  const std::string& path() const noexcept { return reader_.path(); }
  // "FILE:LINE" of the row last read.
  std::string where() const { return reader_.where(); }

  // One line on standard error if any quaternion was normalized.
  void report_normalized() const {
    if (normalized_ == 0) return;
    std::fprintf(stderr,
                 "quatviz: warning: normalized %zu quaternions whose norm was off 1 by up to %.3g (first at %s); "
                 "--strict makes this an error\n",
                 normalized_, worst_, first_normalized_.c_str());
  }

 private:
  CsvReader reader_;
  bool times_, strict_, unflip_, scalar_last_ = false;
  std::size_t count_ = 0, normalized_ = 0, previous_line_ = 0;
  double worst_ = 0, previous_t_ = 0;
  std::string first_normalized_;
  Quatd previous_q_{};
};

}  // namespace qv::app
