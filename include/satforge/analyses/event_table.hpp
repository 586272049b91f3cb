#pragma once
/// @file event_table.hpp  The report of a numerical propagation's events: the `events` table
/// and the outcome (whether an event stopped the propagation, and when).
#include <vector>

#include "satforge/analyses/report.hpp"
#include "satforge/propagation/numerical_propagator.hpp"
#include "satforge/time/eop.hpp"

namespace satforge {

/// The table `events`, one row per occurrence in time order: time [s since the start], epoch
/// (UTC), event name, crossing (increasing / decreasing g, e.g. decreasing = entry into a
/// shadow or descent through a height), geodetic height [km], latitude and longitude [deg]
/// (WGS-84, ITRF with `eop`; empty: zero EOP), radius [km], speed [km/s] (GCRF) and mass [kg],
/// all of the state at the event (before a manoeuvre's burn).
report_table event_table(const std::vector<orbit_event_occurrence>& events, const eop_table& eop);

/// Appends to `section` the outcome of a propagation with `events` (those that occurred, in
/// order): "events" (how many), "stopped by event" (the name of the occurrence whose action was
/// stop, or "no") and, when one stopped it, "stop epoch" (UTC) and "stop time" [s since the start].
void add_event_outcome(report_section& section, const std::vector<orbit_event_occurrence>& events);

}  // namespace satforge
