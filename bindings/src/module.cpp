/// @file module.cpp  The satforge._core extension module: each layer binds itself in its own
/// bind_<layer>.cpp; this file only assembles them.
#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "satforge core module (C++17): time, frames, elements, propagation, case runs";
  m.attr("__version__") = SATFORGE_VERSION;
  satforge::python::register_exceptions(m);
  satforge::python::bind_time(m);
  satforge::python::bind_frames(m);
  satforge::python::bind_elements(m);
  satforge::python::bind_propagation(m);
  satforge::python::bind_bodies(m);
  // JB2008 indices, then the atmospheres and space-weather sources, then what takes them as
  // arguments (the settings classes, numerical propagation, case settings): registered types name themselves in later signatures.
  satforge::python::bind_jb2008(m);
  satforge::python::bind_atmosphere(m);
  satforge::python::bind_events(m);
  satforge::python::bind_settings(m);
  satforge::python::bind_numerical(m);
  satforge::python::bind_environment(m);
  satforge::python::bind_cases(m);
  satforge::python::bind_meanelements(m);
  satforge::python::bind_design(m);
  satforge::python::bind_attitude(m);
  satforge::python::bind_sgp4(m);
}
