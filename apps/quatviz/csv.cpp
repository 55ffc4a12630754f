#include "csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <system_error>

#include "quatviz/core/error.hpp"

namespace qv::app {

namespace {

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

CsvReader::CsvReader(const std::string& path) : path_(path == "-" ? "<stdin>" : path) {
  if (path == "-") {
    file_ = stdin;
  } else {
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) throw Error("cannot read " + path + ": " + std::strerror(errno));
    owns_ = true;
  }
  read_header();
}

CsvReader::CsvReader(std::FILE* file, const std::string& name) : path_(name), file_(file) { read_header(); }

CsvReader::CsvReader(const std::string& path, const std::string& name) : path_(name) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw Error("cannot read " + name + ": " + std::strerror(errno));
  owns_ = true;
  read_header();
}

void CsvReader::read_header() {
  do {
    if (!read_line()) throw Error(path_ + ": empty input (a header row naming the columns is needed)");
  } while (trim(text_).empty());
  split(text_, fields_);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const std::string name(fields_[i]);
    if (name.empty()) throw Error(path_ + ":" + std::to_string(line_) + ":" + std::to_string(i + 1) + ": empty column name");
    for (const std::string& h : header_)
      if (h == name) throw Error(path_ + ":" + std::to_string(line_) + ":" + std::to_string(i + 1) + ": column '" + name + "' appears twice");
    header_.push_back(name);
  }
}

CsvReader::~CsvReader() {
  if (owns_ && file_) std::fclose(file_);
}

bool CsvReader::read_line() {
  text_.clear();
  bool any = false;
  // Byte by byte through the stream's buffer (not fgets, whose strlen would stop at a NUL byte
  // and lose the rest of the line); one reader per stream, so without its lock.
  int c;
  while ((c = getc_unlocked(file_)) != EOF) {
    any = true;
    if (c == '\n') break;
    text_.push_back(char(c));
  }
  if (std::ferror(file_)) throw Error("cannot read " + path_ + ": " + std::strerror(errno));
  if (!any) return false;
  ++line_;
  // A UTF-8 byte order mark before the header is no part of the first column's name.
  if (line_ == 1 && text_.compare(0, 3, "\xEF\xBB\xBF") == 0) text_.erase(0, 3);
  const std::size_t nul = text_.find('\0');
  if (nul != std::string::npos)
    throw Error(path_ + ":" + std::to_string(line_) + ":" + std::to_string(nul + 1) +
                ": a NUL byte (the file is binary, or not text in UTF-8 or ASCII)");
  return true;
}

void CsvReader::select(std::span<const std::string_view> wanted, std::span<const std::string_view> optional) {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    bool known = false;
    for (std::string_view w : wanted) known = known || w == header_[i];
    if (!known) {
      std::string list;
      for (std::string_view w : wanted) list += (list.empty() ? "" : ", ") + std::string(w);
      throw Error(path_ + ":1:" + std::to_string(i + 1) + ": unknown column '" + header_[i] + "' (expected " + list + ")");
    }
  }
  index_.clear();
  selected_names_.assign(wanted.begin(), wanted.end());
  for (std::string_view w : wanted) {
    int found = -1;
    for (std::size_t i = 0; i < header_.size(); ++i)
      if (header_[i] == w) found = int(i);
    bool is_optional = false;
    for (std::string_view o : optional) is_optional = is_optional || o == w;
    if (found < 0 && !is_optional) throw Error(path_ + ":1: missing column '" + std::string(w) + "'");
    index_.push_back(found);
  }
}

bool CsvReader::next(std::span<double> values) {
  do {
    if (!read_line()) return false;
  } while (trim(text_).empty());
  split(text_, fields_);
  if (fields_.size() != header_.size())
    throw Error(where() + ": " + std::to_string(fields_.size()) + " fields, but the header names " +
                std::to_string(header_.size()) + " columns");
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
  return true;
}

std::string CsvReader::where() const { return path_ + ":" + std::to_string(line_); }

std::string CsvReader::where(std::size_t selected) const {
  return where() + ":" + std::to_string(index_[selected] + 1) + " (" + std::string(selected_names_[selected]) + ")";
}

CsvWriter::CsvWriter(const std::string& path, std::span<const std::string> header, int precision)
    : out_(path), file_(out_.get()), precision_(precision) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i) std::fputc(',', file_);
    std::fputs(header[i].c_str(), file_);
  }
  std::fputc('\n', file_);
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::row(std::span<const double> values) {
  // The contract of every tool: a finite, correct result or an error. A computed value that is
  // not finite is a fault of the tool; the output is discarded rather than written with it.
  ++rows_;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw Error("internal error: output row " + std::to_string(rows_) + ", column " + std::to_string(i + 1) +
                  " is not finite (" + detail::format_number(values[i]) + "): stopped before writing it to " + out_.path());
  char buf[40];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) std::fputc(',', file_);
    // +0.0 turns −0.0 into 0, so a value that is zero prints as 0.
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, values[i] + 0.0, std::chars_format::general, precision_);
    std::fwrite(buf, 1, std::size_t(end - buf), file_);
  }
  std::fputc('\n', file_);
}

void CsvWriter::finish() { out_.commit(); }

}  // namespace qv::app
