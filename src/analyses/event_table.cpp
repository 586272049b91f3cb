/// @file event_table.cpp  The `events` table and the stop outcome (event_table.hpp).
#include "satforge/analyses/event_table.hpp"

#include "satforge/core/math.hpp"
#include "satforge/frames/geodetic.hpp"
#include "satforge/frames/transforms.hpp"

namespace satforge {

report_table event_table(const std::vector<orbit_event_occurrence>& events, const eop_table& eop) {
  constexpr double km = 1e3;
  report_table table;
  table.name = "events";
  table.title = "Events";
  table.columns = {{"time", "s"},     {"epoch (UTC)", ""},   {"event", ""},  {"crossing", ""},
                   {"altitude", "km"}, {"latitude", "deg"}, {"longitude", "deg"}, {"radius", "km"},
                   {"speed", "km/s"},  {"mass", "kg"}};
  for (const orbit_event_occurrence& e : events) {
    const cartesian_state s_itrf = transform(e.state_gcrf, frame_id::gcrf, frame_id::itrf, e.at,
                                             eop.at_or_zero(e.at));
    const geodetic_coordinates g = itrf_to_geodetic(s_itrf.r);
    table.rows.push_back({e.t, e.at.to_iso8601(time_scale::utc, 3), e.name,
                          std::string(e.increasing ? "increasing" : "decreasing"), g.height / km, g.latitude / deg,
                          g.longitude / deg, e.state_gcrf.r.norm() / km, e.state_gcrf.v.norm() / km, e.mass});
  }
  return table;
}

void add_event_outcome(report_section& section, const std::vector<orbit_event_occurrence>& events) {
  section.scalars.push_back({"events", static_cast<double>(events.size()), "", "occurrences (table events)"});
  const orbit_event_occurrence* stop = nullptr;
  for (const orbit_event_occurrence& e : events)
    if (e.action == event_action::stop && stop == nullptr) stop = &e;
  if (stop == nullptr) {
    section.scalars.push_back({"stopped by event", std::string("no"), "", ""});
    return;
  }
  section.scalars.push_back({"stopped by event", stop->name, "", "the propagation ends at the event"});
  section.scalars.push_back({"stop epoch", stop->at.to_iso8601(time_scale::utc, 3), "", "UTC"});
  section.scalars.push_back({"stop time", stop->t, "s", "since the start"});
}

}  // namespace satforge
