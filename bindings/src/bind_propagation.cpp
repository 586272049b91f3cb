/// @file bind_propagation.cpp  satforge._core: the analytic two-body (Kepler) propagator.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/propagation/kepler_propagator.hpp"

namespace satforge::python {

void bind_propagation(py::module_& m) {
  const double earth_gm = constants::earth_gm;
  m.def(
      "propagate_kepler",
      [](const input_array& state, const input_array& dt, double gm) {
        const cartesian_state initial = state_of(state, "propagate_kepler");
        return states_at(dt, [&](double t) { return propagate_kepler(initial, t, gm); });
      },
      py::arg("state"), py::arg("dt"), py::arg("gm") = earth_gm,
      "Two-body state(s) [x, y, z, vx, vy, vz] (m, m/s) a time dt [s] after `state` (shape (6,)): dt scalar -> (6,), "
      "dt of shape (N,) -> (N, 6). Universal variables (Vallado 4th ed., Algorithm 8), every conic, any time span. "
      "gm [m^3/s^2] defaults to EGM96 Earth (3.986004415e14). Raises ValueError for invalid input, RuntimeError "
      "(propagation_error) if the iteration fails. The GIL is released during the computation.");

  py::class_<kepler_propagator>(m, "KeplerPropagator",
                                "A two-body orbit from a reference state [m, m/s] at a reference time t0 [s] "
                                "(plain seconds on the caller's time scale).")
      .def(py::init([](const input_array& state, double reference_time, double gm) {
             return kepler_propagator(state_of(state, "KeplerPropagator"), reference_time, gm);
           }),
           py::arg("state"), py::arg("reference_time") = 0.0, py::arg("gm") = earth_gm,
           "state: (6,) array [m, m/s]; reference_time: t0 [s]; gm [m^3/s^2] (default EGM96 Earth).")
      .def(
          "state_at",
          [](const kepler_propagator& p, const input_array& t) {
            return states_at(t, [&](double time) { return p.state_at(time); });
          },
          py::arg("t"), "State(s) at time(s) t [s]: scalar -> (6,), shape (N,) -> (N, 6) [m, m/s].")
      .def_property_readonly(
          "reference_state",
          [](const kepler_propagator& p) { return state_array(p.reference_state()); },
          "The reference state [x, y, z, vx, vy, vz] (m, m/s).")
      .def_property_readonly("reference_time", &kepler_propagator::reference_time, "t0 [s]")
      .def_property_readonly("gm", &kepler_propagator::gm, "gm [m^3/s^2]");
}

}  // namespace satforge::python
