#pragma once
// Reading quaternions (and optional times) from CSV for the data tools: the column names of the
// contract, the unit-length check (a small deviation is normalized with one warning, --strict
// makes any an error, --normalize accepts any non-zero quaternion), strictly increasing times,
// and the default unflipping.

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "csv.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/quat.hpp"

namespace qv::app {

// How far |q| may be from 1 before it is an error rather than normalized with a warning, and
// (with --strict) before it is an error at all.
inline constexpr double kFarFromUnit = 1e-2;
inline constexpr double kStrictUnit = 1e-12;

// An option's "W,X,Y,Z" as a non-zero quaternion, normalized; errors name the option and the text.
inline Quatd quaternion_option(const std::string& text, const char* option) {
  std::vector<double> v;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    v.push_back(parse_finite_number(
        std::string_view(text).substr(start, comma == std::string::npos ? std::string::npos : comma - start), option));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != 4)
    throw Error(std::string(option) + ": '" + text + "' has " + std::to_string(v.size()) + " numbers; a quaternion is W,X,Y,Z");
  const Quatd q{v[0], v[1], v[2], v[3]};
  if (!(norm(q) > 0)) throw Error(std::string(option) + ": the zero quaternion is no rotation");
  return normalized(q);
}

struct QuatRow {
  Quatd q;
  double t = 0;
  std::size_t line = 0;
  // The extra columns a tool asked for, in its order (absent optional ones read as their default).
  std::array<double, 6> extra{};
};

// What QuatInput reads and how.
struct QuatInputOptions {
  bool times = false;        // a first column t, strictly increasing
  bool strict = false;       // any deviation from unit length is an error
  bool normalize = false;    // any non-zero quaternion is normalized, silently
  bool scalar_last = false;  // the names listed x,y,z,w (messages, --columns order)
  bool unflip = false;       // consecutive quaternions made to have dot >= 0
  TableOptions table;
  OtherColumns others = OtherColumns::kPass;
  // Columns read after the quaternion's (at most 6), and which of them may be missing (with
  // their default values).
  std::vector<std::string_view> extra, optional;
  std::vector<double> optional_defaults;
};

class QuatInput {
 public:
  // Columns w,x,y,z (x,y,z,w in messages and --columns with scalar_last), t first when `times`.
  QuatInput(const std::string& path, bool times, bool strict, bool scalar_last, bool unflip)
      : QuatInput(path, path == "-" ? "<stdin>" : path, options_of(times, strict, scalar_last, unflip)) {}
  QuatInput(const std::string& path, const QuatInputOptions& o) : QuatInput(path, path == "-" ? "<stdin>" : path, o) {}
  // Reads `path` naming it `name` in messages (a spool of standard input is "<stdin>").
  QuatInput(const std::string& path, const std::string& name, const QuatInputOptions& o)
      : reader_(path == "-" ? CsvReader(path, o.table) : CsvReader(path, name, o.table)), o_(o) {
    std::vector<std::string_view> cols = o.scalar_last ? std::vector<std::string_view>{"x", "y", "z", "w"}
                                                       : std::vector<std::string_view>{"w", "x", "y", "z"};
    if (o.times) cols.insert(cols.begin(), "t");
    cols.insert(cols.end(), o.extra.begin(), o.extra.end());
    reader_.select(cols, o.optional, o.others);
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (reader_.has(k)) consumed_.push_back(std::size_t(reader_.column_of(k)));
  }

  // The next row, validated, normalized and (unless keep-signs) unflipped; nullopt at the end.
  std::optional<QuatRow> next() {
    double v[11];
    const std::size_t o = o_.times ? 1 : 0, width = o + 4 + o_.extra.size();
    for (std::size_t k = 0; k < o_.extra.size(); ++k) {
      for (std::size_t j = 0; j < o_.optional.size(); ++j)
        if (o_.optional[j] == o_.extra[k]) v[o + 4 + k] = j < o_.optional_defaults.size() ? o_.optional_defaults[j] : 0;
    }
    if (!reader_.next(std::span<double>(v, width))) return std::nullopt;
    QuatRow r;
    r.line = reader_.line();
    r.q = o_.scalar_last ? Quatd{v[o + 3], v[o], v[o + 1], v[o + 2]} : Quatd{v[o], v[o + 1], v[o + 2], v[o + 3]};
    for (std::size_t k = 0; k < o_.extra.size(); ++k) r.extra[k] = v[o + 4 + k];
    const double n = norm(r.q);
    const double off = std::abs(n - 1);
    if (o_.normalize) {
      if (!(n > 0))
        throw Error(reader_.where() + ": the quaternion " + to_string(r.q) + " is zero, so it has no direction to normalize");
      // normalized, not q/|q|: 1/|q| overflows below |q| = 5.6e-309, and |q| itself above 1.8e308.
      if (off > 0) r.q = normalized(r.q);
    } else if (off > kFarFromUnit || (o_.strict && off > kStrictUnit)) {
      throw Error(reader_.where() + ": the quaternion " + to_string(r.q) + " has norm " + detail::format_number(n) +
                  (o_.strict ? " (--strict allows no deviation from 1)"
                             : ", more than 0.01 off unit length (--normalize accepts any non-zero quaternion)"));
    } else if (off > kStrictUnit) {
      // Within round-off of unit length the data are kept exactly as given.
      if (normalized_ == 0) first_normalized_ = reader_.where();
      ++normalized_;
      worst_ = std::max(worst_, off);
      r.q = r.q * (1 / n);
    }
    if (o_.times) {
      r.t = v[0];
      if (count_ > 0 && !(r.t > previous_t_))
        throw Error(reader_.where(0) + ": times must increase strictly, but " + detail::format_number(r.t) +
                    " follows " + detail::format_number(previous_t_) + " on line " + std::to_string(previous_line_));
      previous_t_ = r.t;
      previous_line_ = r.line;
    }
    if (o_.unflip && count_ > 0 && dot(previous_q_, r.q) < 0) r.q = -r.q;
    previous_q_ = r.q;
    ++count_;
    return r;
  }

  // The reader (its header and passed columns, for the output's layout), and the header indices
  // of the columns read.
  const CsvReader& reader() const noexcept { return reader_; }
  std::span<const std::size_t> consumed() const noexcept { return consumed_; }
  std::span<const std::string_view> passed() const noexcept { return reader_.passed(); }

  static QuatInputOptions options_of(bool times, bool strict, bool scalar_last, bool unflip) {
    QuatInputOptions o;
    o.times = times, o.strict = strict, o.scalar_last = scalar_last, o.unflip = unflip;
    return o;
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
  QuatInputOptions o_;
  std::vector<std::size_t> consumed_;
  std::size_t count_ = 0, normalized_ = 0, previous_line_ = 0;
  double worst_ = 0, previous_t_ = 0;
  std::string first_normalized_;
  Quatd previous_q_{};
};

}  // namespace qv::app
