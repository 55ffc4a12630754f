#include "pose_interp.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "quat_input.hpp"
#include "quatviz/core/dual_quat.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/rigid_motion.hpp"
#include "quatviz/core/sphere.hpp"
#include "quatviz/scene/output_file.hpp"

namespace qv::app {
namespace {

std::vector<std::string> pose_header(const PoseInterpOptions& o) {
  std::vector<std::string> h{o.times ? "t" : "u", "px", "py", "pz"};
  if (o.scalar_last) h.insert(h.end(), {"x", "y", "z", "w"});
  else h.insert(h.end(), {"w", "x", "y", "z"});
  if (o.velocity) h.insert(h.end(), {"wx", "wy", "wz", "vx", "vy", "vz"});
  return h;
}

void fill_pose_row(const PoseInterpOptions& o, double x, const PoseSample& s, std::vector<double>& row) {
  std::size_t f = 0;
  row[f++] = x;
  for (double v : s.pose.translation) row[f++] = v;
  const Quatd& q = s.pose.rotation;
  if (o.scalar_last) {
    for (double v : {q.x, q.y, q.z, q.w}) row[f++] = v;
  } else {
    for (double v : {q.w, q.x, q.y, q.z}) row[f++] = v;
  }
  if (o.velocity) {
    for (double v : s.angular) row[f++] = v;
    for (double v : s.origin) row[f++] = v;
  }
}

}  // namespace

PoseMotion parse_pose_motion(const std::string& name) {
  if (name == "decoupled") return PoseMotion::kDecoupled;
  if (name == "screw") return PoseMotion::kScrew;
  if (name == "rational") return PoseMotion::kRational;
  throw Error("--motion: unknown motion '" + name + "' (expected decoupled, screw or rational)");
}

MotionContinuity parse_smoothness(const std::string& name) {
  if (name == "c1") return MotionContinuity::kC1;
  if (name == "c2") return MotionContinuity::kC2;
  throw Error("--smoothness: unknown '" + name + "' (expected c1 or c2)");
}

PoseCurve::PoseCurve(PoseMotion motion, MotionContinuity continuity, std::vector<Pose<double>> keys, std::vector<double> times)
    : motion_(motion), keys_(std::move(keys)), times_(std::move(times)) {
  // The decoupled motion needs its keys as the other two do (their classes check them the same way).
  if (motion_ == PoseMotion::kDecoupled)
    check_key_poses("decoupled motion", std::span<const Pose<double>>(keys_), std::span<const double>(times_));
  if (motion_ == PoseMotion::kRational) rational_.emplace(keys_, times_, continuity);
  if (motion_ == PoseMotion::kScrew) screw_.emplace(keys_, times_);
}

PoseSample PoseCurve::at(double t) const {
  if (rational_) {
    const MotionVelocity<double> v = rational_->velocity(t);
    return PoseSample{rational_->pose(t), v.angular, v.origin};
  }
  if (screw_) {
    const MotionVelocity<double> v = screw_->velocity(t);
    return PoseSample{screw_->pose(t), v.angular, v.origin};
  }
  const double tc = std::clamp(t, begin(), end());
  std::size_t k = std::size_t(std::upper_bound(times_.begin(), times_.end(), tc) - times_.begin());
  k = k == 0 ? 0 : std::min(k - 1, times_.size() - 2);
  const double h = times_[k + 1] - times_[k], u = (tc - times_[k]) / h;
  const Pose<double>& a = keys_[k];
  Pose<double> b = keys_[k + 1];
  if (dot(a.rotation, b.rotation) < 0) b.rotation = -b.rotation;
  PoseSample s;
  s.pose = decoupled_interpolate(a, b, u);
  s.angular = rotate(s.pose.rotation, log_map(conjugate(a.rotation) * b.rotation)) * (2.0 / h);
  s.origin = (b.translation - a.translation) * (1.0 / h);
  return s;
}

PoseKeys read_pose_keys(const PoseKeyOptions& o) {
  QuatInputOptions q;
  q.times = o.times, q.strict = o.strict, q.normalize = o.normalize, q.scalar_last = o.scalar_last;
  q.table = o.table, q.others = OtherColumns::kIgnore;
  q.extra = {"px", "py", "pz"};
  const InputSpool spool(o.path);
  QuatInput input(spool.path(), spool.name(), q);
  PoseKeys k;
  k.name = spool.name();
  while (const auto r = input.next()) {
    k.keys.push_back(Pose<double>{r->q, Vec3<double>{{r->extra[0], r->extra[1], r->extra[2]}}});
    k.times.push_back(o.times ? r->t : double(k.times.size()));
  }
  input.report_normalized();
  if (k.keys.size() < 2)
    throw Error(k.name + ": " + std::to_string(k.keys.size()) + " key pose" + (k.keys.size() == 1 ? "" : "s") +
                ": a motion needs at least 2");
  return k;
}

void interp_poses(const PoseInterpOptions& o) {
  const PoseMotion motion = parse_pose_motion(o.motion);
  const MotionContinuity continuity = parse_smoothness(o.continuity);
  if (o.samples.has_value() == !o.at.empty()) throw Error("give one of --samples N or --at FILE (the parameters to sample at)");
  if (o.normalize && o.strict) throw Error("--normalize and --strict contradict each other: give one");
  require_distinct_files(o.in, o.out);
  if (!o.at.empty()) {
    if (o.at == "-" && o.in == "-") throw Error("--at - and --in - would both read standard input: give one a file");
    require_distinct_files(o.at, o.out);
  }
  install_cleanup_on_signals();
  PoseKeys k = read_pose_keys(PoseKeyOptions{o.in, o.times, o.strict, o.normalize, o.scalar_last, o.table});
  std::optional<PoseCurve> curve;
  try {
    curve.emplace(motion, continuity, std::move(k.keys), std::move(k.times));
  } catch (const Error& e) {
    throw Error(k.name + ": " + e.what());
  }
  const std::vector<std::string> header = pose_header(o);
  std::vector<double> row(header.size());
  if (!o.at.empty()) {
    TableOptions at_table;
    at_table.detect_header = true;
    CsvReader at(o.at, at_table);
    const std::string_view wanted[] = {o.times ? "t" : "u"};
    at.select(wanted);
    const std::size_t consumed[] = {std::size_t(at.column_of(0))};
    CsvWriter out(o.out, pass_through_layout(at, consumed, header), int(o.precision));
    double x = 0;
    while (at.next(std::span<double>(&x, 1))) {
      fill_pose_row(o, x, curve->at(x), row);
      out.row(row, at.passed());
    }
    out.finish();
    return;
  }
  CsvWriter out(o.out, header, int(o.precision));
  const auto n = std::size_t(*o.samples);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = n == 1 ? curve->begin() : i + 1 == n ? curve->end() : curve->begin() + (curve->end() - curve->begin()) * double(i) / double(n - 1);
    fill_pose_row(o, x, curve->at(x), row);
    out.row(row);
  }
  out.finish();
}

}  // namespace qv::app
