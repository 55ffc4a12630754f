// Private to the extension: numpy arrays of quaternions and vectors as the core's types, checked
// (shape, finiteness, unit length) with errors that name the argument and the element, read in
// place where the layout allows and written straight into the output array.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "quatviz/core/error.hpp"
#include "quatviz/core/quat.hpp"

namespace qv::python {

namespace py = pybind11;

template <class T>
using Array = py::array_t<T, py::array::c_style | py::array::forcecast>;

// The leading shape of an (..., k) array, checked: errors name the argument and the shape.
inline std::vector<py::ssize_t> leading_shape(const py::array& a, py::ssize_t k, const char* name) {
  if (a.ndim() < 1 || a.shape(a.ndim() - 1) != k) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) {
      if (i) shape += ", ";
      shape += std::to_string(a.shape(i));
    }
    shape += a.ndim() == 1 ? ",)" : ")";
    throw Error(std::string(name) + ": expected an array of shape (..., " + std::to_string(k) + "), got " + shape);
  }
  return std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim() - 1);
}

inline std::size_t count_of(const std::vector<py::ssize_t>& lead) {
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

// Refuses a zero quaternion (every component ±0) by its index, saying why: for the functions that
// take any other finite quaternion, at any scale (the core computes on q scaled by a power of two
// where |q|² would underflow or overflow).
template <class T>
void require_nonzero_in(const QuatIn<T>& q, const char* name, const char* why) {
  for (std::size_t i = 0; i < q.n; ++i) {
    const Quat<T> x = q[i];
    if (x.w == T(0) && x.x == T(0) && x.y == T(0) && x.z == T(0))
      throw Error(std::string(name) + ": quaternion " + std::to_string(i) + " is zero: " + why);
  }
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
    // The message quotes norm(q), which neither underflows nor overflows where n2 does.
    if (!(std::abs(n - T(1)) <= bound))
      throw Error(std::string(name) + ": quaternion " + std::to_string(i) + " has length " +
                  detail::format_number(double(norm(q[i]))) + ", not 1 (normalize it first)");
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

inline bool is_float32(const py::array& a) { return a.dtype().is(py::dtype::of<float>()); }

// Runs f<float> on float32 input, f<double> otherwise.
#define QV_DISPATCH(array, fn, ...) (is_float32(array) ? fn<float>(__VA_ARGS__) : fn<double>(__VA_ARGS__))

inline double angle_scale(bool degrees) { return degrees ? std::numbers::pi / 180.0 : 1.0; }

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

// f of each quaternion, any non-zero one (a zero one is no rotation and raises).
template <class T, class F>
py::object quat_to_vec(const py::array& a, const char* label, bool scalar_last, const F& f) {
  const Array<T> arr(a);
  const QuatIn<T> q = quat_in(arr, scalar_last, label);
  require_nonzero_in(q, label, "no rotation");
  Array<T> out = make<T>(leading_shape(a, 4, label), {3});
  T* o = vec_out(out);
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < q.n; ++i) set_vec(o, i, f(q[i]));
  return out;
}

// The module's parts, each binding its functions (conversions.cpp, kernels.cpp, curves.cpp,
// pictures.cpp).
void bind_conversions(py::module_& m);
void bind_kernels(py::module_& m);
void bind_curves(py::module_& m);
void bind_pictures(py::module_& m);

}  // namespace qv::python
