#pragma once
// Runs a program (the real quatviz binary) as the tests' end-to-end checks need: its standard
// error and standard output captured, optional standard input from a file, the exit status and
// the peak resident memory.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace qv::test {

struct Outcome {
  int status = -1;
  std::string err, out;
  long max_rss_kib = 0;
};

// A scratch folder for this test process.
inline std::filesystem::path scratch() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() / ("quatviz_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline Outcome run_program(const char* exe, std::vector<std::string> args, const std::filesystem::path& input = {}) {
  const std::filesystem::path err_path = scratch() / "stderr.txt", out_path = scratch() / "stdout.txt";
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* e = std::freopen(err_path.c_str(), "w", stderr);
    std::FILE* o = std::freopen(out_path.c_str(), "w", stdout);
    (void)e;
    (void)o;
    if (!input.empty()) {
      std::FILE* i = std::freopen(input.c_str(), "r", stdin);
      (void)i;
    }
    std::vector<char*> argv{const_cast<char*>(exe)};
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe, argv.data());
    std::_Exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Outcome r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.max_rss_kib = usage.ru_maxrss;
  std::ifstream err(err_path), out(out_path);
  r.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  r.out.assign(std::istreambuf_iterator<char>(out), std::istreambuf_iterator<char>());
  return r;
}

#ifdef QUATVIZ_EXE
// The quatviz executable under test, with its arguments and optional standard input.
inline Outcome quatviz(std::vector<std::string> args, const std::filesystem::path& input = {}) {
  return run_program(QUATVIZ_EXE, std::move(args), input);
}
#endif

}  // namespace qv::test
