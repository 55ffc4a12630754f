// quatviz convert and quatviz project: row-by-row conversions between rotation representations,
// and quaternions to points of R^3 by the notes' two projections. Both stream: one row in
// memory at a time.

#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "quat_input.hpp"
#include "quatviz/core/projection.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv::app {

namespace {

constexpr const char* kConvertHelp = R"(Converts rotations between representations, row by row. REP and its columns:
  quat        w,x,y,z             quat-xyzw   x,y,z,w
  matrix      m00,m01,...,m22     (row-major; its columns are the rotated axes)
  axis-angle  ax,ay,az,angle      rotvec      rx,ry,rz   (axis times angle)
  euler:SEQ   a1,a2,a3            SEQ as scipy names it: XYZ intrinsic, xyz extrinsic, all 12
Angles are radians. Quaternions keep their sign (matrix input gives w >= 0); a quaternion off
unit length by up to 1e-2 is normalized with a warning (--strict: an error). A matrix that is not
orthonormal within 1e-6 is an error, or with --nearest-rotation is replaced by the nearest
rotation. Euler output in gimbal lock sets the third angle to 0 and is counted on stderr.
'-' reads standard input or writes standard output.)";
constexpr const char* kConvertExample = "example: quatviz convert --from matrix --to euler:ZYX --in frames.csv --out angles.csv";

constexpr const char* kProjectHelp = R"(Maps unit quaternions (w,x,y,z) to points of R^3 for plotting elsewhere (the notes'
"Displaying S^3"):
  parallel  x,y,z,hemisphere: the vector part; hemisphere +1 or -1 from the sign of w
  polar     x,y,z: the stereographic projection from the south pole, q/(1 + w); the north pole
            goes to the origin; the south pole itself is an error naming its line
'-' reads standard input or writes standard output.)";
constexpr const char* kProjectExample = "example: quatviz project --mode polar --in curve.csv --out points.csv";

struct ConvertOptions {
  std::string from, to, in, out;
  bool strict = false, nearest_rotation = false;
  long precision = 17;
};

struct ProjectOptions {
  std::string mode, in, out;
  bool strict = false;
  long precision = 17;
};

struct Rep {
  enum Kind { kQuat, kQuatXyzw, kMatrix, kAxisAngle, kRotvec, kEuler } kind;
  EulerSequence euler{};
};

Rep parse_rep(std::string_view name, const char* option) {
  if (name == "quat") return {Rep::kQuat};
  if (name == "quat-xyzw") return {Rep::kQuatXyzw};
  if (name == "matrix") return {Rep::kMatrix};
  if (name == "axis-angle") return {Rep::kAxisAngle};
  if (name == "rotvec") return {Rep::kRotvec};
  if (name.substr(0, 6) == "euler:") return {Rep::kEuler, EulerSequence::parse(name.substr(6))};
  throw Error(std::string(option) + ": unknown representation '" + std::string(name) +
              "' (use quat, quat-xyzw, matrix, axis-angle, rotvec or euler:SEQ)");
}

std::vector<std::string_view> columns_of(const Rep& r) {
  switch (r.kind) {
    case Rep::kQuat: return {"w", "x", "y", "z"};
    case Rep::kQuatXyzw: return {"x", "y", "z", "w"};
    case Rep::kMatrix: return {"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"};
    case Rep::kAxisAngle: return {"ax", "ay", "az", "angle"};
    case Rep::kRotvec: return {"rx", "ry", "rz"};
    case Rep::kEuler: break;
  }
  return {"a1", "a2", "a3"};
}

int convert(const ConvertOptions& o, bool parse_only) {
  const Rep from = parse_rep(o.from, "--from"), to = parse_rep(o.to, "--to");
  const bool strict = o.strict;
  const MatrixRepair repair = o.nearest_rotation ? MatrixRepair::kNearestRotation : MatrixRepair::kReject;
  const int precision = int(o.precision);

  if (parse_only) return 0;  // the arguments are valid; no file is touched
  const bool quat_in = from.kind == Rep::kQuat || from.kind == Rep::kQuatXyzw;
  std::optional<QuatInput> quats;
  std::optional<CsvReader> table;
  const std::vector<std::string_view> in_cols = columns_of(from);
  if (quat_in) {
    quats.emplace(o.in, false, strict, from.kind == Rep::kQuatXyzw, false);
  } else {
    table.emplace(o.in);
    table->select(in_cols);
  }
  std::vector<std::string> header;
  for (std::string_view c : columns_of(to)) header.emplace_back(c);
  CsvWriter out(o.out, header, precision);
  std::vector<double> v(9), row(header.size());
  std::size_t locked = 0;
  for (;;) {
    Quatd q;
    if (quats) {
      const auto r = quats->next();
      if (!r) break;
      q = r->q;
    } else {
      if (!table->next(std::span<double>(v.data(), in_cols.size()))) break;
      try {
        switch (from.kind) {
          case Rep::kMatrix: q = from_matrix(Mat3<double>{{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]}}, repair); break;
          case Rep::kAxisAngle: q = from_axis_angle(Vec3<double>{{v[0], v[1], v[2]}}, v[3]); break;
          case Rep::kRotvec: q = from_rotation_vector(Vec3<double>{{v[0], v[1], v[2]}}); break;
          case Rep::kEuler: q = from_euler(from.euler, Vec3<double>{{v[0], v[1], v[2]}}); break;
          default: break;
        }
      } catch (const Error& e) {
        throw Error(table->where() + ": " + e.what());
      }
    }
    std::size_t f = 0;
    switch (to.kind) {
      case Rep::kQuat:
        for (double c : {q.w, q.x, q.y, q.z}) row[f++] = c;
        break;
      case Rep::kQuatXyzw:
        for (double c : {q.x, q.y, q.z, q.w}) row[f++] = c;
        break;
      case Rep::kMatrix:
        for (double c : to_matrix(q).e) row[f++] = c;
        break;
      case Rep::kAxisAngle: {
        const AxisAngle<double> aa = to_axis_angle(q);
        for (double c : {aa.axis[0], aa.axis[1], aa.axis[2], aa.angle}) row[f++] = c;
        break;
      }
      case Rep::kRotvec:
        for (double c : to_rotation_vector(q)) row[f++] = c;
        break;
      case Rep::kEuler: {
        const EulerAngles<double> e = to_euler(q, to.euler);
        locked += e.gimbal_lock ? 1 : 0;
        for (double c : e.angles) row[f++] = c;
        break;
      }
    }
    out.row(row);
  }
  out.finish();
  if (quats) quats->report_normalized();
  if (locked)
    std::fprintf(stderr, "quatviz: %zu rows are in gimbal lock for %s: their third angle is set to 0\n", locked,
                 to.euler.name().c_str());
  return 0;
}

int project(const ProjectOptions& o, bool parse_only) {
  const std::string_view mode = o.mode;
  if (mode != "parallel" && mode != "polar") throw Error("--mode: '" + std::string(mode) + "' is not parallel or polar");
  const bool parallel = mode == "parallel";
  const int precision = int(o.precision);
  if (parse_only) return 0;  // the arguments are valid; no file is touched
  QuatInput in(o.in, false, o.strict, false, false);
  std::vector<std::string> header{"x", "y", "z"};
  if (parallel) header.emplace_back("hemisphere");
  CsvWriter out(o.out, header, precision);
  std::vector<double> row(header.size());
  while (const auto r = in.next()) {
    if (parallel) {
      const ParallelPoint<double, 3> p = parallel_project(r->q);
      row = {p.vector[0], p.vector[1], p.vector[2], p.hemisphere == Hemisphere::kNorth ? 1.0 : -1.0};
    } else {
      const StereographicPoint<double, 3> p = stereographic_project(r->q);
      if (p.at_infinity)
        throw Error(in.path() + ":" + std::to_string(r->line) + ": the quaternion " + to_string(r->q) +
                    " is at the south pole, which the polar projection sends to infinity");
      row = {p.point[0], p.point[1], p.point[2]};
    }
    out.row(row);
  }
  out.finish();
  in.report_normalized();
  return 0;
}

}  // namespace

Runner declare_convert(CLI::App& app) {
  auto o = std::make_shared<ConvertOptions>();
  describe(app, std::string(kConvertHelp) + "\n\n" + kConvertExample);
  require(text_option(app, "--from", o->from, "the input representation (REP)"));
  require(text_option(app, "--to", o->to, "the output representation (REP)"));
  require(text_option(app, "--in", o->in, "the input CSV ('-': standard input)"));
  require(text_option(app, "--out", o->out, "the output CSV ('-': standard output)"));
  flag_option(app, "--strict", o->strict, "a quaternion off unit length is an error");
  flag_option(app, "--nearest-rotation", o->nearest_rotation,
              "replace a matrix that is not orthonormal by the nearest rotation");
  integer_option(app, "--precision", o->precision, "significant digits", 1, 17);
  return [o](bool parse_only) { return convert(*o, parse_only); };
}

Runner declare_project(CLI::App& app) {
  auto o = std::make_shared<ProjectOptions>();
  describe(app, std::string(kProjectHelp) + "\n\n" + kProjectExample);
  require(text_option(app, "--mode", o->mode, "parallel or polar"));
  require(text_option(app, "--in", o->in, "the input CSV of quaternions w,x,y,z ('-': standard input)"));
  require(text_option(app, "--out", o->out, "the output CSV ('-': standard output)"));
  flag_option(app, "--strict", o->strict, "a quaternion off unit length is an error");
  integer_option(app, "--precision", o->precision, "significant digits", 1, 17);
  return [o](bool parse_only) { return project(*o, parse_only); };
}

}  // namespace qv::app
