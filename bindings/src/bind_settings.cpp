/// @file bind_settings.cpp  The settings of a numerical propagation as Python classes:
/// GravitySettings, SrpSettings, ForceSettings, SpacecraftSettings, EnvironmentSettings,
/// PropagationSettings (the C++ structs of forces/force_settings.hpp and analyses/case_settings.hpp,
/// bound as they are), and CaseSettings, what a loaded case file says. Python builds the same
/// settings a case file gives; propagate_numerical takes them (bind_numerical.cpp).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "settings_class.hpp"
#include "space_weather_source.hpp"
#include "satforge/analyses/case_settings.hpp"
#include "satforge/analyses/initial_state.hpp"
#include "satforge/forces/force_factory.hpp"

namespace satforge::python {
namespace {

/// GravitySettings, SrpSettings, ForceSettings, SpacecraftSettings; returns ForceSettings (its
/// describe() is added once EnvironmentSettings is bound).
py::class_<force_settings> bind_force_settings(py::module_& m) {
  settings_class<spacecraft_settings>(m, "SpacecraftSettings", R"doc(The spacecraft as the orbit's force model sees it
(cannonball), as a case file's spacecraft: mass [kg], drag_area [m^2], drag_coefficient Cd,
srp_area [m^2], reflectivity_coefficient Cr (1 absorbing .. 2 mirror).)doc")
      .value("mass", &spacecraft_settings::mass, "[kg]")
      .value("drag_area", &spacecraft_settings::drag_area, "[m^2]")
      .value("drag_coefficient", &spacecraft_settings::drag_coefficient, "Cd [-]")
      .value("srp_area", &spacecraft_settings::srp_area, "[m^2]")
      .value("reflectivity_coefficient", &spacecraft_settings::reflectivity_coefficient, "Cr [-]")
      .finish(true);

  settings_class<gravity_settings>(m, "GravitySettings", R"doc(Earth gravity, as a case file's forces.gravity:
model 'point_mass' | 'zonal' (closed-form J2..J6, degree 2..6) | 'egm96' | 'jgm3' | 'file' (the
ICGEM .gfc file `file`), to degree and order (order 0: zonal terms only).)doc")
      .choice("model", &gravity_settings::model, gravity_model_names, "The model's name.", "gravity")
      .value("degree", &gravity_settings::degree, "Maximum degree.")
      .value("order", &gravity_settings::order, "Maximum order (<= degree).")
      .value("file", &gravity_settings::file, "model 'file': the path of the ICGEM .gfc file.")
      .finish(true);

  settings_class<srp_settings>(m, "SrpSettings", R"doc(Solar radiation pressure (cannonball), as a case file's
forces.srp: enabled, the Earth's shadow 'none' | 'cylindrical' | 'conical', the Moon's shadow,
the pressure at 1 au [N/m^2] (default 1361 W/m^2 / c) and the radius of the Earth sphere of the
shadow [m] (default 6378136.3, also that of the umbra/penumbra events).)doc")
      .value("enabled", &srp_settings::enabled, "Whether the force model has the SRP term.")
      .choice("shadow", &srp_settings::shadow, shadow_model_names, "The shadow model's name.")
      .value("moon_shadow", &srp_settings::moon_shadow, "Also the Moon's conical shadow.")
      .value("solar_pressure", &srp_settings::solar_pressure, "Radiation pressure at 1 au [N/m^2].")
      .value("earth_radius", &srp_settings::earth_radius, "Radius of the Earth sphere of the shadow [m].")
      .finish(true);

  return settings_class<force_settings>(m, "ForceSettings", R"doc(The force model of a numerical propagation, as a case
file's forces: section: gravity (a GravitySettings), drag (bool; the atmosphere is the
environment's), srp (an SrpSettings), third_bodies (['sun', 'moon']), relativity (bool) and the
ephemeris of the Sun and Moon: 'de421' (the shipped extract), 'analytic' or the path of a JPL SPK
file. describe() gives the force model's description, one line per term.)doc")
      .value("gravity", &force_settings::gravity, "Earth gravity (a GravitySettings; assign a new one to change it).")
      .property(
          "drag", [](const force_settings& f) { return f.drag.enabled; },
          [](force_settings& f, bool on) { f.drag.enabled = on; }, "Atmospheric drag in the environment's atmosphere.")
      .value("srp", &force_settings::srp, "Solar radiation pressure (an SrpSettings).")
      .property(
          "third_bodies",
          [](const force_settings& f) {
            std::vector<std::string> out;
            for (third_body_id b : f.third_bodies) out.emplace_back(to_string(b));
            return out;
          },
          [](force_settings& f, const std::vector<std::string>& names) {
            std::vector<third_body_id> bodies;
            for (const std::string& n : names) bodies.push_back(third_body_names.parse(n, "third_bodies"));
            f.third_bodies = bodies;
          },
          "Third bodies by name ('sun', 'moon').")
      .value("relativity", &force_settings::relativity, "The Schwarzschild term.")
      .property(
          "ephemeris", [](const force_settings& f) { return ephemeris_text(f.ephemeris); },
          [](force_settings& f, const std::string& text) { f.ephemeris = ephemeris_from_text(text); },
          "'de421', 'analytic' or the path of a JPL SPK file.")
      .finish(true);

}

void bind_case_level_settings(py::module_& m, py::class_<force_settings>& forces) {
  settings_class<environment_settings>(m, "EnvironmentSettings", R"doc(A case file's environment: the atmosphere (a
satforge.atmosphere.AtmosphereSettings) and its space-weather source (a
satforge.atmosphere.SpaceWeather; None: the shipped file), used by drag.)doc")
      .value("atmosphere", &environment_settings::atmosphere, "The atmosphere model (an AtmosphereSettings).")
      .property(
          "space_weather",
          [](const environment_settings& e) {
            return std::make_shared<space_weather_source>(e.space_weather, /*read_now=*/false);
          },
          [](environment_settings& e, const std::shared_ptr<space_weather_source>& source) {
            e.space_weather = source ? source->settings : space_weather_settings{};
          },
          "The space-weather source (a SpaceWeather, read when first used); None sets the default.")
      .finish(false);
  forces.def(
          "describe",
          [](const force_settings& f, const spacecraft_settings& spacecraft, const environment_settings& environment) {
            return make_force_model(f, spacecraft, environment.atmosphere, environment.space_weather).description;
          },
          py::arg_v("spacecraft", spacecraft_settings{}, "SpacecraftSettings()"),
          py::arg_v("environment", environment_settings{}, "EnvironmentSettings()"),
          "The force model these settings build (with the spacecraft's properties and the environment's\n"
          "atmosphere and space weather), one line per term: the lines a case report prints as\n"
          "'Force model: ...' and propagate_numerical returns as 'force_model'. Builds the model (reads\n"
          "the gravity field, the space-weather file): InvalidInputError for settings it cannot build.");

  settings_class<propagation_settings>(m, "PropagationSettings", R"doc(A case file's propagation: the propagator
('kepler' | 'numerical' | 'j2_secular' | 'sgp4'), duration and output step [s], the equations
('equinoctial' | 'cowell' | 'encke') and position tolerance [m] of the numerical propagator, the
Earth orientation ('default', 'none' or a file's path), the SGP4 constants and operation mode, and
the events (a list of EventSettings; assign a new list to change them).)doc")
      .choice("propagator", &propagation_settings::propagator, propagator_kind_names, "The propagator's name.")
      .value("duration", &propagation_settings::duration, "[s]")
      .value("step", &propagation_settings::step, "Output step [s].")
      .choice("equations", &propagation_settings::equations, equations_form_names, "numerical: the equations' form.")
      .value("position_tolerance", &propagation_settings::position_tolerance, "numerical: [m]")
      .property(
          "eop", [](const propagation_settings& p) { return p.eop.text(); },
          [](propagation_settings& p, const std::string& text) { p.eop = eop_settings::parse(text); },
          "'default' (the shipped EOP file), 'none' (zero EOP) or a file's path.")
      .choice("sgp4_constants", &propagation_settings::sgp4_constants, sgp4_gravity_model_names, "sgp4: the constant set.")
      .choice("sgp4_opsmode", &propagation_settings::sgp4_opsmode, sgp4_opsmode_names, "sgp4: the operation mode.")
      .value("events", &propagation_settings::events, "numerical: the events detected (EventSettings).")
      .finish(false);

  py::class_<case_settings>(m, "CaseSettings", R"doc(What a case file says (satforge.load_case): its name, epoch,
and the settings of its numerical propagation, as the Python classes propagate_numerical takes
(forces, spacecraft, environment, propagation; attributes of the loaded case, changed in place).)doc")
      .def_readonly("name", &case_settings::name)
      .def_readonly("description", &case_settings::description)
      .def_readonly("file", &case_settings::file, "The case file's path ('' for text).")
      .def_readwrite("start", &case_settings::start, "The case epoch.")
      .def_readwrite("forces", &case_settings::forces)
      .def_readwrite("spacecraft", &case_settings::spacecraft)
      .def_readwrite("environment", &case_settings::environment)
      .def_readwrite("propagation", &case_settings::propagation)
      .def_property_readonly(
          "analyses",
          [](const case_settings& c) {
            std::vector<std::string> out;
            for (const analysis_settings& a : c.analyses) out.emplace_back(a.type());
            return out;
          },
          "The analyses' names, in order.")
      .def(
          "initial_state", [](const case_settings& c) { return state_array(initial_state_gcrf(c.orbit, c.start)); },
          "The orbit's GCRF state at the case epoch (6,) [m, m/s], as the case's propagators start from it.")
      .def("__repr__", [](const case_settings& c) { return "CaseSettings(" + py::repr(py::str(c.name)).cast<std::string>() + ")"; });
}

}  // namespace

void bind_settings(py::module_& m) {
  py::class_<force_settings> forces = bind_force_settings(m);
  bind_case_level_settings(m, forces);
}

}  // namespace satforge::python
