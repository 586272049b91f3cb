#pragma once
/// @file environment_analyses.hpp  The case analyses of the environment layer: `atomic_oxygen`
/// (fluence and erosion depth per day and year), `meteoroids` (Grün flux at the orbit), `debris`
/// (NASA-91 flux at the orbit) and `impacts` (energy check, expected impacts, probability of
/// none, ballistic limit). The schema is cases/README.md.
#include <vector>

#include "satforge/analyses/analysis_entry.hpp"

namespace satforge {

/// Altitude [m] (semi-major axis less the WGS-84 equatorial radius), inclination [rad] and
/// circular speed sqrt(GM/a) [m/s] of the case's initial orbit: the orbit-level inputs of the
/// meteoroid and debris models (both defined for circular orbits).
struct orbit_summary {
  double altitude = 0.0;
  double inclination = 0.0;
  double speed = 0.0;
};
orbit_summary summarise_orbit(const case_settings& settings);

/// Atomic-oxygen exposure of one surface along the case's trajectory (its propagator and Earth
/// orientation: a numerical propagation with drag decays, and the exposure ends where the
/// trajectory does) over the analysis years (or the case's propagation span), NRLMSISE-00 with
/// the case's space weather (environment/atomic_oxygen.hpp, integrate_atomic_oxygen). Throws
/// invalid_input naming the analysis for an unknown material and what the provider throws for
/// days it lacks.
template <>
struct analysis_entry<atomic_oxygen_analysis_settings> {
  static constexpr analysis_info info{"atomic_oxygen", true, false, true};
  static void validate(const atomic_oxygen_analysis_settings& s, const analysis_check& check);
  static report_section run(const atomic_oxygen_analysis_settings& s, analysis_context& context);
  static void request(const atomic_oxygen_analysis_settings& s, const case_settings& c, std::vector<double>& times);
};

/// Grün meteoroid flux at the orbit's altitude on a randomly oriented plate, with focusing,
/// shielding and the spacecraft-motion factor (environment/meteoroids.hpp).
template <>
struct analysis_entry<meteoroids_analysis_settings> {
  static constexpr analysis_info info{"meteoroids"};
  static void validate(const meteoroids_analysis_settings& s, const analysis_check& check);
  static report_section run(const meteoroids_analysis_settings& s, analysis_context& context);
};

/// NASA-91 debris flux at the orbit (environment/debris.hpp); S from the settings or the mean
/// daily F10.7 of the case's space weather over year - 1. Stores the model inputs in the context
/// for a later `impacts` analysis.
template <>
struct analysis_entry<debris_analysis_settings> {
  static constexpr analysis_info info{"debris", false, false, true};
  static void validate(const debris_analysis_settings& s, const analysis_check& check);
  static report_section run(const debris_analysis_settings& s, analysis_context& context);
};

/// Kinetic-energy checks, expected impacts over the mission (meteoroid flux above the mass;
/// debris flux above the diameter when a `debris` analysis ran before), Poisson probability of
/// no impact and the Cour-Palais ballistic limit of an aluminium wall (environment/impacts.hpp).
template <>
struct analysis_entry<impacts_analysis_settings> {
  static constexpr analysis_info info{"impacts"};
  static void validate(const impacts_analysis_settings& s, const analysis_check& check);
  static report_section run(const impacts_analysis_settings& s, analysis_context& context);
};

}  // namespace satforge
