// quatviz convert and quatviz project: row-by-row conversions between rotation representations,
// and quaternions to points of R^3 by the notes' two projections. Both stream: one row in
// memory at a time.

#include <cmath>
#include <numbers>
#include <optional>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "quat_input.hpp"
#include "quatviz/core/mat3.hpp"
#include "quatviz/core/projection.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv::app {

namespace {

constexpr const char* kConvertHelp = R"(Converts rotations between representations, row by row. REP and its columns:
  quat        w,x,y,z             quat-xyzw   x,y,z,w
  matrix      m00,m01,...,m22     (row-major; its columns are the rotated axes)
  axis-angle  ax,ay,az,angle      rotvec      rx,ry,rz   (axis times angle)
  mrp         mx,my,mz            (modified Rodrigues parameters tan(angle/4) axis, |m| <= 1)
  euler:SEQ   a1,a2,a3            SEQ as scipy names it: XYZ intrinsic, xyz extrinsic, all 12
Angles are radians, or degrees with --degrees (Euler angles, axis-angle's angle, the rotation
vector's length), in and out. The columns are found by name in any case and order (--columns
names them otherwise, --no-header reads a file without a header); every other column passes
through unchanged, the converted ones replaced where the first of them stood. Quaternions keep
their sign (matrix input gives w >= 0); a quaternion off unit length by up to 1e-2 is normalized
with a warning (--normalize: any non-zero one, silently; --strict: none). A matrix that is not
orthonormal within 1e-6 is an error, or with --nearest-rotation is replaced by the nearest
rotation. --inverse takes each row's inverse, then --compose-with Q multiplies it by Q on the
right (scipy's r * Q: Q applied first). Euler output in gimbal lock sets the third angle to 0 and
is counted on stderr. '-' reads standard input or writes standard output.)";
constexpr const char* kConvertExample = R"(examples: quatviz frames --curve trefoil --frame frenet --samples 100 --out - | quatviz convert --from quat --to matrix --in - --out -
          quatviz convert --from euler:ZYX --degrees --to quat --in angles.csv --out keys.csv)";

constexpr const char* kProjectHelp = R"(Maps unit quaternions (w,x,y,z) to points of R^3 for plotting elsewhere (the notes'
"Displaying S^3"):
  parallel  x,y,z,hemisphere: the vector part; hemisphere +1 or -1 from the sign of w
  polar     x,y,z: the stereographic projection from the south pole, q/(1 + w); the north pole
            goes to the origin; the south pole itself is an error naming its line
The quaternion's columns are found by name in any case and order (--columns, --no-header as for
convert) and replaced by the point's; every other column passes through unchanged. '-' reads
standard input or writes standard output.)";
constexpr const char* kProjectExample =
    "example: quatviz interp --in keys.csv --out - --scheme catmull-rom --samples 200 | quatviz project --mode polar --in - --out points.csv";

struct ConvertOptions {
  std::string from, to, in, out, compose_with;
  bool strict = false, nearest_rotation = false, degrees = false, normalize = false, inverse = false;
  long precision = 17;
  TableOptions table;
};

struct ProjectOptions {
  std::string mode, in, out;
  bool strict = false, normalize = false;
  long precision = 17;
  TableOptions table;
};

struct Rep {
  enum Kind { kQuat, kQuatXyzw, kMatrix, kAxisAngle, kRotvec, kMrp, kEuler } kind;
  EulerSequence euler{};
};

Rep parse_rep(std::string_view name, const char* option) {
  if (name == "quat") return {Rep::kQuat};
  if (name == "quat-xyzw") return {Rep::kQuatXyzw};
  if (name == "matrix") return {Rep::kMatrix};
  if (name == "axis-angle") return {Rep::kAxisAngle};
  if (name == "rotvec") return {Rep::kRotvec};
  if (name == "mrp") return {Rep::kMrp};
  if (name.substr(0, 6) == "euler:") {
    const std::string_view seq = name.substr(6);
    if (seq.size() != 3)
      throw Error(std::string(option) + ": '" + std::string(name) + "' has " + std::to_string(seq.size()) +
                  " axes; Euler sequences here have three (XYZ, zxz, ...; for one or two axes use axis-angle)");
    try {
      return {Rep::kEuler, EulerSequence::parse(seq)};
    } catch (const Error& e) {
      throw Error(std::string(option) + ": " + e.what());
    }
  }
  throw Error(std::string(option) + ": unknown representation '" + std::string(name) +
              "' (use quat, quat-xyzw, matrix, axis-angle, rotvec, mrp or euler:SEQ)");
}

std::vector<std::string_view> columns_of(const Rep& r) {
  switch (r.kind) {
    case Rep::kQuat: return {"w", "x", "y", "z"};
    case Rep::kQuatXyzw: return {"x", "y", "z", "w"};
    case Rep::kMatrix: return {"m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"};
    case Rep::kAxisAngle: return {"ax", "ay", "az", "angle"};
    case Rep::kRotvec: return {"rx", "ry", "rz"};
    case Rep::kMrp: return {"mx", "my", "mz"};
    case Rep::kEuler: break;
  }
  return {"a1", "a2", "a3"};
}

int convert(const ConvertOptions& o, bool parse_only) {
  const Rep from = parse_rep(o.from, "--from"), to = parse_rep(o.to, "--to");
  const bool angles_in = from.kind == Rep::kEuler || from.kind == Rep::kAxisAngle || from.kind == Rep::kRotvec;
  const bool angles_out = to.kind == Rep::kEuler || to.kind == Rep::kAxisAngle || to.kind == Rep::kRotvec;
  if (o.degrees && !angles_in && !angles_out)
    throw Error("--degrees applies to euler:SEQ, axis-angle and rotvec, but this converts " + o.from + " to " + o.to);
  const bool quat_in = from.kind == Rep::kQuat || from.kind == Rep::kQuatXyzw;
  if ((o.normalize || o.strict) && !quat_in)
    throw Error(std::string(o.normalize ? "--normalize" : "--strict") + " applies to quaternion input (--from quat or quat-xyzw)");
  if (o.normalize && o.strict) throw Error("--normalize and --strict contradict each other: give one");
  if (o.nearest_rotation && from.kind != Rep::kMatrix) throw Error("--nearest-rotation applies to --from matrix");
  const std::optional<Quatd> compose =
      o.compose_with.empty() ? std::nullopt : std::optional<Quatd>(quaternion_option(o.compose_with, "--compose-with"));
  const int precision = int(o.precision);
  constexpr double kDegree = std::numbers::pi / 180;
  const double in_scale = o.degrees && angles_in ? kDegree : 1, out_scale = o.degrees && angles_out ? 1 / kDegree : 1;

  if (parse_only) return 0;  // the arguments are valid; no file is touched
  std::optional<QuatInput> quats;
  std::optional<CsvReader> table;
  const std::vector<std::string_view> in_cols = columns_of(from);
  std::vector<std::size_t> consumed;
  if (quat_in) {
    QuatInputOptions q;
    q.strict = o.strict, q.normalize = o.normalize, q.scalar_last = from.kind == Rep::kQuatXyzw, q.table = o.table;
    quats.emplace(o.in, q);
    consumed.assign(quats->consumed().begin(), quats->consumed().end());
  } else {
    table.emplace(o.in, o.table);
    table->select(in_cols);
    for (std::size_t k = 0; k < in_cols.size(); ++k) consumed.push_back(std::size_t(table->column_of(k)));
  }
  std::vector<std::string> header;
  for (std::string_view c : columns_of(to)) header.emplace_back(c);
  CsvWriter out(o.out, pass_through_layout(quats ? quats->reader() : *table, consumed, header), precision);
  std::vector<double> v(9), row(header.size());
  std::size_t locked = 0;
  for (;;) {
    Quatd q;
    std::span<const std::string_view> passed;
    if (quats) {
      const auto r = quats->next();
      if (!r) break;
      q = r->q;
      passed = quats->passed();
    } else {
      if (!table->next(std::span<double>(v.data(), in_cols.size()))) break;
      passed = table->passed();
      try {
        switch (from.kind) {
          case Rep::kMatrix: {
            const Mat3<double> m{{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]}};
            const double error = orthonormality_error(m);
            const double tolerance = default_orthonormality_tolerance<double>();
            if (!o.nearest_rotation && error > tolerance)
              throw Error("the matrix is not orthonormal: max |(M^T M - I)_ij| = " + detail::format_number(error) +
                          " > " + detail::format_number(tolerance) + " (--nearest-rotation uses the nearest rotation instead)");
            q = from_matrix(m, o.nearest_rotation ? MatrixRepair::kNearestRotation : MatrixRepair::kReject);
            break;
          }
          case Rep::kAxisAngle: q = from_axis_angle(Vec3<double>{{v[0], v[1], v[2]}}, v[3] * in_scale); break;
          case Rep::kRotvec: q = from_rotation_vector(Vec3<double>{{v[0], v[1], v[2]}} * in_scale); break;
          case Rep::kMrp: q = from_mrp(Vec3<double>{{v[0], v[1], v[2]}}); break;
          case Rep::kEuler: q = from_euler(from.euler, Vec3<double>{{v[0], v[1], v[2]}} * in_scale); break;
          default: break;
        }
      } catch (const Error& e) {
        throw Error(table->where() + ": " + e.what());
      }
    }
    if (o.inverse) q = conjugate(q);
    if (compose) q = q * *compose;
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
        for (double c : {aa.axis[0], aa.axis[1], aa.axis[2], aa.angle * out_scale}) row[f++] = c;
        break;
      }
      case Rep::kRotvec:
        for (double c : to_rotation_vector(q)) row[f++] = c * out_scale;
        break;
      case Rep::kMrp:
        for (double c : to_mrp(q)) row[f++] = c;
        break;
      case Rep::kEuler: {
        const EulerAngles<double> e = to_euler(q, to.euler);
        locked += e.gimbal_lock ? 1 : 0;
        for (double c : e.angles) row[f++] = c * out_scale;
        break;
      }
    }
    out.row(row, passed);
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
  if (o.normalize && o.strict) throw Error("--normalize and --strict contradict each other: give one");
  QuatInputOptions options;
  options.strict = o.strict, options.normalize = o.normalize, options.table = o.table;
  QuatInput in(o.in, options);
  std::vector<std::string> header{"x", "y", "z"};
  if (parallel) header.emplace_back("hemisphere");
  CsvWriter out(o.out, pass_through_layout(in.reader(), in.consumed(), header), precision);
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
    out.row(row, in.passed());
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
  flag_option(app, "--degrees", o->degrees, "angles in degrees (euler:SEQ, axis-angle, rotvec), in and out");
  flag_option(app, "--strict", o->strict, "a quaternion off unit length is an error");
  flag_option(app, "--normalize", o->normalize, "accept any non-zero quaternion and normalize it");
  flag_option(app, "--nearest-rotation", o->nearest_rotation,
              "replace a matrix that is not orthonormal by the nearest rotation");
  flag_option(app, "--inverse", o->inverse, "write each row's inverse rotation");
  text_option(app, "--compose-with", o->compose_with, "W,X,Y,Z: multiply each row's rotation by this one on the right");
  integer_option(app, "--precision", o->precision, "significant digits", 1, 17);
  declare_table_options(app, o->table, "the input representation lists them");
  return [o](bool parse_only) { return convert(*o, parse_only); };
}

Runner declare_project(CLI::App& app) {
  auto o = std::make_shared<ProjectOptions>();
  describe(app, std::string(kProjectHelp) + "\n\n" + kProjectExample);
  require(text_option(app, "--mode", o->mode, "parallel or polar"));
  require(text_option(app, "--in", o->in, "the input CSV of quaternions w,x,y,z ('-': standard input)"));
  require(text_option(app, "--out", o->out, "the output CSV ('-': standard output)"));
  flag_option(app, "--strict", o->strict, "a quaternion off unit length is an error");
  flag_option(app, "--normalize", o->normalize, "accept any non-zero quaternion and normalize it");
  integer_option(app, "--precision", o->precision, "significant digits", 1, 17);
  declare_table_options(app, o->table, "w,x,y,z");
  return [o](bool parse_only) { return project(*o, parse_only); };
}

}  // namespace qv::app
