#pragma once
/// @file numpy_arrays.hpp  The one numpy helper of satforge._core: float64 inputs (an array or a
/// scalar), states and vectors as (6,) and (3,) arrays, and rows of 3 or 6 values.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "satforge/core/errors.hpp"
#include "satforge/core/types.hpp"

namespace satforge::python {
namespace py = pybind11;

/// A float64 input in C order: any array or scalar (a scalar is an array of ndim 0).
using input_array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The state of a (6,) array [m, m/s]; invalid_input "<what>: expected a (6,) array [m, m/s]" otherwise.
inline cartesian_state state_of(const input_array& a, const char* what = "state") {
  if (a.ndim() != 1 || a.shape(0) != 6) throw invalid_input(std::string(what) + ": expected a (6,) array [m, m/s]");
  const double* d = a.data();
  return {vec3(d[0], d[1], d[2]), vec3(d[3], d[4], d[5])};
}

/// A (6,) array of a state [m, m/s].
inline py::array_t<double> state_array(const cartesian_state& s) {
  py::array_t<double> out(6);
  double* d = out.mutable_data();
  for (int i = 0; i < 3; ++i) {
    d[i] = s.r[i];
    d[3 + i] = s.v[i];
  }
  return out;
}

}  // namespace satforge::python
