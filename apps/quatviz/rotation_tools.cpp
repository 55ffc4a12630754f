// quatviz apply, random, mean and align: rotations as data, as scipy's Rotation.apply,
// Rotation.random, Rotation.mean and Rotation.align_vectors do them, on CSV tables that chain
// with the other tools (columns found by name, the others passed through where rows map to rows).

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "quat_input.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/rotation_sets.hpp"

namespace qv::app {

namespace {

constexpr const char* kApplyHelp = R"(Rotates vectors by rotations, row by row (scipy's Rotation.apply): each row's quaternion
w,x,y,z turns its vector vx,vy,vz, or --rotation W,X,Y,Z turns every row's vector. The rotated
vector replaces vx,vy,vz where they stood (with the row's quaternion, written beside it as read);
every other column passes through. --inverse applies the inverse rotations. Columns are found by
name in any case (--columns names them otherwise, --no-header reads a file without a header).
'-' reads standard input or writes standard output.)";
constexpr const char* kApplyExample =
    "example: quatviz random --count 3 --seed 1 --out - | quatviz apply --rotation 0,1,0,0 --in vectors.csv --out -";

constexpr const char* kRandomHelp = R"(Writes uniformly distributed random rotations as w,x,y,z (scipy's Rotation.random):
Shoemake's map of three uniform numbers, from a 64-bit --seed, the same rows on every machine.)";
constexpr const char* kRandomExample = "example: quatviz random --count 1000 --seed 7 --out keys.csv";

constexpr const char* kMeanHelp = R"(Writes the mean rotation of the rows' quaternions w,x,y,z as one row w,x,y,z (scipy's
Rotation.mean): the chordal L2 mean of Markley et al. (2007), the largest eigenvector of
sum(weight q q^T), with weights from a column 'weight' when there is one (other columns are
ignored). Signs do not matter (q and -q are one rotation); the result has w >= 0. Rows stream:
memory does not grow with the file. A mean that is not unique (rotations a half turn apart) is an
error. '-' reads standard input or writes standard output.)";
constexpr const char* kMeanExample = "example: quatviz mean --in samples.csv --out -";

constexpr const char* kAlignHelp = R"(Finds the rotation R that best maps vectors b onto a, minimizing sum(weight |a - R b|^2)
(scipy's Rotation.align_vectors(a, b)), by Horn's quaternion method: columns ax,ay,az,bx,by,bz
and an optional 'weight'. Writes one row w,x,y,z,rssd,rmsd: the rotation (w >= 0), the root of
the weighted sum of squared residuals, and that divided by the total weight. Parallel pairs (or a
single pair) leave the turn about their line free: the shortest arc is taken. '-' reads standard
input or writes standard output.)";
constexpr const char* kAlignExample = "example: quatviz align --in observations.csv --out -";

struct ApplyOptions {
  std::string in, out, rotation;
  bool inverse = false, normalize = false, strict = false;
  long precision = 17;
  TableOptions table;
};

struct RandomOptions {
  std::string out;
  std::optional<long> count;
  long seed = 0, precision = 17;
};

struct ReduceOptions {
  std::string in, out;
  bool normalize = false;
  long precision = 17;
  TableOptions table;
};

// The rotated vector, which can be longer in one component than the largest double although v's
// components are not (|v| up to √3 times it): then the row is refused by its line.
Vec3<double> rotated_row(const Quatd& q, const Vec3<double>& v, const std::string& where) {
  const Vec3<double> r = rotate(q, v);
  if (!std::isfinite(r[0]) || !std::isfinite(r[1]) || !std::isfinite(r[2]))
    throw Error(where + ": the rotated vector overflows (a component beyond " +
                detail::format_number(std::numeric_limits<double>::max()) + ")");
  return r;
}

int apply(const ApplyOptions& o, bool parse_only) {
  const std::optional<Quatd> fixed =
      o.rotation.empty() ? std::nullopt : std::optional<Quatd>(quaternion_option(o.rotation, "--rotation"));
  if (o.normalize && o.strict) throw Error("--normalize and --strict contradict each other: give one");
  if (fixed && (o.normalize || o.strict))
    throw Error(std::string(o.normalize ? "--normalize" : "--strict") + " applies to the rows' quaternions, not to --rotation");
  if (parse_only) return 0;
  if (fixed) {
    CsvReader in(o.in, o.table);
    const std::string_view cols[] = {"vx", "vy", "vz"};
    in.select(cols);
    const std::size_t consumed[] = {std::size_t(in.column_of(0)), std::size_t(in.column_of(1)), std::size_t(in.column_of(2))};
    const std::vector<std::string> header{"vx", "vy", "vz"};
    CsvWriter out(o.out, pass_through_layout(in, consumed, header), int(o.precision));
    const Quatd q = o.inverse ? conjugate(*fixed) : *fixed;
    double v[3];
    while (in.next(std::span<double>(v, 3))) {
      const Vec3<double> r = rotated_row(q, Vec3<double>{{v[0], v[1], v[2]}}, in.where());
      out.row(std::span<const double>(r.data(), 3), in.passed());
    }
    out.finish();
    return 0;
  }
  QuatInputOptions q;
  q.normalize = o.normalize, q.strict = o.strict, q.table = o.table;
  q.extra = {"vx", "vy", "vz"};
  QuatInput in(o.in, q);
  const std::vector<std::string> header{"w", "x", "y", "z", "vx", "vy", "vz"};
  CsvWriter out(o.out, pass_through_layout(in.reader(), in.consumed(), header), int(o.precision));
  while (const auto r = in.next()) {
    const Vec3<double> v = rotated_row(o.inverse ? conjugate(r->q) : r->q,
                                       Vec3<double>{{r->extra[0], r->extra[1], r->extra[2]}}, in.reader().where());
    const double row[] = {r->q.w, r->q.x, r->q.y, r->q.z, v[0], v[1], v[2]};
    out.row(row, in.passed());
  }
  out.finish();
  in.report_normalized();
  return 0;
}

int random_rotations(const RandomOptions& o, bool parse_only) {
  if (parse_only) return 0;
  const std::vector<std::string> header{"w", "x", "y", "z"};
  CsvWriter out(o.out, header, int(o.precision));
  RandomRotations random(std::uint64_t(o.seed));
  for (long i = 0; i < *o.count; ++i) {
    const Quatd q = random.next();
    const double row[] = {q.w, q.x, q.y, q.z};
    out.row(row);
  }
  out.finish();
  return 0;
}

int mean(const ReduceOptions& o, bool parse_only) {
  if (parse_only) return 0;
  QuatInputOptions q;
  q.normalize = o.normalize, q.table = o.table, q.others = OtherColumns::kIgnore;
  q.extra = {"weight"};
  q.optional = {"weight"};
  q.optional_defaults = {1.0};
  QuatInput in(o.in, q);
  ChordalMean m;
  while (const auto r = in.next()) {
    try {
      m.add(r->q, r->extra[0]);
    } catch (const Error& e) {
      throw Error(in.where() + ": " + e.what());
    }
  }
  in.report_normalized();
  Quatd result;
  try {
    result = m.mean();
  } catch (const Error& e) {
    throw Error(in.path() + ": " + e.what());
  }
  const std::vector<std::string> header{"w", "x", "y", "z"};
  CsvWriter out(o.out, header, int(o.precision));
  const double row[] = {result.w, result.x, result.y, result.z};
  out.row(row);
  out.finish();
  return 0;
}

int align(const ReduceOptions& o, bool parse_only) {
  if (parse_only) return 0;
  CsvReader in(o.in, o.table);
  const std::string_view cols[] = {"ax", "ay", "az", "bx", "by", "bz", "weight"};
  const std::string_view optional[] = {"weight"};
  in.select(cols, optional, OtherColumns::kIgnore);
  std::vector<Vec3<double>> a, b;
  std::vector<double> w;
  double v[7];
  v[6] = 1;
  while (in.next(std::span<double>(v, 7))) {
    a.push_back(Vec3<double>{{v[0], v[1], v[2]}});
    b.push_back(Vec3<double>{{v[3], v[4], v[5]}});
    w.push_back(in.has(6) ? v[6] : 1.0);
  }
  VectorAlignment<double> r;
  try {
    r = align_vectors<double>(a, b, w);
  } catch (const Error& e) {
    throw Error(in.path() + ": " + e.what());
  }
  const std::vector<std::string> header{"w", "x", "y", "z", "rssd", "rmsd"};
  CsvWriter out(o.out, header, int(o.precision));
  const double row[] = {r.rotation.w, r.rotation.x, r.rotation.y, r.rotation.z, r.rssd, r.rmsd};
  out.row(row);
  out.finish();
  return 0;
}

}  // namespace

Runner declare_apply(CLI::App& app) {
  auto o = std::make_shared<ApplyOptions>();
  describe(app, std::string(kApplyHelp) + "\n\n" + kApplyExample);
  require(text_option(app, "--in", o->in, "the input CSV: w,x,y,z and vx,vy,vz ('-': standard input)"));
  require(text_option(app, "--out", o->out, "the output CSV ('-': standard output)"));
  text_option(app, "--rotation", o->rotation, "W,X,Y,Z: one rotation for every row (then no quaternion columns are read)");
  flag_option(app, "--inverse", o->inverse, "apply the inverse rotations");
  flag_option(app, "--normalize", o->normalize, "accept any non-zero quaternion and normalize it");
  flag_option(app, "--strict", o->strict, "a quaternion off unit length is an error");
  integer_option(app, "--precision", o->precision, "significant digits", 1, 17);
  declare_table_options(app, o->table, "w,x,y,z,vx,vy,vz (vx,vy,vz with --rotation)");
  return [o](bool parse_only) { return apply(*o, parse_only); };
}

Runner declare_random(CLI::App& app) {
  auto o = std::make_shared<RandomOptions>();
  describe(app, std::string(kRandomHelp) + "\n\n" + kRandomExample);
  require(integer_option(app, "--count", o->count, "how many rotations", 1, std::numeric_limits<long>::max()));
  integer_option(app, "--seed", o->seed, "the seed", 0, std::numeric_limits<long>::max());
  require(text_option(app, "--out", o->out, "the output CSV ('-': standard output)"));
  integer_option(app, "--precision", o->precision, "significant digits", 1, 17);
  return [o](bool parse_only) { return random_rotations(*o, parse_only); };
}

Runner declare_mean(CLI::App& app) {
  auto o = std::make_shared<ReduceOptions>();
  describe(app, std::string(kMeanHelp) + "\n\n" + kMeanExample);
  require(text_option(app, "--in", o->in, "the input CSV: w,x,y,z and an optional weight ('-': standard input)"));
  require(text_option(app, "--out", o->out, "the output CSV ('-': standard output)"));
  flag_option(app, "--normalize", o->normalize, "accept any non-zero quaternion and normalize it");
  integer_option(app, "--precision", o->precision, "significant digits", 1, 17);
  declare_table_options(app, o->table, "w,x,y,z,weight");
  return [o](bool parse_only) { return mean(*o, parse_only); };
}

Runner declare_align(CLI::App& app) {
  auto o = std::make_shared<ReduceOptions>();
  describe(app, std::string(kAlignHelp) + "\n\n" + kAlignExample);
  require(text_option(app, "--in", o->in, "the input CSV: ax,ay,az,bx,by,bz and an optional weight ('-': standard input)"));
  require(text_option(app, "--out", o->out, "the output CSV ('-': standard output)"));
  integer_option(app, "--precision", o->precision, "significant digits", 1, 17);
  declare_table_options(app, o->table, "ax,ay,az,bx,by,bz,weight");
  return [o](bool parse_only) { return align(*o, parse_only); };
}

}  // namespace qv::app
