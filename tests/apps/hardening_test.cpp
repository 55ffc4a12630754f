// The data tools as a new user tries them: every reproducer of the hardening issue, run on the
// real binary — long key lists streamed exactly, extreme but finite values, output files that
// appear whole or not at all and touch nothing else, and input that is refused by its line.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/run_program.hpp"
#include "quatviz/core/core.hpp"

namespace qv {
namespace {

namespace fs = std::filesystem;
using test::Outcome;
using test::quatviz;
using test::scratch;


void write_text(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::string read_text(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::vector<std::vector<double>> rows_of(const std::string& csv) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string c;
    // strtod, not stod: a subnormal is a value here, not an out-of-range error.
    while (std::getline(s, c, ',')) row.push_back(std::strtod(c.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

// The temporaries OutputFile leaves beside `dest` if it leaves any: ".NAME.partial-XXXXXX".
std::vector<fs::path> temporaries_of(const fs::path& dest) {
  std::vector<fs::path> found;
  const std::string prefix = "." + dest.filename().string() + ".partial";
  for (const auto& e : fs::directory_iterator(dest.parent_path()))
    if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path());
  return found;
}

// The crash: 5001 timed keys, slerp, the last window loaded first. The output equals the library.
TEST(Hardening, LongTimedKeyListsStreamWithoutCrashing) {
  const fs::path in = scratch() / "k5001.csv", out = scratch() / "k5001_out.csv";
  {
    std::ofstream f(in);
    f << "t,w,x,y,z\n";
    for (int i = 0; i <= 5000; ++i) f << i << ",1,0,0,0\n";
  }
  const Outcome r = quatviz({"interp", "--times", "--scheme", "slerp", "--samples", "10", "--in", in, "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = rows_of(read_text(out));
  ASSERT_EQ(rows.size(), 10u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(rows[i][0], 5000.0 * double(i) / 9);
    EXPECT_EQ(rows[i][1], 1.0);
  }
  EXPECT_TRUE(temporaries_of(out).empty());
}

// The bogus "times must increase" error of small windows: any window size gives the same bytes.
TEST(Hardening, EveryWindowSizeGivesTheSameOutput) {
  const fs::path in = scratch() / "t40.csv";
  {
    std::ofstream f(in);
    f.precision(17);
    f << "t,w,x,y,z\n";
    std::mt19937_64 rng(40);
    std::normal_distribution<double> g;
    double t = 0;
    for (int i = 0; i < 40; ++i) {
      t += 0.1 + std::abs(g(rng));
      const Quatd q = normalized(Quatd{g(rng), g(rng), g(rng), g(rng)});
      f << t << ',' << q.w << ',' << q.x << ',' << q.y << ',' << q.z << '\n';
    }
  }
  for (const char* scheme : {"catmull-rom", "bspline", "squad", "kochanek-bartels", "slerp"}) {
    std::string reference;
    for (const char* chunk : {"4096", "8", "3", "1"}) {
      const fs::path out = scratch() / ("t40_" + std::string(chunk) + ".csv");
      const Outcome r = quatviz({"interp", "--times", "--scheme", scheme, "--chunk-segments", chunk, "--samples", "157",
                                 "--velocity", "--acceleration", "--in", in, "--out", out});
      ASSERT_EQ(r.status, 0) << scheme << " --chunk-segments " << chunk << ": " << r.err;
      const std::string text = read_text(out);
      if (reference.empty()) reference = text;
      EXPECT_EQ(text, reference) << scheme << " --chunk-segments " << chunk;
    }
  }
}

// Closed expmap-base loops whose keys come back at −q0 keep the rotation, as sphere and expmap do.
TEST(Hardening, ClosedExpMapBaseLoopThroughTheAntipode) {
  const fs::path in = scratch() / "loop.csv";
  write_text(in, "w,x,y,z\n1,0,0,0\n0.766044443118978,0,0,0.6427876096865393\n0.17364817766693041,0,0,0.984807753012208\n"
                 "-0.5,0,0,0.8660254037844387\n");
  for (const char* scheme : {"catmull-rom", "bspline", "squad", "kochanek-bartels", "slerp"}) {
    for (const char* space : {"sphere", "expmap", "expmap-base"}) {
      const Outcome r = quatviz({"interp", "--scheme", scheme, "--space", space, "--ends", "closed", "--samples", "9",
                                 "--chunk-segments", "1", "--in", in, "--out", "-"});
      ASSERT_EQ(r.status, 0) << r.err;
      const auto rows = rows_of(r.out);
      ASSERT_EQ(rows.size(), 9u);
      const Quatd at{rows[7][1], rows[7][2], rows[7][3], rows[7][4]};  // u = 3.5
      const Quatd want = from_axis_angle(Vec3<double>{{0, 0, 1}}, 300 * std::numbers::pi / 180);
      EXPECT_LT(rotation_angle(at, want), 0.05) << scheme << " " << space << ": " << to_string(at);
    }
  }
}

// Extreme but finite values: a right answer or a clear error, never NaN or inf with status 0.
TEST(Hardening, ExtremeValuesGiveResultsOrClearErrors) {
  const fs::path in = scratch() / "extreme.csv";
  auto run = [&](const std::string& content, std::vector<std::string> args) {
    write_text(in, content);
    for (std::string& a : args)
      if (a == "IN") a = in.string();
    return quatviz(args);
  };
  auto all_finite = [](const std::string& out) {
    for (const auto& row : rows_of(out))
      for (double v : row)
        if (!std::isfinite(v)) return false;
    return true;
  };
  Outcome r = run("t,w,x,y,z\n-1e308,1,0,0,0\n1e308,0,1,0,0\n", {"interp", "--times", "--scheme", "slerp", "--samples", "3", "--in", "IN", "--out", "-"});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("overflows"), std::string::npos) << r.err;
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--space", "expmap-base"},
                                                std::vector<std::string>{"--keep-signs", "--space", "expmap"}}) {
    std::vector<std::string> args{"interp", "--scheme", "slerp", "--samples", "5", "--velocity", "--in", "IN", "--out", "-"};
    args.insert(args.end(), extra.begin(), extra.end());
    r = run("w,x,y,z\n-1,1e-310,0,0\n1,0,0,0\n", args);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(all_finite(r.out)) << r.out;
  }
  const std::string keys = "w,x,y,z\n1,0,0,0\n0,1,0,0\n0,0,1,0\n0,0,0,1\n";
  for (const char* option : {"--tension", "--bias", "--continuity"})
    for (const char* bad : {"nan", "inf", "-inf", "NaN"}) {
      r = run(keys, {"interp", "--scheme", "kochanek-bartels", option, bad, "--samples", "3", "--in", "IN", "--out", "-"});
      EXPECT_NE(r.status, 0) << option << " " << bad;
      EXPECT_NE(r.err.find(std::string(option) + ": '" + bad + "' is not finite"), std::string::npos) << r.err;
    }
  // Numbers as C++ and Python read them: a '+' sign, and an underflow is a number.
  r = run(keys, {"interp", "--scheme", "kochanek-bartels", "--tension", "+1e-400", "--bias", "+0.5", "--samples", "3",
                 "--in", "IN", "--out", "-"});
  EXPECT_EQ(r.status, 0) << r.err;
  r = run("w,x,y,z\n+1,1e-400,0,0\n0,+1,0,0\n", {"interp", "--scheme", "slerp", "--samples", "3", "--in", "IN", "--out", "-"});
  EXPECT_EQ(r.status, 0) << r.err;
  // The nearest rotation of any scaled or flattened proper matrix, and a subnormal axis.
  r = run("m00,m01,m02,m10,m11,m12,m20,m21,m22\n1e200,0,0,0,1e200,0,0,0,1e200\n1,0,0,0,1,0,0,0,1e-300\n",
          {"convert", "--nearest-rotation", "--from", "matrix", "--to", "quat", "--in", "IN", "--out", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& row : rows_of(r.out)) EXPECT_NEAR(row[0], 1.0, 1e-15);
  r = run("ax,ay,az,angle\n1e-320,0,0,1\n", {"convert", "--from", "axis-angle", "--to", "quat", "--in", "IN", "--out", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto aa = rows_of(r.out);
  ASSERT_EQ(aa.size(), 1u);
  EXPECT_NEAR(aa[0][0], std::cos(0.5), 1e-15);
  EXPECT_NEAR(aa[0][1], std::sin(0.5), 1e-15);
  // --normalize takes any non-zero quaternion, from subnormal to near the largest finite length:
  // each row is the rotation of its direction (1/|q| overflows below 5.6e-309 and |q| itself
  // above 1.8e308, so q/|q| taken naively is NaN or zero there). A half turn (w = 0) takes the
  // canonical sign, its first non-zero component positive.
  r = run("w,x,y,z\n1e-310,0,0,0\n0,5e-324,0,0\n1e308,1e308,1e308,1e308\n0,0,-1e-320,1e-320\n",
          {"convert", "--normalize", "--from", "quat", "--to", "rotvec", "--in", "IN", "--out", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rv = rows_of(r.out);
  ASSERT_EQ(rv.size(), 4u);
  const double pi = std::numbers::pi, third = 2 * pi / 3 / std::sqrt(3.0), half = pi / std::sqrt(2.0);
  const double want_rv[4][3] = {{0, 0, 0}, {pi, 0, 0}, {third, third, third}, {0, half, -half}};
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(rv[i][c], want_rv[i][c], 1e-14) << "row " << i << " column " << c;
  r = run("w,x,y,z\n0,-0,0,0\n", {"convert", "--normalize", "--from", "quat", "--to", "rotvec", "--in", "IN", "--out", "-"});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find(":2: the quaternion (0, -0, 0, 0) is zero"), std::string::npos) << r.err;
  // apply turns vectors up to the largest double (the 15-multiply form alone overflows there),
  // and refuses by its line a row whose image has a component beyond it: (1, 1, 1) · 1.7e308
  // turned onto x̂ is 2.9e308 long.
  r = run("w,x,y,z,vx,vy,vz\n0.70710678118654757,0.70710678118654757,0,0,1.7976931348623157e308,0,1e308\n",
          {"apply", "--in", "IN", "--out", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto turned = rows_of(r.out);
  ASSERT_EQ(turned.size(), 1u);
  EXPECT_EQ(turned[0][4], 1.7976931348623157e308);
  EXPECT_NEAR(turned[0][5] / 1e308, -1.0, 1e-15);
  EXPECT_NEAR(turned[0][6] / 1e308, 0.0, 1e-15);
  r = run("w,x,y,z,vx,vy,vz\n1,0,0,0,1,2,3\n0.8880738339771153,0,0.3250575836718682,-0.3250575836718682,1.7e308,1.7e308,1.7e308\n",
          {"apply", "--in", "IN", "--out", "-"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(":3: the rotated vector overflows"), std::string::npos) << r.err;
  // Poses whose translations (or times) differ by more than a double holds: every motion refuses
  // them by key, before writing (the decoupled lerp and its velocity would be NaN and infinite).
  for (const char* motion : {"decoupled", "screw", "rational"}) {
    r = run("px,py,pz,w,x,y,z\n-1e308,0,0,1,0,0,0\n1e308,1,0,0,1,0,0\n",
            {"interp", "--motion", motion, "--samples", "3", "--velocity", "--in", "IN", "--out", "-"});
    EXPECT_EQ(r.status, 1) << motion;
    EXPECT_NE(r.err.find("key 2's translation is so far from key 1's that their difference overflows"), std::string::npos)
        << motion << ": " << r.err;
    EXPECT_EQ(r.out, "") << motion;
    r = run("t,px,py,pz,w,x,y,z\n-1e308,0,0,0,1,0,0,0\n1e308,1,0,0,0,1,0,0\n",
            {"interp", "--motion", motion, "--times", "--samples", "3", "--in", "IN", "--out", "-"});
    EXPECT_NE(r.err.find("key 2's time 1e+308 is so far from the one before (-1e+308)"), std::string::npos)
        << motion << ": " << r.err;
  }
  // --period that is not finite or too large to shift the keys by: its own message.
  const std::string timed = "t,w,x,y,z\n0,1,0,0,0\n1,0,1,0,0\n2,0,0,1,0\n";
  r = run(timed, {"interp", "--times", "--ends", "closed", "--scheme", "slerp", "--period", "inf", "--samples", "3", "--in", "IN", "--out", "-"});
  EXPECT_NE(r.err.find("--period: 'inf' is not finite"), std::string::npos) << r.err;
  r = run(timed, {"interp", "--times", "--ends", "closed", "--scheme", "slerp", "--period", "1e308", "--samples", "3", "--in", "IN", "--out", "-"});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("period"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("times must increase"), std::string::npos) << r.err;
  // Frames of huge sizes are refused by name; polylines at 1e-200 and 1e200 scale get the frames
  // of the same polyline at unit scale.
  r = quatviz({"frames", "--curve", "torus-knot", "--radius", "1e308", "--samples", "10", "--frame", "frenet", "--out", "-"});
  EXPECT_NE(r.err.find("--radius: 1e+308 is outside"), std::string::npos) << r.err;
  std::vector<std::vector<double>> unit;
  for (const char* scale : {"1", "1e-200", "1e200"}) {
    const double s = std::stod(scale);
    std::ostringstream poly;
    poly.precision(17);
    poly << "x,y,z\n";
    for (const auto& p : std::vector<std::array<double, 3>>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 1}, {3, 0, 1}})
      poly << p[0] * s << ',' << p[1] * s << ',' << p[2] * s << '\n';
    r = run(poly.str(), {"frames", "--in", "IN", "--frame", "rmf", "--out", "-"});
    ASSERT_EQ(r.status, 0) << scale << ": " << r.err;
    const auto rows = rows_of(r.out);
    ASSERT_EQ(rows.size(), 5u);
    if (unit.empty()) unit = rows;
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t c = 4; c < 8; ++c) EXPECT_NEAR(rows[i][c], unit[i][c], 1e-14) << scale << " row " << i;
  }
}

// Devices are written in place, never replaced; a full device is an error naming it.
TEST(Hardening, DevicesAreWrittenInPlace) {
  const fs::path in = scratch() / "dev_keys.csv";
  write_text(in, "w,x,y,z\n1,0,0,0\n0,1,0,0\n");
  Outcome r = quatviz({"interp", "--scheme", "slerp", "--samples", "3", "--in", in, "--out", "/dev/null"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  if (fs::exists("/dev/full")) {
    r = quatviz({"interp", "--scheme", "slerp", "--samples", "3", "--in", in, "--out", "/dev/full"});
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("cannot write /dev/full: No space left on device"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
}

// A link planted where the temporary used to be is never followed; the destination is written
// whole, the input never replaced, a folder named as such.
TEST(Hardening, OutputTouchesNothingElse) {
  const fs::path in = scratch() / "safe_keys.csv", out = scratch() / "safe_out.csv", target = scratch() / "victim.txt";
  write_text(in, "w,x,y,z\n1,0,0,0\n0,1,0,0\n");
  write_text(target, "keep me\n");
  fs::remove(out.string() + ".partial");
  fs::create_symlink(target, out.string() + ".partial");
  Outcome r = quatviz({"interp", "--scheme", "slerp", "--samples", "3", "--in", in, "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(target), "keep me\n");
  EXPECT_EQ(rows_of(read_text(out)).size(), 3u);
  EXPECT_TRUE(temporaries_of(out).empty());
  // A new file gets the usual permissions (0666 less the umask), not mkstemp's 0600.
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);

  const std::string before = read_text(in);
  r = quatviz({"interp", "--scheme", "slerp", "--samples", "3", "--in", in, "--out", in});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--in and --out are the same file"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(in), before);
  const fs::path folder = scratch() / "a_folder";
  fs::create_directories(folder);
  r = quatviz({"interp", "--scheme", "slerp", "--samples", "3", "--in", in, "--out", folder});
  EXPECT_NE(r.err.find("cannot write " + folder.string() + ": it is a folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
}

// SIGINT and SIGTERM remove the temporary output and the stdin spool.
TEST(Hardening, SignalsLeaveNoTemporaries) {
  const fs::path in = scratch() / "sig_keys.csv", out = scratch() / "sig_out.csv";
  write_text(in, "w,x,y,z\n1,0,0,0\n0,1,0,0\n0,0,1,0\n");
  // The child spools standard input into a folder of its own (TMPDIR), so other tests' spools
  // running beside it do not count.
  const fs::path tmp = scratch() / "sig_tmp";
  fs::create_directories(tmp);
  auto spools = [&] {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp)) ++n;
    return n;
  };
  const std::size_t spools_before = spools();
  for (int sig : {SIGINT, SIGTERM}) {
    for (bool from_stdin : {false, true}) {
      fs::remove(out);
      std::fflush(nullptr);
      const pid_t pid = ::fork();
      if (pid == 0) {
        if (from_stdin) std::freopen(in.c_str(), "r", stdin);
        ::setenv("TMPDIR", tmp.c_str(), 1);
        std::freopen("/dev/null", "w", stderr);
        std::string exe = QUATVIZ_EXE, input = from_stdin ? "-" : in.string(), output = out.string();
        std::vector<std::string> args{exe, "interp", "--scheme", "slerp", "--samples", "50000000", "--in", input, "--out", output};
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(exe.c_str(), argv.data());
        std::_Exit(127);
      }
      // Wait until the output's temporary exists (the run is under way), then interrupt it.
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (temporaries_of(out).empty() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      ASSERT_FALSE(temporaries_of(out).empty()) << "the run never started writing";
      ::kill(pid, sig);
      int status = 0;
      ::waitpid(pid, &status, 0);
      EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
      EXPECT_TRUE(temporaries_of(out).empty()) << "signal " << sig << (from_stdin ? " (stdin)" : "");
      EXPECT_FALSE(fs::exists(out));
      EXPECT_EQ(spools(), spools_before) << "the stdin spool was left behind";
    }
  }
}

// Input refused by its line: NUL bytes, errors on standard input named <stdin>; a BOM skipped.
TEST(Hardening, InputIsReadAsTextWithItsLines) {
  const fs::path in = scratch() / "text.csv";
  write_text(in, std::string("w,x,y,z\n1,0,0,0\n\0\0\0\n0,1,0,0\n", 27));
  Outcome r = quatviz({"interp", "--scheme", "slerp", "--samples", "3", "--in", in, "--out", "-"});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find(in.string() + ":3:1: a NUL byte"), std::string::npos) << r.err;
  write_text(in, "\xEF\xBB\xBFw,x,y,z\n1,0,0,0\n0,1,0,0\n");
  r = quatviz({"interp", "--scheme", "slerp", "--samples", "3", "--in", in, "--out", "-"});
  EXPECT_EQ(r.status, 0) << r.err;
  write_text(in, "w,x,y,z\n1,0,0,0\n1,0,x,0\n");
  r = quatviz({"interp", "--scheme", "slerp", "--samples", "3", "--in", "-", "--out", "-"}, in);
  EXPECT_NE(r.err.find("<stdin>:3:3 (y): 'x' is not a number"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("quatviz-stdin"), std::string::npos) << r.err;
  write_text(in, "w,x,y,z\n1,0,0,0\n1,0,0,0\n1,0,0,0\n");
  r = quatviz({"interp", "--scheme", "catmull-rom", "--samples", "3", "--in", "-", "--out", "-"}, in);
  EXPECT_NE(r.err.find("<stdin>: catmull-rom with ends 'open' needs at least 4"), std::string::npos) << r.err;
}

// Counts whose output would fill a disk need consent; decasteljau over many keys is warned of.
TEST(Hardening, HugeOutputsNeedForceAndSlowSchemesAreNamed) {
  const fs::path in = scratch() / "force_keys.csv", out = scratch() / "force_out.csv";
  write_text(in, "w,x,y,z\n1,0,0,0\n0,1,0,0\n");
  Outcome r = quatviz({"interp", "--scheme", "slerp", "--samples", "1099511627776", "--in", in, "--out", out});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("add --force"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = quatviz({"interp", "--help"});
  EXPECT_NE(r.out.find("--force"), std::string::npos);
  EXPECT_NE(r.out.find("decasteljau (O(n^2)"), std::string::npos);
  {
    std::ofstream f(in);
    f << "w,x,y,z\n";
    for (int i = 0; i < 250; ++i) f << std::cos(0.01 * i) << ",0,0," << std::sin(0.01 * i) << '\n';
  }
  r = quatviz({"interp", "--scheme", "decasteljau", "--samples", "2", "--in", in, "--out", out});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("decasteljau over 250 keys costs O(n^2)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace qv
