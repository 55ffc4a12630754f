// The quatviz Python extension (_quatviz): the core's conversions, algebra, batched kernels,
// curves, frames and projections over numpy arrays, and the demos rendered headless. Arrays of
// quaternions are (..., 4), scalar first unless scalar_last; float32 stays float32, anything else
// is computed in float64. quatviz/__init__.py re-exports these with the documented signatures.

#include "arrays.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_quatviz, m) {
  m.doc() = "QuatViz's C++ core over numpy arrays (use the quatviz package, which documents it)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const qv::Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  qv::python::bind_conversions(m);
  qv::python::bind_kernels(m);
  qv::python::bind_curves(m);
  qv::python::bind_pictures(m);
}
