#pragma once
// CSV tables for the quatviz data tools: a header row names the columns (or, with --no-header,
// the columns are numbered); '-' is standard input or output. The reader parses only the columns
// a tool reads, found by name (case-insensitively, or as --columns renames them) wherever they
// stand, and keeps the text of every other column so the writer can pass it through unchanged:
// any tool's output is any tool's input. Errors name file, line and column; the writer writes to
// a temporary file renamed on success, so a failed command leaves no partial output.

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "quatviz/scene/output_file.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace qv::app {

// How a tool finds its columns: --columns (the input's names, or 1-based positions, for the
// columns the tool reads, in the order it lists them) and --no-header (the first line is data;
// the columns are c1, c2, ...).
struct TableOptions {
  std::vector<std::string> columns;
  bool no_header = false;
  // A first line whose fields are all numbers is data, not a header (a bare column of values).
  bool detect_header = false;
};
// Declares --columns and --no-header on a data tool; `reads` names what the tool reads by default.
void declare_table_options(CLI::App& app, TableOptions& options, const std::string& reads);

// What select does with the columns a tool does not read.
enum class OtherColumns {
  kPass,    // keep their text for the writer (tools with one output row per input row)
  kIgnore,  // read past them (tools whose rows are not the input's: interp's samples, mean)
};

// A temporary copy of standard input, so that it can be read more than once; removed at the
// end, on an error, or on SIGINT / SIGTERM. path() is the file to open, name() what messages call
// it ("<stdin>" for a spool). For any other path both are the path itself.
class InputSpool {
 public:
  explicit InputSpool(const std::string& path);
  const std::string& path() const noexcept { return path_; }
  const std::string& name() const noexcept { return name_; }

 private:
  std::string path_, name_;
  std::optional<TemporaryFile> temp_;
};


class CsvReader {
 public:
  // Opens `path` ('-': standard input) and reads its header row (none with no_header). Errors: a
  // file that cannot be opened, an empty file, an empty or repeated column name.
  explicit CsvReader(const std::string& path, const TableOptions& table = {});
  // Reads an already open stream (not closed here); `name` stands for it in messages.
  CsvReader(std::FILE* file, const std::string& name, const TableOptions& table = {});
  // Reads `path`, naming it `name` in messages (a spool of standard input is "<stdin>").
  CsvReader(const std::string& path, const std::string& name, const TableOptions& table);
  ~CsvReader();
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

  const std::string& path() const noexcept { return path_; }
  const std::vector<std::string>& header() const noexcept { return header_; }

  // Selects the columns to read, in this order: each found by its name in `wanted` (or the one
  // --columns gives in its place), case-insensitively; every `wanted` column must be there unless
  // it is in `optional` (a missing column is an error naming it and the header); missing optional
  // ones are absent (has() false). The other columns are passed or ignored as `others` says.
  void select(std::span<const std::string_view> wanted, std::span<const std::string_view> optional = {},
              OtherColumns others = OtherColumns::kPass);
  // Whether a selected column is present.
  bool has(std::size_t selected) const noexcept { return index_[selected] >= 0; }
  // The header index of a selected column (−1 when absent).
  int column_of(std::size_t selected) const noexcept { return index_[selected]; }
  // The header indices of the passed columns, in order, and their text on the current row.
  const std::vector<std::size_t>& passed_columns() const noexcept { return passed_; }
  std::span<const std::string_view> passed() const noexcept { return passed_fields_; }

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
  bool fill();
  void read_header();

  std::vector<char> buffer_;  // the stream's next bytes, [begin_, end_) unread
  std::size_t begin_ = 0, end_ = 0;

  TableOptions table_;
  bool pending_ = false;  // with no_header: the first line, read, is the first data row
  std::vector<std::size_t> passed_;
  std::vector<std::string_view> passed_fields_;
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

// Where each output column comes from: the tool's values, or the input's passed columns.
struct RowLayout {
  std::vector<std::string> header;
  // source[j] ≥ 0: value source[j] of the tool's row; < 0: passed column −source[j] − 1.
  std::vector<int> source;
};

// The output of a tool that writes one row per input row: the input's columns in their order,
// those the tool consumed replaced, where the first of them stood, by the tool's `outputs`;
// without consumed columns the outputs come last. Errors: an output name that a passed column
// already has (case-insensitively), naming both.
RowLayout pass_through_layout(const CsvReader& in, std::span<const std::size_t> consumed,
                              std::span<const std::string> outputs);
// The tool's own columns alone.
RowLayout own_layout(std::span<const std::string> outputs);

class CsvWriter {
 public:
  // Writes to `path` ('-': standard output) through an OutputFile (quatviz/scene/output_file.hpp):
  // whole or not at all, devices written in place, the temporary removed on failure or a signal.
  CsvWriter(const std::string& path, std::span<const std::string> header, int precision);
  CsvWriter(const std::string& path, RowLayout layout, int precision);
  ~CsvWriter();  // without finish(): the output is discarded
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // One row of the tool's values (and, by the layout, the input's passed fields).
  void row(std::span<const double> values, std::span<const std::string_view> passed = {});
  // Flushes, closes and renames; errors name the path.
  void finish();

 private:
  void write_number(double v);
  void flush_rows();
  static constexpr std::size_t kFlushBytes = std::size_t(1) << 16;

  OutputFile out_;
  std::FILE* file_ = nullptr;
  RowLayout layout_;
  std::string line_;  // rows not yet handed to stdio: one fwrite for 64 KiB of rows (each row on a terminal)
  bool terminal_ = false;
  int precision_;
  std::size_t rows_ = 0;
};

}  // namespace qv::app
