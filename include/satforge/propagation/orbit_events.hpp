#pragma once
/// @file orbit_events.hpp  The usual orbit events as orbit_event detectors (Orekit's
/// NodeDetector, ApsideDetector, AltitudeDetector, EclipseDetector, DateDetector and an
/// ImpulseManeuver), each with a g function continuous across the crossing it detects.
#include <functional>
#include <memory>

#include "satforge/core/constants.hpp"
#include "satforge/frames/earth_orientation_cache.hpp"
#include "satforge/frames/local_orbital.hpp"
#include "satforge/propagation/numerical_propagator.hpp"

namespace satforge {

/// Node crossings of the GCRF equator: g = z_gcrf (increasing = ascending node).
orbit_event node_event(event_direction direction = event_direction::both);

/// Apsides: g = r . v (increasing = periapsis, decreasing = apoapsis).
orbit_event apsis_event(event_direction direction = event_direction::both);

/// Geodetic height (WGS-84) crossing `height` [m]: g = h - height (decreasing = descent through
/// it). Uses its own interpolated Earth orientation over `eop`.
orbit_event altitude_event(double height, const eop_table& eop = {}, event_direction direction = event_direction::both);

/// Eclipse by the Earth, a sphere of `earth_radius` [m] (default constants::earth_radius,
/// 6378136.3 m; Orekit's default sphere is 6378137 m, which moves LEO eclipse times by ~0.2 ms;
/// use the SRP term's radius, srp_settings::earth_radius, so that the events and the shadow of
/// the force model agree): umbra (g = umbra_g) or penumbra (g = penumbra_g, bodies/shadow.hpp);
/// decreasing = entry, increasing = exit. `sun` gives the geocentric Sun in GCRF [m].
orbit_event eclipse_event(bool umbra, std::function<vec3(const epoch&)> sun,
                          event_direction direction = event_direction::both,
                          double earth_radius = constants::earth_radius);

/// An instant: g = t - at [s].
orbit_event date_event(const epoch& at);

/// An impulsive manoeuvre at an instant: delta_v [m/s] in `frame` (or GCRF if `inertial`) added
/// to the velocity, mass reduced by the rocket equation with `specific_impulse` [s] (0: no mass
/// change).
orbit_event impulsive_manoeuvre(const epoch& at, const vec3& delta_v, local_frame frame = local_frame::vnc,
                                bool inertial = false, double specific_impulse = 0.0);

/// The orbit event that stops the propagation when `event` occurs.
orbit_event stop_on(orbit_event event);

}  // namespace satforge
