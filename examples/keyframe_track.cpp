// A timed keyframe track through the installed package: three keys, a Catmull-Rom in the
// exponential-map form, sampled with its angular velocity.

#include <cstdio>
#include <numbers>
#include <span>
#include <vector>

#include <quatviz/core/core.hpp>

int main() {
  const qv::Quatd q = qv::from_axis_angle(qv::Vec3<double>{{0, 0, 1}}, std::numbers::pi / 2);
  std::vector<qv::Key<double>> keys = {{0.0, qv::Quatd::identity()}, {1.0, q}, {2.5, q * q}};
  qv::QuatCurveOptions<double> options;
  options.spline.scheme = qv::SplineScheme::kCatmullRom;
  options.spline.ends = qv::SplineEnds::kExtrapolate;
  options.space = qv::CurveSpace::kExpMap;
  const auto track = qv::make_track(std::span<const qv::Key<double>>(keys), options, qv::OutsideRange::kClamp);
  for (double t = 0; t <= 2.5; t += 0.5) {
    const qv::CurveSample<double> s = track.evaluate(t);
    std::printf("t = %.1f  angle about z = %7.3f deg  |w| = %.4f rad/s\n", t,
                qv::to_axis_angle(s.q).angle * 180 / std::numbers::pi, qv::norm(s.velocity));
  }
  return 0;
}
