#include "csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <system_error>

#include <unistd.h>

#include "cli.hpp"
#include "number_format.hpp"
#include "quatviz/core/error.hpp"

namespace qv::app {

namespace {

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// A 1-based column position written as digits, or 0.
std::size_t position_of(std::string_view name) {
  std::size_t v = 0;
  if (name.empty() || name.size() > 9) return 0;
  for (char c : name) {
    if (c < '0' || c > '9') return 0;
    v = v * 10 + std::size_t(c - '0');
  }
  return v;
}

std::string joined(std::span<const std::string_view> names) {
  std::string list;
  for (std::string_view n : names) list += (list.empty() ? "" : ",") + std::string(n);
  return list;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

void split(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

}  // namespace

void declare_table_options(CLI::App& app, TableOptions& options, const std::string& reads) {
  repeated_option(app, "--columns", options.columns,
                  "the input's names (or 1-based positions) for the columns read, in the order " + reads +
                      ", comma-separated: when they are called something else");
  flag_option(app, "--no-header", options.no_header,
              "the input has no header row: its columns are c1, c2, ... and those read are the first ones "
              "(or those --columns numbers)");
}

InputSpool::InputSpool(const std::string& path) : path_(path), name_(path) {
  if (path != "-") return;
  temp_.emplace(std::filesystem::temp_directory_path(), "quatviz-stdin");
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0)
    if (std::fwrite(buf, 1, n, temp_->get()) != n) break;
  const bool failed = std::fflush(temp_->get()) != 0 || std::ferror(temp_->get()) || std::ferror(stdin);
  if (failed) throw Error("cannot spool standard input to " + temp_->path().string() + ": " + std::strerror(errno));
  path_ = temp_->path().string();
  name_ = "<stdin>";
}

CsvReader::CsvReader(const std::string& path, const TableOptions& table)
    : table_(table), path_(path == "-" ? "<stdin>" : path) {
  if (path == "-") {
    file_ = stdin;
  } else {
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) throw Error("cannot read " + path + ": " + std::strerror(errno));
    owns_ = true;
  }
  read_header();
}

CsvReader::CsvReader(std::FILE* file, const std::string& name, const TableOptions& table)
    : table_(table), path_(name), file_(file) {
  read_header();
}

CsvReader::CsvReader(const std::string& path, const std::string& name, const TableOptions& table)
    : table_(table), path_(name) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw Error("cannot read " + name + ": " + std::strerror(errno));
  owns_ = true;
  read_header();
}

void CsvReader::read_header() {
  // --columns may be given once with commas or repeated: one list either way.
  std::vector<std::string> names;
  for (const std::string& c : table_.columns) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = c.find(',', start);
      names.emplace_back(trim(std::string_view(c).substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
      if (names.back().empty()) throw Error("--columns: an empty column name in '" + c + "'");
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  table_.columns = std::move(names);
  do {
    if (!read_line()) {
      if (table_.no_header) throw Error(path_ + ": empty input (no rows)");
      throw Error(path_ + ": empty input (a header row naming the columns is needed; --no-header reads a file "
                          "without one)");
    }
  } while (trim(text_).empty());
  split(text_, fields_);
  if (table_.detect_header && !table_.no_header) {
    bool numbers = true;
    for (std::string_view f : fields_) {
      double v = 0;
      numbers = numbers && parse_number(f, v) == NumberText::kFinite;
    }
    table_.no_header = numbers;
  }
  if (table_.no_header) {
    for (std::size_t i = 0; i < fields_.size(); ++i) header_.push_back("c" + std::to_string(i + 1));
    pending_ = true;
    return;
  }
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const std::string name(fields_[i]);
    if (name.empty()) throw Error(path_ + ":" + std::to_string(line_) + ":" + std::to_string(i + 1) + ": empty column name");
    for (const std::string& h : header_)
      if (same_name(h, name))
        throw Error(path_ + ":" + std::to_string(line_) + ":" + std::to_string(i + 1) + ": column '" + name +
                    "' appears twice" + (h == name ? "" : " (as '" + h + "': names match in any case)"));
    header_.push_back(name);
  }
}

CsvReader::~CsvReader() {
  if (owns_ && file_) std::fclose(file_);
}

bool CsvReader::fill() {
  if (buffer_.empty()) buffer_.resize(1 << 16);
  begin_ = 0;
  end_ = std::fread(buffer_.data(), 1, buffer_.size(), file_);
  if (std::ferror(file_)) throw Error("cannot read " + path_ + ": " + std::strerror(errno));
  return end_ > 0;
}

bool CsvReader::read_line() {
  if (pending_) {
    pending_ = false;
    return true;
  }
  text_.clear();
  bool any = false;
  // Block by block with memchr for the line's end (not fgets, whose strlen would stop at a NUL
  // byte and lose the rest of the line).
  for (;;) {
    if (begin_ == end_ && !fill()) break;
    any = true;
    const char* start = buffer_.data() + begin_;
    const void* newline = std::memchr(start, '\n', end_ - begin_);
    if (newline) {
      const std::size_t n = std::size_t(static_cast<const char*>(newline) - start);
      text_.append(start, n);
      begin_ += n + 1;
      break;
    }
    text_.append(start, end_ - begin_);
    begin_ = end_;
  }
  if (!any) return false;
  ++line_;
  // A UTF-8 byte order mark before the header is no part of the first column's name.
  if (line_ == 1 && text_.compare(0, 3, "\xEF\xBB\xBF") == 0) text_.erase(0, 3);
  if (const void* nul = std::memchr(text_.data(), '\0', text_.size()))
    throw Error(path_ + ":" + std::to_string(line_) + ":" +
                std::to_string(static_cast<const char*>(nul) - text_.data() + 1) +
                ": a NUL byte (the file is binary, or not text in UTF-8 or ASCII)");
  return true;
}

void CsvReader::select(std::span<const std::string_view> wanted, std::span<const std::string_view> optional,
                       OtherColumns others) {
  const std::vector<std::string>& given = table_.columns;
  if (!given.empty() && given.size() != wanted.size()) {
    throw Error("--columns names " + std::to_string(given.size()) + " columns, but " + std::to_string(wanted.size()) +
                " are read here (" + joined(wanted) + ", in this order)");
  }
  index_.clear();
  selected_names_.clear();
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    const std::string_view look = given.empty() ? wanted[k] : std::string_view(given[k]);
    int found = -1;
    if (const std::size_t at = position_of(look); at > 0 && (!given.empty())) {
      if (at > header_.size())
        throw Error("--columns: column " + std::to_string(at) + " (for " + std::string(wanted[k]) + ") is past the " +
                    std::to_string(header_.size()) + " columns of " + path_);
      found = int(at - 1);
    } else if (table_.no_header && given.empty()) {
      if (k < header_.size()) found = int(k);
    } else {
      for (std::size_t i = 0; i < header_.size(); ++i)
        if (same_name(header_[i], look)) found = int(i);
    }
    bool is_optional = false;
    for (std::string_view o : optional) is_optional = is_optional || o == wanted[k];
    if (found < 0 && !is_optional) {
      std::string header;
      for (const std::string& h : header_) header += (header.empty() ? "" : ",") + h;
      throw Error(path_ + ":1: no column '" + std::string(look) + "'" +
                  (look == wanted[k] ? "" : " (for " + std::string(wanted[k]) + ")") + " among " + header +
                  (given.empty() ? " (--columns names the columns when they are called something else)" : ""));
    }
    for (int j : index_)
      if (found >= 0 && j == found)
        throw Error("--columns: column " + std::to_string(found + 1) + " is named for two of " + joined(wanted));
    index_.push_back(found);
    selected_names_.push_back(found >= 0 ? std::string_view(header_[std::size_t(found)]) : wanted[k]);
  }
  passed_.clear();
  if (others == OtherColumns::kPass)
    for (std::size_t i = 0; i < header_.size(); ++i) {
      bool read = false;
      for (int j : index_) read = read || j == int(i);
      if (!read) passed_.push_back(i);
    }
}

bool CsvReader::next(std::span<double> values) {
  do {
    if (!read_line()) return false;
  } while (trim(text_).empty());
  split(text_, fields_);
  if (fields_.size() != header_.size())
    throw Error(where() + ": " + std::to_string(fields_.size()) + " fields, but " +
                (table_.no_header ? "the first row has " : "the header names ") + std::to_string(header_.size()) +
                " columns");
  for (std::size_t k = 0; k < index_.size() && k < values.size(); ++k) {
    if (index_[k] < 0) continue;
    const std::string_view f = fields_[std::size_t(index_[k])];
    double v = 0;
    switch (parse_number(f, v)) {
      case NumberText::kFinite:
        break;
      case NumberText::kNotFinite:
        throw Error(where(k) + ": '" + std::string(f) + "' is not finite");
      case NumberText::kOutOfRange:
        throw Error(where(k) + ": '" + std::string(f) + "' is out of range (beyond ±1.8e308)");
      case NumberText::kNotANumber:
        throw Error(where(k) + ": '" + std::string(f) + "' is not a number");
    }
    values[k] = v;
  }
  passed_fields_.clear();
  for (std::size_t i : passed_) passed_fields_.push_back(fields_[i]);
  return true;
}

std::string CsvReader::where() const { return path_ + ":" + std::to_string(line_); }

std::string CsvReader::where(std::size_t selected) const {
  return where() + ":" + std::to_string(index_[selected] + 1) + " (" + std::string(selected_names_[selected]) + ")";
}

RowLayout pass_through_layout(const CsvReader& in, std::span<const std::size_t> consumed,
                              std::span<const std::string> outputs) {
  RowLayout layout;
  const auto& header = in.header();
  const auto& passed = in.passed_columns();
  auto add_outputs = [&] {
    for (std::size_t j = 0; j < outputs.size(); ++j) {
      layout.header.push_back(outputs[j]);
      layout.source.push_back(int(j));
    }
  };
  bool placed = false;
  for (std::size_t i = 0; i < header.size(); ++i) {
    bool is_consumed = false;
    for (std::size_t c : consumed) is_consumed = is_consumed || c == i;
    if (is_consumed) {
      if (!placed) add_outputs(), placed = true;
      continue;
    }
    for (std::size_t p = 0; p < passed.size(); ++p)
      if (passed[p] == i) {
        for (const std::string& o : outputs)
          if (same_name(o, header[i]))
            throw Error(in.path() + ":1: the input's column '" + header[i] + "' would pass through beside this tool's '" +
                        o + "': rename it, or name the columns to read with --columns");
        layout.header.push_back(header[i]);
        layout.source.push_back(-int(p) - 1);
      }
  }
  if (!placed) add_outputs();
  return layout;
}

RowLayout own_layout(std::span<const std::string> outputs) {
  RowLayout layout;
  for (std::size_t j = 0; j < outputs.size(); ++j) {
    layout.header.push_back(outputs[j]);
    layout.source.push_back(int(j));
  }
  return layout;
}

CsvWriter::CsvWriter(const std::string& path, std::span<const std::string> header, int precision)
    : CsvWriter(path, own_layout(header), precision) {}

CsvWriter::CsvWriter(const std::string& path, RowLayout layout, int precision)
    : out_(path), file_(out_.get()), layout_(std::move(layout)), precision_(precision) {
  terminal_ = isatty(fileno(file_)) != 0;
  for (std::size_t i = 0; i < layout_.header.size(); ++i) {
    if (i) std::fputc(',', file_);
    std::fputs(layout_.header[i].c_str(), file_);
  }
  std::fputc('\n', file_);
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::write_number(double v) {
  // +0.0 turns −0.0 into 0, so a value that is zero prints as 0.
  char buf[kGeneralNumberMaxChars];
  line_.append(buf, std::size_t(write_general(buf, v + 0.0, precision_) - buf));
}

void CsvWriter::row(std::span<const double> values, std::span<const std::string_view> passed) {
  // The contract of every tool: a finite, correct result or an error. A computed value that is
  // not finite is a fault of the tool; the output is discarded rather than written with it.
  ++rows_;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw Error("internal error: output row " + std::to_string(rows_) + ", column " + std::to_string(i + 1) +
                  " is not finite (" + detail::format_number(values[i]) + "): stopped before writing it to " + out_.path());
  for (std::size_t i = 0; i < layout_.source.size(); ++i) {
    if (i) line_.push_back(',');
    const int s = layout_.source[i];
    if (s >= 0) {
      write_number(values[std::size_t(s)]);
    } else {
      line_.append(passed[std::size_t(-s - 1)]);
    }
  }
  line_.push_back('\n');
  if (terminal_ || line_.size() >= kFlushBytes) flush_rows();
}

void CsvWriter::flush_rows() {
  std::fwrite(line_.data(), 1, line_.size(), file_);
  line_.clear();
}

void CsvWriter::finish() {
  flush_rows();
  out_.commit();
}

}  // namespace qv::app
