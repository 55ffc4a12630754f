// End-to-end tests of the quatviz data tools: the real binary on real files, checked against
// the library's own evaluation, with the error cases' messages and exit statuses, and a
// 10^6-row streaming run whose peak memory is measured.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "quatviz/core/core.hpp"
#include "../support/run_program.hpp"

namespace qv {
namespace {

namespace fs = std::filesystem;

using test::Outcome;
using test::quatviz;
using test::scratch;


std::vector<std::vector<double>> read_csv(const fs::path& path, std::vector<std::string>* header = nullptr) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  if (header) {
    header->clear();
    std::stringstream s(line);
    std::string c;
    while (std::getline(s, c, ',')) header->push_back(c);
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string c;
    while (std::getline(s, c, ',')) row.push_back(std::stod(c));
    rows.push_back(row);
  }
  return rows;
}

std::vector<Quatd> walk(std::size_t n, double step, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Quatd> q{normalized(Quatd{g(rng), g(rng), g(rng), g(rng)})};
  while (q.size() < n) q.push_back(q.back() * from_axis_angle(Vec3<double>{{g(rng), g(rng), g(rng)}}, step));
  // Flip some signs: the tools must unflip them by default.
  for (std::size_t i = 3; i < q.size(); i += 5) q[i] = -q[i];
  return q;
}

void write_keys(const fs::path& path, const std::vector<Quatd>& q, const std::vector<double>* t = nullptr) {
  std::ofstream out(path);
  out.precision(17);
  out << (t ? "t," : "") << "w,x,y,z\n";
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (t) out << (*t)[i] << ',';
    out << q[i].w << ',' << q[i].x << ',' << q[i].y << ',' << q[i].z << '\n';
  }
}

struct InterpCase {
  const char* scheme;
  const char* ends;
  std::size_t keys;
};

// Every scheme and space against the library, uniform and timed, with velocity and
// acceleration; windows of 3 segments so that the windowed path is what is tested.
TEST(Cli, InterpMatchesTheLibrary) {
  const InterpCase cases[] = {{"slerp", "open", 9},        {"slerp", "closed", 9},         {"bezier", "open", 10},
                              {"catmull-rom", "open", 9},  {"catmull-rom", "extrapolate", 9}, {"catmull-rom", "clamp", 9},
                              {"catmull-rom", "closed", 9}, {"bspline", "open", 9},        {"bspline", "closed", 9},
                              {"decasteljau", "open", 6},  {"squad", "open", 9},           {"kochanek-bartels", "clamp", 9},
                              {"min-accel", "open", 7}};
  for (bool timed : {false, true}) {
    for (const InterpCase& c : cases) {
      for (const char* space : {"sphere", "euclid", "expmap", "expmap-base"}) {
        if (std::string(c.scheme) == "min-accel" && std::string(space) != "sphere") continue;
        const auto keys = walk(c.keys, 0.6, 7);
        std::vector<double> times;
        for (std::size_t i = 0; i < keys.size(); ++i) times.push_back(0.3 * double(i) + 0.1 * double(i * i % 3));
        const fs::path in = scratch() / "keys.csv", out = scratch() / "out.csv";
        write_keys(in, keys, timed ? &times : nullptr);
        std::vector<std::string> args{"interp", "--in", in, "--out", out, "--scheme", c.scheme, "--space", space,
                                      "--ends", c.ends, "--samples", "37", "--velocity", "--acceleration",
                                      "--chunk-segments", "3"};
        const bool closed = std::string(c.ends) == "closed";
        if (timed) args.push_back("--times");
        if (timed && closed) args.insert(args.end(), {"--period", "4"});
        const Outcome r = quatviz(args);
        ASSERT_EQ(r.status, 0) << r.err << c.scheme << " " << space;
        QuatCurveOptions<double> o;
        o.spline.scheme = parse_spline_scheme(c.scheme);
        o.spline.ends = parse_spline_ends(c.ends);
        o.spline.period = 4;
        o.space = parse_curve_space(space);
        const QuatCurve<double> curve(keys, o, timed ? std::span<const double>(times) : std::span<const double>());
        std::vector<std::string> header;
        const auto rows = read_csv(out, &header);
        ASSERT_EQ(rows.size(), 37u);
        EXPECT_EQ(header[0], timed ? "t" : "u");
        EXPECT_EQ(header.size(), 11u);
        for (std::size_t i = 0; i < rows.size(); ++i) {
          const double x = rows[i][0];
          const double expected_x = curve.domain_begin() + (curve.domain_end() - curve.domain_begin()) * double(i) / 36.0;
          EXPECT_NEAR(x, expected_x, 1e-12) << c.scheme << " " << c.ends << " " << space << " timed=" << timed;
          const CurveSample<double> s = curve.evaluate(x);
          const Quatd q{rows[i][1], rows[i][2], rows[i][3], rows[i][4]};
          EXPECT_LE(geodesic_distance(q, s.q), 1e-12) << c.scheme << " " << c.ends << " " << space << " timed=" << timed << " x=" << x;
          const double vs = std::max(1.0, norm(s.velocity)), as = std::max(1.0, norm(s.acceleration));
          EXPECT_LE(norm(Vec3<double>{{rows[i][5], rows[i][6], rows[i][7]}} - s.velocity), 1e-7 * vs) << c.scheme << " " << space;
          EXPECT_LE(norm(Vec3<double>{{rows[i][8], rows[i][9], rows[i][10]}} - s.acceleration), 1e-5 * as) << c.scheme << " " << space;
        }
      }
    }
  }
}

TEST(Cli, InterpOptions) {
  const auto keys = walk(8, 0.5, 8);
  const fs::path in = scratch() / "keys.csv", out = scratch() / "out.csv";
  {
    std::ofstream f(in);
    f.precision(17);
    f << "x,y,z,w\n";
    for (const Quatd& q : keys) f << q.x << ',' << q.y << ',' << q.z << ',' << q.w << '\n';
  }
  ASSERT_EQ(quatviz({"interp", "--in", in, "--out", out, "--scheme", "slerp", "--samples", "8", "--scalar-last", "--keep-signs"}).status, 0);
  std::vector<std::string> header;
  const auto rows = read_csv(out, &header);
  EXPECT_EQ(header, (std::vector<std::string>{"u", "x", "y", "z", "w"}));
  // --keep-signs: the samples at the keys are the keys exactly as given, signs and all.
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(rows[i][4], keys[i].w, 1e-15);
    EXPECT_NEAR(rows[i][1], keys[i].x, 1e-15);
  }
  // Without --keep-signs the flipped keys come back unflipped.
  ASSERT_EQ(quatviz({"interp", "--in", in, "--out", out, "--scheme", "slerp", "--samples", "8", "--scalar-last"}).status, 0);
  const auto unflipped = read_csv(out);
  for (std::size_t i = 1; i < 8; ++i) {
    const Quatd a{unflipped[i - 1][4], unflipped[i - 1][1], unflipped[i - 1][2], unflipped[i - 1][3]};
    const Quatd b{unflipped[i][4], unflipped[i][1], unflipped[i][2], unflipped[i][3]};
    EXPECT_GE(dot(a, b), 0.0);
  }
  // Kochanek–Bartels parameters reach the curve: tension 1 stops it at every key.
  write_keys(in, keys);
  ASSERT_EQ(quatviz({"interp", "--in", in, "--out", out, "--scheme", "kochanek-bartels", "--tension", "1", "--samples", "8",
                     "--velocity"}).status,
            0);
  for (const auto& row : read_csv(out)) EXPECT_LE(std::hypot(row[5], row[6], row[7]), 1e-9);
  // Standard input gives what the file gives (it is spooled to a temporary file and read twice).
  const fs::path from_stdin = scratch() / "from_stdin.csv";
  ASSERT_EQ(quatviz({"interp", "--in", in, "--out", out, "--scheme", "catmull-rom", "--samples", "20"}).status, 0);
  ASSERT_EQ(quatviz({"interp", "--in", "-", "--out", from_stdin, "--scheme", "catmull-rom", "--samples", "20"}, in).status, 0);
  EXPECT_EQ(read_csv(out), read_csv(from_stdin));
}

// interp --motion: pose keys (t, px, py, pz, w, x, y, z) through each motion kind; the samples
// at the key times are the keys, the rational motion's rows are the library's, and options of
// the rotation schemes are refused.
TEST(Cli, InterpMotionsThroughPoseKeys) {
  const auto q = walk(6, 0.8, 31);
  const std::vector<double> times{0, 0.7, 2, 2.4, 4, 5.5};
  std::vector<Pose<double>> keys;
  const fs::path in = scratch() / "poses.csv", at = scratch() / "pose_times.csv", out = scratch() / "motion.csv";
  {
    std::ofstream f(in);
    f.precision(17);
    f << "t,w,x,y,z,px,py,pz\n";
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Vec3<double> p{{std::sin(1.3 * double(i)), 0.5 * double(i), std::cos(double(i))}};
      keys.push_back({q[i], p});
      f << times[i] << ',' << q[i].w << ',' << q[i].x << ',' << q[i].y << ',' << q[i].z << ',' << p[0] << ',' << p[1] << ',' << p[2] << '\n';
    }
    std::ofstream a(at);
    a.precision(17);
    a << "t\n";
    for (double t : times) a << t << '\n';
  }
  for (const char* motion : {"decoupled", "screw", "rational"}) {
    ASSERT_EQ(quatviz({"interp", "--in", in, "--out", out, "--times", "--motion", motion, "--at", at}).status, 0) << motion;
    std::vector<std::string> header;
    const auto rows = read_csv(out, &header);
    EXPECT_EQ(header, (std::vector<std::string>{"t", "px", "py", "pz", "w", "x", "y", "z"}));
    ASSERT_EQ(rows.size(), keys.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Quatd r{rows[i][4], rows[i][5], rows[i][6], rows[i][7]};
      EXPECT_LE(std::min(norm(r - keys[i].rotation), norm(r + keys[i].rotation)), 1e-12) << motion << " " << i;
      for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(rows[i][1 + c], keys[i].translation[c], 1e-12) << motion << " " << i;
    }
  }
  ASSERT_EQ(quatviz({"interp", "--in", in, "--out", out, "--times", "--motion", "rational", "--smoothness", "c1", "--samples", "37",
                     "--velocity"}).status,
            0);
  const RationalMotion<double> lib(keys, times, MotionContinuity::kC1);
  for (const auto& row : read_csv(out)) {
    const Pose<double> p = lib.pose(row[0]);
    const MotionVelocity<double> v = lib.velocity(row[0]);
    EXPECT_LE(std::abs(row[1] - p.translation[0]) + std::abs(row[3] - p.translation[2]), 1e-13);
    EXPECT_LE(std::abs(row[4] - p.rotation.w) + std::abs(row[7] - p.rotation.z), 1e-13);
    EXPECT_LE(std::abs(row[10] - v.angular[2]) + std::abs(row[13] - v.origin[2]), 1e-12);
  }
  const Outcome scheme = quatviz({"interp", "--in", in, "--out", out, "--times", "--motion", "screw", "--scheme", "slerp", "--samples", "3"});
  EXPECT_NE(scheme.status, 0);
  EXPECT_NE(scheme.err.find("--scheme shapes a rotation curve"), std::string::npos) << scheme.err;
  const Outcome smooth = quatviz({"interp", "--in", in, "--out", out, "--times", "--motion", "decoupled", "--smoothness", "c1", "--samples", "3"});
  EXPECT_NE(smooth.err.find("--smoothness chooses the rational motion's"), std::string::npos) << smooth.err;
  const Outcome unknown = quatviz({"interp", "--in", in, "--out", out, "--motion", "twirl", "--samples", "3"});
  EXPECT_NE(unknown.err.find("unknown motion 'twirl'"), std::string::npos) << unknown.err;
  write_keys(in, q);
  const Outcome no_position = quatviz({"interp", "--in", in, "--out", out, "--motion", "rational", "--samples", "3"});
  EXPECT_NE(no_position.err.find("no column 'px'"), std::string::npos) << no_position.err;
}

// export-gltf: the files pass Khronos's glTF validator with no errors, and the animation read
// back from them (by the validator's side, tools/gltf/check.mjs) is the motion's poses to float
// rounding; the paths come out as polylines. Skips the validation, saying so, without node and
// the validator (scripts/setup installs them from the lock file).
TEST(Cli, ExportGltfValidatesAndReadsBack) {
  const fs::path in = scratch() / "flight.csv", glb = scratch() / "flight.glb", gltf = scratch() / "flight.gltf";
  const fs::path obj = scratch() / "paths.obj", ply = scratch() / "paths.ply", at = scratch() / "gltf_times.csv";
  const auto q = walk(5, 1.1, 41);
  {
    std::ofstream f(in);
    f.precision(17);
    f << "t,px,py,pz,w,x,y,z\n";
    for (std::size_t i = 0; i < q.size(); ++i)
      f << 0.8 * double(i) << ',' << std::cos(double(i)) << ',' << std::sin(double(i)) << ',' << 0.3 * double(i) << ',' << q[i].w << ','
        << q[i].x << ',' << q[i].y << ',' << q[i].z << '\n';
  }
  ASSERT_EQ(quatviz({"export-gltf", "--in", in, "--times", "--motion", "rational", "--fps", "20", "--out", glb, "--paths", obj}).status, 0);
  ASSERT_EQ(quatviz({"export-gltf", "--in", in, "--times", "--out", gltf, "--paths", ply}).status, 0);
  {
    std::ifstream f(glb, std::ios::binary);
    char magic[4] = {};
    f.read(magic, 4);
    EXPECT_EQ(std::string(magic, 4), "glTF");
    std::ifstream paths(obj);
    std::string line;
    int polylines = 0;
    while (std::getline(paths, line)) polylines += line.rfind("l ", 0) == 0;
    EXPECT_EQ(polylines, 3);  // the nose and two wingtips
    std::ifstream edges(ply);
    std::stringstream text;
    text << edges.rdbuf();
    EXPECT_NE(text.str().find("element edge " + std::to_string(3 * 64 * 4)), std::string::npos);
  }
  const Outcome bad = quatviz({"export-gltf", "--in", in, "--out", scratch() / "flight.txt"});
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("must end in .gltf or .glb"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(scratch() / "flight.txt"));
  const Outcome rate = quatviz({"export-gltf", "--in", in, "--out", glb, "--motion", "screw", "--fps", "0"});
  EXPECT_NE(rate.err.find("--fps: 0 is not a positive rate"), std::string::npos) << rate.err;

  const fs::path checker = fs::path(QUATVIZ_SOURCE_DIR) / "tools/gltf/check.mjs";
  if (::access("/usr/bin/node", X_OK) != 0 && ::access("/usr/local/bin/node", X_OK) != 0)
    GTEST_SKIP() << "node is not installed: the glTF files were not validated (scripts/setup installs it)";
  if (!fs::exists(fs::path(QUATVIZ_SOURCE_DIR) / "tools/gltf/node_modules/gltf-validator"))
    GTEST_SKIP() << "Khronos's gltf-validator is not installed in tools/gltf (scripts/setup: npm ci): not validated";
  for (const fs::path& file : {glb, gltf}) {
    const Outcome v = test::run_program("/bin/sh", {"-c", "node '" + checker.string() + "' '" + file.string() + "'"});
    ASSERT_EQ(v.status, 0) << file << ": " << v.out << v.err;
    std::stringstream lines(v.out);
    std::string report;
    std::getline(lines, report);
    EXPECT_NE(report.find("\"errors\":0"), std::string::npos) << report;
    EXPECT_NE(report.find("\"warnings\":0"), std::string::npos) << report;
    // The channels read back and evaluated by the spec (keyframes and midpoints), against interp
    // --motion at the same times: the decoupled motion is glTF's LINEAR exactly, the rational
    // motion's rotation its CUBICSPLINE exactly; the rational translation, sampled at 20 fps, is
    // exact at its keyframes only.
    const bool rational = file == glb;
    struct Row {
      bool rotation, key;
      double t;
      std::vector<double> v;
    };
    std::vector<Row> rows_back;
    for (std::string row; std::getline(lines, row);) {
      std::vector<std::string> f;
      std::stringstream fields(row);
      for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
      ASSERT_GE(f.size(), 6u) << row;
      Row r{f[0] == "R", f[1] == "key", 0, {}};
      try {
        r.t = std::stod(f[2]);
        for (std::size_t c = 3; c < f.size(); ++c) r.v.push_back(std::stod(f[c]));
      } catch (const std::exception&) {
        FAIL() << file << ": not a row of numbers: " << row;
      }
      rows_back.push_back(r);
    }
    std::size_t rotation_keys = 0, translation_keys = 0;
    for (const Row& r : rows_back) (r.rotation ? rotation_keys : translation_keys) += r.key;
    EXPECT_EQ(rotation_keys, q.size()) << file;  // the keys themselves, for both motions
    EXPECT_EQ(translation_keys, rational ? std::size_t(3.2 * 20 + 1) : q.size()) << file;
    {
      std::ofstream a(at);
      a.precision(17);
      a << "t\n";
      for (const Row& r : rows_back) a << r.t << '\n';
    }
    const fs::path expect = scratch() / "gltf_expect.csv";
    ASSERT_EQ(quatviz({"interp", "--in", in, "--out", expect, "--times", "--motion", rational ? "rational" : "decoupled", "--at", at}).status, 0);
    const auto rows = read_csv(expect);
    ASSERT_EQ(rows.size(), rows_back.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows_back[i];
      if (r.rotation) {
        const Quatd a{r.v[0], r.v[1], r.v[2], r.v[3]}, b{rows[i][4], rows[i][5], rows[i][6], rows[i][7]};
        EXPECT_NEAR(std::abs(dot(a, b)), 1.0, 1e-6) << file << " rotation at t=" << r.t;
      } else if (r.key || !rational) {
        for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(r.v[c], rows[i][1 + c], 2e-6 * (1 + std::abs(rows[i][1 + c]))) << file << " t=" << r.t;
      }
    }
  }
}

// --uneven-tangents catmull-rom is the `splines` package's rule: on uneven times, in the euclid
// space (R^4, normalized), zero-TCB Kochanek–Bartels is then the timed Catmull-Rom curve; the
// default rule is not.
TEST(Cli, UnevenTangentsFollowTheSplinesPackage) {
  const auto keys = walk(7, 0.6, 12);
  const std::vector<double> times{0, 0.4, 2, 2.3, 4.5, 7, 7.2};
  const fs::path in = scratch() / "uneven.csv", cr = scratch() / "cr.csv", kb = scratch() / "kb.csv";
  write_keys(in, keys, &times);
  auto run = [&](const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> args{"interp", "--in", in, "--out", out, "--times", "--space", "euclid", "--samples", "141"};
    args.insert(args.end(), extra.begin(), extra.end());
    ASSERT_EQ(quatviz(args).status, 0);
  };
  run(cr, {"--scheme", "catmull-rom", "--ends", "extrapolate"});
  run(kb, {"--scheme", "kochanek-bartels", "--uneven-tangents", "catmull-rom"});
  const auto a = read_csv(cr), b = read_csv(kb);
  ASSERT_EQ(a.size(), b.size());
  double splines_gap = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i][0] >= times[1] && a[i][0] <= times[5])  // interior segments: each end has its own phantom key
      for (std::size_t c = 1; c < 5; ++c) splines_gap = std::max(splines_gap, std::abs(a[i][c] - b[i][c]));
  EXPECT_LE(splines_gap, 1e-12);
  run(kb, {"--scheme", "kochanek-bartels"});
  const auto d = read_csv(kb);
  double default_gap = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t c = 1; c < 5; ++c) default_gap = std::max(default_gap, std::abs(a[i][c] - d[i][c]));
  EXPECT_GT(default_gap, 1e-3);
}

// Every representation round-trips through convert (as a rotation), all 24 Euler conventions.
TEST(Cli, ConvertRoundTrips) {
  const auto keys = walk(50, 0.9, 9);
  const fs::path in = scratch() / "quats.csv", mid = scratch() / "mid.csv", back = scratch() / "back.csv";
  write_keys(in, keys);
  std::vector<std::string> reps{"quat", "quat-xyzw", "matrix", "axis-angle", "rotvec"};
  for (const EulerSequence& e : all_euler_sequences()) reps.push_back("euler:" + e.name());
  for (const std::string& rep : reps) {
    ASSERT_EQ(quatviz({"convert", "--from", "quat", "--to", rep, "--in", in, "--out", mid}).status, 0) << rep;
    const Outcome r = quatviz({"convert", "--from", rep, "--to", "quat", "--in", mid, "--out", back});
    ASSERT_EQ(r.status, 0) << rep << r.err;
    const auto rows = read_csv(back);
    ASSERT_EQ(rows.size(), keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i)
      EXPECT_LE(rotation_angle(Quatd{rows[i][0], rows[i][1], rows[i][2], rows[i][3]}, keys[i]), 1e-12) << rep << " row " << i;
  }
  ASSERT_EQ(quatviz({"convert", "--from", "quat", "--to", "matrix", "--in", in, "--out", mid}).status, 0);
  const auto m = read_csv(mid);
  const Mat3<double> expected = to_matrix(keys[4]);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(m[4][k], expected.e[k], 1e-15);
}

TEST(Cli, ProjectMatchesTheLibrary) {
  const auto keys = walk(40, 0.7, 10);
  const fs::path in = scratch() / "quats.csv", out = scratch() / "points.csv";
  write_keys(in, keys);
  ASSERT_EQ(quatviz({"project", "--mode", "parallel", "--in", in, "--out", out}).status, 0);
  auto rows = read_csv(out);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_EQ(rows[i][0], keys[i].x);
    EXPECT_EQ(rows[i][3], keys[i].w >= 0 ? 1.0 : -1.0);  // signs kept: project does not unflip
  }
  ASSERT_EQ(quatviz({"project", "--mode", "polar", "--in", in, "--out", out}).status, 0);
  rows = read_csv(out);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const auto p = stereographic_project(keys[i]);
    EXPECT_NEAR(rows[i][2], p.point[2], 1e-15 * std::max(1.0, norm(p.point)));
  }
}

TEST(Cli, FramesMatchTheLibrary) {
  const fs::path out = scratch() / "frames.csv";
  const Outcome r = quatviz({"frames", "--curve", "trefoil", "--frame", "frenet", "--samples", "300", "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("quaternion curve ends at -q0"), std::string::npos) << r.err;
  const auto family = compute_frames(sample_curve(*make_trefoil<double>(), 300), FrameKind::kFrenet);
  const auto rows = read_csv(out);
  ASSERT_EQ(rows.size(), 300u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], double(i));
    EXPECT_LE(geodesic_distance(Quatd{rows[i][4], rows[i][5], rows[i][6], rows[i][7]}, family.frames[i].q), 1e-15);
  }
  // A polyline from a file, closed by repeating its first point: the circle.
  const fs::path circle = scratch() / "circle.csv";
  {
    std::ofstream f(circle);
    f.precision(17);
    f << "x,y,z\n";
    for (int i = 0; i <= 64; ++i) {
      const double a = 2 * std::numbers::pi * (i % 64) / 64;
      f << std::cos(a) << ',' << std::sin(a) << ",0\n";
    }
  }
  const Outcome c = quatviz({"frames", "--in", circle, "--frame", "parallel", "--out", out});
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(read_csv(out).size(), 64u);
  EXPECT_NE(c.err.find("quaternion curve ends at -q0"), std::string::npos) << c.err;
  // A knotted polyline read from a file, streamed in two passes to spread its holonomy, gives
  // the library's frames.
  const fs::path knot = scratch() / "knot.csv";
  const auto samples = sample_curve(*make_torus_knot<double>(3, 2, 1.0, 0.3), 500);
  {
    std::ofstream k(knot);
    k.precision(17);
    k << "x,y,z\n";
    for (std::size_t i = 0; i <= samples.position.size(); ++i) {
      const auto& p = samples.position[i % samples.position.size()];
      k << p[0] << ',' << p[1] << ',' << p[2] << '\n';
    }
  }
  for (const char* frame : {"frenet", "parallel", "rmf"}) {
    const Outcome k = quatviz({"frames", "--in", knot, "--frame", frame, "--close", "--out", out});
    ASSERT_EQ(k.status, 0) << k.err;
    FrameOptions<double> close;
    close.close = true;
    const auto expected = compute_frames(sample_polyline(std::span<const Vec3<double>>(samples.position), true),
                                         parse_frame_kind(frame), close);
    const auto got = read_csv(out);
    ASSERT_EQ(got.size(), expected.frames.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_LE(geodesic_distance(Quatd{got[i][4], got[i][5], got[i][6], got[i][7]}, expected.frames[i].q), 1e-14) << frame << " " << i;
    EXPECT_NE(k.err.find(std::string("quaternion curve ") + (expected.closure == QuaternionClosure::kCloses ? "closes" : "ends at -q0")),
              std::string::npos)
        << k.err;
  }
}

// The error cases: one line naming file, line and column; a non-zero status; no output file.
TEST(Cli, BadInputIsNamedAndLeavesNoOutput) {
  const fs::path in = scratch() / "bad.csv", out = scratch() / "never.csv";
  auto expect_error = [&](const std::string& content, std::vector<std::string> args, const std::string& message) {
    {
      std::ofstream f(in);
      f << content;
    }
    fs::remove(out);
    const Outcome r = quatviz(args);
    EXPECT_NE(r.status, 0) << message;
    EXPECT_NE(r.err.find(message), std::string::npos) << "expected: " << message << "\ngot: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << message;
    EXPECT_FALSE(fs::exists(out.string() + ".partial")) << message;
  };
  const std::vector<std::string> interp{"interp", "--in", in, "--out", out, "--scheme", "catmull-rom", "--samples", "5"};
  const std::string f = in.string();
  expect_error("w,x,y\n1,0,0\n", interp, f + ":1: no column 'z' among w,x,y (--columns names the columns");
  expect_error("w,x,y,z\n1,0,0,0\n1,0,zero,0\n", interp, f + ":3:3 (y): 'zero' is not a number");
  expect_error("w,x,y,z\n1,0,0,0\nnan,0,0,0\n", interp, f + ":3:1 (w): 'nan' is not finite");
  expect_error("w,x,y,z\n1,0,0,0\ninf,0,0,0\n", interp, f + ":3:1 (w): 'inf' is not finite");
  expect_error("w,x,y,z\n1,0,0,0\n2,0,0,0\n", interp, f + ":3: the quaternion (2, 0, 0, 0) has norm 2, more than 0.01 off unit length (--normalize accepts");
  std::vector<std::string> strict = interp;
  strict.push_back("--strict");
  expect_error("w,x,y,z\n1.001,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,0\n", strict, f + ":2: the quaternion (1.001, 0, 0, 0) has norm");
  expect_error("w,x,y,z\n1,0,0,0\n1,0,0,0\n1,0,0,0\n", interp, f + ": catmull-rom with ends 'open' needs at least 4 control points, got 3");
  const std::vector<std::string> bezier{"interp", "--in", in, "--out", out, "--scheme", "bezier", "--samples", "5"};
  expect_error("w,x,y,z\n1,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,0\n1,0,0,0\n", bezier,
               f + ": bezier with ends 'open' needs 3m + 1 control points (4, 7, 10, ...), got 5");
  std::vector<std::string> timed = interp;
  timed.push_back("--times");
  expect_error("t,w,x,y,z\n0,1,0,0,0\n1,1,0,0,0\n1,1,0,0,0\n2,1,0,0,0\n", timed,
               f + ":4:1 (t): times must increase strictly, but 1 follows 1 on line 3");
  expect_error("w,x,y,z\n1,0,0,0,7\n", interp, f + ":2: 5 fields, but the header names 4 columns");
  expect_error("w,x,y,z\n1,0,0,0\n", {"interp", "--in", in, "--out", out, "--scheme", "cubic", "--samples", "5"},
               "unknown scheme 'cubic'");
  expect_error("w,x,y,z\n1,0,0,0\n", {"interp", "--in", in, "--out", out, "--scheme", "slerp"}, "give one of --samples N or --at FILE");
  expect_error("w,x,y,z\n1,0,0,0\n", {"interp", "--in", in, "--out", out, "--scheme", "slerp", "--samples", "x"},
               "--samples: 'x' is not an integer");
  expect_error("m00,m01,m02,m10,m11,m12,m20,m21,m22\n1,0,0,0,1,0,0,0,-1\n",
               {"convert", "--from", "matrix", "--to", "quat", "--in", in, "--out", out},
               f + ":2: from_matrix: the matrix has determinant -1 < 0 (a reflection, not a rotation)");
  expect_error("w,x,y,z\n-1,0,0,0\n", {"convert", "--from", "quat", "--to", "euler:XXY", "--in", in, "--out", out},
               "unknown Euler sequence \"XXY\"");
  expect_error("w,x,y,z\n-1,0,0,0\n", {"project", "--mode", "polar", "--in", in, "--out", out},
               f + ":2: the quaternion (-1, 0, 0, 0) is at the south pole");
  expect_error("x,y,z\n0,0,0\n0,0,0\n1,0,0\n", {"frames", "--in", in, "--frame", "rmf", "--out", out},
               f + ":3: the point repeats the one on line 2, so there is no tangent between them");
  const Outcome missing = quatviz({"interp", "--in", (scratch() / "nope.csv").string(), "--out", out, "--scheme", "slerp", "--samples", "2"});
  EXPECT_NE(missing.err.find("cannot read"), std::string::npos);
}

// The command line (CLI11, apps/quatviz/cli.hpp): --help anywhere on the line, even after a bad
// value, prints the command's help and exits 0; every option a command takes is in its help (one
// declaration makes both); --opt=value is --opt value; a repeated option or flag, an unknown
// argument and a missing required option exit 2 naming it, and write nothing; the top-level help
// lists every command.
TEST(Cli, CommandLineRules) {
  const fs::path in = scratch() / "rules_keys.csv", out = scratch() / "rules_out.csv", spaced = scratch() / "rules_spaced.csv";
  write_keys(in, walk(6, 0.5, 301));
  Outcome r = quatviz({"interp", "--samples", "abc", "--scheme", "nope", "--help"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Usage: quatviz interp"), std::string::npos) << r.out;
  for (const char* option : {"--in", "--out", "--scheme", "--space", "--ends", "--samples", "--keep-signs", "--times",
                             "--velocity", "--acceleration", "--scalar-last", "--tension", "--continuity", "--bias",
                             "--knots", "--period", "--strict", "--precision", "--chunk-segments", "--force"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  r = quatviz({"convert", "--in", in, "-h", "--to"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("--nearest-rotation"), std::string::npos) << r.out;

  r = quatviz({"interp", "--in=" + in.string(), "--out=" + out.string(), "--scheme=catmull-rom", "--samples=9"});
  ASSERT_EQ(r.status, 0) << r.err;
  r = quatviz({"interp", "--in", in.string(), "--out", spaced.string(), "--scheme", "catmull-rom", "--samples", "9"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_csv(out), read_csv(spaced));
  fs::remove(out);

  // At 12 digits the samples come from the compiled track: the same values to what 12 digits show.
  r = quatviz({"interp", "--in", in.string(), "--out", out.string(), "--scheme", "catmull-rom", "--samples", "777",
               "--precision", "12"});
  ASSERT_EQ(r.status, 0) << r.err;
  r = quatviz({"interp", "--in", in.string(), "--out", spaced.string(), "--scheme", "catmull-rom", "--samples", "777"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto twelve = read_csv(out), full = read_csv(spaced);
  ASSERT_EQ(twelve.size(), full.size());
  for (std::size_t i = 0; i < full.size(); ++i)
    for (std::size_t j = 0; j < full[i].size(); ++j)
      ASSERT_NEAR(twelve[i][j], full[i][j], 1e-11 * std::max(1.0, std::abs(full[i][j]))) << i << "," << j;
  fs::remove(out);

  struct Refused {
    std::vector<std::string> args;
    const char* message;
  };
  const std::vector<Refused> refused{
      {{"interp", "--in", in, "--out", out, "--scheme", "slerp", "--samples", "3", "--samples", "4"}, "--samples"},
      {{"interp", "--in", in, "--out", out, "--scheme", "slerp", "--samples", "3", "--strict", "--strict"}, "--strict"},
      {{"interp", "--in", in, "--out", out, "--scheme", "slerp", "--samples", "3", "--sample", "4"},
       "unknown argument '--sample'"},
      {{"interp", "--in", in, "--out", out, "--samples", "3"}, "--scheme (or --motion, for pose keys) is required"},
      {{"project", "--in", in, "--out", out}, "--mode is required"},
      {{"spin"}, "unknown command 'spin'"},
      // A flag given a value that is not on or off (CLI11 2.1 would throw std::invalid_argument).
      {{"interp", "--in", in, "--out", out, "--scheme", "slerp", "--samples", "3", "--times=--ends"},
       "--times: '--ends' is not a flag's value"},
      {{"interp", "--in", in, "--out", out, "--scheme", "slerp", "--samples", "3", "--strict=x"},
       "--strict: 'x' is not a flag's value"},
  };
  for (const Refused& c : refused) {
    r = quatviz(c.args);
    EXPECT_EQ(r.status, 2) << c.message << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.message;
  }
  r = quatviz({"--help"});
  EXPECT_EQ(r.status, 0);
  for (const char* command : {"tour", "continuity", "interp", "frames", "convert", "project", "view", "demos", "render",
                              "gallery", "mesh"})
    EXPECT_NE(r.out.find(std::string("  ") + command + " "), std::string::npos) << command;
}

// Frames are streamed too: 10^6 samples of a knot with the holonomy spread (two passes) stay
// under 64 MiB (holding them would take about 150 MiB).
TEST(Cli, FramesStreamInBoundedMemory) {
  const fs::path out = scratch() / "million_frames.csv";
  const Outcome r = quatviz({"frames", "--curve", "trefoil", "--frame", "parallel", "--close", "--samples", "1000000",
                             "--precision", "9", "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("quaternion curve closes"), std::string::npos) << r.err;
  EXPECT_LT(r.max_rss_kib, 64 * 1024) << "peak RSS " << r.max_rss_kib << " KiB";
  RecordProperty("peak_rss_kib", std::to_string(r.max_rss_kib));
  fs::remove(out);
}

// 10^6 rows in, 10^6 samples out, in bounded memory: the peak RSS of the run is measured and
// must stay under 64 MiB (holding the curve whole would take about 300 MiB).
TEST(Cli, StreamsAMillionRowsInBoundedMemory) {
  const fs::path in = scratch() / "million.csv", out = scratch() / "million_out.csv";
  {
    std::FILE* f = std::fopen(in.c_str(), "w");
    std::fputs("w,x,y,z\n", f);
    for (int i = 0; i < 1000000; ++i) {
      const double a = 0.001 * i, b = 0.0007 * i;
      const Quatd q = from_axis_angle(Vec3<double>{{std::cos(b), std::sin(b), 0.5}}, a);
      std::fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", q.w, q.x, q.y, q.z);
    }
    std::fclose(f);
  }
  const Outcome r = quatviz({"interp", "--in", in, "--out", out, "--scheme", "catmull-rom", "--space", "expmap", "--samples",
                             "1000000", "--precision", "9"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream result(out);
  std::size_t lines = 0;
  std::string line;
  while (std::getline(result, line)) ++lines;
  EXPECT_EQ(lines, 1000001u);
  EXPECT_LT(r.max_rss_kib, 64 * 1024) << "peak RSS " << r.max_rss_kib << " KiB";
  RecordProperty("peak_rss_kib", std::to_string(r.max_rss_kib));
  fs::remove(in);
  fs::remove(out);
}

}  // namespace
}  // namespace qv
