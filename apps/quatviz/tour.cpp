// quatviz tour: the first sections of the notes, printed. A rotation as a quaternion, the
// frame it is, its vector part growing along the axis, its two projections, and a slerp.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <string>
#include <string_view>

#include "cli.hpp"
#include "commands.hpp"
#include "quatviz/core/core.hpp"

namespace qv::app {

namespace {

// Rounds values that print as ±0.000000 to +0, so round-off does not show as "-0.000000".
double tidy(double v) { return std::abs(v) < 5e-7 ? 0.0 : v; }

void print_quat(const char* label, const Quatd& q) {
  std::printf("  %-28s (%+.6f, %+.6f, %+.6f, %+.6f)\n", label, tidy(q.w), tidy(q.x), tidy(q.y), tidy(q.z));
}

void print_vec(const char* label, const Vec3<double>& v) {
  std::printf("  %-28s (%+.6f, %+.6f, %+.6f)\n", label, tidy(v[0]), tidy(v[1]), tidy(v[2]));
}

int tour() {
  constexpr double kPi = std::numbers::pi;
  const Vec3<double> axis{{1.0, 1.0, 1.0}};
  const double theta = 2.0 * kPi / 3.0;
  const Quatd q = from_axis_angle(axis, theta);

  std::printf("QuatViz tour: one rotation, many views\n\n");
  std::printf("1. A rotation by theta = 120 deg about n = (1,1,1)/sqrt(3) is the unit quaternion\n");
  std::printf("   q = (cos theta/2, n sin theta/2), a point of S^3:\n");
  print_quat("q", q);
  std::printf("  |q| = %.17g\n\n", norm(q));

  std::printf("2. q is a frame: its 3x3 matrix has the rotated x, y, z axes as columns.\n");
  std::printf("   This rotation carries x to y, y to z and z to x:\n");
  const Mat3<double> m = to_matrix(q);
  for (int r = 0; r < 3; ++r) std::printf("     [%+.6f %+.6f %+.6f]\n", tidy(m(r, 0)), tidy(m(r, 1)), tidy(m(r, 2)));
  std::printf("   and back to a quaternion (Shepperd's method): ");
  const Quatd back = from_matrix(m);
  std::printf("(%+.6f, %+.6f, %+.6f, %+.6f)\n\n", back.w, back.x, back.y, back.z);

  std::printf("3. The growing quaternion: as theta runs 0 -> 4 pi the vector part n sin(theta/2)\n");
  std::printf("   grows from the identity at the origin along n and back (|q_vec| = |sin(theta/2)|):\n");
  for (int k = 0; k <= 8; ++k) {
    const double t = k * kPi / 2.0;
    const Quatd g = from_axis_angle(axis, t);
    std::printf("     theta = %4.2f pi   q0 = %+.4f   |q_vec| = %.4f\n", t / kPi, tidy(g.w), norm(g.vec()));
  }
  std::printf("\n");

  std::printf("4. Projections. Parallel: show q_vec, keep the sign of q0 (north/south):\n");
  const auto north = parallel_project(q);
  const auto south = parallel_project(Quatd{-q.w, q.x, q.y, q.z});
  print_vec(north.hemisphere == Hemisphere::kNorth ? "(+q0, q_vec): north" : "(+q0, q_vec): south", north.vector);
  print_vec(south.hemisphere == Hemisphere::kNorth ? "(-q0, q_vec): north" : "(-q0, q_vec): south", south.vector);
  std::printf("   Polar (stereographic from the south pole) separates them:\n");
  print_vec("(+q0, q_vec) -> q_vec/(1+q0)", stereographic_project(q).point);
  print_vec("(-q0, q_vec) -> q_vec/(1-q0)", stereographic_project(Quatd{-q.w, q.x, q.y, q.z}).point);
  std::printf("\n");

  std::printf("5. SLERP from the identity to q moves at constant angular speed:\n");
  for (int k = 0; k <= 4; ++k) {
    const double t = k / 4.0;
    const Quatd s = slerp(Quatd::identity(), q, t, QuatPath::kShortest);
    std::printf("     t = %.2f  angle from identity = %7.3f deg\n", t, rotation_angle(Quatd::identity(), s) * 180.0 / kPi);
  }
  std::printf("\n6. Euler angles (intrinsic XYZ) of q: ");
  const auto e = to_euler(q, EulerSequence::parse("XYZ"));
  std::printf("(%.3f, %.3f, %.3f) deg%s\n", e.angles[0] * 180 / kPi, e.angles[1] * 180 / kPi, e.angles[2] * 180 / kPi,
              e.gimbal_lock ? "  [gimbal lock]" : "");
  return 0;
}

}  // namespace

Runner declare_tour(CLI::App&) {
  return [](bool parse_only) { return parse_only ? 0 : tour(); };
}

}  // namespace qv::app
