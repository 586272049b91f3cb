#pragma once
/// @file lifetime_dispersions.hpp  The dispersions of a lifetime Monte Carlo
/// (lifetime_monte_carlo.hpp), plain settings shared by the case analysis and C++ callers.

namespace satforge {

/// 1-sigma dispersions; 0 leaves a factor at its nominal value.
struct lifetime_dispersions {
  double drag_coefficient = 0.0;  ///< relative 1-sigma of C_D [-]
  double drag_area = 0.0;         ///< relative 1-sigma of the drag area [-] (attitude: tumbling vs stable)
  double mass = 0.0;              ///< relative 1-sigma of the mass [-]
  double semi_major_axis = 0.0;   ///< 1-sigma of the initial mean a [m]
  double eccentricity = 0.0;      ///< 1-sigma of the initial mean e [-] (e kept >= 0)
  /// Solar activity (with a scenario table): the percentile uniform in [low, high] [0..100].
  double percentile_low = 50.0;
  double percentile_high = 50.0;
};

}  // namespace satforge
