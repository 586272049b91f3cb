#pragma once
/// @file lifetime_settings.hpp  Settings of the `lifetime` analysis (lifetime_analysis.hpp): how
/// long the orbit lasts, by the averaged (semi-analytic) propagator, the case's numerical
/// trajectory, or both, and whether the re-entry meets a disposal rule.
#include "satforge/core/name_table.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/operations/lifetime_dispersions.hpp"

namespace satforge {

/// How the lifetime is computed.
enum class lifetime_method {
  averaged,   ///< mean elements with orbit-averaged forces (propagation/averaged_propagator.hpp)
  numerical,  ///< the case's numerical trajectory, stopped at the re-entry altitude
  both,       ///< both, and their difference
};

/// The one name table of lifetime_method.
inline constexpr name_table<lifetime_method, 3> lifetime_method_names{
    {{{lifetime_method::averaged, "averaged"}, {lifetime_method::numerical, "numerical"}, {lifetime_method::both, "both"}}},
    "a lifetime method"};

/// The Monte Carlo of a `lifetime` analysis (operations/lifetime_monte_carlo.hpp): 1-sigma
/// dispersions about the case's values; samples 0: none.
struct lifetime_monte_carlo_options {
  int samples = 0;
  unsigned long long seed = 1;
  lifetime_dispersions dispersions;  ///< the percentile range needs environment.space_weather: {scenario: ...}
};

/// The `lifetime` analysis.
struct lifetime_analysis_settings {
  lifetime_method method = lifetime_method::averaged;
  /// Re-entry: the mean perigee altitude above the WGS-84 equatorial radius (averaged) or the
  /// geodetic altitude (numerical) falls to this [m] (STELA's and Orekit DSST users' 120 km).
  double stop_altitude = 120e3;
  /// The longest span propagated [s]; 0: 100 years averaged (the compliance tools' cap), the
  /// case's propagation.duration numerical.
  double max_duration = 0.0;
  /// The disposal rule: re-entry within this span of the case epoch [s] (25 years: the IADC and
  /// ISO 24113 guideline; 5 years: the FCC rule for US-licensed LEO missions of 2024).
  double rule = 25.0 * constants::julian_year;
  /// Rows of the history table [s]; 0: 1 day numerical, 10 days averaged.
  double step = 0.0;
  int quadrature_points = 32;  ///< averaged: nodes per revolution (averaged_propagator_settings)
  lifetime_monte_carlo_options monte_carlo;  ///< averaged and both: the dispersed runs
};

}  // namespace satforge
