/// @file propagate_analysis.cpp  The `propagate` analysis (see propagate_analysis.hpp).
#include "satforge/analyses/propagate_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "satforge/analyses/case_trajectory.hpp"
#include "satforge/analyses/event_table.hpp"
#include "settings_checks.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/elements/keplerian.hpp"
#include "satforge/frames/geodetic.hpp"
#include "satforge/frames/transforms.hpp"

namespace satforge {
namespace {

constexpr double km = 1e3;

report_table state_table(frame_id frame, const trajectory& orbit, const std::vector<double>& times, const eop_table& eop) {
  report_table table;
  table.name = "state_" + std::string(to_string(frame));
  table.title = "State in " + std::string(to_string(frame));
  table.columns = {{"time", "s"}, {"epoch (UTC)", ""}, {"x", "km"}, {"y", "km"}, {"z", "km"},
                   {"vx", "km/s"}, {"vy", "km/s"}, {"vz", "km/s"}};
  for (std::size_t k = 0; k < times.size(); ++k) {
    const cartesian_state s = frame == frame_id::gcrf
                                  ? orbit.states_gcrf[k]
                                  : transform(orbit.states_gcrf[k], frame_id::gcrf, frame, orbit.epochs[k], eop.at_or_zero(orbit.epochs[k]));
    table.rows.push_back({times[k], orbit.epochs[k].to_iso8601(time_scale::utc, 3), s.r.x() / km,
                          s.r.y() / km, s.r.z() / km, s.v.x() / km, s.v.y() / km, s.v.z() / km});
  }
  return table;
}

}  // namespace

void analysis_entry<propagate_analysis_settings>::validate(const propagate_analysis_settings& p, const analysis_check& c) {
  using settings_checks::fail;
  const std::string frames_key = c.key + ".frames";
  if (p.frames.empty()) fail(c.where, frames_key, "[]", "is empty", "at least one frame");
  for (std::size_t i = 0; i < p.frames.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (p.frames[i] == p.frames[j]) {
        fail(c.where, frames_key + "[" + std::to_string(i) + "]", std::string(to_string(p.frames[i])),
             "repeats frames[" + std::to_string(j) + "]", "each frame at most once");
      }
    }
  }
}

void analysis_entry<propagate_analysis_settings>::request(const propagate_analysis_settings&, const case_settings& c,
                                                          std::vector<double>& times) {
  const std::vector<double> grid = output_grid(c.propagation.duration, c.propagation.step);
  times.insert(times.end(), grid.begin(), grid.end());
}

report_section analysis_entry<propagate_analysis_settings>::run(const propagate_analysis_settings& analysis,
                                                               analysis_context& context) {
  const case_settings& settings = context.settings();
  const propagation_settings& prop = settings.propagation;
  const double gm = settings.orbit.gm;
  const case_trajectory& path = context.trajectory();
  const eop_table& eop = context.eop();
  const propagator_description& described = path.description();
  std::string end_note;
  trajectory orbit = path.sample(output_grid(prop.duration, prop.step), &end_note);
  const std::vector<double>& times = orbit.times;
  const cartesian_state initial = path.propagator().initial_state();

  report_section section;
  section.title = "Propagation (" + described.title + ")";
  section.scalars = described.scalars;
  section.notes = described.notes;
  if (!path.propagator().analytic()) {
    const propagated_samples& run = path.integrated();
    section.scalars.push_back({"integrator steps", static_cast<double>(run.statistics.steps), "", ""});
    section.scalars.push_back({"right-hand-side evaluations", static_cast<double>(run.statistics.rhs_evaluations), "", ""});
    section.scalars.push_back({"final mass", run.final_mass, "kg", ""});
    if (run.stopped_by_event && !orbit.times.empty()) {
      // The tables end at the stop: its final state is the last row (after a burn at the same instant).
      if (run.final_time > orbit.times.back()) {
        orbit.times.push_back(run.final_time);
        orbit.epochs.push_back(settings.start + run.final_time);
        orbit.states_gcrf.push_back(run.final_state_gcrf);
      }
      orbit.states_gcrf.back() = run.final_state_gcrf;
      end_note.clear();  // the stop is the outcome (add_event_outcome), not a truncation
    }
    if (!prop.events.empty()) {
      add_event_outcome(section, run.events);
      section.tables.push_back(event_table(run.events, eop));
    }
  }
  if (!end_note.empty()) section.notes.push_back(end_note + "; the tables end at the last valid time.");
  if (orbit.states_gcrf.empty()) {
    throw invalid_input(settings.orbit.where.describe() + ": orbit: the propagation has no state at the start " +
                        settings.start.to_iso8601(time_scale::utc, 3) + " (" + end_note + ")");
  }
  section.scalars.push_back({"start epoch", settings.start.to_iso8601(time_scale::utc, 3), "", ""});
  section.scalars.push_back({"duration", prop.duration, "s", ""});
  section.scalars.push_back({"output step", prop.step, "s", ""});
  section.scalars.push_back({"central body GM", gm / 1e9, "km^3/s^2", ""});

  // Conservation along the grid: the analytic propagator should keep both to round-off.
  const double energy0 = specific_energy(initial, gm);
  const vec3 h0 = initial.r.cross(initial.v);
  double energy_drift = 0.0, momentum_drift = 0.0;
  for (const cartesian_state& s : orbit.states_gcrf) {
    energy_drift = std::max(energy_drift, std::abs(specific_energy(s, gm) - energy0) / std::abs(energy0));
    momentum_drift = std::max(momentum_drift, (s.r.cross(s.v) - h0).norm() / h0.norm());
  }

  const keplerian_elements el = cartesian_to_keplerian(initial, gm);
  const double a = el.semi_major_axis();
  section.scalars.push_back({"semi-major axis", a / km, "km", "osculating, GCRF, at the start epoch"});
  section.scalars.push_back({"semi-latus rectum", el.semi_latus_rectum / km, "km", ""});
  section.scalars.push_back({"eccentricity", el.eccentricity, "", ""});
  section.scalars.push_back({"inclination", el.inclination / deg, "deg", ""});
  section.scalars.push_back({"RAAN", el.raan / deg, "deg", ""});
  section.scalars.push_back({"argument of periapsis", el.argument_of_periapsis / deg, "deg", ""});
  section.scalars.push_back({"true anomaly", el.true_anomaly / deg, "deg", ""});
  section.scalars.push_back({"periapsis altitude", (periapsis_radius(el) - constants::earth_radius) / km, "km",
                             "above the EGM96 reference radius 6378.1363 km"});
  if (el.eccentricity < 1.0) {
    section.scalars.push_back({"apoapsis altitude", (apoapsis_radius(el) - constants::earth_radius) / km, "km", ""});
    section.scalars.push_back({"orbital period", orbital_period(el, gm) / 60.0, "min", ""});
  }
  section.scalars.push_back({"specific orbital energy", energy0 / 1e6, "km^2/s^2", ""});
  if (prop.propagator == propagator_kind::kepler) {  // two-body invariants: constant to round-off
    section.scalars.push_back({"max relative energy drift", energy_drift, "", "over the output grid"});
    section.scalars.push_back({"max relative angular momentum drift", momentum_drift, "", "over the output grid"});
  }
  section.scalars.push_back({"output rows", static_cast<double>(times.size()), "", ""});

  for (frame_id frame : analysis.frames) section.tables.push_back(state_table(frame, orbit, times, eop));

  const bool needs_itrf = analysis.geodetic ||
                          std::find(analysis.frames.begin(), analysis.frames.end(), frame_id::itrf) != analysis.frames.end();
  if (analysis.geodetic) {
    report_table geo;
    geo.name = "geodetic";
    geo.title = "Geodetic coordinates (WGS-84)";
    geo.columns = {{"time", "s"}, {"latitude", "deg"}, {"longitude", "deg"}, {"height", "km"}};
    for (std::size_t k = 0; k < times.size(); ++k) {
      const cartesian_state s_itrf = transform(orbit.states_gcrf[k], frame_id::gcrf, frame_id::itrf, orbit.epochs[k], eop.at_or_zero(orbit.epochs[k]));
      const geodetic_coordinates g = itrf_to_geodetic(s_itrf.r);
      geo.rows.push_back({times[k], g.latitude / deg, g.longitude / deg, g.height / km});
    }
    section.tables.push_back(std::move(geo));
  }
  if (needs_itrf) {
    section.notes.push_back(eop.empty() ? "ITRF with zero Earth orientation parameters (UT1 = UTC, no polar motion, no CIP offsets)."
                                        : "ITRF with the Earth orientation parameters of " + eop.source() + ".");
  }
  if (analysis.elements) {
    report_table elements;
    elements.name = "elements";
    elements.title = "Osculating Keplerian elements (GCRF)";
    elements.columns = {{"time", "s"}, {"semi-major axis", "km"}, {"eccentricity", ""}, {"inclination", "deg"},
                        {"RAAN", "deg"}, {"argument of periapsis", "deg"}, {"true anomaly", "deg"}};
    for (std::size_t k = 0; k < times.size(); ++k) {
      const keplerian_elements e = cartesian_to_keplerian(orbit.states_gcrf[k], gm);
      elements.rows.push_back({times[k], e.semi_major_axis() / km, e.eccentricity, e.inclination / deg,
                               e.raan / deg, e.argument_of_periapsis / deg, e.true_anomaly / deg});
    }
    section.tables.push_back(std::move(elements));
  }
  return section;
}

}  // namespace satforge
