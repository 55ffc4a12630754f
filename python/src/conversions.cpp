// The quatviz Python extension: conversions between quaternions and matrices, rotation vectors,
// MRPs and Euler angles.

#include "arrays.hpp"

#include <algorithm>

#include "quatviz/core/batch.hpp"
#include "quatviz/core/rotation.hpp"

namespace qv::python {
namespace {

template <class T>
py::object as_matrix_t(const py::array& a, bool scalar_last) {
  const Array<T> arr(a);
  const QuatIn<T> q = quat_in(arr, scalar_last, "as_matrix");
  Array<T> out = make<T>(leading_shape(a, 4, "as_matrix"), {3, 3});
  T* o = out.mutable_data();
  require_nonzero_in(q, "as_matrix", "no rotation");
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < q.n; ++i) {
    const Mat3<T> m = to_matrix(q[i]);  // the rotation of q/|q| at any scale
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
  static_assert(sizeof(Mat3<T>) == 9 * sizeof(T));
  const auto in = std::span<const Mat3<T>>(reinterpret_cast<const Mat3<T>*>(m.data()), n);
  const auto repair = nearest ? MatrixRepair::kNearestRotation : MatrixRepair::kReject;
  py::gil_scoped_release release;
  try {
    from_matrix(in, std::span<Quat<T>>(reinterpret_cast<Quat<T>*>(out.mutable_data()), n), repair);
  } catch (const Error& e) {
    const std::string what = e.what();
    if (nearest || what.find("not orthonormal") == std::string::npos) throw;
    throw Error(what + " (nearest=True repairs it)");
  }
  if (scalar_last) {
    T* o = out.mutable_data();
    for (std::size_t i = 0; i < n; ++i) std::rotate(o + 4 * i, o + 4 * i + 1, o + 4 * i + 4);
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

}  // namespace

void bind_conversions(py::module_& m) {
  m.def("as_matrix", [](py::array q, bool sl) { return QV_DISPATCH(q, as_matrix_t, q, sl); }, py::arg("q"), py::arg("scalar_last"));
  m.def("from_matrix", [](py::array a, bool nearest, bool sl) { return QV_DISPATCH(a, from_matrix_t, a, nearest, sl); });
  m.def("from_rotvec", [](py::array a, bool deg, bool sl) { return QV_DISPATCH(a, from_rotvec_t, a, deg, sl); });
  m.def("as_rotvec", [](py::array a, bool deg, bool sl) { return QV_DISPATCH(a, as_rotvec_t, a, deg, sl); });
  m.def("from_mrp", [](py::array a, bool sl) { return QV_DISPATCH(a, from_mrp_t, a, sl); });
  m.def("as_mrp", [](py::array a, bool sl) { return QV_DISPATCH(a, as_mrp_t, a, sl); });
  m.def("from_euler", [](const std::string& seq, py::array a, bool deg, bool sl) { return QV_DISPATCH(a, from_euler_t, seq, a, deg, sl); });
  m.def("as_euler", [](py::array a, const std::string& seq, bool deg, bool sl) { return QV_DISPATCH(a, as_euler_t, a, seq, deg, sl); });
}

}  // namespace qv::python
