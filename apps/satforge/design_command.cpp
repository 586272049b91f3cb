/// @file design_command.cpp  `satforge design ...` (design_command.hpp).
#include "design_command.hpp"

#include <iostream>

#include "satforge/analyses/design_analysis.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/io/local_time.hpp"
#include "satforge/io/quantity.hpp"
#include "satforge/io/report_writers.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge_cli {
namespace {

using satforge::dimension;

/// The value of option `name` in SI, or an invalid_input naming the option, value and expected.
double quantity(const std::string& name, const std::string& text, dimension dim, const char* unit) {
  try {
    return satforge::parse_quantity(text, dim, unit);
  } catch (const satforge::invalid_input& e) {
    throw satforge::invalid_input(name + ": value '" + text + "' is invalid: expected " +
                                  std::string(satforge::describe(dim)) + " (plain numbers in " + unit + "), e.g. " +
                                  std::string(satforge::example(dim)));
  }
}

double optional(const std::string& name, const std::string& text, dimension dim, const char* unit) {
  return text.empty() ? satforge::design_not_given : quantity(name, text, dim, unit);
}

}  // namespace

void add_design_command(CLI::App& app, design_options& o) {
  o.command = app.add_subcommand("design", "Orbit design: sun-synchronous, repeat ground track, frozen, Walker");
  o.command->require_subcommand(1);
  o.command->add_flag("--json", o.json, "Print the summary JSON instead of the text report");

  o.sso = o.command->add_subcommand("sso", "Sun-synchronous orbit: inclination from altitude or altitude from inclination");
  o.sso->add_option("--altitude,-a", o.altitude, "Mean altitude a - R (e.g. 800 km)");
  o.sso->add_option("--inclination,-i", o.inclination, "Mean inclination (e.g. 98.6 deg)");
  o.sso->add_option("--eccentricity,-e", o.eccentricity, "Mean eccentricity (default 0)");
  o.sso->add_option("--ltan", o.ltan, "Local time of the ascending node (e.g. 10:30): gives the RAAN at --epoch");
  o.sso->add_option("--epoch", o.epoch, "Epoch of the node and start of the beta-angle year (default 2025-01-01T00:00:00Z)");
  o.sso->add_option("--beta-days", o.beta_days, "Days of beta-angle history (default 365, 0: none)");

  o.rgt = o.command->add_subcommand("rgt", "Repeat ground tracks: k revolutions in m days, or all in an altitude range");
  o.rgt->add_option("--revolutions,-k", o.revolutions, "Revolutions per cycle (with --days)");
  o.rgt->add_option("--days,-m", o.days, "Days per cycle (with --revolutions)");
  o.rgt->add_option("--min-altitude", o.min_altitude, "Search: lowest altitude (default 400 km)");
  o.rgt->add_option("--max-altitude", o.max_altitude, "Search: highest altitude (default 1000 km)");
  o.rgt->add_option("--max-days", o.max_days, "Search: longest cycle in days (default 3)");
  o.rgt->add_option("--inclination,-i", o.inclination, "Fixed inclination (default: sun-synchronous)");
  o.rgt->add_option("--eccentricity,-e", o.eccentricity, "Mean eccentricity (default 0)");

  o.frozen = o.command->add_subcommand("frozen", "J2/J3 frozen orbit: eccentricity and argument of perigee");
  o.frozen->add_option("--altitude,-a", o.altitude, "Mean altitude a - R (e.g. 800 km)")->required();
  o.frozen->add_option("--inclination,-i", o.inclination, "Mean inclination (default: sun-synchronous)");

  o.walker = o.command->add_subcommand("walker", "Walker delta/star pattern i:t/p/f: every satellite's mean elements");
  o.walker->add_option("pattern", o.pattern, "Pattern i:t/p/f (e.g. 56:24/3/1) or t/p/f with --inclination")->required();
  o.walker->add_option("--altitude,-a", o.altitude, "Mean altitude a - R (e.g. 23222 km)")->required();
  o.walker->add_option("--inclination,-i", o.inclination, "Inclination when the pattern has no 'i:'");
  o.walker->add_option("--raan0", o.raan0, "Node of plane 0 (default 0 deg)");
  o.walker->add_flag("--star", o.star, "Star pattern (nodes over 180 deg) instead of delta");
}

int run_design_command(const design_options& o) {
  try {
    satforge::report rep;
    rep.title = "satforge design";
    if (*o.sso) {
      satforge::design_sso_settings s;
      s.altitude = optional("--altitude", o.altitude, dimension::length, "km");
      s.inclination = optional("--inclination", o.inclination, dimension::angle, "deg");
      s.eccentricity = quantity("--eccentricity", o.eccentricity, dimension::dimensionless, "");
      if (!o.ltan.empty()) {
        try {
          s.ltan_hours = satforge::parse_local_time_hours(o.ltan);
        } catch (const satforge::invalid_input& e) {
          throw satforge::invalid_input(std::string("--ltan: ") + e.what());
        }
      }
      s.beta_days = quantity("--beta-days", o.beta_days, dimension::dimensionless, "");
      satforge::epoch at;
      try {
        at = satforge::epoch::parse(o.epoch);
      } catch (const std::exception& e) {
        throw satforge::invalid_input("--epoch: value '" + o.epoch + "' is invalid: expected an ISO-8601 UTC time, e.g. "
                                      "2025-01-01T00:00:00Z (" + e.what() + ")");
      }
      satforge::validate_design(s, "design sso");
      rep.sections.push_back(satforge::run_design_sso(s, at));
    } else if (*o.rgt) {
      satforge::design_rgt_settings s;
      s.revolutions = o.revolutions;
      s.days = o.days;
      s.min_altitude = quantity("--min-altitude", o.min_altitude, dimension::length, "km");
      s.max_altitude = quantity("--max-altitude", o.max_altitude, dimension::length, "km");
      s.max_days = o.max_days;
      s.inclination = optional("--inclination", o.inclination, dimension::angle, "deg");
      s.sun_synchronous = o.inclination.empty();
      s.eccentricity = quantity("--eccentricity", o.eccentricity, dimension::dimensionless, "");
      satforge::validate_design(s, "design rgt");
      rep.sections.push_back(satforge::run_design_rgt(s));
    } else if (*o.frozen) {
      satforge::design_frozen_settings s;
      s.altitude = quantity("--altitude", o.altitude, dimension::length, "km");
      s.inclination = optional("--inclination", o.inclination, dimension::angle, "deg");
      satforge::validate_design(s, "design frozen");
      rep.sections.push_back(satforge::run_design_frozen(s));
    } else {
      satforge::design_walker_settings s;
      s.pattern = o.pattern;
      s.altitude = quantity("--altitude", o.altitude, dimension::length, "km");
      s.inclination = optional("--inclination", o.inclination, dimension::angle, "deg");
      s.raan0 = quantity("--raan0", o.raan0, dimension::angle, "deg");
      s.star = o.star;
      satforge::validate_design(s, "design walker");
      rep.sections.push_back(satforge::run_design_walker(s));
    }
    // The section's machine id is the analysis name a case file uses for the same design.
    rep.sections.back().id = *o.sso ? "design_sso" : *o.rgt ? "design_rgt" : *o.frozen ? "design_frozen" : "design_walker";
    std::cout << (o.json ? satforge::render_json(rep) : satforge::render_text(rep));
    return 0;
  } catch (const satforge::invalid_input& e) {
    std::cerr << "satforge: error: " << e.what() << "\n";
    return 2;
  } catch (const satforge::domain_error& e) {
    std::cerr << "satforge: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "satforge: run failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace satforge_cli
