/// @file event_factory.cpp  Event settings -> orbit_event detectors (event_factory.hpp).
#include "satforge/propagation/event_factory.hpp"

#include <memory>

#include "satforge/core/errors.hpp"

namespace satforge {
namespace {

/// The Earth's Sun in GCRF [m] from the ephemeris the force models use.
std::function<vec3(const epoch&)> sun_of(const ephemeris_settings& ephemeris) {
  auto env = std::make_shared<environment_provider>(make_environment(eop_table{}, ephemeris));
  return [env](const epoch& t) {
    eval_context c;
    c.at = t;
    env->fill(c, needs_sun);
    return c.sun_gcrf;
  };
}

local_frame local_frame_of(manoeuvre_frame frame) {
  switch (frame) {
    case manoeuvre_frame::vnc: return local_frame::vnc;
    case manoeuvre_frame::lvlh: return local_frame::lvlh;
    case manoeuvre_frame::lvlh_ccsds: return local_frame::lvlh_ccsds;
    default: return local_frame::rsw;
  }
}

}  // namespace

std::vector<orbit_event> make_orbit_events(const std::vector<event_settings>& events, const epoch& start,
                                           const eop_table& eop, const ephemeris_settings& ephemeris,
                                           double shadow_earth_radius) {
  std::vector<orbit_event> out;
  std::function<vec3(const epoch&)> sun;  // built on first use (it loads the ephemeris)
  for (const event_settings& s : events) {
    const event_kind kind = s.kind();
    const event_direction direction = s.direction.value_or(event_direction::both);
    orbit_event e;
    switch (kind) {
      case event_kind::ascending_node: e = node_event(event_direction::increasing); break;
      case event_kind::descending_node: e = node_event(event_direction::decreasing); break;
      case event_kind::node: e = node_event(direction); break;
      case event_kind::periapsis: e = apsis_event(event_direction::increasing); break;
      case event_kind::apoapsis: e = apsis_event(event_direction::decreasing); break;
      case event_kind::apsis: e = apsis_event(direction); break;
      case event_kind::umbra:
      case event_kind::penumbra:
        if (!sun) sun = sun_of(ephemeris);
        e = eclipse_event(kind == event_kind::umbra, sun, direction, shadow_earth_radius);
        break;
      case event_kind::altitude: {
        const auto* a = std::get_if<altitude_event_settings>(&s.event);
        if (a == nullptr) throw invalid_input("event 'altitude' needs a height: expected {altitude: 150 km}");
        e = altitude_event(a->altitude, eop, direction);
        break;
      }
      case event_kind::date:
      case event_kind::manoeuvre: {
        const auto* d = std::get_if<date_event_settings>(&s.event);
        const auto* m = std::get_if<manoeuvre_event_settings>(&s.event);
        if (d == nullptr && m == nullptr) {
          throw invalid_input("event '" + std::string(to_string(kind)) + "' needs an instant: expected {date: <epoch>}, "
                              "{at: <time after the start>} or {manoeuvre: {at, delta_v, ...}}");
        }
        if (d != nullptr) {
          e = date_event(d->at.resolve(start));
        } else {
          e = impulsive_manoeuvre(m->at.resolve(start), m->delta_v, local_frame_of(m->frame),
                                  m->frame == manoeuvre_frame::gcrf, m->specific_impulse);
        }
        break;
      }
    }
    e.name = s.name.empty() ? default_event_name(s, start) : s.name;
    if (kind == event_kind::manoeuvre && s.stop) {
      // The burn resets the state; the stop at the same instant then ends with the new state.
      orbit_event stop = stop_on(date_event(std::get<manoeuvre_event_settings>(s.event).at.resolve(start)));
      stop.name = e.name + " (stop)";
      out.push_back(std::move(e));
      out.push_back(std::move(stop));
      continue;
    }
    out.push_back(s.stop ? stop_on(std::move(e)) : std::move(e));
  }
  return out;
}

}  // namespace satforge
