#pragma once
/// @file event_factory.hpp  Event settings -> orbit_event detectors (orbit_events.hpp): the one
/// factory the case runner and the Python bindings use (DESIGN.md, "settings -> factory ->
/// models").
#include <vector>

#include "satforge/bodies/ephemeris_settings.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/propagation/event_settings.hpp"
#include "satforge/propagation/orbit_events.hpp"
#include "satforge/time/eop.hpp"

namespace satforge {

/// The detectors of `events` for a propagation from `start` (instants resolved against it),
/// in the same order. Heights are geodetic (WGS-84) in the ITRF of `eop` (empty: zero EOP);
/// the umbra and penumbra use the Sun of `ephemeris` (the force model's: forces.ephemeris) and a
/// spherical Earth of `shadow_earth_radius` [m] (forces.srp.earth_radius), as the SRP term does.
/// Each detector is named event_settings::name, or default_event_name when that is empty. A
/// manoeuvre with `stop` gives two detectors at its instant, the burn and then a stop named
/// "<name> (stop)", so that the propagation ends with the state after the burn.
/// The settings are not checked here (validate_event does that); a crossing of a kind that
/// needs parameters throws invalid_input.
std::vector<orbit_event> make_orbit_events(const std::vector<event_settings>& events, const epoch& start,
                                           const eop_table& eop = {}, const ephemeris_settings& ephemeris = {},
                                           double shadow_earth_radius = constants::earth_radius);

}  // namespace satforge
