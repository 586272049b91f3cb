/// @file environment_analyses.cpp  The atomic_oxygen, meteoroids, debris and impacts analyses
/// (environment_analyses.hpp).
#include "satforge/analyses/environment_analyses.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "case_rules.hpp"
#include "settings_checks.hpp"
#include "satforge/analyses/initial_state.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/elements/keplerian.hpp"
#include "satforge/environment/atomic_oxygen.hpp"
#include "satforge/environment/erosion_materials.hpp"
#include "satforge/environment/impacts.hpp"
#include "satforge/environment/meteoroids.hpp"
#include "satforge/frames/local_orbital.hpp"
#include "satforge/analyses/case_trajectory.hpp"
#include "satforge/atmosphere/space_weather.hpp"

namespace satforge {
namespace {

constexpr double cm = 1e-2;
constexpr double gram = 1e-3;

std::string date_text(const atomic_oxygen_period& p) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", p.year, p.month, p.day);
  return buf;
}

/// Default decades: 10^first .. 10^last (in the unit `scale`).
std::vector<double> decades(int first, int last, double scale) {
  std::vector<double> v;
  for (int e = first; e <= last; ++e) v.push_back(std::pow(10.0, e) * scale);
  return v;
}

}  // namespace

orbit_summary summarise_orbit(const case_settings& settings) {
  const cartesian_state s = initial_state_gcrf(settings.orbit, settings.start);
  const keplerian_elements el = cartesian_to_keplerian(s, settings.orbit.gm);
  orbit_summary o;
  const double a = el.semi_major_axis();
  if (!(el.eccentricity < 1.0)) {
    throw invalid_input(settings.orbit.where.describe() + ": orbit: eccentricity " + case_rules::number_text(el.eccentricity) +
                        " is not an ellipse: expected a bound orbit for the meteoroid and debris models");
  }
  o.altitude = a - constants::wgs84_a;
  o.inclination = el.inclination;
  o.speed = std::sqrt(settings.orbit.gm / a);
  return o;
}

namespace {

/// The exposure settings of the analysis (interval, step, thermal correction) for the case.
atomic_oxygen_exposure_settings exposure_settings(const atomic_oxygen_analysis_settings& p, const case_settings& settings) {
  atomic_oxygen_exposure_settings s;
  if (p.first_year != 0) {
    s.start = epoch::from_calendar(p.first_year, 1, 1, 0, 0, 0.0, time_scale::utc);
    s.duration = epoch::from_calendar(p.last_year + 1, 1, 1, 0, 0, 0.0, time_scale::utc) - s.start;
  } else {
    s.start = settings.start;
    s.duration = settings.propagation.duration;
  }
  s.step = std::min(p.step, s.duration);
  s.thermal = p.thermal;
  return s;
}

}  // namespace

void analysis_entry<atomic_oxygen_analysis_settings>::request(const atomic_oxygen_analysis_settings& p,
                                                              const case_settings& settings, std::vector<double>& times) {
  const atomic_oxygen_exposure_settings s = exposure_settings(p, settings);
  const double offset = s.start - settings.start;
  const std::size_t n = atomic_oxygen_sample_count(s);
  times.reserve(times.size() + n);
  for (std::size_t k = 0; k < n; ++k) times.push_back(offset + atomic_oxygen_sample_interval(s, k).midpoint());
}

report_section analysis_entry<atomic_oxygen_analysis_settings>::run(const atomic_oxygen_analysis_settings& p,
                                                                    analysis_context& context) {
  const case_settings& settings = context.settings();
  const std::string key = context.analysis_key();
  const erosion_material_table materials = erosion_material_table::load_default();
  if (!materials.contains(p.material)) {
    std::string names;
    for (const auto& m : materials.materials()) names += (names.empty() ? "" : ", ") + m.key;
    throw invalid_input(key + ".material: value '" + p.material + "' is not in " + materials.source() + ": expected one of " + names);
  }
  const erosion_material& material = materials.find(p.material);
  atomic_oxygen_exposure_settings s = exposure_settings(p, settings);
  s.surface = surface_orientation_of(p.surface, p.normal);
  const double offset = s.start - settings.start;
  if (offset < 0.0) {
    throw invalid_input(key + ".years: the exposure starts " + s.start.to_iso8601(time_scale::utc, 0) +
                        ", before the case epoch " + settings.start.to_iso8601(time_scale::utc, 0) +
                        ": expected years from the case epoch's on (the trajectory starts there)");
  }
  const case_trajectory& path = context.trajectory();
  // The exposure ends where the trajectory does (a stopping event, re-entry), on a whole step.
  std::string truncated;
  const std::size_t samples = atomic_oxygen_sample_count(s);
  if (samples > 0 && offset + atomic_oxygen_sample_interval(s, samples - 1).midpoint() > path.end_time()) {
    const double reached = std::max(0.0, path.end_time() - offset);
    s.duration = std::floor(reached / s.step + 0.5) * s.step;  // the samples whose midpoint is reached
    truncated = "The trajectory ends at " + (settings.start + path.end_time()).to_iso8601(time_scale::utc, 0) + " (" +
                path.integrated().end_note + "): the exposure is counted until " +
                (s.start + s.duration).to_iso8601(time_scale::utc, 0) + ".";
    if (!(s.duration > 0.0)) throw invalid_input(key + ": " + truncated + " No exposure is left: expected a trajectory over the years");
  }
  const std::shared_ptr<const nrlmsise00> model = detail::shipped_nrlmsise00();
  atomic_oxygen_exposure e;
  try {
    const auto orbit = [&](double t) {
      const std::optional<cartesian_state> state = path.state_at(offset + t);
      if (!state) {
        throw invalid_input("the trajectory has no state at " + (s.start + t).to_iso8601(time_scale::utc, 3) +
                            " (" + path.description().summary + ")");
      }
      return *state;
    };
    e = integrate_atomic_oxygen(*model, context.space_weather(), orbit, s, context.eop());
  } catch (const invalid_input& error) {
    throw invalid_input(key + ": " + error.what());
  }

  report_section section;
  section.title = "Atomic oxygen (" + material.name + ")";
  section.scalars.push_back({"material", material.name, "", material.source});
  section.scalars.push_back({"erosion yield", material.yield * 1e6, "cm^3/atom", material.source});
  section.scalars.push_back({"surface", s.surface.describe(), "", ""});
  section.scalars.push_back({"thermal-speed correction", std::string(p.thermal ? "on" : "off"), "",
                             "drifting-Maxwellian one-sided flux (Bird 1994, Molecular Gas Dynamics)"});
  section.scalars.push_back({"exposure start", s.start.to_iso8601(time_scale::utc, 0), "", ""});
  section.scalars.push_back({"exposure duration", s.duration / 86400.0, "day", ""});
  section.scalars.push_back({"sampling step", s.step, "s", "midpoint rule"});
  section.scalars.push_back({"samples", static_cast<double>(e.samples), "", ""});
  section.scalars.push_back({"total fluence", e.fluence * 1e-4, "atoms/cm^2", "NRLMSISE-00 O density"});
  const double total_depth = erosion_depth(e.fluence, material.yield);
  section.scalars.push_back({"total erosion depth", total_depth / cm, "cm", "fluence x yield"});
  if (!p.reference_depths.empty()) {
    double ref_total = 0.0;
    for (double d : p.reference_depths) ref_total += d;
    section.scalars.push_back({"reference total erosion depth", ref_total / cm, "cm", p.reference_source});
    section.scalars.push_back({"ratio to the reference (total)", total_depth / ref_total, "", "this / reference"});
  }

  report_table years;
  years.name = "atomic_oxygen_years";
  years.title = "Atomic-oxygen fluence and erosion per year";
  years.columns = {{"year", ""}, {"exposure", "day"}, {"mean F10.7", "sfu"}, {"mean F10.7 (81-day)", "sfu"},
                   {"mean O density", "m^-3"}, {"mean flux", "cm^-2 s^-1"}, {"fluence", "atoms/cm^2"},
                   {"erosion depth", "cm"}};
  const bool compare = !p.reference_depths.empty();
  if (compare) {
    years.columns.push_back({"reference depth", "cm"});
    years.columns.push_back({"ratio", ""});
  }
  for (std::size_t k = 0; k < e.years.size(); ++k) {
    const atomic_oxygen_period& y = e.years[k];
    const double depth = erosion_depth(y.fluence, material.yield);
    std::vector<report_value> row{static_cast<double>(y.year), y.duration / 86400.0, y.mean_f107, y.mean_f107a,
                                  y.mean_o_density, y.mean_flux * 1e-4, y.fluence * 1e-4, depth / cm};
    if (compare) {
      if (k < p.reference_depths.size()) {
        row.push_back(p.reference_depths[k] / cm);
        row.push_back(depth / p.reference_depths[k]);
      } else {
        row.push_back(std::string("-"));
        row.push_back(std::string("-"));
      }
    }
    years.rows.push_back(std::move(row));
    std::string note = "fluence x yield";
    if (compare && k < p.reference_depths.size()) {
      note = "reference " + case_rules::number_text(p.reference_depths[k] / cm) + " cm, ratio " +
             case_rules::number_text(std::round(depth / p.reference_depths[k] * 1e4) / 1e4);
    }
    section.scalars.push_back({"erosion depth " + std::to_string(y.year), depth / cm, "cm", note});
  }
  section.tables.push_back(std::move(years));

  report_table days;
  days.name = "atomic_oxygen_days";
  days.title = "Atomic-oxygen fluence per UTC day";
  days.columns = {{"date (UTC)", ""}, {"exposure", "s"}, {"F10.7", "sfu"}, {"mean O density", "m^-3"},
                  {"fluence", "atoms/cm^2"}, {"erosion depth", "cm"}};
  for (const atomic_oxygen_period& d : e.days) {
    days.rows.push_back({date_text(d), d.duration, d.mean_f107, d.mean_o_density, d.fluence * 1e-4,
                         erosion_depth(d.fluence, material.yield) / cm});
  }
  section.tables.push_back(std::move(days));
  section.notes.push_back(path.used_note());
  if (!truncated.empty()) section.notes.push_back(truncated);
  section.notes.push_back("Sampled every step; O number density and temperature from NRLMSISE-00 at the geodetic point "
                          "with the day's F10.7 (previous day), 81-day centred F10.7 and daily Ap; ITRF with the case's "
                          "Earth orientation parameters.");
  section.notes.push_back("Flux = n_O x (velocity relative to the co-rotating atmosphere) . normal: the ITRF velocity.");
  return section;
}

report_section analysis_entry<meteoroids_analysis_settings>::run(const meteoroids_analysis_settings& p, analysis_context& context) {
  const orbit_summary o = summarise_orbit(context.settings());
  const meteoroid_environment env = meteoroid_environment_at(o.altitude, o.speed);
  report_section section;
  section.title = "Meteoroids (Grün 1985, ECSS-E-ST-10-04C)";
  section.scalars.push_back({"altitude", o.altitude / 1e3, "km", "semi-major axis - 6378.137 km"});
  section.scalars.push_back({"spacecraft speed", o.speed / 1e3, "km/s", "circular speed sqrt(GM/a)"});
  section.scalars.push_back({"gravitational focusing G", env.focusing_factor, "",
                             "SSP 30425 speeds, Öpik focusing (meteoroids.hpp)"});
  section.scalars.push_back({"Earth shielding sf", env.shielding_factor, "", "ECSS-E-ST-10-04C eqs. C-13, C-14"});
  section.scalars.push_back({"spacecraft-motion factor K", env.motion_factor, "", "ECSS-E-ST-10-04C C.1.3.2"});
  section.scalars.push_back({"mean impact speed", env.mean_impact_speed / 1e3, "km/s", "flux-weighted"});
  report_table t;
  t.name = "meteoroid_flux";
  t.title = "Cumulative meteoroid flux on a randomly oriented plate";
  t.columns = {{"mass", "g"}, {"diameter", "cm"}, {"interplanetary flux", "m^-2 yr^-1"}, {"flux at the orbit", "m^-2 yr^-1"}};
  const std::vector<double> masses = p.masses.empty() ? decades(-18, 0, gram) : p.masses;
  for (double m : masses) {
    t.rows.push_back({m / gram, sphere_diameter(m, p.density) / cm, grun_interplanetary_flux(m) * seconds_per_julian_year,
                      meteoroid_flux(env, m) * seconds_per_julian_year});
  }
  section.tables.push_back(std::move(t));
  section.notes.push_back("Diameters for a meteoroid density of " + case_rules::number_text(p.density / 1e3) + " g/cm^3.");
  return section;
}

report_section analysis_entry<debris_analysis_settings>::run(const debris_analysis_settings& p, analysis_context& context) {
  const case_settings& settings = context.settings();
  const std::string key = context.analysis_key();
  const orbit_summary o = summarise_orbit(settings);
  nasa91_inputs in;
  in.altitude = o.altitude;
  in.inclination = o.inclination;
  in.year = p.year != 0 ? p.year : settings.start.to_calendar(time_scale::utc).year;
  in.clamp_low_inclination = p.clamp_low_inclination;
  std::string s_source = "given (debris.solar_flux)";
  if (!std::isnan(p.solar_flux)) {
    in.solar_flux = p.solar_flux;
  } else {
    const int previous = static_cast<int>(in.year) - 1;
    const space_weather_provider& weather = context.space_weather();
    const int first = utc_day_mjd(epoch::from_calendar(previous, 1, 1, 12, 0, 0.0, time_scale::utc));
    const int end = utc_day_mjd(epoch::from_calendar(previous + 1, 1, 1, 12, 0, 0.0, time_scale::utc));
    double sum = 0.0;
    try {
      for (int mjd = first; mjd < end; ++mjd) sum += weather.day(mjd).f107_obs;
    } catch (const invalid_input& e) {
      throw invalid_input(key + ".solar_flux: the space weather does not cover " + std::to_string(previous) + " (" + e.what() +
                          "): expected solar_flux, the mean F10.7 of " + std::to_string(previous));
    }
    in.solar_flux = sum / (end - first);
    s_source = "mean daily F10.7 of " + std::to_string(previous) + " from the case's space weather";
  }
  try {
    validate_nasa91_inputs(in);
  } catch (const invalid_input& e) {
    throw invalid_input(key + ": " + e.what());
  }
  context.debris = in;
  report_section section;
  section.title = "Debris (NASA-91, Kessler et al. 1991)";
  section.scalars.push_back({"altitude", o.altitude / 1e3, "km", "semi-major axis - 6378.137 km"});
  section.scalars.push_back({"inclination", o.inclination / deg, "deg", ""});
  section.scalars.push_back({"year", in.year, "", ""});
  section.scalars.push_back({"solar activity S", in.solar_flux, "sfu", s_source});
  section.scalars.push_back({"inclination factor Psi", nasa91_inclination_factor(in.inclination, in.clamp_low_inclination), "",
                             in.clamp_low_inclination && in.inclination < 28.5 * deg
                                 ? "below the model's 28.5 deg: the 28.5 deg factor (clamp_low_inclination)"
                                 : "Kessler et al. 1991 table"});
  report_table t;
  t.name = "debris_flux";
  t.title = "Cumulative debris flux on a randomly tumbling surface";
  t.columns = {{"diameter", "cm"}, {"mass", "g"}, {"flux", "m^-2 yr^-1"}};
  const std::vector<double> diameters = p.diameters.empty() ? decades(-3, 2, cm) : p.diameters;
  for (double d : diameters) {
    double flux = 0.0;
    try {
      flux = nasa91_flux(in, d);
    } catch (const invalid_input& e) {
      throw invalid_input(key + ".diameters: " + e.what());
    }
    t.rows.push_back({d / cm, sphere_mass(d, p.density) / gram, flux * seconds_per_julian_year});
  }
  section.tables.push_back(std::move(t));
  section.notes.push_back("Masses for spheres of " + case_rules::number_text(p.density / 1e3) + " g/cm^3.");
  return section;
}

report_section analysis_entry<impacts_analysis_settings>::run(const impacts_analysis_settings& p, analysis_context& context) {
  const orbit_summary o = summarise_orbit(context.settings());
  const meteoroid_environment env = meteoroid_environment_at(o.altitude, o.speed);
  report_section section;
  section.title = "Impacts";
  section.scalars.push_back({"impact strength", p.impact_strength, "J", "of the exposed material"});
  section.scalars.push_back({"exposed area", p.area, "m^2", ""});
  section.scalars.push_back({"mission duration", p.mission_duration / seconds_per_julian_year, "yr", ""});
  report_table t;
  t.name = "impact_checks";
  t.title = "Kinetic energy against the impact strength; expected impacts over the mission";
  t.columns = {{"particle", ""}, {"mass", "g"}, {"diameter", "cm"}, {"speed", "km/s"}, {"kinetic energy", "J"},
               {"strength / energy", "", "strength_over_energy"}, {"withstood", ""},
               {"meteoroids >= mass", "", "expected_meteoroid_impacts"}, {"debris >= diameter", "", "expected_debris_impacts"},
               {"P(no impact)", ""}};
  single_wall_target wall;
  wall.thickness = p.wall_thickness;
  if (p.wall_thickness > 0.0) t.columns.push_back({"critical diameter (Al wall)", "cm"});
  for (const impact_particle_settings& particle : p.particles) {
    const std::string n = std::to_string(&particle - p.particles.data() + 1);  // 1-based: the scalar ids' suffix
    const double density = particle.density > 0.0 ? particle.density : 2500.0;
    const double mass = particle.mass > 0.0 ? particle.mass : sphere_mass(particle.diameter, particle.density);
    const double diameter = particle.diameter > 0.0 ? particle.diameter : sphere_diameter(mass, density);
    const impact_energy_check c = check_impact_energy(mass, particle.speed, p.impact_strength);
    const bool in_grun = mass >= grun_min_mass && mass <= grun_max_mass;
    const double n_met = in_grun ? expected_impacts(meteoroid_flux(env, mass), p.area, p.mission_duration) : 0.0;
    double n_deb = 0.0;
    bool has_debris = false;
    if (context.debris && diameter >= 1e-5 && diameter <= 10.0) {
      n_deb = expected_impacts(nasa91_flux(*context.debris, diameter), p.area, p.mission_duration);
      has_debris = true;
    }
    std::vector<report_value> row{particle.name, mass / gram, diameter / cm, particle.speed / 1e3, c.kinetic_energy,
                                  c.margin(), std::string(c.withstood() ? "yes" : "no")};
    row.push_back(in_grun ? report_value(n_met) : report_value(std::string("outside the Grün range")));
    row.push_back(has_debris ? report_value(n_deb) : report_value(std::string("-")));
    row.push_back(probability_of_no_impact(n_met + n_deb));
    if (p.wall_thickness > 0.0) row.push_back(cour_palais_critical_diameter(wall, density, particle.speed) / cm);
    t.rows.push_back(std::move(row));
    section.scalars.push_back({"kinetic energy (" + particle.name + ")", c.kinetic_energy, "J",
                               std::string(c.withstood() ? "below" : "ABOVE") + " the impact strength, strength / energy " +
                                   case_rules::number_text(std::round(c.margin() * 1e4) / 1e4), "kinetic_energy_" + n});
    section.scalars.push_back({"expected impacts (" + particle.name + ")", n_met + n_deb, "",
                               std::string("meteoroids >= its mass") + (has_debris ? " + debris >= its diameter" : "") +
                                   ", over the mission on the area", "expected_impacts_" + n});
    section.scalars.push_back({"P(no impact) (" + particle.name + ")", probability_of_no_impact(n_met + n_deb), "", "Poisson",
                               "p_no_impact_" + n});
  }
  section.tables.push_back(std::move(t));
  section.notes.push_back("Energy check E = m v^2/2 <= impact strength (microsatellite study, section C, eq. 3); "
                          "expected impacts N = F A T and P(no impact) = exp(-N) (Poisson).");
  section.notes.push_back(context.debris ? "Debris flux from the preceding debris analysis (NASA-91)."
                                         : "No debris analysis before this one: debris impacts are not counted.");
  if (p.wall_thickness > 0.0) {
    section.notes.push_back("Ballistic limit: Cour-Palais (1987) single wall, aluminium 6061-T6 (2.713 g/cm^3, BH 95, "
                            "C 5.1 km/s), threshold t = 1.8 P_inf (Christiansen 1993), normal impact.");
  }
  return section;
}

// --- validate(): the settings of each environment analysis -------------------------------------

using settings_checks::check;
using settings_checks::check_integer;
using settings_checks::fail;
using settings_checks::report_site;
namespace rules = case_rules;

namespace {

/// Each value of the list `key` (key[0], key[1], ...) inside `range`.
void check_each(const report_site& site, const std::string& key, const std::vector<double>& values,
                const rules::value_range& range) {
  for (std::size_t i = 0; i < values.size(); ++i) check(site, key + "[" + std::to_string(i) + "]", values[i], range);
}

}  // namespace

void analysis_entry<atomic_oxygen_analysis_settings>::validate(const atomic_oxygen_analysis_settings& ao,
                                                               const analysis_check& c) {
  const report_site site{c.settings.locations, c.where};
  check(site, c.key + ".step", ao.step, rules::step);
  if ((ao.first_year == 0) != (ao.last_year == 0) || ao.last_year < ao.first_year) {
    fail(c.where, c.key + ".years", std::to_string(ao.first_year) + "-" + std::to_string(ao.last_year),
         "is not a range of years", "first-last with first <= last, e.g. 2005-2009");
  }
  if (!(ao.normal.norm() > 0.0 && ao.normal.allFinite())) {
    fail(c.where, c.key + ".normal", "[0, 0, 0]", "is not a direction", "a non-zero vector");
  }
  check_each(site, c.key + ".reference.depths", ao.reference_depths, rules::erosion_depth);
}

void analysis_entry<meteoroids_analysis_settings>::validate(const meteoroids_analysis_settings& m, const analysis_check& c) {
  const report_site site{c.settings.locations, c.where};
  check_each(site, c.key + ".masses", m.masses, rules::meteoroid_mass);
  check(site, c.key + ".density", m.density, rules::density);
}

void analysis_entry<debris_analysis_settings>::validate(const debris_analysis_settings& d, const analysis_check& c) {
  const report_site site{c.settings.locations, c.where};
  check_each(site, c.key + ".diameters", d.diameters, rules::debris_diameter);
  if (d.year != 0) {
    check_integer(site, c.key + ".year", d.year, 1988, 2100, "a year in [1988, 2100] (NASA-91 growth laws start in 1988)");
  }
  if (!std::isnan(d.solar_flux)) check(site, c.key + ".solar_flux", d.solar_flux, rules::solar_flux);
  check(site, c.key + ".density", d.density, rules::density);
}

void analysis_entry<impacts_analysis_settings>::validate(const impacts_analysis_settings& im, const analysis_check& c) {
  const report_site site{c.settings.locations, c.where};
  check(site, c.key + ".impact_strength", im.impact_strength, rules::impact_strength);
  check(site, c.key + ".area", im.area, rules::exposed_area);
  check(site, c.key + ".mission_duration", im.mission_duration, rules::duration);
  check(site, c.key + ".wall_thickness", im.wall_thickness, rules::wall_thickness);
  for (std::size_t i = 0; i < im.particles.size(); ++i) {
    const impact_particle_settings& p = im.particles[i];
    const std::string key = c.key + ".particles[" + std::to_string(i) + "]";
    if (site.given(key + ".mass") || p.mass != 0.0) {
      check(site, key + ".mass", p.mass, rules::meteoroid_mass);
    } else if (site.given(key + ".diameter") || p.diameter != 0.0 || p.density != 0.0) {
      check(site, key + ".diameter", p.diameter, rules::debris_diameter);
      check(site, key + ".density", p.density, rules::density);
    }
    check(site, key + ".speed", p.speed, rules::impact_speed);
    if (!(p.mass > 0.0) && !(p.diameter > 0.0 && p.density > 0.0)) {
      fail(c.where, key, "'" + p.name + "'", "has neither a mass nor a diameter and density",
           "mass, or diameter and density");
    }
  }
}

}  // namespace satforge
