#pragma once
/// @file
/// Output files written whole or not at all, touching nothing else: every file QuatViz writes
/// (CSV, OBJ, PLY, PNG, keyframe lists, galleries) goes through OutputFile.
///
/// - A regular file (or a name that does not exist yet) is written to a temporary in the same
///   folder, created with O_CREAT | O_EXCL under a name no one can guess (mkstemp), so no link
///   planted beside the destination is ever followed; commit() renames it over the destination
///   (a destination that is a symbolic link is resolved first: the file it names is replaced, as
///   a shell's `>` would write it). The result has the destination's permissions, or 0666 less
///   the umask for a new file.
/// - "-" is standard output, and a destination that exists and is not a regular file (a
///   character device such as /dev/null or /dev/full, a FIFO, a socket) is opened and written
///   directly: never renamed over, so device nodes stay what they are.
/// - A folder is refused with that reason.
/// - Without commit() (an error, an exception) the temporary is removed; so is it on SIGINT,
///   SIGTERM and SIGHUP once install_cleanup_on_signals() has run (the signal then takes its
///   default course, so the exit status still says which). Only SIGKILL can leave one behind.

#include <cstdio>
#include <filesystem>
#include <string>

namespace qv {

/// A file being written; see the file comment.
class OutputFile {
 public:
  /// Opens `path` for writing ("-": standard output). Errors (qv::Error) name the path and the
  /// reason: a folder, a missing folder, no permission.
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The stream to write to (buffered; 64 KiB).
  std::FILE* get() const noexcept { return file_; }
  /// The destination as given.
  const std::string& path() const noexcept { return path_; }
  /// Whether the file is written in place (standard output, a device, a FIFO).
  bool direct() const noexcept { return temp_.empty(); }

  /// Flushes and closes the stream and, for a regular file, renames the temporary over the
  /// destination. Errors (qv::Error) name the path and the reason (the disk full, a write error
  /// of the device); the temporary is then removed and the destination left as it was.
  void commit();

 private:
  std::string path_;
  std::filesystem::path target_, temp_;
  std::FILE* file_ = nullptr;
  bool is_stdout_ = false;
  int slot_ = -1;  // the temporary's place among those removed on a signal
  char buffer_[1 << 16];
};

/// A temporary file that is removed when this object ends or on the signals above (the stdin
/// spool of a command that reads its input twice). Created in `folder` with O_CREAT | O_EXCL.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::filesystem::path& folder, const std::string& stem);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const noexcept { return path_; }
  /// The open stream (binary, read and write).
  std::FILE* get() const noexcept { return file_; }

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  int slot_ = -1;
};

/// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove every temporary of OutputFile
/// and TemporaryFile still open, then re-raise the signal with its default action. Idempotent.
void install_cleanup_on_signals();

/// Throws qv::Error when `input` and `output` name the same existing file (writing the output
/// would replace the input it is read from): "--in and --out are the same file: PATH".
void require_distinct_files(const std::string& input, const std::string& output);

}  // namespace qv
