// The quatviz Python extension (_quatviz): the core's conversions, algebra, batched kernels,
// curves, frames and projections over numpy arrays, and the demos rendered headless. Arrays of
// quaternions are (..., 4), scalar first unless scalar_last; float32 stays float32, anything else
// is computed in float64. quatviz/__init__.py re-exports these with the documented signatures.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "quatviz/core/batch.hpp"
#include "quatviz/core/compiled_curve.hpp"
#include "quatviz/core/double_cover.hpp"
#include "quatviz/core/error.hpp"
#include "quatviz/core/exp_log.hpp"
#include "quatviz/core/frames.hpp"
#include "quatviz/core/projection.hpp"
#include "quatviz/core/quat_curve.hpp"
#include "quatviz/core/rotation.hpp"
#include "quatviz/core/rotation_sets.hpp"
#include "quatviz/core/space_curve.hpp"
#include "quatviz/core/sphere.hpp"
#ifdef QUATVIZ_PYTHON_RENDER
#include "quatviz/demos/demo.hpp"
#include "quatviz/gl/renderer.hpp"
#include "quatviz/platform/headless_context.hpp"
#endif

namespace py = pybind11;

namespace qv::python {
namespace {

template <class T>
using Array = py::array_t<T, py::array::c_style | py::array::forcecast>;

// The leading shape of an (..., k) array, checked: errors name the argument and the shape.
std::vector<py::ssize_t> leading_shape(const py::array& a, py::ssize_t k, const char* name) {
  if (a.ndim() < 1 || a.shape(a.ndim() - 1) != k) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
    shape += a.ndim() == 1 ? ",)" : ")";
    throw Error(std::string(name) + ": expected an array of shape (..., " + std::to_string(k) + "), got " + shape);
  }
  return std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim() - 1);
}

std::size_t count_of(const std::vector<py::ssize_t>& lead) {
  std::size_t n = 1;
  for (py::ssize_t d : lead) n *= std::size_t(d);
  return n;
}

template <class T>
Array<T> make(std::vector<py::ssize_t> lead, std::initializer_list<py::ssize_t> tail) {
  for (py::ssize_t d : tail) lead.push_back(d);
  return Array<T>(lead);
}

// Quaternions of a (..., 4) array in either order, as Quat<T> (a copy: the order may differ).
template <class T>
std::vector<Quat<T>> quats(const Array<T>& a, bool scalar_last, const char* name) {
  const auto lead = leading_shape(a, 4, name);
  const std::size_t n = count_of(lead);
  const T* p = a.data();
  std::vector<Quat<T>> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    const T* c = p + 4 * i;
    q[i] = scalar_last ? Quat<T>{c[3], c[0], c[1], c[2]} : Quat<T>{c[0], c[1], c[2], c[3]};
    if (!std::isfinite(q[i].w) || !std::isfinite(q[i].x) || !std::isfinite(q[i].y) || !std::isfinite(q[i].z))
      throw Error(std::string(name) + ": quaternion " + std::to_string(i) + " is not finite");
  }
  return q;
}

template <class T>
void put(T* out, const Quat<T>& q, bool scalar_last) {
  if (scalar_last) {
    out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
  } else {
    out[0] = q.w, out[1] = q.x, out[2] = q.y, out[3] = q.z;
  }
}

template <class T>
Array<T> quat_array(const std::vector<Quat<T>>& q, std::vector<py::ssize_t> lead, bool scalar_last) {
  Array<T> out = make<T>(std::move(lead), {4});
  T* o = out.mutable_data();
  for (std::size_t i = 0; i < q.size(); ++i) put(o + 4 * i, q[i], scalar_last);
  return out;
}

template <class T>
std::vector<Vec3<T>> vecs(const Array<T>& a, const char* name) {
  const auto lead = leading_shape(a, 3, name);
  const std::size_t n = count_of(lead);
  std::vector<Vec3<T>> v(n);
  const T* p = a.data();
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = Vec3<T>{{p[3 * i], p[3 * i + 1], p[3 * i + 2]}};
    if (!std::isfinite(v[i][0]) || !std::isfinite(v[i][1]) || !std::isfinite(v[i][2]))
      throw Error(std::string(name) + ": vector " + std::to_string(i) + " is not finite");
  }
  return v;
}

template <class T>
Array<T> vec_array(const std::vector<Vec3<T>>& v, std::vector<py::ssize_t> lead) {
  Array<T> out = make<T>(std::move(lead), {3});
  T* o = out.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i) o[3 * i] = v[i][0], o[3 * i + 1] = v[i][1], o[3 * i + 2] = v[i][2];
  return out;
}

// Unit quaternions as the algebra needs them: within 1e-4 of unit length (1e-3 in float32; the
// output of the fast kernels and of rounding passes), normalized; further, the index and the
// length are named.
template <class T>
void require_unit(std::vector<Quat<T>>& q, const char* name) {
  for (std::size_t i = 0; i < q.size(); ++i) {
    const T n = norm(q[i]);
    if (!(std::abs(n - T(1)) <= (sizeof(T) == 4 ? T(1e-3) : T(1e-4))))
      throw Error(std::string(name) + ": quaternion " + std::to_string(i) + " has length " + detail::format_number(double(n)) +
                  ", not 1 (normalize it first)");
    q[i] = q[i] * (T(1) / n);
  }
}

// A read-only view of an (..., 4) array's quaternions, in either order, checked finite once.
// Scalar-first float arrays have Quat<T>'s layout, so the batched kernels read them in place.
template <class T>
struct QuatIn {
  const T* p = nullptr;
  std::size_t n = 0;
  bool last = false;
  bool unit = true;  // every length within 16 eps of 1: usable as it is
  Quat<T> operator[](std::size_t i) const noexcept {
    const T* c = p + 4 * i;
    return last ? Quat<T>{c[3], c[0], c[1], c[2]} : Quat<T>{c[0], c[1], c[2], c[3]};
  }
  // The i-th, normalized where it was not unit to rounding (require_unit_in checked the bound).
  Quat<T> unit_at(std::size_t i) const noexcept {
    const Quat<T> q = (*this)[i];
    return unit ? q : q * (T(1) / norm(q));
  }
  std::span<const Quat<T>> span() const noexcept { return {reinterpret_cast<const Quat<T>*>(p), n}; }
  bool in_place() const noexcept { return !last && unit; }
};

template <class T>
QuatIn<T> quat_in(const Array<T>& a, bool scalar_last, const char* name) {
  const auto lead = leading_shape(a, 4, name);
  QuatIn<T> q{a.data(), count_of(lead), scalar_last, true};
  for (std::size_t i = 0; i < 4 * q.n; ++i)
    if (!std::isfinite(q.p[i])) throw Error(std::string(name) + ": quaternion " + std::to_string(i / 4) + " is not finite");
  return q;
}

// Checks the view's lengths against the bound of require_unit (naming the first beyond it) and
// records whether all are unit to rounding.
template <class T>
void require_unit_in(QuatIn<T>& q, const char* name) {
  constexpr T kRounding = T(16) * std::numeric_limits<T>::epsilon();
  const T bound = sizeof(T) == 4 ? T(1e-3) : T(1e-4);
  for (std::size_t i = 0; i < q.n; ++i) {
    const T n2 = squared_norm(q[i]);
    if (std::abs(n2 - T(1)) <= kRounding) continue;
    q.unit = false;
    const T n = std::sqrt(n2);
    if (!(std::abs(n - T(1)) <= bound))
      throw Error(std::string(name) + ": quaternion " + std::to_string(i) + " has length " + detail::format_number(double(n)) +
                  ", not 1 (normalize it first)");
  }
}

// The quaternions as a span the kernels take: in place where the layout and lengths allow, else
// a normalized scalar-first copy in `store`.
template <class T>
std::span<const Quat<T>> kernel_span(const QuatIn<T>& q, std::vector<Quat<T>>& store) {
  if (q.in_place()) return q.span();
  store.resize(q.n);
  for (std::size_t i = 0; i < q.n; ++i) store[i] = q.unit_at(i);
  return store;
}

// Writes quaternions into an output array's buffer, in either order.
template <class T>
struct QuatOut {
  T* p;
  bool last;
  void set(std::size_t i, const Quat<T>& q) const noexcept { put(p + 4 * i, q, last); }
};

template <class T>
T* vec_out(Array<T>& a) { return a.mutable_data(); }

template <class T>
Vec3<T> vec_at(const T* p, std::size_t i) noexcept { return Vec3<T>{{p[3 * i], p[3 * i + 1], p[3 * i + 2]}}; }

template <class T>
void set_vec(T* p, std::size_t i, const Vec3<T>& v) noexcept { p[3 * i] = v[0], p[3 * i + 1] = v[1], p[3 * i + 2] = v[2]; }

bool is_float32(const py::array& a) { return a.dtype().is(py::dtype::of<float>()); }

// Runs f<float> on float32 input, f<double> otherwise.
#define QV_DISPATCH(array, fn, ...) (is_float32(array) ? fn<float>(__VA_ARGS__) : fn<double>(__VA_ARGS__))

double angle_scale(bool degrees) { return degrees ? std::numbers::pi / 180.0 : 1.0; }

// Quaternions (..., 4) from vectors (..., 3), one f(v) each, written in place.
template <class T, class F>
py::object vec_to_quat(const py::array& a, const char* label, bool scalar_last, const F& f) {
  const Array<T> arr(a);
  const auto lead = leading_shape(a, 3, label);
  const std::size_t n = count_of(lead);
  const T* v = arr.data();
  for (std::size_t i = 0; i < 3 * n; ++i)
    if (!std::isfinite(v[i])) throw Error(std::string(label) + ": vector " + std::to_string(i / 3) + " is not finite");
  Array<T> out = make<T>(lead, {4});
  const QuatOut<T> o{out.mutable_data(), scalar_last};
  for (std::size_t i = 0; i < n; ++i) o.set(i, f(vec_at(v, i)));
  return out;
}

// Quaternions (..., 4) or vectors (..., 3) from quaternions, one f(q) each, written in place.
template <class T, class F>
py::object quat_to_quat(const py::array& a, const char* label, bool scalar_last, const F& f) {
  const Array<T> arr(a);
  const QuatIn<T> q = quat_in(arr, scalar_last, label);
  Array<T> out = make<T>(leading_shape(a, 4, label), {4});
  const QuatOut<T> o{out.mutable_data(), scalar_last};
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < q.n; ++i) o.set(i, f(q[i]));
  return out;
}

template <class T, class F>
py::object quat_to_vec(const py::array& a, const char* label, bool scalar_last, const F& f) {
  const Array<T> arr(a);
  const QuatIn<T> q = quat_in(arr, scalar_last, label);
  Array<T> out = make<T>(leading_shape(a, 4, label), {3});
  T* o = vec_out(out);
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < q.n; ++i) set_vec(o, i, f(q[i]));
  return out;
}

// --- conversions -------------------------------------------------------------------------

template <class T>
py::object as_matrix_t(const py::array& a, bool scalar_last) {
  const Array<T> arr(a);
  const QuatIn<T> q = quat_in(arr, scalar_last, "as_matrix");
  Array<T> out = make<T>(leading_shape(a, 4, "as_matrix"), {3, 3});
  T* o = out.mutable_data();
  for (std::size_t i = 0; i < q.n; ++i)
    if (!(squared_norm(q[i]) > T(0))) throw Error("as_matrix: quaternion " + std::to_string(i) + " is zero: no rotation");
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < q.n; ++i) {
    const Quat<T> x = q[i];
    const Mat3<T> m = to_matrix(x * (T(1) / norm(x)));
    std::copy(m.e.begin(), m.e.end(), o + 9 * i);
  }
  return out;
}

template <class T>
py::object from_matrix_t(const py::array& a, bool nearest, bool scalar_last) {
  if (a.ndim() < 2 || a.shape(a.ndim() - 1) != 3 || a.shape(a.ndim() - 2) != 3)
    throw Error("from_matrix: expected an array of shape (..., 3, 3)");
  const Array<T> m(a);
  std::vector<py::ssize_t> lead(a.shape(), a.shape() + a.ndim() - 2);
  const std::size_t n = count_of(lead);
  Array<T> out = make<T>(lead, {4});
  const QuatOut<T> o{out.mutable_data(), scalar_last};
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < n; ++i) {
    Mat3<T> r;
    std::copy(m.data() + 9 * i, m.data() + 9 * i + 9, r.e.begin());
    try {
      o.set(i, from_matrix(r, nearest ? MatrixRepair::kNearestRotation : MatrixRepair::kReject));
    } catch (const Error& e) {
      throw Error("from_matrix: matrix " + std::to_string(i) + ": " + e.what() + (nearest ? "" : " (nearest=True repairs it)"));
    }
  }
  return out;
}

template <class T>
py::object from_rotvec_t(const py::array& a, bool degrees, bool scalar_last) {
  const T s = T(angle_scale(degrees));
  return vec_to_quat<T>(a, "from_rotvec", scalar_last, [s](const Vec3<T>& x) { return from_rotation_vector(x * s); });
}

template <class T>
py::object as_rotvec_t(const py::array& a, bool degrees, bool scalar_last) {
  const T s = T(1 / angle_scale(degrees));
  return quat_to_vec<T>(a, "as_rotvec", scalar_last, [s](const Quat<T>& q) { return to_rotation_vector(q) * s; });
}

template <class T>
py::object from_mrp_t(const py::array& a, bool scalar_last) {
  return vec_to_quat<T>(a, "from_mrp", scalar_last, [](const Vec3<T>& x) { return from_mrp(x); });
}

template <class T>
py::object as_mrp_t(const py::array& a, bool scalar_last) {
  return quat_to_vec<T>(a, "as_mrp", scalar_last, [](const Quat<T>& q) { return to_mrp(q); });
}

template <class T>
py::object from_euler_t(const std::string& seq, const py::array& a, bool degrees, bool scalar_last) {
  const EulerSequence e = EulerSequence::parse(seq);
  const T k = T(angle_scale(degrees));
  return vec_to_quat<T>(a, "from_euler", scalar_last, [&e, k](const Vec3<T>& x) { return from_euler(e, x * k); });
}

template <class T>
py::object as_euler_t(const py::array& a, const std::string& seq, bool degrees, bool scalar_last) {
  const EulerSequence e = EulerSequence::parse(seq);
  const T k = T(1 / angle_scale(degrees));
  return quat_to_vec<T>(a, "as_euler", scalar_last, [&e, k](const Quat<T>& q) { return to_euler(q, e).angles * k; });
}

// --- algebra and kernels -----------------------------------------------------------------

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
    for (std::size_t i = 0; i < q.n; ++i)
      if (!(squared_norm(q[i]) > T(0))) throw Error("inverse: quaternion " + std::to_string(i) + " is zero: it has no inverse");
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
  for (std::size_t i = 0; i < 3 * nv; ++i)
    if (!std::isfinite(varr.data()[i])) throw Error("rotate: vector " + std::to_string(i / 3) + " is not finite");
  if (q.n != nv && q.n != 1)
    throw Error("rotate: " + std::to_string(q.n) + " rotations for " + std::to_string(nv) + " vectors: give as many, or one");
  Array<T> out = make<T>(lead, {3});
  T* o = vec_out(out);
  std::vector<Quat<T>> store;
  py::gil_scoped_release release;
  if (q.n == nv) {
    const auto x = std::span<const Vec3<T>>(reinterpret_cast<const Vec3<T>*>(varr.data()), nv);
    rotate(kernel_span(q, store), x, std::span<Vec3<T>>(reinterpret_cast<Vec3<T>*>(o), nv));
  } else {
    const Quat<T> r = q.unit_at(0);
    for (std::size_t i = 0; i < nv; ++i) set_vec(o, i, qv::rotate(r, vec_at(varr.data(), i)));
  }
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
  auto q = quats<T>(Array<T>(a), scalar_last, "unflip");
  unflip(std::span<Quat<T>>(q));
  return quat_array(q, leading_shape(a, 4, "unflip"), scalar_last);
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

// --- curves ------------------------------------------------------------------------------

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
    std::vector<Quatd> q(n);
    std::vector<Vec3<double>> w(n), a(n);
    {
      py::gil_scoped_release release;
      for (std::size_t i = 0; i < n; ++i) {
        const CurveSample<double> s = curve_->evaluate(x.data()[i], order);
        q[i] = s.q, w[i] = s.velocity, a[i] = s.acceleration;
      }
    }
    const std::vector<py::ssize_t> lead(x.shape(), x.shape() + x.ndim());
    return py::make_tuple(quat_array(q, lead, scalar_last_), vec_array(w, lead), vec_array(a, lead));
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

#ifdef QUATVIZ_PYTHON_RENDER
py::list demo_list() {
  py::list out;
  for (const demos::Demo& d : demos::all_demos()) {
    py::list params;
    for (const demos::ParamSpec& s : d.params) {
      py::dict p;
      p["name"] = s.name;
      p["kind"] = std::string(demos::to_string(s.kind));
      p["help"] = s.help;
      if (s.kind == demos::ParamKind::kNumber || s.kind == demos::ParamKind::kInteger) {
        p["min"] = s.min;
        p["max"] = s.max;
      }
      if (s.kind == demos::ParamKind::kChoice) p["choices"] = s.choices;
      demos::Params defaults(std::span<const demos::ParamSpec>(&s, 1));
      p["default"] = defaults.text(s.name);
      params.append(p);
    }
    py::dict m;
    m["name"] = d.name, m["title"] = d.title, m["caption"] = d.caption, m["section"] = d.section;
    m["duration"] = d.duration;
    m["params"] = params;
    out.append(m);
  }
  return out;
}

py::array render_demo(const std::string& name, int width, int height, double time, const py::dict& params, int samples) {
  const demos::Demo& d = demos::find_demo(name);
  demos::Params p = d.default_params();
  for (const auto& [key, value] : params) {
    std::string k = py::str(key);
    std::replace(k.begin(), k.end(), '_', '-');
    const demos::ParamSpec& s = p.spec(k);
    if (py::isinstance<py::bool_>(value) && s.kind == demos::ParamKind::kToggle) p.set(k, demos::ParamValue(value.cast<bool>()));
    else if (py::isinstance<py::int_>(value) && s.kind == demos::ParamKind::kInteger) p.set(k, demos::ParamValue(value.cast<long>()));
    else if ((py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) && s.kind == demos::ParamKind::kNumber)
      p.set(k, demos::ParamValue(value.cast<double>()));
    else p.set_text(k, std::string(py::str(value)));
  }
  if (!(width > 0 && height > 0 && width <= 8192 && height <= 8192))
    throw Error("render: size " + std::to_string(width) + "x" + std::to_string(height) + " (each side 1 to 8192)");
  const Figure f = demos::build_scene(d, p, time);
  gl::Image image;
  {
    py::gil_scoped_release release;
    static std::optional<platform::HeadlessContext> context;
    static std::optional<gl::Renderer> renderer;
    if (!context) context.emplace(), renderer.emplace();
    context->make_current();
    image = renderer->render(f, width, height, samples);
  }
  py::array_t<std::uint8_t> out({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(3)});
  std::uint8_t* o = out.mutable_data();
  for (std::size_t i = 0; i < std::size_t(image.width) * std::size_t(image.height); ++i)
    for (int c = 0; c < 3; ++c) o[3 * i + std::size_t(c)] = image.rgba[4 * i + std::size_t(c)];
  return out;
}
#endif

}  // namespace
}  // namespace qv::python

PYBIND11_MODULE(_quatviz, m) {
  using namespace qv::python;
  namespace qp = qv::python;
  m.doc() = "QuatViz's C++ core over numpy arrays (use the quatviz package, which documents it)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const qv::Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("as_matrix", [](py::array q, bool sl) { return QV_DISPATCH(q, qp::as_matrix_t, q, sl); }, py::arg("q"), py::arg("scalar_last"));
  m.def("from_matrix", [](py::array a, bool nearest, bool sl) { return QV_DISPATCH(a, qp::from_matrix_t, a, nearest, sl); });
  m.def("from_rotvec", [](py::array a, bool deg, bool sl) { return QV_DISPATCH(a, qp::from_rotvec_t, a, deg, sl); });
  m.def("as_rotvec", [](py::array a, bool deg, bool sl) { return QV_DISPATCH(a, qp::as_rotvec_t, a, deg, sl); });
  m.def("from_mrp", [](py::array a, bool sl) { return QV_DISPATCH(a, qp::from_mrp_t, a, sl); });
  m.def("as_mrp", [](py::array a, bool sl) { return QV_DISPATCH(a, qp::as_mrp_t, a, sl); });
  m.def("from_euler", [](const std::string& seq, py::array a, bool deg, bool sl) { return QV_DISPATCH(a, qp::from_euler_t, seq, a, deg, sl); });
  m.def("as_euler", [](py::array a, const std::string& seq, bool deg, bool sl) { return QV_DISPATCH(a, qp::as_euler_t, a, seq, deg, sl); });
  m.def("multiply", [](py::array a, py::array b, bool sl) { return QV_DISPATCH(a, qp::multiply_t, a, b, sl); });
  m.def("inverse", [](py::array a, bool sl) { return QV_DISPATCH(a, qp::inverse_t, a, sl); });
  m.def("rotate", [](py::array q, py::array v, bool sl) { return QV_DISPATCH(q, qp::rotate_t, q, v, sl); });
  m.def("log", [](py::array a, bool sl) { return QV_DISPATCH(a, qp::log_t, a, sl); });
  m.def("exp", [](py::array a, bool sl) { return QV_DISPATCH(a, qp::exp_t, a, sl); });
  m.def("slerp", [](py::array a, py::array b, py::array t, const std::string& path, const std::string& mode, bool sl) {
    return QV_DISPATCH(a, qp::slerp_t, a, b, t, path, mode, sl);
  });
  m.def("distance", [](py::array a, py::array b, bool blind, bool sl) { return QV_DISPATCH(a, qp::distance_t, a, b, blind, sl); });
  m.def("canonicalize", [](py::array a, bool sl) { return QV_DISPATCH(a, qp::canonicalize_t, a, sl); });
  m.def("unflip", [](py::array a, bool sl) { return QV_DISPATCH(a, qp::unflip_t, a, sl); });
  m.def("mean", [](py::array a, std::optional<py::array> w, bool sl) { return QV_DISPATCH(a, qp::mean_t, a, w, sl); });
  m.def("align", [](py::array a, py::array b, std::optional<py::array> w, bool sl) { return QV_DISPATCH(a, qp::align_t, a, b, w, sl); });
  m.def("random", &qp::random_rotations);
  m.def("project", [](py::array a, const std::string& mode, bool sl) { return QV_DISPATCH(a, qp::project_t, a, mode, sl); });
  m.def("frames", &qp::frames_of);
  m.def("batch_isa", [] { return std::string(qv::to_string(qv::batch_isa())); });
  py::class_<Curve>(m, "Curve")
      .def(py::init<const py::array&, const std::optional<py::array>&, const std::string&, const std::string&, const std::string&,
                    const std::optional<std::string>&, std::optional<double>, double, double, double, bool, bool>())
      .def_property_readonly("domain", &Curve::domain)
      .def("__call__", &Curve::call)
      .def("evaluate", &Curve::evaluate)
      .def("sample_fast", &Curve::sample_fast)
      .def("continuity", &Curve::continuity);
#ifdef QUATVIZ_PYTHON_RENDER
  m.def("demos", &qp::demo_list);
  m.def("render", &qp::render_demo);
  m.attr("has_renderer") = true;
#else
  m.attr("has_renderer") = false;
#endif
}
