// stream_curve against the whole QuatCurve on the same keys: bit for bit, for every scheme ×
// space × ends × (uniform, timed, timed closed with a period), at key counts around the window
// size (2, 3, 4, W − 1, W, W + 1, 3W + 7) for several windows W, on random walks with sign
// flips and far-apart keys, and on loops whose unflipped keys come back at −q0. Invalid
// combinations must fail in both with the same message.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "quatviz/core/core.hpp"

namespace qv {
namespace {

struct Keys {
  std::vector<Quatd> q;
  std::vector<double> t;
};

// A walk with steps of up to `step` rad about random axes, each key negated at random (so the
// unflipping is exercised), and random time gaps in [0.1, 3].
Keys random_walk(std::size_t n, double step, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), gap(0.1, 3);
  Keys k;
  Quatd q = Quatd::identity();
  double t = u(rng) * 5;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3<double> axis{{u(rng), u(rng), u(rng)}};
    if (norm(axis) < 1e-3) axis = Vec3<double>{{0, 0, 1}};
    q = normalized(q * from_axis_angle(axis, step * (0.5 + 0.5 * u(rng))));
    k.q.push_back(u(rng) < 0 ? -q : q);
    k.t.push_back(t);
    t += gap(rng);
  }
  return k;
}

// A loop about a tilted axis, once round in n keys: the unflipped keys end near −q0, so a closed
// curve wraps negated.
Keys loop_through_antipode(std::size_t n) {
  Keys k;
  const Vec3<double> axis{{0.2, -0.3, 1}};
  for (std::size_t i = 0; i < n; ++i) {
    k.q.push_back(from_axis_angle(axis, 2 * std::numbers::pi * double(i) / double(n)));
    k.t.push_back(0.5 * double(i) + 0.1 * double(i % 3));
  }
  return k;
}

struct Case {
  SplineScheme scheme;
  CurveSpace space;
  SplineEnds ends;
  bool timed;
  std::size_t window;
};

std::string describe(const Case& c, std::size_t n, const char* keys) {
  return std::string(to_string(c.scheme)) + "/" + std::string(to_string(c.space)) + "/" + std::string(to_string(c.ends)) +
         (c.timed ? "/timed" : "/uniform") + " W=" + std::to_string(c.window) + " n=" + std::to_string(n) + " " + keys;
}

// Runs one case both ways; returns whether the combination was valid.
bool compare(const Case& c, const Keys& keys, const char* name) {
  const std::size_t n = keys.q.size();
  QuatCurveOptions<double> o;
  o.spline.scheme = c.scheme;
  o.spline.ends = c.ends;
  o.space = c.space;
  o.min_accel_samples_per_segment = 4;
  o.min_accel_max_iterations = 5;
  if (c.timed && c.ends == SplineEnds::kClosed) o.spline.period = keys.t.back() - keys.t.front() + 0.7;
  const std::string what = describe(c, n, name);

  std::optional<QuatCurve<double>> whole;
  std::string whole_error;
  try {
    whole.emplace(std::span<const Quatd>(keys.q), o, c.timed ? std::span<const double>(keys.t) : std::span<const double>());
  } catch (const Error& e) {
    whole_error = e.what();
  }

  std::size_t next = 0, rewinds = 0;
  KeySource<double> source;
  source.rewind = [&] { next = 0, ++rewinds; };
  source.next = [&]() -> std::optional<Key<double>> {
    if (next == n) return std::nullopt;
    const std::size_t i = next++;
    return Key<double>{keys.t[i], keys.q[i]};
  };
  CurveStreamOptions<double> so;
  so.curve = o;
  so.timed = c.timed;
  so.samples = 2 * n + 3;
  so.order = 2;
  so.window_segments = c.window;
  std::vector<std::pair<double, CurveSample<double>>> streamed;
  std::string stream_error;
  try {
    stream_curve<double>(source, so, [&](std::size_t i, double x, const CurveSample<double>& s) {
      EXPECT_EQ(i, streamed.size());
      streamed.emplace_back(x, s);
    });
  } catch (const Error& e) {
    stream_error = e.what();
  }
  if (!whole) {
    EXPECT_EQ(stream_error, whole_error) << what;
    return false;
  }
  EXPECT_EQ(stream_error, "") << what;
  if (!stream_error.empty()) return true;
  EXPECT_EQ(streamed.size(), so.samples) << what;
  const double a = whole->domain_begin(), b = whole->domain_end();
  for (std::size_t i = 0; i < streamed.size(); ++i) {
    const double x = i + 1 == so.samples ? b : a + (b - a) * double(i) / double(so.samples - 1);
    EXPECT_EQ(streamed[i].first, x) << what << " i=" << i;
    const CurveSample<double> want = whole->evaluate(x, 2);
    const CurveSample<double>& got = streamed[i].second;
    EXPECT_EQ(got.q, want.q) << what << " i=" << i << " x=" << x << ": " << to_string(got.q) << " vs " << to_string(want.q);
    EXPECT_EQ(got.velocity, want.velocity) << what << " i=" << i;
    EXPECT_EQ(got.acceleration, want.acceleration) << what << " i=" << i;
  }
  return true;
}

TEST(StreamCurve, EqualsTheWholeCurveForEverySchemeSpaceEndsAndWindow) {
  const SplineScheme schemes[] = {SplineScheme::kSlerp,       SplineScheme::kBezier, SplineScheme::kCatmullRom,
                                  SplineScheme::kBSpline,     SplineScheme::kSquad,  SplineScheme::kKochanekBartels,
                                  SplineScheme::kDeCasteljau, SplineScheme::kMinAccel};
  const CurveSpace spaces[] = {CurveSpace::kSphere, CurveSpace::kEuclid, CurveSpace::kExpMap, CurveSpace::kExpMapBase};
  const SplineEnds ends[] = {SplineEnds::kOpen, SplineEnds::kExtrapolate, SplineEnds::kClamp, SplineEnds::kClosed};
  std::size_t valid = 0, seed = 1;
  for (std::size_t window : {1, 3, 6}) {
    std::set<std::size_t> counts{2, 3, 4, window - 1, window, window + 1, 3 * window + 7};
    for (std::size_t n : counts) {
      if (n < 2) continue;
      const Keys smooth = random_walk(n, 0.7, seed++), far = random_walk(n, 2.6, seed++), loop = loop_through_antipode(n);
      for (SplineScheme scheme : schemes) {
        // The global schemes hold every key: one window size is enough, and min-accel is slow.
        if ((scheme == SplineScheme::kDeCasteljau || scheme == SplineScheme::kMinAccel) && (window != 3 || n > 10)) continue;
        for (CurveSpace space : spaces)
          for (SplineEnds e : ends)
            for (bool timed : {false, true}) {
              const Case c{scheme, space, e, timed, window};
              valid += compare(c, smooth, "walk");
              compare(c, far, "far keys");
              if (e == SplineEnds::kClosed) compare(c, loop, "loop through -q0");
            }
      }
    }
  }
  std::printf("%zu valid combinations compared\n", valid);
  EXPECT_GT(valid, 500u);  // the valid combinations were compared, not only refused
}

// Float curves stream as they evaluate too (their batched fits play no part in evaluate).
TEST(StreamCurve, FloatCurvesEqualTheWholeCurve) {
  std::size_t compared = 0;
  for (SplineScheme scheme : {SplineScheme::kCatmullRom, SplineScheme::kBSpline, SplineScheme::kSquad, SplineScheme::kSlerp})
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kExpMap, CurveSpace::kExpMapBase})
      for (SplineEnds ends : {SplineEnds::kOpen, SplineEnds::kClosed})
        for (bool timed : {false, true}) {
          const Keys k = random_walk(23, 1.1, 77);
          std::vector<Quatf> q;
          std::vector<float> t;
          for (std::size_t i = 0; i < k.q.size(); ++i) q.push_back(quat_cast<float>(k.q[i])), t.push_back(float(k.t[i]));
          QuatCurveOptions<float> o;
          o.spline.scheme = scheme;
          o.spline.ends = ends;
          o.space = space;
          if (timed && ends == SplineEnds::kClosed) o.spline.period = t.back() - t.front() + 0.5f;
          const QuatCurve<float> whole(std::span<const Quatf>(q), o, timed ? std::span<const float>(t) : std::span<const float>());
          std::size_t next = 0;
          KeySource<float> source;
          source.rewind = [&] { next = 0; };
          source.next = [&]() -> std::optional<Key<float>> {
            if (next == q.size()) return std::nullopt;
            const std::size_t i = next++;
            return Key<float>{t[i], q[i]};
          };
          CurveStreamOptions<float> so;
          so.curve = o;
          so.timed = timed;
          so.samples = 101;
          so.order = 2;
          so.window_segments = 4;
          stream_curve<float>(source, so, [&](std::size_t i, float x, const CurveSample<float>& got) {
            const CurveSample<float> want = whole.evaluate(x, 2);
            EXPECT_EQ(got.q, want.q) << to_string(scheme) << "/" << to_string(space) << " i=" << i;
            EXPECT_EQ(got.velocity, want.velocity);
            EXPECT_EQ(got.acceleration, want.acceleration);
            ++compared;
          });
        }
  EXPECT_EQ(compared, 4u * 3 * 2 * 2 * 101);
}

// With options.compiled (order 0), each window is sampled through its compiled track: every
// sample within 1e-13 rad of the whole curve's evaluate() at the same x, for every scheme with
// windows (the global ones ignore the option), every space and ends, uniform and timed, windows
// of 1, 3 and 6 segments, smooth keys and keys far apart; the x are the same.
TEST(StreamCurve, CompiledWindowsStayWithinTheTracksBound) {
  std::size_t compared = 0;
  for (SplineScheme scheme : {SplineScheme::kSlerp, SplineScheme::kBezier, SplineScheme::kCatmullRom,
                              SplineScheme::kBSpline, SplineScheme::kSquad, SplineScheme::kKochanekBartels,
                              SplineScheme::kDeCasteljau})
    for (CurveSpace space : {CurveSpace::kSphere, CurveSpace::kEuclid, CurveSpace::kExpMap, CurveSpace::kExpMapBase})
      for (SplineEnds ends : {SplineEnds::kOpen, SplineEnds::kExtrapolate, SplineEnds::kClosed})
        for (bool timed : {false, true})
          for (std::size_t window : {1, 3, 6})
            for (double step : {0.7, 2.6}) {
              const Keys k = random_walk(19, step, 91 + window);
              QuatCurveOptions<double> o;
              o.spline.scheme = scheme;
              o.spline.ends = ends;
              o.space = space;
              if (timed && ends == SplineEnds::kClosed) o.spline.period = k.t.back() - k.t.front() + 0.7;
              std::optional<QuatCurve<double>> whole;
              try {
                whole.emplace(std::span<const Quatd>(k.q), o, timed ? std::span<const double>(k.t) : std::span<const double>());
              } catch (const Error&) {
                continue;  // a combination the curve refuses (the test above compares the errors)
              }
              std::size_t next = 0;
              KeySource<double> source;
              source.rewind = [&] { next = 0; };
              source.next = [&]() -> std::optional<Key<double>> {
                if (next == k.q.size()) return std::nullopt;
                const std::size_t i = next++;
                return Key<double>{k.t[i], k.q[i]};
              };
              CurveStreamOptions<double> so;
              so.curve = o;
              so.timed = timed;
              so.samples = kCompiledSamplesPerSegment * 20;  // enough a segment for the tracks to be used
              so.window_segments = window;
              so.compiled = true;
              std::size_t seen = 0;
              const double a = whole->domain_begin(), b = whole->domain_end();
              stream_curve<double>(source, so, [&](std::size_t i, double x, const CurveSample<double>& got) {
                ASSERT_EQ(i, seen++);
                const double want_x = i + 1 == so.samples ? b : a + (b - a) * double(i) / double(so.samples - 1);
                ASSERT_EQ(x, want_x);
                ASSERT_LE(rotation_angle(got.q, (*whole)(x)), 1e-13)
                    << to_string(scheme) << "/" << to_string(space) << "/" << to_string(ends) << (timed ? " timed" : "")
                    << " window " << window << " i=" << i;
              });
              EXPECT_EQ(seen, so.samples);
              compared += seen;
            }
  EXPECT_GT(compared, 150000u);
}

// A closed expmap-base loop whose keys come back at −q0 keeps the rotation: at the middle of the
// closing segment it lies between the last key and the first, as the sphere and expmap spaces
// have it (keys about z by 0°, 80°, 160°, 240°; at u = 3.5 the rotation by 300°).
TEST(StreamCurve, ClosedExpMapBaseLoopThroughTheAntipodeKeepsTheRotation) {
  std::vector<Quatd> keys;
  for (int i = 0; i < 4; ++i) keys.push_back(from_axis_angle(Vec3<double>{{0, 0, 1}}, double(i) * 80 * std::numbers::pi / 180));
  for (SplineScheme scheme : {SplineScheme::kCatmullRom, SplineScheme::kBSpline, SplineScheme::kSquad,
                              SplineScheme::kKochanekBartels, SplineScheme::kSlerp}) {
    QuatCurveOptions<double> o;
    o.spline.scheme = scheme;
    o.spline.ends = SplineEnds::kClosed;
    o.space = CurveSpace::kExpMapBase;
    const QuatCurve<double> curve(std::span<const Quatd>(keys), o);
    const Quatd want = from_axis_angle(Vec3<double>{{0, 0, 1}}, 300 * std::numbers::pi / 180);
    EXPECT_LT(rotation_angle(curve(3.5), want), 0.05) << to_string(scheme) << ": " << to_string(curve(3.5));
    // The loop turns about z only: the rotation stays about z all the way round.
    for (int i = 0; i <= 40; ++i) {
      const Quatd q = curve(0.1 * i);
      EXPECT_LT(std::hypot(q.x, q.y), 1e-12) << to_string(scheme) << " u=" << 0.1 * i << ": " << to_string(q);
    }
  }
}

// Errors about a key name where it came from.
TEST(StreamCurve, ErrorsNameTheKey) {
  std::vector<Key<double>> keys{{0, Quatd::identity()}, {1, Quatd{0, 0, 0, 0}}, {2, Quatd::identity()}};
  std::size_t next = 0;
  KeySource<double> source;
  source.rewind = [&] { next = 0; };
  source.next = [&]() -> std::optional<Key<double>> {
    if (next == keys.size()) return std::nullopt;
    return keys[next++];
  };
  source.where = [&] { return "keys.csv:" + std::to_string(next + 1); };
  CurveStreamOptions<double> so;
  so.curve.spline.scheme = SplineScheme::kSlerp;
  so.samples = 4;
  try {
    stream_curve<double>(source, so, [](std::size_t, double, const CurveSample<double>&) {});
    ADD_FAILURE() << "a zero key was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("keys.csv:3: control point 1", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace qv
