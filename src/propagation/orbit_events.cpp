/// @file orbit_events.cpp  The usual orbit events (orbit_events.hpp).
#include "satforge/propagation/orbit_events.hpp"

#include <cmath>

#include "satforge/bodies/shadow.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/frames/geodetic.hpp"

namespace satforge {

orbit_event node_event(event_direction direction) {
  orbit_event e;
  e.name = direction == event_direction::increasing ? "ascending node"
           : direction == event_direction::decreasing ? "descending node" : "node";
  e.direction = direction;
  e.g = [](const epoch&, const cartesian_state& s, double) { return s.r.z(); };
  return e;
}

orbit_event apsis_event(event_direction direction) {
  orbit_event e;
  e.name = direction == event_direction::increasing ? "periapsis"
           : direction == event_direction::decreasing ? "apoapsis" : "apsis";
  e.direction = direction;
  e.g = [](const epoch&, const cartesian_state& s, double) { return s.r.dot(s.v); };
  return e;
}

orbit_event altitude_event(double height, const eop_table& eop, event_direction direction) {
  orbit_event e;
  e.name = "altitude " + std::to_string(height / 1000.0) + " km";
  e.direction = direction;
  auto orientation = std::make_shared<earth_orientation_cache>(eop);
  e.g = [orientation, height](const epoch& t, const cartesian_state& s, double) {
    return itrf_to_geodetic(orientation->gcrf_to_itrf(t) * s.r).height - height;
  };
  return e;
}

orbit_event eclipse_event(bool umbra, std::function<vec3(const epoch&)> sun, event_direction direction,
                          double earth_radius) {
  if (!(earth_radius > 0.0) || !std::isfinite(earth_radius)) {
    throw invalid_input("eclipse event: earth_radius " + std::to_string(earth_radius) + " m: expected a radius > 0");
  }
  orbit_event e;
  e.name = umbra ? "umbra" : "penumbra";
  e.direction = direction;
  e.g = [umbra, sun = std::move(sun), earth_radius](const epoch& t, const cartesian_state& s, double) {
    const vec3 r_sun = sun(t);
    return umbra ? umbra_g(s.r, r_sun, earth_radius) : penumbra_g(s.r, r_sun, earth_radius);
  };
  return e;
}

orbit_event date_event(const epoch& at) {
  orbit_event e;
  e.name = "date " + at.to_iso8601();
  e.direction = event_direction::increasing;
  e.g = [at](const epoch& t, const cartesian_state&, double) { return t - at; };
  return e;
}

orbit_event impulsive_manoeuvre(const epoch& at, const vec3& delta_v, local_frame frame, bool inertial,
                                double specific_impulse) {
  orbit_event e = date_event(at);
  e.name = "impulsive manoeuvre " + at.to_iso8601();
  e.direction = event_direction::both;
  e.handler = [delta_v, frame, inertial, specific_impulse](const epoch&, cartesian_state& s, double& mass, bool) {
    const vec3 dv = inertial ? delta_v : vec3(inertial_to_local_matrix(frame, s).transpose() * delta_v);
    s.v += dv;
    if (specific_impulse > 0.0) mass *= std::exp(-dv.norm() / (constants::standard_gravity * specific_impulse));
    return event_action::reset_state;
  };
  return e;
}

orbit_event stop_on(orbit_event event) {
  event.handler = [](const epoch&, cartesian_state&, double&, bool) { return event_action::stop; };
  return event;
}

}  // namespace satforge
