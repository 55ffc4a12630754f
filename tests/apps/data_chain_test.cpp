// The data tools chain (docs/cli.md, "Tools that chain"): each chain of the docs run as a shell
// pipeline through the real binary and checked against the library; the column contract (names
// in any case, --columns, --no-header, other columns passed through in order); interp --at;
// --degrees, --normalize; options that do not apply; and apply, random, mean, align, mrp against
// the library's functions.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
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

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  double at(std::size_t row, const std::string& column) const {
    for (std::size_t j = 0; j < header.size(); ++j)
      if (header[j] == column) return std::stod(rows.at(row).at(j));
    ADD_FAILURE() << "no column " << column;
    return 0;
  }
  Quatd quat(std::size_t row) const { return Quatd{at(row, "w"), at(row, "x"), at(row, "y"), at(row, "z")}; }
};

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string c;
  while (std::getline(s, c, ',')) out.push_back(c);
  return out;
}

Table parse(const std::string& text) {
  Table t;
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);
  t.header = fields(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(fields(line));
  return t;
}

// Runs a shell pipeline, `Q` standing for the quatviz binary.
Outcome shell(const std::string& pipeline) {
  std::string command;
  for (char c : pipeline) {
    if (c == 'Q') {
      command += std::string("'") + QUATVIZ_EXE + "'";
    } else {
      command += c;
    }
  }
  return test::run_program("/bin/sh", {"-c", "set -e; " + command});
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

std::string keys_csv() {
  return "w,x,y,z\n1,0,0,0\n0.7071067811865476,0.7071067811865476,0,0\n0,1,0,0\n0.5,0.5,0.5,0.5\n"
         "0.5,-0.5,0.5,0.5\n";
}

std::vector<Quatd> keys() {
  return {Quatd{1, 0, 0, 0}, Quatd{0.7071067811865476, 0.7071067811865476, 0, 0}, Quatd{0, 1, 0, 0},
          Quatd{0.5, 0.5, 0.5, 0.5}, Quatd{0.5, -0.5, 0.5, 0.5}};
}

// interp | project: the samples' u passes through, the quaternion becomes the projected point.
TEST(DataChain, InterpThenProject) {
  const fs::path k = write("keys.csv", keys_csv());
  const Outcome r = shell("Q interp --in " + k.string() + " --out - --scheme catmull-rom --samples 9 | Q project --mode polar --in - --out -");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = parse(r.out);
  ASSERT_EQ(t.header, (std::vector<std::string>{"u", "x", "y", "z"}));
  QuatCurveOptions<double> o;
  o.spline.scheme = SplineScheme::kCatmullRom;
  const QuatCurve<double> curve(keys(), o);
  ASSERT_EQ(t.rows.size(), 9u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const StereographicPoint<double, 3> p = stereographic_project(curve(t.at(i, "u")));
    EXPECT_NEAR(t.at(i, "x"), p.point[0], 1e-14);
    EXPECT_NEAR(t.at(i, "y"), p.point[1], 1e-14);
    EXPECT_NEAR(t.at(i, "z"), p.point[2], 1e-14);
  }
}

// frames | convert --to matrix: i and the point pass through, the frame quaternion becomes its
// matrix, whose columns are the frame's axes.
TEST(DataChain, FramesThenConvertToMatrix) {
  const Outcome r = shell("Q frames --curve trefoil --frame frenet --samples 20 --out - 2>/dev/null | Q convert --from quat --to matrix --in - --out -");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = parse(r.out);
  ASSERT_EQ(t.header, (std::vector<std::string>{"i", "px", "py", "pz", "m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"}));
  const Outcome f = quatviz({"frames", "--curve", "trefoil", "--frame", "frenet", "--samples", "20", "--out", "-"});
  const Table frames = parse(f.out);
  ASSERT_EQ(t.rows.size(), frames.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.rows[i][0], frames.rows[i][0]);  // passed through as text
    EXPECT_EQ(t.rows[i][1], frames.rows[i][1]);
    const Mat3<double> m = to_matrix(frames.quat(i));
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(std::stod(t.rows[i][std::size_t(4 + k)]), m.e[std::size_t(k)], 1e-15);
  }
}

// interp --motion | convert --to matrix (docs/cli.md, "Poses"): the ScLERP poses become matrices,
// the position and velocity columns pass through; and frames | interp --motion, the frames'
// poses (px, py, pz and the frame) as keys.
TEST(DataChain, PoseMotionsChain) {
  const fs::path k = write("poses.csv", "t,px,py,pz,w,x,y,z\n0,0,0,0,1,0,0,0\n1,1,0,0,0.7071067811865476,0,0,0.7071067811865476\n"
                                        "2.5,1,1,0.5,0,0,0,1\n");
  const Outcome r = shell("Q interp --in " + k.string() +
                          " --out - --times --motion screw --samples 11 --velocity | Q convert --from quat --to matrix --in - --out -");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = parse(r.out);
  ASSERT_EQ(t.header, (std::vector<std::string>{"t", "px", "py", "pz", "m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22",
                                                "wx", "wy", "wz", "vx", "vy", "vz"}));
  const std::vector<Pose<double>> keys{{Quatd{1, 0, 0, 0}, {{0, 0, 0}}},
                                       {Quatd{0.7071067811865476, 0, 0, 0.7071067811865476}, {{1, 0, 0}}},
                                       {Quatd{0, 0, 0, 1}, {{1, 1, 0.5}}}};
  const std::vector<double> times{0, 1, 2.5};
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double at = t.at(i, "t");
    const std::size_t seg = at < 1 ? 0 : 1;
    const Pose<double> p = sclerp(keys[seg], keys[seg + 1], (at - times[seg]) / (times[seg + 1] - times[seg]));
    const Mat3<double> m = to_matrix(p.rotation);
    EXPECT_NEAR(t.at(i, "m01"), m(0, 1), 1e-14) << at;
    EXPECT_NEAR(t.at(i, "m22"), m(2, 2), 1e-14) << at;
    EXPECT_NEAR(t.at(i, "px"), p.translation[0], 1e-14) << at;
    EXPECT_NEAR(t.at(i, "pz"), p.translation[2], 1e-14) << at;
  }
  // frames writes i, px, py, pz and the frame: a pose track that interp --motion reads as keys.
  const Outcome f = shell("Q frames --curve trefoil --frame parallel --samples 40 --out - 2>/dev/null | Q interp --in - --out - --motion rational --samples 40");
  ASSERT_EQ(f.status, 0) << f.err;
  const Table poses = parse(f.out);
  const Table frames = parse(quatviz({"frames", "--curve", "trefoil", "--frame", "parallel", "--samples", "40", "--out", "-"}).out);
  ASSERT_EQ(poses.rows.size(), frames.rows.size());
  for (std::size_t i = 0; i < poses.rows.size(); ++i) {
    EXPECT_NEAR(poses.at(i, "px"), frames.at(i, "px"), 1e-12) << i;
    EXPECT_NEAR(poses.at(i, "pz"), frames.at(i, "pz"), 1e-12) << i;
    EXPECT_NEAR(std::abs(dot(poses.quat(i), frames.quat(i))), 1.0, 1e-12) << i;
  }
}

// frames | export-gltf: a camera flying along a curve, its frames as the keys of a glTF animation.
TEST(DataChain, FramesThenExportGltf) {
  const fs::path out = scratch() / "camera.glb";
  const Outcome r = shell("Q frames --curve trefoil --frame rmf --samples 48 --out - 2>/dev/null | Q export-gltf --in - --out " +
                          out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(out, std::ios::binary);
  char magic[4] = {};
  f.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
}

// convert | interp: Euler angles in degrees to quaternions, interpolated; and back.
TEST(DataChain, ConvertThenInterpAndDegreesRoundTrip) {
  const fs::path angles = write("angles.csv", "a1,a2,a3\n0,0,0\n90,0,0\n90,45,0\n180,45,30\n");
  const Outcome r = shell("Q convert --from euler:ZYX --degrees --to quat --in " + angles.string() +
                          " --out - | Q interp --in - --out - --scheme slerp --samples 7");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = parse(r.out);
  std::vector<Quatd> k;
  const double d = std::numbers::pi / 180;
  for (Vec3<double> a : {Vec3<double>{{0, 0, 0}}, Vec3<double>{{90, 0, 0}}, Vec3<double>{{90, 45, 0}}, Vec3<double>{{180, 45, 30}}})
    k.push_back(from_euler(EulerSequence::parse("ZYX"), a * d));
  QuatCurveOptions<double> o;
  o.spline.scheme = SplineScheme::kSlerp;
  const QuatCurve<double> curve(k, o);
  for (std::size_t i = 0; i < t.rows.size(); ++i) EXPECT_LT(geodesic_distance(t.quat(i), curve(t.at(i, "u"))), 1e-14);
  const Outcome back = shell("Q convert --from euler:ZYX --degrees --to quat --in " + angles.string() +
                             " --out - | Q convert --from quat --to euler:ZYX --degrees --in - --out -");
  ASSERT_EQ(back.status, 0) << back.err;
  const Table b = parse(back.out);
  EXPECT_NEAR(b.at(3, "a1"), 180 - 360 * (b.at(3, "a1") < 0), 1e-12);
  EXPECT_NEAR(b.at(3, "a2"), 45, 1e-12);
  EXPECT_NEAR(b.at(3, "a3"), 30, 1e-12);
  // rotvec and axis-angle in degrees: a quarter turn about z is 90 long.
  const fs::path quarter = write("quarter.csv", "w,x,y,z\n0.7071067811865476,0,0,0.7071067811865476\n");
  const Table rv = parse(quatviz({"convert", "--from", "quat", "--to", "rotvec", "--degrees", "--in", quarter, "--out", "-"}).out);
  EXPECT_NEAR(rv.at(0, "rz"), 90, 1e-12);
  const Table aa = parse(quatviz({"convert", "--from", "quat", "--to", "axis-angle", "--degrees", "--in", quarter, "--out", "-"}).out);
  EXPECT_NEAR(aa.at(0, "angle"), 90, 1e-12);
}

// The column contract: names in any case and order, other columns passed through in order,
// --columns for other names or positions, --no-header for a bare table.
TEST(DataChain, ColumnsAreFoundByNameAndTheRestPassThrough) {
  const fs::path mixed = write("mixed.csv", "label,Z,Y,X,W,note\na,0,0,0,1,first\nb,0,0,1,0,second\n");
  const Outcome r = quatviz({"project", "--mode", "parallel", "--in", mixed, "--out", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = parse(r.out);
  EXPECT_EQ(t.header, (std::vector<std::string>{"label", "x", "y", "z", "hemisphere", "note"}));
  EXPECT_EQ(t.rows[1][0], "b");
  EXPECT_EQ(t.rows[1][5], "second");
  EXPECT_EQ(t.at(1, "x"), 1.0);
  EXPECT_EQ(t.at(0, "hemisphere"), 1.0);
  const fs::path named = write("named.csv", "time,qw,qx,qy,qz\n0,1,0,0,0\n1,0,0,0,1\n");
  const Table c = parse(quatviz({"convert", "--from", "quat", "--to", "rotvec", "--columns", "qw,qx,qy,qz", "--in", named, "--out", "-"}).out);
  EXPECT_EQ(c.header, (std::vector<std::string>{"time", "rx", "ry", "rz"}));
  EXPECT_NEAR(c.at(1, "rz"), std::numbers::pi, 1e-15);
  const fs::path bare = write("bare.csv", "7,0,0,0,1\n8,0,1,0,0\n");
  const Outcome p = quatviz({"convert", "--from", "quat", "--to", "rotvec", "--no-header", "--columns", "2,3,4,5", "--in", bare, "--out", "-"});
  ASSERT_EQ(p.status, 0) << p.err;
  const Table pt = parse(p.out);
  EXPECT_EQ(pt.header, (std::vector<std::string>{"c1", "rx", "ry", "rz"}));
  EXPECT_EQ(pt.rows[1][0], "8");
  EXPECT_NEAR(pt.at(1, "rx"), std::numbers::pi, 1e-15);
  // Errors name the problem: a column missing, a clash of names, a count that does not match.
  const Outcome missing = quatviz({"project", "--mode", "polar", "--in", named, "--out", "-"});
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("no column 'w' among time,qw,qx,qy,qz (--columns names"), std::string::npos) << missing.err;
  const fs::path clash = write("clash.csv", "w,x,y,z,rx\n1,0,0,0,5\n");
  const Outcome twice = quatviz({"convert", "--from", "quat", "--to", "rotvec", "--in", clash, "--out", "-"});
  EXPECT_EQ(twice.status, 1);
  EXPECT_NE(twice.err.find("the input's column 'rx' would pass through beside this tool's 'rx'"), std::string::npos) << twice.err;
  const Outcome count = quatviz({"project", "--mode", "polar", "--columns", "qw,qx", "--in", named, "--out", "-"});
  EXPECT_NE(count.err.find("--columns names 2 columns, but 4 are read here (w,x,y,z, in this order)"), std::string::npos) << count.err;
  const fs::path repeated = write("repeated.csv", "w,W,x,y,z\n1,1,0,0,0\n");
  const Outcome dup = quatviz({"project", "--mode", "polar", "--in", repeated, "--out", "-"});
  EXPECT_NE(dup.err.find("column 'W' appears twice (as 'w': names match in any case)"), std::string::npos) << dup.err;
}

// interp --at: the curve at the parameters given, in their order, repeats kept, other columns
// passed through; a bare column needs no header.
TEST(DataChain, InterpAtGivenParameters) {
  const fs::path k = write("keys.csv", keys_csv());
  const fs::path at = write("at.csv", "frame,u\n10,2.5\n11,0\n12,2.5\n13,3.75\n");
  const Outcome r = quatviz({"interp", "--in", k, "--at", at, "--scheme", "squad", "--velocity", "--out", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = parse(r.out);
  EXPECT_EQ(t.header, (std::vector<std::string>{"frame", "u", "w", "x", "y", "z", "wx", "wy", "wz"}));
  QuatCurveOptions<double> o;
  o.spline.scheme = SplineScheme::kSquad;
  const QuatCurve<double> curve(keys(), o);
  ASSERT_EQ(t.rows.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const CurveSample<double> s = curve.evaluate(t.at(i, "u"), 1);
    EXPECT_LT(geodesic_distance(t.quat(i), s.q), 1e-15);
    EXPECT_NEAR(t.at(i, "wx"), s.velocity[0], 1e-12);
    EXPECT_EQ(t.rows[i][0], std::to_string(10 + i));
  }
  EXPECT_EQ(std::vector<std::string>(t.rows[0].begin() + 1, t.rows[0].end()),
            std::vector<std::string>(t.rows[2].begin() + 1, t.rows[2].end()));
  const fs::path timed = write("timed.csv", "t,w,x,y,z\n0,1,0,0,0\n0.5,0.7071067811865476,0.7071067811865476,0,0\n2,0,1,0,0\n");
  const fs::path bare = write("times.txt", "1.25\n0.25\n");
  const Outcome b = quatviz({"interp", "--in", timed, "--times", "--at", bare, "--scheme", "slerp", "--out", "-"});
  ASSERT_EQ(b.status, 0) << b.err;
  const Table bt = parse(b.out);
  EXPECT_EQ(bt.header, (std::vector<std::string>{"t", "w", "x", "y", "z"}));
  // t = 1.25 is halfway in time from the second key to the third: the slerp there.
  EXPECT_LT(geodesic_distance(bt.quat(0), slerp(Quatd{0.7071067811865476, 0.7071067811865476, 0, 0}, Quatd{0, 1, 0, 0}, 0.5, QuatPath::kRaw)), 1e-15);
  const Outcome both = quatviz({"interp", "--in", "-", "--at", "-", "--scheme", "slerp", "--out", "-"});
  EXPECT_NE(both.err.find("--at - and --in - would both read standard input"), std::string::npos) << both.err;
  const Outcome neither = quatviz({"interp", "--in", k, "--scheme", "slerp", "--out", "-"});
  EXPECT_NE(neither.err.find("give one of --samples N or --at FILE"), std::string::npos) << neither.err;
}

// --normalize takes any non-zero quaternion; without it the row and the option are named.
// Options a scheme does not read are errors that say why.
TEST(DataChain, NormalizeAndOptionsThatDoNotApply) {
  const fs::path loose = write("loose.csv", "w,x,y,z\n0.7,0.7,0,0\n3,0,0,0\n");
  const Outcome plain = quatviz({"convert", "--from", "quat", "--to", "rotvec", "--in", loose, "--out", "-"});
  EXPECT_EQ(plain.status, 1);
  EXPECT_NE(plain.err.find(loose.string() + ":2: the quaternion (0.7, 0.7, 0, 0) has norm 0.98994949366116"), std::string::npos) << plain.err;
  EXPECT_NE(plain.err.find("--normalize accepts any non-zero quaternion"), std::string::npos);
  const Outcome fixed = quatviz({"convert", "--from", "quat", "--to", "quat", "--normalize", "--in", loose, "--out", "-"});
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  const Table t = parse(fixed.out);
  EXPECT_NEAR(t.at(0, "w"), std::sqrt(0.5), 1e-16);
  EXPECT_EQ(t.at(1, "w"), 1.0);
  const fs::path zero = write("zero.csv", "w,x,y,z\n0,0,0,0\n");
  const Outcome z = quatviz({"convert", "--from", "quat", "--to", "quat", "--normalize", "--in", zero, "--out", "-"});
  EXPECT_NE(z.err.find(":2: the quaternion (0, 0, 0, 0) is zero"), std::string::npos) << z.err;
  const fs::path k = write("keys.csv", keys_csv());
  const std::vector<std::string> base{"interp", "--in", k.string(), "--out", "-", "--samples", "5", "--scheme"};
  auto refused = [&](std::vector<std::string> extra, const std::string& message) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = quatviz(args);
    EXPECT_EQ(r.status, 1) << message;
    EXPECT_NE(r.err.find(message), std::string::npos) << "expected: " << message << "\ngot: " << r.err;
  };
  refused({"catmull-rom", "--tension", "0.5"}, "--tension shapes kochanek-bartels tangents; catmull-rom has no such parameter");
  refused({"slerp", "--knots", "chordal"}, "--knots spaces catmull-rom's knots; slerp has none to space");
  refused({"min-accel", "--space", "euclid"}, "--space euclid does not apply to min-accel");
  const fs::path m = write("matrix.csv", "m00,m01,m02,m10,m11,m12,m20,m21,m22\n1,0.01,0,0,1,0,0,0,1\n");
  const Outcome mat = quatviz({"convert", "--from", "matrix", "--to", "quat", "--in", m, "--out", "-"});
  EXPECT_NE(mat.err.find("> 1e-06 (--nearest-rotation uses the nearest rotation instead)"), std::string::npos) << mat.err;
  EXPECT_EQ(mat.err.find("MatrixRepair"), std::string::npos) << mat.err;
  const Outcome deg = quatviz({"convert", "--from", "quat", "--to", "matrix", "--degrees", "--in", loose, "--out", "-"});
  EXPECT_NE(deg.err.find("--degrees applies to euler:SEQ, axis-angle and rotvec"), std::string::npos) << deg.err;
  const Outcome two = quatviz({"convert", "--from", "euler:XY", "--to", "quat", "--in", loose, "--out", "-"});
  EXPECT_NE(two.err.find("'euler:XY' has 2 axes; Euler sequences here have three"), std::string::npos) << two.err;
}

// --unit-speed: the samples equally spaced in arc length on S^3 (measured here on a fine
// polyline of the library's curve), s their length from the start, from one end to the other.
// --alpha: any Catmull-Rom knot exponent, 0.5 and 1 giving centripetal and chordal exactly.
TEST(DataChain, UnitSpeedAndKnotExponents) {
  const fs::path k = write("keys.csv", keys_csv());
  const Outcome r = quatviz({"interp", "--in", k, "--scheme", "catmull-rom", "--ends", "extrapolate", "--samples", "41",
                             "--unit-speed", "--out", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("unit speed: 41 samples"), std::string::npos) << r.err;
  const Table t = parse(r.out);
  EXPECT_EQ(t.header.back(), "s");
  QuatCurveOptions<double> o;
  o.spline.scheme = SplineScheme::kCatmullRom;
  o.spline.ends = SplineEnds::kExtrapolate;
  const QuatCurve<double> curve(keys(), o);
  EXPECT_EQ(t.at(0, "u"), curve.domain_begin());
  EXPECT_EQ(t.at(40, "u"), curve.domain_end());
  auto arc = [&](double a, double b) {
    double length = 0;
    for (int m = 0; m < 2000; ++m) length += geodesic_distance(curve(a + (b - a) * m / 2000.0), curve(a + (b - a) * (m + 1) / 2000.0));
    return length;
  };
  const double total = arc(curve.domain_begin(), curve.domain_end());
  EXPECT_NEAR(t.at(40, "s"), total, 1e-4 * total);
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    EXPECT_LT(geodesic_distance(t.quat(i), curve(t.at(i, "u"))), 1e-15);
    EXPECT_NEAR(arc(t.at(i - 1, "u"), t.at(i, "u")), total / 40, 1e-3 * total / 40) << "sample " << i;
  }
  auto samples = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"interp", "--in", k.string(), "--scheme", "catmull-rom", "--samples", "9", "--out", "-"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome run = quatviz(args);
    EXPECT_EQ(run.status, 0) << run.err;
    return run.out;
  };
  EXPECT_EQ(samples({"--alpha", "0.5"}), samples({"--knots", "centripetal"}));
  EXPECT_EQ(samples({"--alpha", "1"}), samples({"--knots", "chordal"}));
  EXPECT_NE(samples({"--alpha", "0.25"}), samples({"--alpha", "0.5"}));
  const Outcome both = quatviz({"interp", "--in", k, "--scheme", "catmull-rom", "--samples", "9", "--alpha", "0.5",
                                "--knots", "chordal", "--out", "-"});
  EXPECT_NE(both.err.find("--alpha and --knots both space the knots"), std::string::npos) << both.err;
}

// Per-key tension/continuity/bias columns in the keys file (the splines package's tcb list):
// the library's key_tcb; beside --tension they are an error; other schemes warn that they do not
// read them.
TEST(DataChain, KochanekBartelsReadsPerKeyColumns) {
  const fs::path k = write("tcb.csv", "w,x,y,z,tension,bias\n1,0,0,0,0,0\n0.7071067811865476,0.7071067811865476,0,0,0.5,-0.3\n"
                                      "0,1,0,0,0,0.2\n0.5,0.5,0.5,0.5,1,0\n0.5,-0.5,0.5,0.5,0,0\n");
  const Outcome r = quatviz({"interp", "--in", k, "--scheme", "kochanek-bartels", "--samples", "17", "--out", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  QuatCurveOptions<double> o;
  o.spline.scheme = SplineScheme::kKochanekBartels;
  o.spline.key_tcb = {{0, 0, 0}, {0.5, 0, -0.3}, {0, 0, 0.2}, {1, 0, 0}, {0, 0, 0}};
  const QuatCurve<double> curve(keys(), o);
  const Table t = parse(r.out);
  ASSERT_EQ(t.rows.size(), 17u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) EXPECT_LT(geodesic_distance(t.quat(i), curve(t.at(i, "u"))), 1e-15);
  const Outcome both = quatviz({"interp", "--in", k, "--scheme", "kochanek-bartels", "--tension", "0.2", "--samples", "5", "--out", "-"});
  EXPECT_NE(both.err.find("gives them per key in its columns: use one or the other"), std::string::npos) << both.err;
  const Outcome other = quatviz({"interp", "--in", k, "--scheme", "catmull-rom", "--samples", "5", "--out", "-"});
  EXPECT_EQ(other.status, 0) << other.err;
  EXPECT_NE(other.err.find("which only kochanek-bartels reads"), std::string::npos) << other.err;
}

// apply, random, mean, align and mrp against the library's functions.
TEST(DataChain, RotationToolsMatchTheLibrary) {
  const Outcome r = quatviz({"random", "--count", "200", "--seed", "42", "--out", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Table rt = parse(r.out);
  RandomRotations random(42);
  std::vector<Quatd> qs;
  for (std::size_t i = 0; i < rt.rows.size(); ++i) {
    qs.push_back(random.next());
    EXPECT_EQ(rt.quat(i), qs.back());
  }
  const fs::path rotations = write("rotations.csv", r.out);
  const Table mean = parse(quatviz({"mean", "--in", rotations, "--out", "-"}).out);
  EXPECT_LT(geodesic_distance(mean.quat(0), rotation_mean<double>(qs)), 1e-15);
  const Table mrp = parse(quatviz({"convert", "--from", "quat", "--to", "mrp", "--in", rotations, "--out", "-"}).out);
  for (std::size_t i = 0; i < qs.size(); ++i) EXPECT_NEAR(mrp.at(i, "mx"), to_mrp(qs[i])[0], 1e-16);
  const fs::path mrp_file = write("mrp.csv", quatviz({"convert", "--from", "quat", "--to", "mrp", "--in", rotations, "--out", "-"}).out);
  const Table back = parse(quatviz({"convert", "--from", "mrp", "--to", "quat", "--in", mrp_file, "--out", "-"}).out);
  for (std::size_t i = 0; i < qs.size(); ++i) EXPECT_LT(rotation_angle(back.quat(i), qs[i]), 1e-15);
  std::string vectors = "w,x,y,z,vx,vy,vz,tag\n";
  for (std::size_t i = 0; i < 5; ++i) vectors += rt.rows[i][0] + "," + rt.rows[i][1] + "," + rt.rows[i][2] + "," + rt.rows[i][3] + ",1,2,3,t" + std::to_string(i) + "\n";
  const fs::path v = write("vectors.csv", vectors);
  const Table applied = parse(quatviz({"apply", "--in", v, "--out", "-"}).out);
  EXPECT_EQ(applied.header, (std::vector<std::string>{"w", "x", "y", "z", "vx", "vy", "vz", "tag"}));
  for (std::size_t i = 0; i < 5; ++i) {
    const Vec3<double> want = rotate(qs[i], Vec3<double>{{1, 2, 3}});
    EXPECT_NEAR(applied.at(i, "vx"), want[0], 1e-15);
    EXPECT_NEAR(applied.at(i, "vz"), want[2], 1e-15);
    EXPECT_EQ(applied.rows[i][7], "t" + std::to_string(i));
  }
  std::string pairs = "ax,ay,az,bx,by,bz,weight\n";
  std::vector<Vec3<double>> a, b;
  std::vector<double> w;
  for (int i = 0; i < 6; ++i) {
    b.push_back(Vec3<double>{{std::cos(i * 1.3), std::sin(i * 0.7), 0.3 * i - 1}});
    a.push_back(rotate(qs[0], b.back()) + Vec3<double>{{0.01 * i, -0.02, 0.005 * i * i}});
    w.push_back(1 + i);
    std::ostringstream line;
    line.precision(17);
    line << a.back()[0] << ',' << a.back()[1] << ',' << a.back()[2] << ',' << b.back()[0] << ',' << b.back()[1] << ','
         << b.back()[2] << ',' << w.back() << '\n';
    pairs += line.str();
  }
  const Table aligned = parse(quatviz({"align", "--in", write("pairs.csv", pairs), "--out", "-"}).out);
  const VectorAlignment<double> want = align_vectors<double>(a, b, w);
  EXPECT_LT(geodesic_distance(aligned.quat(0), want.rotation), 1e-15);
  EXPECT_NEAR(aligned.at(0, "rssd"), want.rssd, 1e-15);
  EXPECT_NEAR(aligned.at(0, "rmsd"), want.rmsd, 1e-15);
}

}  // namespace
}  // namespace qv
