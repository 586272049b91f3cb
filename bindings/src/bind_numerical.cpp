/// @file bind_numerical.cpp  Numerical orbit propagation for satforge._core: numpy in, numpy
/// out, the GIL released while integrating (and taken back only inside Python event functions).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "space_weather_source.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/forces/force_factory.hpp"
#include "satforge/propagation/orbit_events.hpp"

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

event_direction direction_named(const std::string& name) {
  if (name == "increasing") return event_direction::increasing;
  if (name == "decreasing") return event_direction::decreasing;
  if (name == "both") return event_direction::both;
  throw invalid_input("event direction '" + name + "': expected increasing, decreasing or both");
}

/// One event from Python: a name, ("altitude", metres), or {"g": callable, "direction": ...,
/// "stop": bool, "name": str}.
orbit_event event_from(const py::handle& item, const eop_table& eop) {
  if (py::isinstance<py::str>(item)) {
    const std::string name = item.cast<std::string>();
    if (name == "ascending_node") return node_event(event_direction::increasing);
    if (name == "descending_node") return node_event(event_direction::decreasing);
    if (name == "node") return node_event();
    if (name == "periapsis") return apsis_event(event_direction::increasing);
    if (name == "apoapsis") return apsis_event(event_direction::decreasing);
    if (name == "umbra" || name == "penumbra") {
      auto env = std::make_shared<environment_provider>(make_environment(eop));
      return eclipse_event(name == "umbra", [env](const epoch& t) {
        eval_context c;
        c.at = t;
        env->fill(c, needs_sun);
        return c.sun_gcrf;
      });
    }
    throw invalid_input("event '" + name + "': expected ascending_node, descending_node, node, periapsis, apoapsis, "
                        "umbra, penumbra, ('altitude', metres) or a dict with a 'g' callable");
  }
  if (py::isinstance<py::tuple>(item)) {
    const py::tuple t = item.cast<py::tuple>();
    if (t.size() == 2 && t[0].cast<std::string>() == "altitude") return altitude_event(t[1].cast<double>(), eop);
    throw invalid_input("event tuple: expected ('altitude', metres)");
  }
  if (py::isinstance<py::dict>(item)) {
    const py::dict d = item.cast<py::dict>();
    if (!d.contains("g")) throw invalid_input("event dict: needs a 'g' callable g(t_seconds, state) -> float");
    orbit_event e;
    e.name = d.contains("name") ? d["name"].cast<std::string>() : "user event";
    e.direction = d.contains("direction") ? direction_named(d["direction"].cast<std::string>()) : event_direction::both;
    auto g = std::make_shared<py::object>(d["g"]);
    e.g = [g](const epoch& t, const cartesian_state& s, double) {
      py::gil_scoped_acquire acquire;
      return (*g)(t.tai_seconds(), to_array(s)).cast<double>();
    };
    if (d.contains("stop") && d["stop"].cast<bool>()) e = stop_on(e);
    return e;
  }
  throw invalid_input("event: expected a name, ('altitude', metres) or a dict with a 'g' callable");
}

}  // namespace

void bind_numerical(py::module_& m) {
  m.def(
      "propagate_numerical",
      [](const epoch& start, const py::array_t<double, py::array::c_style | py::array::forcecast>& state,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& times, const std::string& gravity, int degree,
         int order, bool drag, const std::string& atmosphere, bool srp, const std::string& shadow,
         const std::vector<std::string>& third_bodies, bool relativity, double mass, double drag_area,
         double drag_coefficient, double srp_area, double reflectivity_coefficient, const std::string& equations,
         double position_tolerance, const std::string& eop_choice, const py::list& events,
         const std::shared_ptr<space_weather_source>& space_weather) {
        force_settings fs;
        fs.gravity = {gravity, degree, order};
        fs.drag.enabled = drag;
        fs.srp.enabled = srp;
        fs.srp.shadow = shadow;
        fs.third_bodies = third_bodies;
        fs.relativity = relativity;
        spacecraft_settings sc{mass, drag_area, drag_coefficient, srp_area, reflectivity_coefficient};
        atmosphere_settings air;
        air.model = atmosphere;
        const built_force_model model =
            make_force_model(fs, sc, air, space_weather ? space_weather->settings : space_weather_settings{});
        numerical_propagator_settings ns;
        ns.form = equations_form_names.parse(equations, "equations");
        ns.position_tolerance = position_tolerance;
        ns.central_gm = model.central_gm;
        const eop_table eop = eop_settings::parse(eop_choice).load();
        const environment_provider env = make_environment(eop);
        std::vector<orbit_event> detectors;
        for (const py::handle& e : events) detectors.push_back(event_from(e, eop));
        if (times.ndim() != 1) throw invalid_input("times: expected a 1-D array of seconds since the start");
        const std::vector<double> grid(times.data(), times.data() + times.shape(0));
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
      py::arg("degree") = 2, py::arg("order") = 0, py::arg("drag") = false, py::arg("atmosphere") = "exponential",
      py::arg("srp") = false, py::arg("shadow") = "conical", py::arg("third_bodies") = std::vector<std::string>{},
      py::arg("relativity") = false, py::arg("mass") = 100.0, py::arg("drag_area") = 1.0,
      py::arg("drag_coefficient") = 2.2, py::arg("srp_area") = 1.0, py::arg("reflectivity_coefficient") = 1.3,
      py::arg("equations") = "equinoctial", py::arg("position_tolerance") = 1e-5, py::arg("eop") = "default",
      py::arg("events") = py::list(), py::arg("space_weather") = nullptr,
      "Numerical orbit propagation (CVODE Adams) from `start` (Epoch) and a GCRF state (6,) [m, m/s] over\n"
      "`times` (N,) [s since start, increasing]. Forces: gravity 'point_mass' | 'zonal' (degree 2..6) |\n"
      "'egm96' | 'jgm3' to degree/order; drag (atmosphere: one of satforge.atmosphere.model_names, its\n"
      "indices from `space_weather`, a satforge.atmosphere.SpaceWeather, default the shipped file);\n"
      "srp (shadow 'none' |\n"
      "'cylindrical' | 'conical'); third_bodies ['sun', 'moon'] (JPL DE421); relativity. Events: names\n"
      "'ascending_node', 'descending_node', 'node', 'periapsis', 'apoapsis', 'umbra', 'penumbra',\n"
      "('altitude', metres), or {'g': g(t_tai_seconds, state) -> float, 'direction': 'increasing' |\n"
      "'decreasing' | 'both', 'stop': bool, 'name': str}. Returns a dict: times, states (N, 6), masses,\n"
      "events [{name, t, epoch, increasing, state, mass}], statistics, stopped_by_event, final_time,\n"
      "final_state, force_model (a description per term). The GIL is released while integrating.");
}

}  // namespace satforge::python
