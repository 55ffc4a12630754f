#include "quatviz/scene/output_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include "quatviz/core/error.hpp"

namespace qv {

namespace {

// The temporaries to remove on a signal: fixed slots of plain characters, so that the handler
// reads them with nothing but async-signal-safe calls (unlink).
constexpr int kSlots = 32;
constexpr std::size_t kPathMax = 4096;
char slot_path[kSlots][kPathMax];
std::atomic<bool> slot_used[kSlots];

int register_temporary(const std::filesystem::path& path) {
  const std::string s = path.string();
  if (s.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (slot_used[i].load() || !slot_used[i].compare_exchange_strong(expected, true)) continue;
    std::memcpy(slot_path[i], s.c_str(), s.size() + 1);
    return i;
  }
  return -1;  // more temporaries at once than slots: that one is removed by its destructor only
}

void unregister_temporary(int slot) {
  if (slot >= 0) slot_used[slot].store(false);
}

extern "C" void remove_temporaries_and_reraise(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (slot_used[i].load()) ::unlink(slot_path[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::string reason() { return std::strerror(errno); }

// A name in `folder` no one can guess, created with O_CREAT | O_EXCL (mkstemp), mode 0600, and
// registered for removal on the signals: both with those signals blocked, so that one arriving
// between the two cannot leave the file behind (it is delivered once the file is registered).
int create_exclusive(const std::filesystem::path& folder, const std::string& stem, std::filesystem::path& created,
                     int& slot) {
  sigset_t block, old;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
  ::pthread_sigmask(SIG_BLOCK, &block, &old);
  std::string name = (folder / ("." + stem + ".partial-XXXXXX")).string();
  const int fd = ::mkstemp(name.data());
  const int saved = errno;
  if (fd >= 0) {
    created = name;
    slot = register_temporary(created);
  }
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  errno = saved;
  return fd;
}

// The stream on a temporary just created, or (fdopen failing) the temporary removed and the
// reason returned in `why`.
std::FILE* open_temporary(int fd, const char* mode, const std::filesystem::path& path, int slot, std::string& why) {
  std::FILE* f = ::fdopen(fd, mode);
  if (f) return f;
  why = reason();
  ::close(fd);
  ::unlink(path.c_str());
  unregister_temporary(slot);
  return nullptr;
}

}  // namespace

OutputFile::OutputFile(const std::string& path) : path_(path) {
  namespace fs = std::filesystem;
  if (path == "-") {
    file_ = stdout;
    is_stdout_ = true;
    return;
  }
  if (path.empty()) throw Error("cannot write an output file with an empty name");
  std::error_code ec;
  target_ = path;
  // A link names the file it points to (a shell's '>' writes there too).
  if (fs::is_symlink(fs::symlink_status(target_, ec))) target_ = fs::weakly_canonical(target_, ec);
  const fs::file_status st = fs::status(target_, ec);
  if (fs::is_directory(st)) throw Error("cannot write " + path + ": it is a folder, not a file");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    // A device, a FIFO, a socket: written in place, never replaced.
    const int fd = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) throw Error("cannot write " + path + ": " + reason());
    file_ = ::fdopen(fd, "wb");
    if (!file_) {
      ::close(fd);
      throw Error("cannot write " + path + ": " + reason());
    }
    std::setvbuf(file_, buffer_, _IOFBF, sizeof buffer_);
    return;
  }
  const fs::path folder = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec)) throw Error("cannot write " + path + ": the folder " + folder.string() + " does not exist");
  const int fd = create_exclusive(folder, target_.filename().string(), temp_, slot_);
  if (fd < 0) throw Error("cannot write " + path + ": " + reason());
  // The permissions a new file gets (0666 less the umask), or the replaced file's own.
  mode_t mode;
  if (fs::exists(st)) {
    mode = mode_t(fs::status(target_, ec).permissions()) & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd, mode);
  std::string why;
  file_ = open_temporary(fd, "wb", temp_, slot_, why);
  if (!file_) throw Error("cannot write " + path + ": " + why);
  std::setvbuf(file_, buffer_, _IOFBF, sizeof buffer_);
}

OutputFile::~OutputFile() {
  if (is_stdout_) {
    if (file_) std::fflush(file_);
    return;
  }
  if (file_) {
    std::fclose(file_);
    if (!temp_.empty()) ::unlink(temp_.c_str());
  }
  unregister_temporary(slot_);
}

void OutputFile::commit() {
  if (!file_) throw Error("cannot write " + path_ + ": the file was committed already");
  if (is_stdout_) {
    const bool failed = std::fflush(file_) != 0 || std::ferror(file_);
    file_ = nullptr;
    if (failed) throw Error("cannot write standard output: " + reason());
    return;
  }
  errno = 0;
  const bool write_failed = std::fflush(file_) != 0 || std::ferror(file_);
  const std::string why = errno ? reason() : "the write failed";
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (write_failed || close_failed) {
    if (!temp_.empty()) ::unlink(temp_.c_str());
    unregister_temporary(slot_);
    throw Error("cannot write " + path_ + ": " + why);
  }
  if (temp_.empty()) return;
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const std::string rename_why = reason();
    ::unlink(temp_.c_str());
    unregister_temporary(slot_);
    throw Error("cannot write " + path_ + ": " + rename_why);
  }
  unregister_temporary(slot_);
}

TemporaryFile::TemporaryFile(const std::filesystem::path& folder, const std::string& stem) {
  const int fd = create_exclusive(folder, stem, path_, slot_);
  if (fd < 0) throw Error("cannot create a temporary file in " + folder.string() + ": " + reason());
  std::string why;
  file_ = open_temporary(fd, "w+b", path_, slot_, why);
  if (!file_) throw Error("cannot create a temporary file in " + folder.string() + ": " + why);
}

TemporaryFile::~TemporaryFile() {
  if (file_) std::fclose(file_);
  ::unlink(path_.c_str());
  unregister_temporary(slot_);
}

void install_cleanup_on_signals() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    ::sigaction(sig, &action, nullptr);
  }
}

void require_distinct_files(const std::string& input, const std::string& output) {
  if (input == "-" || output == "-") return;
  std::error_code ec;
  if (std::filesystem::equivalent(input, output, ec) && !ec)
    throw Error("--in and --out are the same file (" + output + "): writing the output would replace its input");
}

}  // namespace qv
