#pragma once
/// @file lifetime_monte_carlo.hpp  A Monte Carlo of the orbital lifetime: the averaged propagator
/// (propagation/averaged_propagator.hpp) run for samples of dispersed drag coefficient, area,
/// mass, initial mean semi-major axis and eccentricity and solar-activity percentile, on threads,
/// giving the lifetime distribution (median and 5-95 %) that ISO 27852 asks a lifetime estimate
/// to state.
///
/// Sampling: each factor is Gaussian about its nominal value (relative 1-sigma for C_D, area and
/// mass; absolute for a and e), truncated at 3 sigma (redrawn beyond); the solar-activity
/// percentile is uniform in [low, high]. Sample k draws from its own generator seeded by
/// (seed, k) (std::seed_seq into std::mt19937_64), so a sample and the whole distribution do
/// not depend on the number of threads or their scheduling.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "satforge/atmosphere/atmosphere_settings.hpp"
#include "satforge/atmosphere/space_weather_table.hpp"
#include "satforge/atmosphere/solar_activity_scenario.hpp"
#include "satforge/core/quantile.hpp"
#include "satforge/operations/lifetime_dispersions.hpp"
#include "satforge/forces/force_settings.hpp"
#include "satforge/propagation/averaged_propagator.hpp"
#include "satforge/time/eop.hpp"

namespace satforge {

/// What a lifetime Monte Carlo runs.
struct lifetime_monte_carlo_settings {
  int samples = 1000;
  std::uint64_t seed = 1;
  unsigned threads = 0;  ///< 0: std::thread::hardware_concurrency()
  double cap = 100.0 * constants::julian_year;  ///< longest span propagated [s]
  averaged_propagator_settings propagator;
};

/// The nominal case of a Monte Carlo: its force model settings, spacecraft, environment, start,
/// initial mean elements and Earth orientation. With `scenario_table` the space weather of a sample
/// is solar_activity_scenario(table, {percentile, its drawn percentile}); without it, the one
/// provider of `environment_space_weather` is built once and shared.
struct lifetime_case {
  force_settings forces;
  spacecraft_settings spacecraft;
  atmosphere_settings atmosphere;
  space_weather_settings space_weather;
  std::shared_ptr<const space_weather_table> scenario_table;
  solar_activity_scenario_settings scenario;  ///< with scenario_table: all but the percentile
  epoch start;
  averaged_elements mean;
  eop_table eop;
};

/// One sample: its factors and its outcome.
struct lifetime_sample {
  double drag_coefficient = 0.0, drag_area = 0.0, mass = 0.0;  ///< as propagated
  double semi_major_axis = 0.0, eccentricity = 0.0;            ///< initial mean a [m], e
  double percentile = 50.0;                                    ///< solar activity
  bool reentered = false;
  double lifetime = 0.0;  ///< [s]: the re-entry, or the cap when none
};

/// The distribution.
struct lifetime_distribution {
  std::vector<lifetime_sample> samples;  ///< in sample order
  int reentered = 0;                     ///< samples that re-entered within the cap
  /// Quantiles of the lifetime [s] over all samples (a sample without re-entry counts as the cap,
  /// so a quantile equal to the cap means "at least the cap"); linear between order statistics.
  double median = 0.0, p5 = 0.0, p95 = 0.0;
};

/// Runs the Monte Carlo. Throws invalid_input for fewer than 1 sample, negative dispersions or a
/// percentile range outside [0, 100] (low <= high); what a sample's propagation throws is rethrown
/// with the sample's index and factors.
lifetime_distribution run_lifetime_monte_carlo(const lifetime_case& nominal, const lifetime_dispersions& dispersions,
                                               const lifetime_monte_carlo_settings& settings);

}  // namespace satforge
