/// @file bind_events.cpp  Orbit-event settings for satforge._core (EventSettings): the same
/// settings a case file's `propagation.events:` gives, for propagate_numerical's `events`.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <variant>

#include "bindings.hpp"
#include "satforge/propagation/event_settings.hpp"

namespace satforge::python {
namespace {

std::optional<event_direction> direction_of(const std::optional<std::string>& name) {
  if (!name) return std::nullopt;
  return event_direction_names.parse(*name, "direction");
}

event_time time_of(const std::variant<epoch, double>& at) {
  if (const auto* t = std::get_if<epoch>(&at)) return {*t, 0.0};
  return {std::nullopt, std::get<double>(at)};
}

}  // namespace

void bind_events(py::module_& m) {
  py::class_<event_settings> e(m, "EventSettings", R"doc(One orbit event for propagate_numerical(events=[...]),
as a case file's propagation.events gives it (cases/README.md): a crossing (node, apsis,
umbra, penumbra), a geodetic height, an instant, or an impulsive manoeuvre. Every event may
stop the propagation (stop=True); crossings and heights may take a direction ('increasing',
'decreasing' or 'both'). Build one with the static constructors.)doc");
  e.def_static(
       "crossing",
       [](const std::string& kind, const std::optional<std::string>& direction, bool stop) {
         return event_settings::crossing(event_kind_names.parse(kind, "event"), direction_of(direction), stop);
       },
       py::arg("kind"), py::arg("direction") = py::none(), py::arg("stop") = false,
       "A crossing: kind one of 'ascending_node', 'descending_node', 'node', 'periapsis', 'apoapsis', 'apsis', "
       "'umbra', 'penumbra' (decreasing = entry into the shadow).")
      .def_static(
          "altitude",
          [](double altitude, const std::optional<std::string>& direction, bool stop) {
            return event_settings::altitude_crossing(altitude, direction_of(direction), stop);
          },
          py::arg("altitude"), py::arg("direction") = py::none(), py::arg("stop") = false,
          "A geodetic height (WGS-84) crossed [m]; direction 'decreasing' = descent through it.")
      .def_static(
          "date", [](const std::variant<epoch, double>& at, bool stop) { return event_settings::at(time_of(at), stop); },
          py::arg("at"), py::arg("stop") = false, "An instant: an Epoch, or seconds after the start.")
      .def_static(
          "manoeuvre",
          [](const std::variant<epoch, double>& at, const vec3& delta_v, const std::string& frame, double isp,
             bool stop) {
            return event_settings::impulse(time_of(at), delta_v, manoeuvre_frame_names.parse(frame, "frame"), isp,
                                           stop);
          },
          py::arg("at"), py::arg("delta_v"), py::arg("frame") = "rsw", py::arg("isp") = 0.0, py::arg("stop") = false,
          "An impulsive manoeuvre at `at` (an Epoch, or seconds after the start): delta_v (3,) [m/s] in frame "
          "'rsw' (radial, along-track, cross-track), 'vnc', 'lvlh', 'lvlh_ccsds' or 'gcrf'; the mass reduced by "
          "the rocket equation with isp [s] (0: no mass change). With stop=True the propagation ends just "
          "after the burn.")
      .def_property_readonly(
          "kind", [](const event_settings& s) { return std::string(to_string(s.kind())); },
          "The event's kind ('ascending_node', ..., 'altitude', 'date', 'manoeuvre').")
      .def_property_readonly(
          "direction",
          [](const event_settings& s) {
            return s.direction ? std::optional<std::string>(std::string(to_string(*s.direction))) : std::nullopt;
          },
          "The crossing direction, or None (both).")
      .def_readwrite("stop", &event_settings::stop, "Whether the propagation ends at the event.")
      .def_readwrite("name", &event_settings::name, "The name in results ('' for the default name).")
      .def("__repr__", [](const event_settings& s) {
        return "EventSettings(" + std::string(to_string(s.kind())) +
               (s.direction ? ", direction=" + std::string(to_string(*s.direction)) : std::string()) +
               (s.stop ? ", stop=True" : "") + ")";
      });
}

}  // namespace satforge::python
