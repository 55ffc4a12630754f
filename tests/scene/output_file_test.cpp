// OutputFile and TemporaryFile: written whole or not at all, devices in place, links planted
// beside the destination never followed, links at the destination written through, permissions.

#include "quatviz/scene/output_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "quatviz/core/error.hpp"

namespace qv {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("quatviz_output_file_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(OutputFile, AppearsWholeOnCommitAndNotAtAllWithout) {
  const fs::path dir = scratch() / "whole";
  fs::create_directories(dir);
  const fs::path dest = dir / "out.txt";
  {
    OutputFile f(dest.string());
    std::fputs("half", f.get());
    EXPECT_FALSE(fs::exists(dest));  // nothing at the destination before commit
    EXPECT_EQ(entries(dir), 1u);     // the temporary
  }
  EXPECT_FALSE(fs::exists(dest));
  EXPECT_EQ(entries(dir), 0u);  // removed without commit
  std::ofstream(dest) << "old";
  {
    OutputFile f(dest.string());
    std::fputs("new", f.get());
    EXPECT_EQ(read_text(dest), "old");  // the old file stays until the new one is whole
    f.commit();
  }
  EXPECT_EQ(read_text(dest), "new");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(OutputFile, KeepsTheReplacedFilesPermissionsAndGivesNewOnesTheUmasks) {
  const fs::path dest = scratch() / "modes.txt";
  {
    OutputFile f(dest.string());
    f.commit();
  }
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(dest.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
  ::chmod(dest.c_str(), 0640);
  {
    OutputFile f(dest.string());
    f.commit();
  }
  ASSERT_EQ(::stat(dest.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(OutputFile, DevicesAreWrittenInPlace) {
  {
    OutputFile f("/dev/null");
    EXPECT_TRUE(f.direct());
    std::fputs("gone", f.get());
    f.commit();
  }
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  if (fs::exists("/dev/full")) {
    OutputFile f("/dev/full");
    for (int i = 0; i < 100000; ++i) std::fputs("more than a buffer ", f.get());
    try {
      f.commit();
      ADD_FAILURE() << "/dev/full took the write";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
}

TEST(OutputFile, LinksBesideTheDestinationAreNeverFollowed) {
  const fs::path dir = scratch() / "links";
  fs::create_directories(dir);
  const fs::path victim = dir / "victim", dest = dir / "out.csv";
  std::ofstream(victim) << "keep";
  for (const char* planted : {"out.csv.partial", ".out.csv.partial", ".out.csv.partial-XXXXXX"})
    fs::create_symlink(victim, dir / planted);
  {
    OutputFile f(dest.string());
    std::fputs("data", f.get());
    f.commit();
  }
  EXPECT_EQ(read_text(victim), "keep");
  EXPECT_EQ(read_text(dest), "data");
  // A link at the destination is written through: the file it names is replaced, the link kept.
  const fs::path real = dir / "real.csv", link = dir / "link.csv";
  std::ofstream(real) << "before";
  fs::create_symlink(real, link);
  {
    OutputFile f(link.string());
    std::fputs("after", f.get());
    f.commit();
  }
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_text(real), "after");
}

TEST(OutputFile, ErrorsNameThePathAndTheReason) {
  const fs::path dir = scratch() / "errors";
  fs::create_directories(dir);
  try {
    OutputFile f(dir.string());
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + dir.string() + ": it is a folder, not a file");
  }
  try {
    OutputFile f((dir / "no" / "such" / "x.csv").string());
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

TEST(OutputFile, RequireDistinctFiles) {
  const fs::path a = scratch() / "a.csv", b = scratch() / "b.csv", link = scratch() / "a_link.csv";
  std::ofstream(a) << "a";
  std::ofstream(b) << "b";
  fs::create_symlink(a, link);
  EXPECT_THROW(require_distinct_files(a.string(), a.string()), Error);
  EXPECT_THROW(require_distinct_files(a.string(), link.string()), Error);
  EXPECT_NO_THROW(require_distinct_files(a.string(), b.string()));
  EXPECT_NO_THROW(require_distinct_files("-", "-"));
  EXPECT_NO_THROW(require_distinct_files(a.string(), (scratch() / "new.csv").string()));
}

TEST(TemporaryFile, IsRemovedAtTheEnd) {
  fs::path p;
  {
    TemporaryFile t(scratch(), "spool");
    p = t.path();
    std::fputs("x", t.get());
    EXPECT_TRUE(fs::exists(p));
  }
  EXPECT_FALSE(fs::exists(p));
}

}  // namespace
}  // namespace qv
