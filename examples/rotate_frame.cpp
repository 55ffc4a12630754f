// The smallest use of the installed package: a quarter turn about z as a quaternion, its frame,
// and where it carries the x axis.

#include <cstdio>
#include <numbers>

#include <quatviz/core/core.hpp>

int main() {
  const qv::Quatd q = qv::from_axis_angle(qv::Vec3<double>{{0, 0, 1}}, std::numbers::pi / 2);
  const qv::Vec3<double> x = qv::rotate(q, qv::Vec3<double>{{1, 0, 0}});
  std::printf("q = (%.6f, %.6f, %.6f, %.6f)\n", q.w, q.x, q.y, q.z);
  std::printf("x -> (%.6f, %.6f, %.6f)\n", x[0] + 0.0, x[1] + 0.0, x[2] + 0.0);
  const qv::Mat3<double> m = qv::to_matrix(q);
  for (int r = 0; r < 3; ++r) std::printf("[%+.6f %+.6f %+.6f]\n", m(r, 0), m(r, 1), m(r, 2));
  return 0;
}
