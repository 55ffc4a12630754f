// Fuzzes qv::stream_curve against the whole QuatCurve on the same keys: the first bytes choose
// the scheme, space, ends, timing and window size, the rest are keys (four signed bytes a
// quaternion, scaled by a power of two the next byte picks, and a time step). Both must throw the
// same qv::Error or give the same samples bit for bit; anything else aborts.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "quatviz/core/core.hpp"

namespace {

constexpr qv::SplineScheme kSchemes[] = {qv::SplineScheme::kSlerp,  qv::SplineScheme::kBezier,
                                         qv::SplineScheme::kCatmullRom, qv::SplineScheme::kBSpline,
                                         qv::SplineScheme::kSquad,  qv::SplineScheme::kKochanekBartels,
                                         qv::SplineScheme::kDeCasteljau};
constexpr qv::CurveSpace kSpaces[] = {qv::CurveSpace::kSphere, qv::CurveSpace::kEuclid, qv::CurveSpace::kExpMap,
                                      qv::CurveSpace::kExpMapBase};
constexpr qv::SplineEnds kEnds[] = {qv::SplineEnds::kOpen, qv::SplineEnds::kExtrapolate, qv::SplineEnds::kClamp,
                                    qv::SplineEnds::kClosed};

bool same(const qv::CurveSample<double>& a, const qv::CurveSample<double>& b) {
  return a.q == b.q && a.velocity == b.velocity && a.acceleration == b.acceleration;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  qv::QuatCurveOptions<double> o;
  o.spline.scheme = kSchemes[data[0] % std::size(kSchemes)];
  o.space = kSpaces[data[1] % std::size(kSpaces)];
  o.spline.ends = kEnds[(data[1] / 4) % std::size(kEnds)];
  o.keep_signs = data[1] & 0x10;
  o.spline.tension = double(std::int8_t(data[2])) / 128;
  const bool timed = data[3] & 1;
  const std::size_t window = 1 + (data[3] >> 1) % 7;
  std::vector<qv::Quatd> qs;
  std::vector<double> ts;
  double t = 0;
  for (std::size_t i = 4; i + 6 <= size && qs.size() < 64; i += 6) {
    const int e = int(data[i + 4] % 64) - 32;  // scales from 2^-32 to 2^31
    qs.push_back(qv::Quatd{std::ldexp(double(std::int8_t(data[i])), e), std::ldexp(double(std::int8_t(data[i + 1])), e),
                           std::ldexp(double(std::int8_t(data[i + 2])), e), std::ldexp(double(std::int8_t(data[i + 3])), e)});
    t += 0.01 + double(data[i + 5]) / 16;
    ts.push_back(t);
  }
  if (timed && o.spline.ends == qv::SplineEnds::kClosed && !ts.empty()) o.spline.period = ts.back() - ts.front() + 0.5;

  std::optional<qv::QuatCurve<double>> whole;
  std::string whole_error;
  try {
    whole.emplace(std::span<const qv::Quatd>(qs), o, timed ? std::span<const double>(ts) : std::span<const double>());
  } catch (const qv::Error& e) {
    whole_error = e.what();
  }
  std::size_t next = 0;
  qv::KeySource<double> source;
  source.rewind = [&] { next = 0; };
  source.next = [&]() -> std::optional<qv::Key<double>> {
    if (next == qs.size()) return std::nullopt;
    const std::size_t i = next++;
    return qv::Key<double>{ts[i], qs[i]};
  };
  qv::CurveStreamOptions<double> so;
  so.curve = o;
  so.timed = timed;
  so.samples = 2 * qs.size() + 3;
  so.order = 2;
  so.window_segments = window;
  std::vector<std::pair<double, qv::CurveSample<double>>> streamed;
  std::string stream_error;
  try {
    qv::stream_curve<double>(source, so, [&](std::size_t, double x, const qv::CurveSample<double>& s) {
      streamed.emplace_back(x, s);
    });
  } catch (const qv::Error& e) {
    stream_error = e.what();
  }
  if (!whole) {
    if (stream_error != whole_error) std::abort();
    return 0;
  }
  if (!stream_error.empty() || streamed.size() != so.samples) std::abort();
  for (const auto& [x, s] : streamed)
    if (!same(s, whole->evaluate(x, 2))) std::abort();
  return 0;
}
