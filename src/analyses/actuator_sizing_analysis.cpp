/// @file actuator_sizing_analysis.cpp  The `actuator_sizing` analysis (actuator_sizing_analysis.hpp).
#include "satforge/analyses/actuator_sizing_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "satforge/actuators/detumbling.hpp"
#include "satforge/actuators/magnetorquer_sizing.hpp"
#include "satforge/actuators/reaction_wheel_sizing.hpp"
#include "../core/number_text.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"

#include "settings_checks.hpp"

namespace satforge {
namespace {

const auto g4 = text_detail::significant_digits<4>;

std::string joined(const std::vector<disturbance_torque>& torques) {
  std::string s;
  for (const disturbance_torque t : torques) s += (s.empty() ? "" : " + ") + std::string(to_string(t));
  return s.empty() ? "none" : s;
}

report_value given_or_dash(double x) { return x > 0.0 ? report_value(x) : report_value(std::string("-")); }

}  // namespace

report_section analysis_entry<actuator_sizing_settings>::run(const actuator_sizing_settings& analysis,
                                                             analysis_context& context) {
  if (!context.torques) {
    throw invalid_input("actuator_sizing: no disturbance_torques result to size from: expected a disturbance_torques "
                        "analysis before actuator_sizing");
  }
  const disturbance_torque_result& t = *context.torques;
  report_section section;
  section.title = "Actuator sizing";
  const char axis_name = "xyz"[analysis.wheel_axis];

  double wheel_torque = 0.0, secular = 0.0, cyclic = 0.0, torquer_torque = 0.0;
  if (t.worst_case) {
    for (const disturbance_torque n : analysis.wheel_torques) wheel_torque += t.worst_case->line(n).torque;
    for (const disturbance_torque n : analysis.magnetorquer_torques) torquer_torque += t.worst_case->line(n).torque;
    secular = wheel_torque;
    section.notes.push_back("From the worst-case budget: the wheel counters " + joined(analysis.wheel_torques) +
                            " as a constant (secular) torque, as the IAC 2004 paper's eq. 15 does; the magnetorquers of "
                            "the axes without a wheel counter " + joined(analysis.magnetorquer_torques) + ".");
  } else {
    const torque_statistics& s = *t.total;
    const int k = analysis.wheel_axis;
    wheel_torque = s.max_abs(k);
    secular = std::abs(s.secular_torque(k));
    cyclic = s.cyclic_momentum(k);
    for (int i = 0; i < 3; ++i) {
      if (i != k) torquer_torque = std::max(torquer_torque, s.max_abs(i));
    }
    section.notes.push_back(std::string("From the time history: the wheel on body ") + axis_name +
                            " counters the total torque's peak on that axis, its secular part fills the wheel and its "
                            "cyclic part comes and goes; the magnetorquers counter the larger peak of the other axes.");
  }

  wheel_sizing_inputs w;
  w.disturbance_torque = wheel_torque;
  w.secular_torque = secular;
  w.cyclic_momentum = cyclic;
  w.orbit_period = t.orbit_period;
  w.momentum_capacity = analysis.wheel_momentum;
  w.torque_margin = analysis.torque_margin;
  w.momentum_margin = analysis.momentum_margin;
  const wheel_sizing wheel = size_reaction_wheel(w);
  const double unloading_time = analysis.unloading_time > 0.0 ? analysis.unloading_time : analysis.unloading_orbits * t.orbit_period;

  section.scalars.push_back({"wheel axis", std::string(1, axis_name), "", ""});
  const std::string wheel_source = t.worst_case ? joined(analysis.wheel_torques)
                                               : std::string("peak of the total torque on ") + axis_name;
  const std::string torquer_source = t.worst_case ? joined(analysis.magnetorquer_torques)
                                                 : std::string("peak of the total torque on the other axes");
  section.scalars.push_back({"wheel disturbance torque", wheel_torque, "N m", wheel_source});
  section.scalars.push_back({"wheel required torque", wheel.required_torque, "N m", "margin " + g4(analysis.torque_margin)});
  section.scalars.push_back({"wheel secular momentum per orbit", wheel.secular_momentum_per_orbit, "N m s", ""});
  section.scalars.push_back({"wheel cyclic momentum", cyclic, "N m s", "half peak-to-peak"});
  section.scalars.push_back({"wheel momentum capacity", analysis.wheel_momentum, "N m s", "as given"});
  section.scalars.push_back({"wheel time to saturation", wheel.time_to_saturation / 3600.0, "h",
                             "(capacity - cyclic) / secular torque (IAC 2004 eq. 15)"});
  section.scalars.push_back({"wheel orbits to saturation", wheel.orbits_to_saturation, "", ""});
  section.scalars.push_back({"unloading time", unloading_time / 3600.0, "h",
                             analysis.unloading_time > 0.0 ? std::string("as given")
                                                           : g4(analysis.unloading_orbits) + " orbits"});
  section.scalars.push_back({"orbit field min (model)", t.field_min, "T", "IGRF-14 on the evaluated orbit"});
  if (analysis.field_min > 0.0) section.scalars.push_back({"field min (given)", analysis.field_min, "T", "as given"});

  report_table table;
  table.name = "actuator_sizing";
  table.title = "Actuator sizing";
  table.columns = {{"quantity", ""}, {"B_min", "T"}, {"required", ""}, {"selected", ""}, {"unit", ""}};
  table.rows.push_back({std::string("wheel torque (") + axis_name + ")", std::string("-"), wheel.required_torque,
                        given_or_dash(analysis.wheel_max_torque), std::string("N m")});
  table.rows.push_back({std::string("wheel momentum per orbit"), std::string("-"), wheel.required_momentum_per_orbit,
                        analysis.wheel_momentum, std::string("N m s")});
  table.rows.push_back({std::string("time to saturation"), std::string("-"), wheel.time_to_saturation / 3600.0,
                        std::string("-"), std::string("h")});

  // The model's B_min first, then a given one.
  std::vector<std::pair<std::string, double>> fields{{"model", t.field_min}};
  if (analysis.field_min > 0.0) fields.emplace_back("given", analysis.field_min);
  double unloading_dipole_model = 0.0;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const auto& [label, b] = fields[k];
    const unloading_sizing u = size_momentum_unloading(analysis.wheel_momentum, unloading_time, wheel_torque, b,
                                                       analysis.dipole_margin);
    const double torquer = magnetorquer_dipole(torquer_torque, b, analysis.dipole_margin);
    if (k == 0) unloading_dipole_model = u.dipole;
    const std::string note = "B_min " + g4(b) + " T (" + label + ")";
    section.scalars.push_back({"unloading torque", u.unloading_torque, "N m", "capacity / unloading time (eq. 19)",
                               "unloading_torque_" + label});
    section.scalars.push_back({"unloading dipole (" + label + " B_min)", u.dipole, "A m^2",
                               "(disturbance + unloading torque) / B_min (eq. 20), " + note,
                               "unloading_dipole_" + label});
    section.scalars.push_back({"magnetorquer dipole, axes without a wheel (" + label + " B_min)", torquer, "A m^2",
                               "(" + torquer_source + ") / B_min (eq. 18), " + note, "magnetorquer_dipole_" + label});
    table.rows.push_back({"unloading dipole (" + label + ")", b, u.dipole, given_or_dash(analysis.magnetorquer_dipole),
                          std::string("A m^2")});
    table.rows.push_back({"dipole for the axes without a wheel (" + label + ")", b, torquer,
                          given_or_dash(analysis.magnetorquer_dipole), std::string("A m^2")});
  }
  table.rows.insert(table.rows.begin() + 3, {std::string("unloading torque"), std::string("-"),
                                             analysis.wheel_momentum / unloading_time, std::string("-"), std::string("N m")});

  // B-dot detumbling with the selected torquer (or the unloading dipole) in the weakest field.
  const double dipole = analysis.magnetorquer_dipole > 0.0 ? analysis.magnetorquer_dipole : unloading_dipole_model;
  if (dipole > 0.0 && analysis.initial_rate > 0.0) {
    const double inertia = t.mass.principal_moments.maxCoeff();
    const double time = bdot_detumbling_time(inertia, analysis.initial_rate, analysis.final_rate, dipole, t.field_min);
    section.scalars.push_back({"detumbling time", time / 60.0, "min",
                               "B-dot, saturated " + g4(dipole) + " A m^2, J_max " + g4(inertia) + " kg m^2, " +
                                   g4(analysis.initial_rate / deg) + " -> " + g4(analysis.final_rate / deg) +
                                   " deg/s in B_min " + g4(t.field_min) + " T, efficiency 2/pi"});
    table.rows.push_back({std::string("detumbling time"), t.field_min, time / 60.0, std::string("-"), std::string("min")});
  }
  section.tables.push_back(std::move(table));

  report_table config;
  config.name = "actuator_configuration";
  config.title = "Actuator configuration (as Table 4 of the IAC 2004 microsatellite paper)";
  config.columns = {{"actuator", ""}, {"quantity", ""}, {"momentum or linear dipole", ""}, {"torque or saturation dipole", ""},
                    {"mass", "kg"}, {"meets the requirement", ""}};
  const bool wheel_ok = (analysis.wheel_max_torque == 0.0 || analysis.wheel_max_torque >= wheel.required_torque) &&
                        wheel.time_to_saturation >= unloading_time;
  config.rows.push_back({std::string("reaction wheel"), std::string("1 (") + axis_name + " axis)",
                         g4(analysis.wheel_momentum) + " N m s",
                         analysis.wheel_max_torque > 0.0 ? g4(analysis.wheel_max_torque * 1e3) + " mN m" : std::string("-"),
                         given_or_dash(analysis.wheel_mass), std::string(wheel_ok ? "yes" : "no")});
  const bool torquer_ok = analysis.magnetorquer_dipole == 0.0 || analysis.magnetorquer_dipole >= unloading_dipole_model;
  config.rows.push_back({std::string("magnetic torquers"), std::to_string(analysis.magnetorquers) + " (one each axis)",
                         analysis.magnetorquer_dipole > 0.0 ? g4(analysis.magnetorquer_dipole) + " A m^2" : std::string("-"),
                         analysis.magnetorquer_saturation_dipole > 0.0 ? g4(analysis.magnetorquer_saturation_dipole) + " A m^2"
                                                                       : std::string("-"),
                         given_or_dash(analysis.magnetorquer_mass),
                         std::string(analysis.magnetorquer_dipole == 0.0 ? "-" : torquer_ok ? "yes" : "no")});
  section.tables.push_back(std::move(config));
  section.notes.push_back("Margins: torque " + g4(analysis.torque_margin) + ", momentum " + g4(analysis.momentum_margin) +
                          ", dipole " + g4(analysis.dipole_margin) + " (required = value x (1 + margin)).");
  section.notes.push_back("A torquer gives at most m B_min when normal to the field (eq. 17): the dipoles are sized for "
                          "the weakest field on the orbit.");
  return section;
}

using settings_checks::check;
using settings_checks::fail;
using settings_checks::quoted;
using settings_checks::report_site;
namespace rules = case_rules;

void analysis_entry<actuator_sizing_settings>::validate(const actuator_sizing_settings& s, const analysis_check& c) {
  const input_location& at = c.where;
  const report_site site{c.settings.locations, c.where};
  const std::string& key = c.key;
  bool earlier = false;
  for (std::size_t i = 0; i < c.index; ++i) {
    earlier = earlier || std::holds_alternative<disturbance_torques_settings>(c.settings.analyses[i].parameters);
  }
  if (!earlier) {
    fail(at, "analyses[" + std::to_string(c.index) + "]", "'actuator_sizing'",
         "has no earlier disturbance_torques analysis to size from", "a disturbance_torques analysis earlier in analyses:");
  }
  for (const auto& [name, list] : {std::pair{"wheel_torques", &s.wheel_torques},
                                   std::pair{"magnetorquer_torques", &s.magnetorquer_torques}}) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if ((*list)[j] == (*list)[i]) {
          fail(at, key + "." + name + "[" + std::to_string(i) + "]", quoted(to_string((*list)[i])),
               "repeats " + std::string(name) + "[" + std::to_string(j) + "]", "each torque at most once");
        }
      }
    }
  }
  if (s.wheel_axis < 0 || s.wheel_axis > 2) {
    fail(at, key + ".wheel_axis", std::to_string(s.wheel_axis), "is not a body axis", "0 (x), 1 (y) or 2 (z)");
  }
  check(site, key + ".wheel_momentum", s.wheel_momentum, rules::momentum_capacity);
  check(site, key + ".wheel_max_torque", s.wheel_max_torque, rules::optional_torque);
  check(site, key + ".wheel_mass", s.wheel_mass, rules::optional_mass);
  check(site, key + ".torque_margin", s.torque_margin, rules::margin);
  check(site, key + ".momentum_margin", s.momentum_margin, rules::margin);
  check(site, key + ".dipole_margin", s.dipole_margin, rules::margin);
  // A given unloading_time is a time > 0 (0 stands for "use unloading_orbits").
  check(site, key + ".unloading_time", s.unloading_time,
        site.given(key + ".unloading_time") ? rules::history_step : rules::optional_time);
  if (s.unloading_time == 0.0) check(site, key + ".unloading_orbits", s.unloading_orbits, rules::orbit_count);
  check(site, key + ".field_min", s.field_min, rules::optional_field);
  check(site, key + ".magnetorquer_dipole", s.magnetorquer_dipole, rules::optional_dipole);
  check(site, key + ".magnetorquer_saturation_dipole", s.magnetorquer_saturation_dipole, rules::optional_dipole);
  check(site, key + ".magnetorquer_mass", s.magnetorquer_mass, rules::optional_mass);
  check(site, key + ".magnetorquers", s.magnetorquers, rules::torquer_count);
  check(site, key + ".initial_rate", s.initial_rate, rules::rate);
  check(site, key + ".final_rate", s.final_rate, rules::rate);
  if (s.final_rate > s.initial_rate) {
    if (!site.given(key + ".final_rate") && site.given(key + ".initial_rate")) {
      fail(site, key + ".initial_rate", s.initial_rate, rules::shown(s.initial_rate, rules::rate),
           "is below final_rate " + rules::shown(s.final_rate, rules::rate), "an initial rate >= final_rate");
    }
    fail(site, key + ".final_rate", s.final_rate, rules::shown(s.final_rate, rules::rate),
         "is above initial_rate " + rules::shown(s.initial_rate, rules::rate), "a final rate <= initial_rate");
  }
}

}  // namespace satforge
