/// @file bind_numerical.cpp  Numerical orbit propagation for satforge._core: numpy in, numpy
/// out, the GIL released while integrating (and taken back only inside Python event functions).
/// The settings (ForceSettings, SpacecraftSettings, EnvironmentSettings, PropagationSettings,
/// bind_settings.cpp) go to the one C++ call that the case propagator also makes
/// (make_numerical_setup); the flat keyword arguments only replace fields of those settings.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "space_weather_source.hpp"
#include "satforge/analyses/case_propagator.hpp"
#include "satforge/analyses/numerical_setup.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/name_table.hpp"
#include "satforge/propagation/event_factory.hpp"
#include "satforge/propagation/orbit_events.hpp"

namespace satforge::python {
namespace {

/// A user event from Python: {"g": g(t_tai_seconds, state) -> float, "direction": ..., "stop":
/// bool, "name": str} (the g callable is called with the GIL taken).
orbit_event user_event(const py::dict& d) {
  if (!d.contains("g")) throw invalid_input("event dict: needs a 'g' callable g(t_seconds, state) -> float");
  orbit_event e;
  e.name = d.contains("name") ? d["name"].cast<std::string>() : "user event";
  e.direction = d.contains("direction") ? event_direction_names.parse(d["direction"].cast<std::string>(), "event direction")
                                        : event_direction::both;
  auto g = std::make_shared<py::object>(d["g"]);
  e.g = [g](const epoch& t, const cartesian_state& s, double) {
    py::gil_scoped_acquire acquire;
    return (*g)(t.tai_seconds(), state_array(s)).cast<double>();
  };
  if (d.contains("stop") && d["stop"].cast<bool>()) e = stop_on(e);
  return e;
}

/// Settings of a Python event given as an EventSettings, a crossing name or ("altitude", metres).
event_settings event_settings_from(const py::handle& item) {
  const std::string forms = join_names(crossing_names()) + ", ('altitude', metres), an EventSettings or a dict with a "
                            "'g' callable";
  if (py::isinstance<event_settings>(item)) return item.cast<event_settings>();
  if (py::isinstance<py::str>(item)) {
    const std::string name = item.cast<std::string>();
    const auto kind = event_kind_names.find(name);
    if (!kind || !is_crossing(*kind))
      throw invalid_input("event '" + name + "'" + did_you_mean(name, crossing_names()) + ": expected one of " + forms);
    return event_settings::crossing(*kind);
  }
  const py::tuple t = item.cast<py::tuple>();
  if (t.size() == 2 && event_kind_names.find(t[0].cast<std::string>()) == event_kind::altitude) return event_settings::altitude_crossing(t[1].cast<double>());
  throw invalid_input("event tuple: expected ('altitude', metres)");
}

/// Python's `events`: the settings among them (names, ('altitude', m), EventSettings) with their
/// keys "events[i]" (i: the position in the list, for messages), and the user events (dicts
/// with a 'g' callable) in order.
struct python_events {
  std::vector<event_settings> settings;
  std::vector<std::string> keys;
  std::vector<orbit_event> user;
};

python_events events_from(const py::list& events) {
  python_events out;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const py::handle item = events[i];
    if (py::isinstance<py::dict>(item)) {
      out.user.push_back(user_event(item.cast<py::dict>()));
      continue;
    }
    if (!py::isinstance<event_settings>(item) && !py::isinstance<py::str>(item) && !py::isinstance<py::tuple>(item))
      throw invalid_input("event: expected a name, ('altitude', metres), an EventSettings or a dict with a 'g' callable");
    out.settings.push_back(event_settings_from(item));
    out.keys.push_back("events[" + std::to_string(i) + "]");
  }
  return out;
}

/// The flat keyword arguments of propagate_numerical: each one given (not None) replaces its
/// field of the settings, parsed with the same name tables as the settings' attributes.
struct numerical_keywords {
  std::optional<std::string> gravity;
  std::optional<int> degree, order;
  std::optional<std::string> gravity_file;
  std::optional<bool> drag;
  std::optional<std::string> atmosphere;
  std::optional<bool> srp;
  std::optional<std::string> shadow;
  std::optional<std::vector<std::string>> third_bodies;
  std::optional<bool> relativity;
  std::optional<double> mass, drag_area, drag_coefficient, srp_area, reflectivity_coefficient;
  std::optional<std::string> equations;
  std::optional<double> position_tolerance;
  std::optional<std::string> eop;
  std::shared_ptr<space_weather_source> space_weather;
  std::optional<double> solar_pressure, shadow_earth_radius;
  std::optional<std::string> ephemeris;
};

template <class T>
void replace(T& field, const std::optional<T>& value) {
  if (value) field = *value;
}

void apply_force_keywords(const numerical_keywords& k, force_settings& fs) {
  gravity_settings& g = fs.gravity;
  if (k.gravity) {
    g.model = gravity_model_names.parse(*k.gravity, "gravity");
    if (k.gravity_file && g.model != gravity_model_kind::file)
      throw invalid_input("gravity '" + *k.gravity + "' and gravity_file '" + *k.gravity_file +
                          "': expected one of them (gravity_file replaces the model)");
    if (g.model != gravity_model_kind::file) g.file.clear();
  }
  if (k.gravity_file) {
    g.model = gravity_model_kind::file;
    g.file = *k.gravity_file;
  }
  replace(g.degree, k.degree);
  replace(g.order, k.order);
  replace(fs.drag.enabled, k.drag);
  replace(fs.srp.enabled, k.srp);
  if (k.shadow) fs.srp.shadow = shadow_model_names.parse(*k.shadow, "shadow");
  replace(fs.srp.solar_pressure, k.solar_pressure);
  replace(fs.srp.earth_radius, k.shadow_earth_radius);
  if (k.third_bodies) {
    fs.third_bodies.clear();
    for (const std::string& body : *k.third_bodies) fs.third_bodies.push_back(third_body_names.parse(body, "third_bodies"));
  }
  replace(fs.relativity, k.relativity);
  if (k.ephemeris) fs.ephemeris = ephemeris_from_text(*k.ephemeris);
}

void apply_keywords(const numerical_keywords& k, force_settings& fs, spacecraft_settings& sc, environment_settings& env,
                    propagation_settings& p) {
  apply_force_keywords(k, fs);
  replace(sc.mass, k.mass);
  replace(sc.drag_area, k.drag_area);
  replace(sc.drag_coefficient, k.drag_coefficient);
  replace(sc.srp_area, k.srp_area);
  replace(sc.reflectivity_coefficient, k.reflectivity_coefficient);
  if (k.atmosphere) env.atmosphere.model = atmosphere_kind_names.parse(*k.atmosphere, "atmosphere");
  if (k.space_weather) env.space_weather = k.space_weather->settings;
  if (k.equations) p.equations = equations_form_names.parse(*k.equations, "equations");
  replace(p.position_tolerance, k.position_tolerance);
  if (k.eop) p.eop = eop_settings::parse(*k.eop);
}

/// The events that occurred: [{name, t, epoch, increasing, state, mass}].
py::list events_list(const std::vector<orbit_event_occurrence>& events) {
  py::list occurred;
  for (const orbit_event_occurrence& e : events) {
    py::dict d;
    d["name"] = e.name;
    d["t"] = e.t;
    d["epoch"] = e.at;
    d["increasing"] = e.increasing;
    d["state"] = state_array(e.state_gcrf);
    d["mass"] = e.mass;
    occurred.append(d);
  }
  return occurred;
}

py::dict result_dict(const numerical_propagation_result& r, const std::vector<std::string>& force_model) {
  py::dict stats;
  stats["steps"] = r.statistics.steps;
  stats["rhs_evaluations"] = r.statistics.rhs_evaluations;
  stats["error_test_failures"] = r.statistics.error_test_failures;
  py::dict out;
  out["times"] = py::array_t<double>(static_cast<py::ssize_t>(r.times.size()), r.times.data());
  out["states"] = rows_array(r.states_gcrf);
  out["masses"] = py::array_t<double>(static_cast<py::ssize_t>(r.masses.size()), r.masses.data());
  out["events"] = events_list(r.events);
  out["statistics"] = stats;
  out["stopped_by_event"] = r.stopped_by_event;
  out["final_time"] = r.final_time;
  out["final_state"] = state_array(r.final_state_gcrf);
  out["force_model"] = force_model;
  return out;
}

/// The propagation of the settings (the keywords applied), with Python's events.
py::dict propagate(const epoch& start, const input_array& state, const input_array& times, force_settings fs,
                   spacecraft_settings sc, environment_settings env, propagation_settings p,
                   const std::optional<py::list>& events, const numerical_keywords& k) {
  apply_keywords(k, fs, sc, env, p);
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < p.events.size(); ++i) keys.push_back("propagation.events[" + std::to_string(i) + "]");
  python_events py_events;
  if (events) {
    py_events = events_from(*events);
    p.events = py_events.settings;
    keys = py_events.keys;
  }
  const eop_table eop = p.eop.load();
  if (times.ndim() != 1) throw invalid_input("times: expected a 1-D array of seconds since the start");
  const std::vector<double> grid(times.data(), times.data() + times.shape(0));
  for (std::size_t i = 0; i < p.events.size(); ++i) validate_event(p.events[i], keys[i], start, grid.empty() ? 0.0 : grid.back());
  // The ephemeris must cover the run when the force model uses the Sun or the Moon.
  const auto span = grid.empty() ? std::nullopt : std::optional(std::make_pair(start + grid.front(), start + grid.back()));
  // The setup and the detectors (which may hold Python callables) live outside the
  // released-GIL block, so they are destroyed with the GIL held.
  numerical_setup setup = make_numerical_setup(fs, sc, env, p, eop, start, span);
  for (orbit_event& e : py_events.user) setup.events.push_back(std::move(e));
  const cartesian_state s0 = state_of(state);
  numerical_propagation_result r;
  {
    py::gil_scoped_release release;
    r = setup.propagator->propagate(start, s0, sc.mass, grid, setup.events);
  }
  return result_dict(r, setup.force_model);
}

}  // namespace

void bind_numerical(py::module_& m) {
  m.def(
      "propagate_case",
      [](const case_settings& settings, const input_array& times) {
        settings.validate();
        const std::vector<double> grid = vector_of(times, "times");
        const eop_table eop = case_eop(settings.propagation);
        const std::unique_ptr<case_propagator> propagator = make_case_propagator(settings, eop);
        propagated_samples r;
        {
          py::gil_scoped_release release;
          r = propagator->propagate(grid);
        }
        py::dict out;
        out["times"] = py::array_t<double>(static_cast<py::ssize_t>(r.times.size()), r.times.data());
        out["states"] = rows_array(r.states_gcrf);
        out["events"] = events_list(r.events);
        out["stopped_by_event"] = r.stopped_by_event;
        out["end_note"] = r.end_note;
        out["propagator"] = propagator->description().summary;
        out["notes"] = propagator->description().notes;
        return out;
      },
      py::arg("case"), py::arg("times"),
      "Propagates a CaseSettings (satforge.load_case, possibly changed) with the case's own propagator\n"
      "(propagation.propagator: kepler, j2_secular, sgp4 or numerical with its forces, spacecraft,\n"
      "environment and events) and Earth orientation, as a case run does, over `times` [s since the case\n"
      "epoch, ascending]: a dict with times and GCRF states (N, 6) [m, m/s] (ending early where the\n"
      "propagator stopped), events, stopped_by_event, end_note, propagator (one line) and notes (the\n"
      "force model for numerical). The settings are checked first, as a case file's (InvalidInputError).");
  m.def(
      "propagate_numerical",
      [](const epoch& start, const input_array& state, const input_array& times, const std::optional<force_settings>& forces,
         const std::optional<spacecraft_settings>& spacecraft, const std::optional<environment_settings>& environment,
         const std::optional<propagation_settings>& propagation, const std::optional<py::list>& events,
         const std::optional<std::string>& gravity, std::optional<int> degree, std::optional<int> order,
         const std::optional<std::string>& gravity_file, std::optional<bool> drag, const std::optional<std::string>& atmosphere,
         std::optional<bool> srp, const std::optional<std::string>& shadow,
         const std::optional<std::vector<std::string>>& third_bodies, std::optional<bool> relativity,
         std::optional<double> mass, std::optional<double> drag_area, std::optional<double> drag_coefficient,
         std::optional<double> srp_area, std::optional<double> reflectivity_coefficient,
         const std::optional<std::string>& equations, std::optional<double> position_tolerance,
         const std::optional<std::string>& eop, const std::shared_ptr<space_weather_source>& space_weather,
         std::optional<double> solar_pressure, std::optional<double> shadow_earth_radius,
         const std::optional<std::string>& ephemeris) {
        const numerical_keywords k{gravity,  degree,    order,    gravity_file,     drag,
                                   atmosphere, srp,     shadow,   third_bodies,     relativity,
                                   mass,     drag_area, drag_coefficient, srp_area, reflectivity_coefficient,
                                   equations, position_tolerance, eop, space_weather, solar_pressure,
                                   shadow_earth_radius, ephemeris};
        return propagate(start, state, times, forces.value_or(force_settings{}), spacecraft.value_or(spacecraft_settings{}),
                         environment.value_or(environment_settings{}), propagation.value_or(propagation_settings{}), events,
                         k);
      },
      py::arg("start"), py::arg("state"), py::arg("times"), py::kw_only(), py::arg("forces") = py::none(),
      py::arg("spacecraft") = py::none(), py::arg("environment") = py::none(), py::arg("propagation") = py::none(),
      py::arg("events") = py::none(), py::arg("gravity") = py::none(), py::arg("degree") = py::none(),
      py::arg("order") = py::none(), py::arg("gravity_file") = py::none(), py::arg("drag") = py::none(),
      py::arg("atmosphere") = py::none(), py::arg("srp") = py::none(), py::arg("shadow") = py::none(),
      py::arg("third_bodies") = py::none(), py::arg("relativity") = py::none(), py::arg("mass") = py::none(),
      py::arg("drag_area") = py::none(), py::arg("drag_coefficient") = py::none(), py::arg("srp_area") = py::none(),
      py::arg("reflectivity_coefficient") = py::none(), py::arg("equations") = py::none(),
      py::arg("position_tolerance") = py::none(), py::arg("eop") = py::none(), py::arg("space_weather") = py::none(),
      py::arg("solar_pressure") = py::none(), py::arg("shadow_earth_radius") = py::none(),
      py::arg("ephemeris") = py::none(),
      "Numerical orbit propagation (CVODE Adams) from `start` (Epoch) and a GCRF state (6,) [m, m/s] over\n"
      "`times` (N,) [s since start, increasing], with the settings a case file gives: forces (a ForceSettings),\n"
      "spacecraft (a SpacecraftSettings), environment (an EnvironmentSettings: atmosphere and space weather)\n"
      "and propagation (a PropagationSettings: its equations, position_tolerance, eop and events; its\n"
      "propagator, duration and step are not read), each default-constructed when not given. The case\n"
      "propagator makes the same call: the same settings give the same states.\n"
      "Every further keyword given (not None) replaces one field of those settings:\n"
      "forces: gravity 'point_mass' | 'zonal' (degree 2..6) | 'egm96' | 'jgm3' (default egm96) to degree/order\n"
      "(default 2/0), or the ICGEM .gfc file `gravity_file` to degree/order; drag (default False); srp (default\n"
      "False; shadow 'none' | 'cylindrical' | 'conical' (default); solar_pressure at 1 au [N/m^2], default\n"
      "1361 W/m^2 / c; shadow_earth_radius [m], default 6378136.3, also that of the umbra/penumbra events);\n"
      "third_bodies ['sun', 'moon']; relativity; ephemeris of the Sun and Moon (third bodies, SRP,\n"
      "Harris-Priester drag, eclipse events): 'de421' (default, the shipped extract, 2000-2050), 'analytic' or\n"
      "the path of a JPL SPK file (e.g. a DE440 extract). spacecraft: mass [kg] (default 100), drag_area [m^2]\n"
      "(1), drag_coefficient (2.2), srp_area [m^2] (1), reflectivity_coefficient (1.3). environment:\n"
      "atmosphere (one of satforge.atmosphere.model_names, default exponential), space_weather (a\n"
      "satforge.atmosphere.SpaceWeather, default the shipped file). propagation: equations 'equinoctial'\n"
      "(default) | 'cowell' | 'encke', position_tolerance [m] (default 1e-5), eop 'default' | 'none' | a file,\n"
      "and events, which replace the propagation's: names 'ascending_node', 'descending_node', 'node',\n"
      "'periapsis', 'apoapsis', 'apsis', 'umbra', 'penumbra', ('altitude', metres), EventSettings (heights,\n"
      "dates, manoeuvres, with direction and stop, checked as a case file's), or {'g': g(t_tai_seconds,\n"
      "state) -> float, 'direction': 'increasing' | 'decreasing' | 'both', 'stop': bool, 'name': str}.\n"
      "Returns a dict: times, states (N, 6), masses, events [{name, t, epoch, increasing, state, mass}],\n"
      "statistics, stopped_by_event, final_time, final_state, force_model (a description per term). The GIL\n"
      "is released while integrating.");
}

}  // namespace satforge::python
