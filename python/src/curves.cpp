// The quatviz Python extension: quaternion curves of every scheme with their compiled tracks, and
// frames of space curves.

#include "arrays.hpp"

#include <optional>
#include <utility>

#include "quatviz/core/compiled_curve.hpp"
#include "quatviz/core/frames.hpp"
#include "quatviz/core/quat_curve.hpp"
#include "quatviz/core/space_curve.hpp"

namespace qv::python {
namespace {

// A quaternion curve in float64, with its compiled track for fast sampling.
class Curve {
 public:
  Curve(const py::array& keys, const std::optional<py::array>& times, const std::string& scheme, const std::string& space,
        const std::string& ends, const std::optional<std::string>& knots, std::optional<double> alpha, double tension,
        double continuity, double bias, bool keep_signs, bool scalar_last)
      : scalar_last_(scalar_last) {
    QuatCurveOptions<double> o;
    o.spline.scheme = parse_spline_scheme(scheme);
    o.spline.ends = parse_spline_ends(ends);
    if (knots) o.spline.spacing = parse_knot_spacing(*knots);
    o.spline.alpha = alpha;
    o.spline.tension = tension, o.spline.continuity = continuity, o.spline.bias = bias;
    o.space = parse_curve_space(space);
    o.keep_signs = keep_signs;
    const auto q = quats<double>(Array<double>(keys), scalar_last, "Curve");
    std::vector<double> t;
    if (times) {
      const Array<double> ta(*times);
      t.assign(ta.data(), ta.data() + ta.size());
    }
    curve_.emplace(std::span<const Quatd>(q), o, std::span<const double>(t));
  }

  std::pair<double, double> domain() const { return {curve_->domain_begin(), curve_->domain_end()}; }

  py::object call(const py::array& u) const {
    const Array<double> x(u);
    Array<double> out = make<double>(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()), {4});
    const QuatOut<double> o{out.mutable_data(), scalar_last_};
    const std::size_t n = std::size_t(x.size());
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) o.set(i, (*curve_)(x.data()[i]));
    return out;
  }

  py::object evaluate(const py::array& u, int order) const {
    if (order < 0 || order > 2) throw Error("Curve.evaluate: order " + std::to_string(order) + " (expected 0, 1 or 2)");
    const Array<double> x(u);
    const std::size_t n = std::size_t(x.size());
    const std::vector<py::ssize_t> lead(x.shape(), x.shape() + x.ndim());
    Array<double> q = make<double>(lead, {4}), w = make<double>(lead, {3}), a = make<double>(lead, {3});
    const QuatOut<double> qo{q.mutable_data(), scalar_last_};
    double *wo = w.mutable_data(), *ao = a.mutable_data();
    {
      py::gil_scoped_release release;
      for (std::size_t i = 0; i < n; ++i) {
        const CurveSample<double> s = curve_->evaluate(x.data()[i], order);
        qo.set(i, s.q), set_vec(wo, i, s.velocity), set_vec(ao, i, s.acceleration);
      }
    }
    return py::make_tuple(q, w, a);
  }

  py::object sample_fast(const py::array& u) {
    if (!track_) track_.emplace(*curve_);
    const Array<double> x(u);
    const std::size_t n = std::size_t(x.size());
    Array<double> out = make<double>(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()), {4});
    py::gil_scoped_release release;
    std::vector<Quatd> reordered(scalar_last_ ? n : 0);
    const std::span<Quatd> dst = scalar_last_ ? std::span<Quatd>(reordered)
                                              : std::span<Quatd>(reinterpret_cast<Quatd*>(out.mutable_data()), n);
    track_->sample(std::span<const double>(x.data(), n), dst, scratch_);
    if (scalar_last_) {
      const QuatOut<double> o{out.mutable_data(), true};
      for (std::size_t i = 0; i < n; ++i) o.set(i, reordered[i]);
    }
    return out;
  }

  py::dict continuity(int samples_per_segment) const {
    const ContinuityReport<double> r = continuity_report(*curve_, samples_per_segment);
    py::dict d;
    d["max_value_jump"] = r.max_value_jump;
    d["max_velocity_jump"] = r.max_velocity_jump;
    d["max_acceleration_jump"] = r.max_acceleration_jump;
    d["max_speed"] = r.max_speed;
    d["max_acceleration"] = r.max_acceleration;
    d["joints"] = r.joints.size();
    return d;
  }

 private:
  std::optional<QuatCurve<double>> curve_;
  std::optional<CompiledCurve<double>> track_;
  CurveSampleScratch<double> scratch_;
  bool scalar_last_ = false;
};

py::object frames_of(const py::array& points, const std::string& kind, bool closed, bool scalar_last) {
  const auto p = vecs<double>(Array<double>(points), "frames");
  const FrameKind k = parse_frame_kind(kind);
  const CurveSamples<double> s = sample_polyline(std::span<const Vec3<double>>(p), closed);
  const FrameFamily<double> f = compute_frames(s, k);
  std::vector<Quatd> q;
  for (const auto& fr : f.frames) q.push_back(fr.q);
  return quat_array(q, {py::ssize_t(q.size())}, scalar_last);
}

}  // namespace

void bind_curves(py::module_& m) {
  py::class_<Curve>(m, "Curve")
      .def(py::init<const py::array&, const std::optional<py::array>&, const std::string&, const std::string&, const std::string&,
                    const std::optional<std::string>&, std::optional<double>, double, double, double, bool, bool>())
      .def_property_readonly("domain", &Curve::domain)
      .def("__call__", &Curve::call)
      .def("evaluate", &Curve::evaluate)
      .def("sample_fast", &Curve::sample_fast)
      .def("continuity", &Curve::continuity);
  m.def("frames", &frames_of);
}

}  // namespace qv::python
