#pragma once
/// @file solar_activity_settings.hpp  The settings of a solar-activity scenario
/// (solar_activity_scenario.hpp): what follows a space-weather file's predictions.
#include "satforge/core/name_table.hpp"

namespace satforge {

/// What follows the file's predictions.
enum class solar_activity_extension {
  repeat_cycles,  ///< the complete cycles of the record replayed in phase (daily values)
  percentile,     ///< the percentile cycle (smooth monthly values)
};

/// The one name table of solar_activity_extension.
inline constexpr name_table<solar_activity_extension, 2> solar_activity_extension_names{
    {{{solar_activity_extension::repeat_cycles, "repeat_cycles"}, {solar_activity_extension::percentile, "percentile"}}},
    "a solar-activity extension"};

/// Settings of a scenario.
struct solar_activity_scenario_settings {
  solar_activity_extension extension = solar_activity_extension::percentile;
  double percentile = 50.0;        ///< percentile: 0..100 (5, 50 and 95 are ISO 27852's spread)
  double phase_shift_years = 0.0;  ///< repeat_cycles: replay that many years later in the record
  /// Use the file's monthly predictions (F10.7; Ap from the 50 % cycle) between its daily rows
  /// and the extension; false: the extension starts after the daily rows.
  bool use_monthly_predictions = true;
};

}  // namespace satforge
