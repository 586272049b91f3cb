#pragma once
/// @file solar_activity_scenario.hpp  Solar-activity scenarios for lifetime estimates: the
/// observed record and the predictions of a space-weather file, then, past their end, either the
/// file's complete solar cycles replayed in phase, or a percentile cycle (e.g. 5 / 50 / 95 %, as
/// ISO 27852:2016 "Space systems - Estimation of orbit lifetime" asks a lifetime to be stated
/// for) built from the spread of those cycles.
///
/// Cycles: the monthly means of the adjusted (1 au) F10.7 of the observed daily rows, smoothed by
/// the 13-month running mean with half weights at both ends (the smoothing of SILSO's sunspot
/// minima and maxima), have a minimum at month m when m is the lowest month within five years
/// either side; a complete cycle runs from one minimum to the next. In the percentile scenario
/// each complete cycle is resampled on its own phase (0 at its first minimum, 1 at the next) and
/// the percentile is taken across cycles (linear between order statistics) for the monthly mean
/// adjusted F10.7 and the monthly mean Ap; the day's phase is counted from the record's last
/// minimum in units of the mean cycle length. The observed F10.7 of a scenario day is the
/// adjusted one times (1 au / r)^2 for the Earth-Sun distance of its date,
/// r / au = 1 - 0.01671 cos(2 pi (MJD - 51546) / 365.2596) (eccentricity 0.01671, perihelion
/// 2000-01-03 = MJD 51546, anomalistic year 365.2596 d; Astronomical Almanac, Earth's orbit).
#include <memory>
#include <string>
#include <vector>

#include "satforge/atmosphere/solar_activity_settings.hpp"
#include "satforge/atmosphere/space_weather.hpp"

namespace satforge {

/// A complete solar cycle of the record: from one minimum of the smoothed F10.7 to the next.
struct solar_cycle {
  int start_mjd = 0;  ///< UTC MJD of the 1st of the month of the first minimum
  int end_mjd = 0;    ///< of the next minimum
};

/// The cycles of a space-weather record and their statistics.
class solar_cycle_record {
 public:
  /// From the observed daily rows of `table`; throws invalid_input naming the file when it holds
  /// fewer than two complete cycles.
  explicit solar_cycle_record(const space_weather_table& table);

  const std::vector<solar_cycle>& cycles() const { return m_cycles; }
  /// UTC MJD of the record's last minimum (the start of the cycle in progress).
  int last_minimum_mjd() const { return m_last_minimum; }
  double mean_length_days() const { return m_mean_length; }
  /// The `percentile` (0..100) across the complete cycles, at `phase` (wrapped into [0, 1)), of
  /// the monthly mean adjusted F10.7 [sfu] and of the monthly mean Ap [-]: the percentile at
  /// each of the 120 phase bins, linear in phase between them (percentile_curve(...).at(phase)).
  double f107_adjusted_percentile(double phase, double percentile) const;
  double ap_percentile(double phase, double percentile) const;
  /// The percentile cycle on the phase bins: {F10.7 adjusted, Ap} per bin.
  struct curve {
    std::vector<double> f107_adjusted, ap;
    double f107_at(double phase) const;  ///< linear between bins, periodic
    double ap_at(double phase) const;
  };
  curve percentile_curve(double percentile) const;
  /// The phase of UTC day `mjd` in the record's cycle sequence continued past its last minimum.
  double phase_of(int mjd) const;

 private:
  std::vector<solar_cycle> m_cycles;
  int m_last_minimum = 0;
  double m_mean_length = 0.0;
  /// Per cycle, monthly means on `phase_bins` equal phase bins.
  std::vector<std::vector<double>> m_f107_curves, m_ap_curves;
};

/// Daily indices: the file's daily rows (observed, then its daily predictions), its monthly
/// predictions, then the extension, for any later day.
class solar_activity_scenario final : public space_weather_provider {
 public:
  /// Throws invalid_input for a percentile outside [0, 100], a non-finite phase shift, or a record
  /// without two complete cycles.
  solar_activity_scenario(space_weather_table table, solar_activity_scenario_settings settings = {});
  /// Days before the file throw invalid_input naming the date and the file.
  space_weather_day day(int mjd) const override;
  const solar_cycle_record& record() const { return m_record; }
  /// UTC MJD of the first day of the extension.
  int extension_start_mjd() const { return m_extension_start; }
  /// One line for reports: what the scenario assumes and from when.
  std::string describe() const;

 private:
  space_weather_day percentile_day(int mjd) const;
  space_weather_day repeated_day(int mjd) const;
  const space_weather_table& table() const { return m_file.table(); }
  space_weather_file m_file;  ///< the file's own rows (holds the table)
  solar_activity_scenario_settings m_settings;
  solar_cycle_record m_record;
  solar_cycle_record::curve m_percentile;  ///< the settings' percentile cycle
  solar_cycle_record::curve m_median;      ///< the 50 % cycle (Ap of the monthly predictions)
  int m_extension_start = 0;
};

/// (1 au / r)^2 of the Earth-Sun distance on UTC day `mjd` (the file comment's series): the factor
/// from adjusted to observed F10.7.
double earth_sun_flux_factor(int mjd);

}  // namespace satforge
