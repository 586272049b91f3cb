/// @file bind_numerical.cpp  Numerical orbit propagation for satforge._core: numpy in, numpy
/// out, the GIL released while integrating (and taken back only inside Python event functions).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "space_weather_source.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/name_table.hpp"
#include "satforge/forces/force_factory.hpp"
#include "satforge/propagation/event_factory.hpp"

namespace satforge::python {
namespace {

cartesian_state state_from(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 1 || a.shape(0) != 6) throw invalid_input("state: expected a (6,) array [m, m/s]");
  const double* d = a.data();
  return {vec3(d[0], d[1], d[2]), vec3(d[3], d[4], d[5])};
}

py::array_t<double> to_array(const cartesian_state& s) {
  py::array_t<double> out(6);
  double* d = out.mutable_data();
  for (int i = 0; i < 3; ++i) {
    d[i] = s.r[i];
    d[3 + i] = s.v[i];
  }
  return out;
}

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
    return (*g)(t.tai_seconds(), to_array(s)).cast<double>();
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

/// The detectors of Python `events` in order: settings through the event factory (checked as a
/// case file's are, keys "events[i]"; eclipses with the force model's ephemeris and shadow radius),
/// dicts with a 'g' callable as user events.
std::vector<orbit_event> events_from(const py::list& events, const epoch& start, double duration, const eop_table& eop,
                                     const force_settings& forces) {
  std::vector<orbit_event> out;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const py::handle item = events[i];
    if (py::isinstance<py::dict>(item)) {
      out.push_back(user_event(item.cast<py::dict>()));
      continue;
    }
    if (!py::isinstance<event_settings>(item) && !py::isinstance<py::str>(item) && !py::isinstance<py::tuple>(item))
      throw invalid_input("event: expected a name, ('altitude', metres), an EventSettings or a dict with a 'g' callable");
    const event_settings s = event_settings_from(item);
    validate_event(s, "events[" + std::to_string(i) + "]", start, duration);
    for (orbit_event& e : make_orbit_events({s}, start, eop, forces.ephemeris, forces.srp.earth_radius)) out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

void bind_numerical(py::module_& m) {
  m.def(
      "propagate_numerical",
      [](const epoch& start, const py::array_t<double, py::array::c_style | py::array::forcecast>& state,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& times, const std::string& gravity, int degree,
         int order, const std::string& gravity_file, bool drag, const std::string& atmosphere, bool srp, const std::string& shadow,
         const std::vector<std::string>& third_bodies, bool relativity, double mass, double drag_area,
         double drag_coefficient, double srp_area, double reflectivity_coefficient, const std::string& equations,
         double position_tolerance, const std::string& eop_choice, const py::list& events,
         const std::shared_ptr<space_weather_source>& space_weather, double solar_pressure, double shadow_earth_radius,
         const std::string& ephemeris) {
        force_settings fs;
        const gravity_model_kind gravity_model = gravity_model_names.parse(gravity, "gravity");
        if (!gravity_file.empty() && gravity_model != gravity_model_kind::egm96)
          throw invalid_input("gravity '" + gravity + "' and gravity_file '" + gravity_file +
                              "': expected one of them (gravity_file replaces the model)");
        fs.gravity = gravity_file.empty() ? gravity_settings{gravity_model, degree, order}
                                          : gravity_settings{gravity_model_kind::file, degree, order, gravity_file};
        fs.drag.enabled = drag;
        fs.srp.enabled = srp;
        fs.srp.shadow = shadow_model_names.parse(shadow, "shadow");
        fs.srp.solar_pressure = solar_pressure;
        fs.srp.earth_radius = shadow_earth_radius;
        for (const std::string& body : third_bodies) fs.third_bodies.push_back(third_body_names.parse(body, "third_bodies"));
        fs.relativity = relativity;
        fs.ephemeris = ephemeris_from_text(ephemeris);
        spacecraft_settings sc{mass, drag_area, drag_coefficient, srp_area, reflectivity_coefficient};
        atmosphere_settings air;
        air.model = atmosphere_kind_names.parse(atmosphere, "atmosphere");
        const built_force_model model =
            make_force_model(fs, sc, air, space_weather ? space_weather->settings : space_weather_settings{});
        numerical_propagator_settings ns;
        ns.form = equations_form_names.parse(equations, "equations");
        ns.position_tolerance = position_tolerance;
        ns.central_gm = model.central_gm;
        const eop_table eop = eop_settings::parse(eop_choice).load();
        if (times.ndim() != 1) throw invalid_input("times: expected a 1-D array of seconds since the start");
        const std::vector<double> grid(times.data(), times.data() + times.shape(0));
        const std::vector<orbit_event> detectors = events_from(events, start, grid.empty() ? 0.0 : grid.back(), eop, fs);
        // The ephemeris must cover the run when the force model uses the Sun or the Moon.
        const environment_provider env =
            grid.empty() ? make_environment(eop, fs.ephemeris)
                         : make_environment(eop, fs.ephemeris, model.forces.requirements(), start + grid.front(), start + grid.back());
        const cartesian_state s0 = state_from(state);
        // The propagator and the detectors (which may hold Python callables) live outside the
        // released-GIL block, so they are destroyed with the GIL held.
        numerical_propagator<force_model_set> propagator(model.forces, ns, env);
        numerical_propagation_result r;
        {
          py::gil_scoped_release release;
          r = propagator.propagate(start, s0, mass, grid, detectors);
        }
        py::array_t<double> states({static_cast<py::ssize_t>(r.times.size()), py::ssize_t{6}});
        auto view = states.mutable_unchecked<2>();
        for (std::size_t k = 0; k < r.times.size(); ++k)
          for (int i = 0; i < 3; ++i) {
            view(k, i) = r.states_gcrf[k].r[i];
            view(k, 3 + i) = r.states_gcrf[k].v[i];
          }
        py::list occurred;
        for (const orbit_event_occurrence& e : r.events) {
          py::dict d;
          d["name"] = e.name;
          d["t"] = e.t;
          d["epoch"] = e.at;
          d["increasing"] = e.increasing;
          d["state"] = to_array(e.state_gcrf);
          d["mass"] = e.mass;
          occurred.append(d);
        }
        py::dict stats;
        stats["steps"] = r.statistics.steps;
        stats["rhs_evaluations"] = r.statistics.rhs_evaluations;
        stats["error_test_failures"] = r.statistics.error_test_failures;
        py::dict out;
        out["times"] = py::array_t<double>(static_cast<py::ssize_t>(r.times.size()), r.times.data());
        out["states"] = states;
        out["masses"] = py::array_t<double>(static_cast<py::ssize_t>(r.masses.size()), r.masses.data());
        out["events"] = occurred;
        out["statistics"] = stats;
        out["stopped_by_event"] = r.stopped_by_event;
        out["final_time"] = r.final_time;
        out["final_state"] = to_array(r.final_state_gcrf);
        out["force_model"] = model.description;
        return out;
      },
      py::arg("start"), py::arg("state"), py::arg("times"), py::kw_only(), py::arg("gravity") = "egm96",
      py::arg("degree") = 2, py::arg("order") = 0, py::arg("gravity_file") = "", py::arg("drag") = false, py::arg("atmosphere") = "exponential",
      py::arg("srp") = false, py::arg("shadow") = "conical", py::arg("third_bodies") = std::vector<std::string>{},
      py::arg("relativity") = false, py::arg("mass") = 100.0, py::arg("drag_area") = 1.0,
      py::arg("drag_coefficient") = 2.2, py::arg("srp_area") = 1.0, py::arg("reflectivity_coefficient") = 1.3,
      py::arg("equations") = "equinoctial", py::arg("position_tolerance") = 1e-5, py::arg("eop") = "default",
      py::arg("events") = py::list(), py::arg("space_weather") = nullptr,
      py::arg("solar_pressure") = constants::solar_pressure_1au, py::arg("shadow_earth_radius") = constants::earth_radius,
      py::arg("ephemeris") = "de421",
      "Numerical orbit propagation (CVODE Adams) from `start` (Epoch) and a GCRF state (6,) [m, m/s] over\n"
      "`times` (N,) [s since start, increasing]. Forces: gravity 'point_mass' | 'zonal' (degree 2..6) |\n"
      "'egm96' | 'jgm3' to degree/order, or the ICGEM .gfc file `gravity_file` to degree/order; drag (atmosphere: one of satforge.atmosphere.model_names, its\n"
      "indices from `space_weather`, a satforge.atmosphere.SpaceWeather, default the shipped file);\n"
      "srp (shadow 'none' |\n"
      "'cylindrical' | 'conical'; solar_pressure at 1 au [N/m^2], default 1361 W/m^2 / c; shadow_earth_radius [m],\n"
      "default 6378136.3, also that of the umbra/penumbra events); third_bodies ['sun', 'moon']; relativity;\n"
      "ephemeris of the Sun and Moon (third bodies, SRP, Harris-Priester drag, eclipse events): 'de421' (the\n"
      "shipped extract, 2000-2050), 'analytic' or the path of a JPL SPK file (e.g. a DE440 extract). Events: names\n"
      "'ascending_node', 'descending_node', 'node', 'periapsis', 'apoapsis', 'apsis', 'umbra', 'penumbra',\n"
      "('altitude', metres), EventSettings (heights, dates, manoeuvres, with direction and stop, checked\n"
      "as a case file's), or {'g': g(t_tai_seconds, state) -> float, 'direction': 'increasing' |\n"
      "'decreasing' | 'both', 'stop': bool, 'name': str}. Returns a dict: times, states (N, 6), masses,\n"
      "events [{name, t, epoch, increasing, state, mass}], statistics, stopped_by_event, final_time,\n"
      "final_state, force_model (a description per term). The GIL is released while integrating.");
}

}  // namespace satforge::python
