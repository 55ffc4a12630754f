#pragma once
// interp --motion: key poses (t?, px, py, pz, w, x, y, z) interpolated as rigid motions.

#include <optional>
#include <string>
#include <vector>

#include "csv.hpp"
#include "quatviz/core/rigid_motion.hpp"

namespace qv::app {

struct PoseInterpOptions {
  std::string in, out, at, motion, continuity = "c2";
  std::optional<long> samples;
  bool times = false, velocity = false, scalar_last = false, strict = false, normalize = false;
  long precision = 17;
  TableOptions table;
};

enum class PoseMotion { kDecoupled, kScrew, kRational };
// "decoupled", "screw", "rational"; errors name the option and list the names.
PoseMotion parse_pose_motion(const std::string& name);
// "c1", "c2" (the rational motion's smoothness); errors name --smoothness.
MotionContinuity parse_smoothness(const std::string& name);

// A motion through key poses at key times: piecewise between keys (decoupled, screw) or the
// rational spline. at(t) gives the pose and the space-frame angular and origin velocities.
struct PoseSample {
  Pose<double> pose;
  Vec3<double> angular{}, origin{};
};
class PoseCurve {
 public:
  PoseCurve(PoseMotion motion, MotionContinuity continuity, std::vector<Pose<double>> keys, std::vector<double> times);
  double begin() const { return times_.front(); }
  double end() const { return times_.back(); }
  PoseSample at(double t) const;
  const std::vector<Pose<double>>& keys() const { return keys_; }
  const std::vector<double>& times() const { return times_; }
  const RationalMotion<double>* rational() const { return rational_ ? &*rational_ : nullptr; }

 private:
  PoseMotion motion_;
  std::vector<Pose<double>> keys_;
  std::vector<double> times_;
  std::optional<RationalMotion<double>> rational_;
  std::optional<ScrewMotion<double>> screw_;
};

// Key poses from CSV: columns px, py, pz and the quaternion by name (t first with times; the
// quaternion's unit length checked as the other tools check it). Errors name the file and line;
// fewer than 2 keys is an error.
struct PoseKeyOptions {
  std::string path;  // '-': standard input
  bool times = false, strict = false, normalize = false, scalar_last = false;
  TableOptions table;
};
struct PoseKeys {
  std::vector<Pose<double>> keys;
  std::vector<double> times;  // the keys' times, or 0, 1, … without them
  std::string name;           // the input's name in messages
};
PoseKeys read_pose_keys(const PoseKeyOptions& o);

// Reads the keys, writes the samples (u or t, px, py, pz, the quaternion, and with velocity
// wx, wy, wz, vx, vy, vz). Errors (qv::Error) name the file and line, or the option.
void interp_poses(const PoseInterpOptions& o);

}  // namespace qv::app
