// The quatviz Python extension: the algebra and the batched kernels (multiply, rotate, log/exp,
// slerp, distance, signs, mean, align, projections).

#include "arrays.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "quatviz/core/batch.hpp"
#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/projection.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/rotation_sets.hpp"
#include "quatviz/core/sphere.hpp"

namespace qv::python {
namespace {

template <class T>
py::object multiply_t(const py::array& a, const py::array& b, bool scalar_last) {
  const Array<T> aa(a), bb(b);
  const QuatIn<T> qa = quat_in(aa, scalar_last, "multiply"), qb = quat_in(bb, scalar_last, "multiply");
  if (qa.n != qb.n && qa.n != 1 && qb.n != 1)
    throw Error("multiply: " + std::to_string(qa.n) + " and " + std::to_string(qb.n) + " quaternions: give as many, or one");
  const std::size_t n = qa.n == 0 || qb.n == 0 ? 0 : std::max(qa.n, qb.n);
  Array<T> out = make<T>(leading_shape(qa.n >= qb.n ? a : b, 4, "multiply"), {4});
  const QuatOut<T> o{out.mutable_data(), scalar_last};
  py::gil_scoped_release release;
  if (qa.n == qb.n && !scalar_last) {
    multiply(qa.span(), qb.span(), std::span<Quat<T>>(reinterpret_cast<Quat<T>*>(out.mutable_data()), n));
  } else {
    for (std::size_t i = 0; i < n; ++i) o.set(i, qa[qa.n == 1 ? 0 : i] * qb[qb.n == 1 ? 0 : i]);
  }
  return out;
}

template <class T>
py::object inverse_t(const py::array& a, bool scalar_last) {
  {
    const Array<T> arr(a);
    const QuatIn<T> q = quat_in(arr, scalar_last, "inverse");
    require_nonzero_in(q, "inverse", "it has no inverse");
  }
  return quat_to_quat<T>(a, "inverse", scalar_last, [](const Quat<T>& q) { return inverse(q); });
}

template <class T>
py::object rotate_t(const py::array& a, const py::array& v, bool scalar_last) {
  const Array<T> arr(a), varr(v);
  QuatIn<T> q = quat_in(arr, scalar_last, "rotate");
  require_unit_in(q, "rotate");
  const auto lead = leading_shape(v, 3, "rotate");
  const std::size_t nv = count_of(lead);
  // Only a vector with a component beyond max/8 can have an image beyond the largest value
  // (|R v| = |v|); such a call's images are checked by row.
  bool huge = false;
  for (std::size_t i = 0; i < 3 * nv; ++i) {
    const T c = varr.data()[i];
    if (!std::isfinite(c)) throw Error("rotate: vector " + std::to_string(i / 3) + " is not finite");
    huge = huge || std::abs(c) > std::numeric_limits<T>::max() / T(8);
  }
  if (q.n != nv && q.n != 1)
    throw Error("rotate: " + std::to_string(q.n) + " rotations for " + std::to_string(nv) + " vectors: give as many, or one");
  Array<T> out = make<T>(lead, {3});
  T* o = vec_out(out);
  std::vector<Quat<T>> store;
  {
    py::gil_scoped_release release;
    if (q.n == nv) {
      const auto x = std::span<const Vec3<T>>(reinterpret_cast<const Vec3<T>*>(varr.data()), nv);
      rotate(kernel_span(q, store), x, std::span<Vec3<T>>(reinterpret_cast<Vec3<T>*>(o), nv));
    } else {
      const Quat<T> r = q.unit_at(0);
      for (std::size_t i = 0; i < nv; ++i) set_vec(o, i, qv::rotate(r, vec_at(varr.data(), i)));
    }
  }
  if (huge)
    for (std::size_t i = 0; i < 3 * nv; ++i)
      if (!std::isfinite(o[i]))
        throw Error("rotate: vector " + std::to_string(i / 3) + " rotated overflows (a component beyond the largest value)");
  return out;
}

template <class T>
py::object log_t(const py::array& a, bool scalar_last) {
  const Array<T> arr(a);
  QuatIn<T> q = quat_in(arr, scalar_last, "log");
  require_unit_in(q, "log");
  Array<T> out = make<T>(leading_shape(a, 4, "log"), {3});
  T* o = vec_out(out);
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < q.n; ++i) set_vec(o, i, log_map(q.unit_at(i)));
  return out;
}

template <class T>
py::object exp_t(const py::array& a, bool scalar_last) {
  return vec_to_quat<T>(a, "exp", scalar_last, [](const Vec3<T>& x) { return exp_map(x); });
}

template <class T>
py::object slerp_t(const py::array& a, const py::array& b, const py::array& t, const std::string& path, const std::string& mode,
                   bool scalar_last) {
  const Array<T> aa(a), bb(b), tt(t);
  QuatIn<T> qa = quat_in(aa, scalar_last, "slerp"), qb = quat_in(bb, scalar_last, "slerp");
  require_unit_in(qa, "slerp");
  require_unit_in(qb, "slerp");
  const std::size_t nt = std::size_t(tt.size());
  if (path != "shortest" && path != "raw") throw Error("slerp: path '" + path + "' (expected 'shortest' or 'raw')");
  if (mode != "exact" && mode != "fast") throw Error("slerp: mode '" + mode + "' (expected 'exact' or 'fast')");
  const std::size_t n = std::max({qa.n, qb.n, nt});
  for (std::size_t size : {qa.n, qb.n, nt})
    if (size != n && size != 1)
      throw Error("slerp: a, b and t have " + std::to_string(qa.n) + ", " + std::to_string(qb.n) + " and " + std::to_string(nt) +
                  " elements: give as many, or one");
  for (std::size_t i = 0; i < nt; ++i)
    if (!std::isfinite(tt.data()[i])) throw Error("slerp: t[" + std::to_string(i) + "] is not finite");
  std::vector<py::ssize_t> lead;
  if (nt == n && nt > 1) lead.assign(tt.shape(), tt.shape() + tt.ndim());
  else lead = leading_shape(qa.n == n ? a : b, 4, "slerp");
  Array<T> out = make<T>(lead, {4});
  py::gil_scoped_release release;
  // Broadcast operands are expanded; full ones are read in place where their layout allows.
  std::vector<Quat<T>> sa, sb, so;
  std::vector<T> st;
  auto full = [n](const QuatIn<T>& q, std::vector<Quat<T>>& store) {
    if (q.n == n) return kernel_span(q, store);
    store.assign(n, q.unit_at(0));
    return std::span<const Quat<T>>(store);
  };
  const auto A = full(qa, sa), B = full(qb, sb);
  std::span<const T> ts(tt.data(), nt);
  if (nt != n) st.assign(n, nt ? tt.data()[0] : T(0)), ts = st;
  std::span<Quat<T>> dst(reinterpret_cast<Quat<T>*>(out.mutable_data()), n);
  if (scalar_last) so.resize(n), dst = so;
  slerp(A, B, ts, dst, path == "raw" ? QuatPath::kRaw : QuatPath::kShortest, mode == "fast" ? SlerpMode::kFast : SlerpMode::kExact);
  if (scalar_last) {
    const QuatOut<T> o{out.mutable_data(), true};
    for (std::size_t i = 0; i < n; ++i) o.set(i, so[i]);
  }
  return out;
}

template <class T>
py::object distance_t(const py::array& a, const py::array& b, bool sign_blind, bool scalar_last) {
  const Array<T> aa(a), bb(b);
  QuatIn<T> qa = quat_in(aa, scalar_last, "distance"), qb = quat_in(bb, scalar_last, "distance");
  require_unit_in(qa, "distance");
  require_unit_in(qb, "distance");
  if (qa.n != qb.n && qa.n != 1 && qb.n != 1)
    throw Error("distance: " + std::to_string(qa.n) + " and " + std::to_string(qb.n) + " quaternions: give as many, or one");
  const std::size_t n = qa.n == 0 || qb.n == 0 ? 0 : std::max(qa.n, qb.n);
  Array<T> out(leading_shape(qa.n >= qb.n ? a : b, 4, "distance"));
  T* o = out.mutable_data();
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < n; ++i) {
    const Quat<T> x = qa.unit_at(qa.n == 1 ? 0 : i), y = qb.unit_at(qb.n == 1 ? 0 : i);
    o[i] = sign_blind ? rotation_angle(x, y) : geodesic_distance(x, y);
  }
  return out;
}

template <class T>
py::object canonicalize_t(const py::array& a, bool scalar_last) {
  return quat_to_quat<T>(a, "canonicalize", scalar_last, [](const Quat<T>& q) { return canonicalize(q); });
}

template <class T>
py::object unflip_t(const py::array& a, bool scalar_last) {
  const Array<T> arr(a);
  const QuatIn<T> q = quat_in(arr, scalar_last, "unflip");
  Array<T> out = make<T>(leading_shape(a, 4, "unflip"), {4});
  T* o = out.mutable_data();
  py::gil_scoped_release release;
  // The dot and the negation ignore the components' order, so either order is unflipped as it is.
  std::copy(q.p, q.p + 4 * q.n, o);
  unflip(std::span<Quat<T>>(reinterpret_cast<Quat<T>*>(o), q.n));
  return out;
}

template <class T>
py::object mean_t(const py::array& a, const std::optional<py::array>& weights, bool scalar_last) {
  auto q = quats<T>(Array<T>(a), scalar_last, "mean");
  std::vector<T> w;
  if (weights) {
    const Array<T> wa(*weights);
    w.assign(wa.data(), wa.data() + wa.size());
  }
  const Quat<T> m = rotation_mean(std::span<const Quat<T>>(q), std::span<const T>(w));
  return quat_array(std::vector<Quat<T>>{m}, {}, scalar_last);
}

template <class T>
py::object align_t(const py::array& a, const py::array& b, const std::optional<py::array>& weights, bool scalar_last) {
  auto va = vecs<T>(Array<T>(a), "align"), vb = vecs<T>(Array<T>(b), "align");
  std::vector<T> w;
  if (weights) {
    const Array<T> wa(*weights);
    w.assign(wa.data(), wa.data() + wa.size());
  }
  const VectorAlignment<T> r = align_vectors(std::span<const Vec3<T>>(va), std::span<const Vec3<T>>(vb), std::span<const T>(w));
  return py::make_tuple(quat_array(std::vector<Quat<T>>{r.rotation}, {}, scalar_last), double(r.rmsd), double(r.rssd));
}

py::object random_rotations(std::size_t n, std::uint64_t seed, bool scalar_last) {
  RandomRotations g(seed);
  std::vector<Quat<double>> q(n);
  for (auto& x : q) x = g.next();
  return quat_array(q, {py::ssize_t(n)}, scalar_last);
}

template <class T>
py::object project_t(const py::array& a, const std::string& mode, bool scalar_last) {
  if (mode != "parallel" && mode != "polar") throw Error("project: mode '" + mode + "' (expected 'parallel' or 'polar')");
  const Array<T> arr(a);
  QuatIn<T> q = quat_in(arr, scalar_last, "project");
  require_unit_in(q, "project");
  Array<T> out = make<T>(leading_shape(a, 4, "project"), {3});
  T* o = vec_out(out);
  for (std::size_t i = 0; i < q.n; ++i) {
    const Quat<T> x = q.unit_at(i);
    if (mode == "parallel") {
      set_vec(o, i, parallel_project(x).vector);
    } else {
      const auto p = stereographic_project(x);
      if (p.at_infinity) throw Error("project: quaternion " + std::to_string(i) + " is the south pole (q0 = -1): its polar image is at infinity");
      set_vec(o, i, p.point);
    }
  }
  return out;
}

}  // namespace

void bind_kernels(py::module_& m) {
  m.def("multiply", [](py::array a, py::array b, bool sl) { return QV_DISPATCH(a, multiply_t, a, b, sl); });
  m.def("inverse", [](py::array a, bool sl) { return QV_DISPATCH(a, inverse_t, a, sl); });
  m.def("rotate", [](py::array q, py::array v, bool sl) { return QV_DISPATCH(q, rotate_t, q, v, sl); });
  m.def("log", [](py::array a, bool sl) { return QV_DISPATCH(a, log_t, a, sl); });
  m.def("exp", [](py::array a, bool sl) { return QV_DISPATCH(a, exp_t, a, sl); });
  m.def("slerp", [](py::array a, py::array b, py::array t, const std::string& path, const std::string& mode, bool sl) {
    return QV_DISPATCH(a, slerp_t, a, b, t, path, mode, sl);
  });
  m.def("distance", [](py::array a, py::array b, bool blind, bool sl) { return QV_DISPATCH(a, distance_t, a, b, blind, sl); });
  m.def("canonicalize", [](py::array a, bool sl) { return QV_DISPATCH(a, canonicalize_t, a, sl); });
  m.def("unflip", [](py::array a, bool sl) { return QV_DISPATCH(a, unflip_t, a, sl); });
  m.def("mean", [](py::array a, std::optional<py::array> w, bool sl) { return QV_DISPATCH(a, mean_t, a, w, sl); });
  m.def("align", [](py::array a, py::array b, std::optional<py::array> w, bool sl) { return QV_DISPATCH(a, align_t, a, b, w, sl); });
  m.def("random", &random_rotations);
  m.def("project", [](py::array a, const std::string& mode, bool sl) { return QV_DISPATCH(a, project_t, a, mode, sl); });
  m.def("batch_isa", [] { return std::string(qv::to_string(qv::batch_isa())); });
}

}  // namespace qv::python
