#pragma once
// CSV tables for the quatviz data tools: a header row names the columns; '-' is standard input
// or output. The reader parses only the columns it is asked for and names file, line and column
// in every error; the writer writes to a temporary file renamed on success, so a failed command
// leaves no partial output.

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "quatviz/scene/output_file.hpp"

namespace qv::app {

class CsvReader {
 public:
  // Opens `path` ('-': standard input) and reads its header row. Errors: a file that cannot be
  // opened, an empty file, an empty or repeated column name.
  explicit CsvReader(const std::string& path);
  // Reads an already open stream (not closed here); `name` stands for it in messages.
  CsvReader(std::FILE* file, const std::string& name);
  // Reads `path`, naming it `name` in messages (a spool of standard input is "<stdin>").
  CsvReader(const std::string& path, const std::string& name);
  ~CsvReader();
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

  const std::string& path() const noexcept { return path_; }
  const std::vector<std::string>& header() const noexcept { return header_; }

  // Selects the columns to read, in this order. Every header column must be among `wanted`
  // (an unknown column is an error naming it), and every `wanted` column must be in the header
  // unless it is in `optional` (a missing column is an error naming it); missing optional ones
  // read as NaN-free absent (index −1).
  void select(std::span<const std::string_view> wanted, std::span<const std::string_view> optional = {});
  // Whether a selected column is present.
  bool has(std::size_t selected) const noexcept { return index_[selected] >= 0; }

  // Reads the next data row's selected columns into `values`; false at the end of the input.
  // Blank lines are skipped. Errors name the file, line and column: a row with the wrong number
  // of fields, an unparsable number, NaN or infinity.
  bool next(std::span<double> values);

  std::size_t line() const noexcept { return line_; }
  // "FILE:LINE:COLUMN (NAME)" for selected column `selected` of the current line.
  std::string where(std::size_t selected) const;
  // "FILE:LINE" of the current line.
  std::string where() const;

 private:
  bool read_line();
  void read_header();

  std::string path_;
  std::FILE* file_ = nullptr;
  bool owns_ = false;
  std::string text_;
  std::size_t line_ = 0;
  std::vector<std::string> header_;
  std::vector<int> index_;          // header index of each selected column, −1 when absent
  std::vector<std::string_view> selected_names_;
  std::vector<std::string_view> fields_;
};

class CsvWriter {
 public:
  // Writes to `path` ('-': standard output) through an OutputFile (quatviz/scene/output_file.hpp):
  // whole or not at all, devices written in place, the temporary removed on failure or a signal.
  CsvWriter(const std::string& path, std::span<const std::string> header, int precision);
  ~CsvWriter();  // without finish(): the output is discarded
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void row(std::span<const double> values);
  // Flushes, closes and renames; errors name the path.
  void finish();

 private:
  OutputFile out_;
  std::FILE* file_ = nullptr;
  int precision_;
  std::size_t rows_ = 0;
};

}  // namespace qv::app
