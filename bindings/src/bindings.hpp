#pragma once
/// @file bindings.hpp  The per-layer binding functions of satforge._core.
#include <pybind11/pybind11.h>

namespace satforge::python {
namespace py = pybind11;
void register_exceptions(py::module_& m);  ///< exception translation (bind_cases.cpp)
void bind_time(py::module_& m);            ///< epoch, time scales, EOP (bind_time.cpp)
void bind_frames(py::module_& m);          ///< frame transforms, geodetic, local frames (bind_frames.cpp)
void bind_elements(py::module_& m);        ///< element conversions, anomalies (bind_elements.cpp)
void bind_propagation(py::module_& m);     ///< Kepler propagator (bind_propagation.cpp)
void bind_bodies(py::module_& m);          ///< Sun/Moon ephemerides, shadow (bind_bodies.cpp)
void bind_events(py::module_& m);          ///< orbit-event settings (bind_events.cpp)
void bind_settings(py::module_& m);        ///< force, spacecraft, environment, propagation, case settings (bind_settings.cpp)
void bind_numerical(py::module_& m);       ///< numerical propagation (bind_numerical.cpp)
void bind_environment(py::module_& m);     ///< meteoroid/debris flux, impacts, atomic oxygen (bind_environment.cpp)
void bind_cases(py::module_& m);           ///< case loading and running (bind_cases.cpp)
void bind_meanelements(py::module_& m);    ///< Brouwer-Lyddane mean elements (bind_meanelements.cpp)
void bind_design(py::module_& m);          ///< orbit design (bind_design.cpp)
void bind_attitude(py::module_& m);        ///< panels, mass properties, torques, actuator sizing (bind_attitude.cpp)
void bind_atmosphere(py::module_& m);      ///< atmosphere models over arrays, space weather (bind_atmosphere.cpp)
void bind_jb2008(py::module_& m);          ///< JB2008 thermosphere model and adapter (bind_jb2008.cpp)
void bind_sgp4(py::module_& m);            ///< TLEs, mean motion, SGP4/SDP4, batch (bind_sgp4.cpp)
}  // namespace satforge::python
