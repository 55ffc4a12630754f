// A timed keyframe track through the installed package: three keys, a Catmull-Rom in the
// exponential-map form, sampled with its angular velocity; then the same keys in float,
// compiled once and exported at 24 frames a second through the compiled track's evenly spaced
// sampler.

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
  // 2.5 s at 24 frames a second: 61 frames, t = 0, 1/24, … 2.5.
  std::vector<qv::Key<float>> fkeys;
  for (const qv::Key<double>& k : keys) fkeys.push_back({float(k.time), qv::quat_cast<float>(k.q)});
  qv::QuatCurveOptions<float> foptions;
  foptions.spline.scheme = options.spline.scheme;
  foptions.spline.ends = options.spline.ends;
  foptions.space = options.space;
  const qv::CompiledCurve<float> ftrack(
      qv::make_track(std::span<const qv::Key<float>>(fkeys), foptions, qv::OutsideRange::kClamp));
  std::vector<qv::Quatf> frames(61);
  ftrack.sample_uniform(0.0f, 2.5f, frames);
  std::printf("exported %zu frames at 24 fps: frame 24 (t = 1 s) %.2f deg, last frame %.2f deg about z\n", frames.size(),
              double(qv::to_axis_angle(frames[24]).angle) * 180 / std::numbers::pi,
              double(qv::to_axis_angle(frames.back()).angle) * 180 / std::numbers::pi);
  return 0;
}
