// Solar-activity scenarios: the cycles found in the shipped CelesTrak record against the published
// minima, the percentile cycles, the replayed cycles, and the hand-over from the file's rows.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "satforge/atmosphere/solar_activity_scenario.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/time/epoch.hpp"

using namespace satforge;

namespace {

const space_weather_table& shipped() {
  static const space_weather_table table = space_weather_table::load_default();
  return table;
}

int mjd_of(int year, int month, int day) {
  return static_cast<int>(std::lround(epoch::from_calendar(year, month, day, 0, 0, 0.0).to_mjd(time_scale::utc)));
}

}  // namespace

TEST_CASE("solar cycles of the shipped record: minima at the published dates", "[space_weather][scenario]") {
  const solar_cycle_record record(shipped());
  // Minima of the 13-month smoothed sunspot number, SILSO (Royal Observatory of Belgium), "Solar
  // cycle minima and maxima" table, version 2: 1964-10, 1976-03, 1986-09, 1996-08, 2008-12,
  // 2019-12. The F10.7 minima need not fall in the same month: within 6 months (measured: 0, +3,
  // 0, -3, -2 and 0 months).
  const std::vector<int> published{mjd_of(1964, 10, 1), mjd_of(1976, 3, 1), mjd_of(1986, 9, 1),
                                   mjd_of(1996, 8, 1), mjd_of(2008, 12, 1), mjd_of(2019, 12, 1)};
  REQUIRE(record.cycles().size() == 5);
  for (std::size_t c = 0; c < 5; ++c) {
    CHECK(std::abs(record.cycles()[c].start_mjd - published[c]) < 185);
    CHECK(record.cycles()[c].end_mjd == (c + 1 < 5 ? record.cycles()[c + 1].start_mjd : record.last_minimum_mjd()));
  }
  CHECK(std::abs(record.last_minimum_mjd() - published[5]) < 185);
  // Cycles 20-24: 1964.8 to 2019.9 in five cycles, 11.0 years each on average (SILSO's table).
  CHECK(record.mean_length_days() / 365.25 == Approx(11.0).margin(0.3));
}

TEST_CASE("solar cycles: percentile cycles are ordered, low at the minimum and peak in the rising third", "[space_weather][scenario]") {
  const solar_cycle_record record(shipped());
  double peak = 0.0, peak_phase = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double phase = (k + 0.5) / 200.0;
    const double low = record.f107_adjusted_percentile(phase, 5.0);
    const double median = record.f107_adjusted_percentile(phase, 50.0);
    const double high = record.f107_adjusted_percentile(phase, 95.0);
    CHECK(low <= median);
    CHECK(median <= high);
    CHECK(record.ap_percentile(phase, 5.0) <= record.ap_percentile(phase, 95.0));
    if (median > peak) {
      peak = median;
      peak_phase = phase;
    }
  }
  // Solar-minimum F10.7 is close to the quiet-Sun level of ~64-70 sfu (K. F. Tapping, "The 10.7 cm
  // solar radio flux (F10.7)", Space Weather 11, 2013); the smoothed flux of cycles 20-24 peaked
  // between ~125 (cycle 24) and ~215 sfu (NOAA SWPC, solar-cycle progression); cycles rise in 3 to 6
  // of their ~11 years (D. H. Hathaway, "The solar cycle", Living Reviews in Solar Physics 12, 2015,
  // sec. 4.3): phase 0.27-0.55. Measured: 72.2 sfu, peak 197.4 sfu at phase 0.47.
  CHECK(record.f107_adjusted_percentile(0.0, 50.0) == Approx(70.0).margin(8.0));
  CHECK(peak > 120.0);
  CHECK(peak < 230.0);
  CHECK(peak_phase > 0.27);
  CHECK(peak_phase < 0.55);
  // phase wraps: phase 1.3 is phase 0.3
  CHECK(record.f107_adjusted_percentile(1.3, 50.0) == Approx(record.f107_adjusted_percentile(0.3, 50.0)).epsilon(1e-12));
}

TEST_CASE("solar-activity scenario: the file's rows, its monthly predictions, then the extension", "[space_weather][scenario]") {
  const solar_activity_scenario median(shipped());
  const space_weather_file file(shipped());
  // A day of the observed record is the file's own day.
  const int observed = mjd_of(2003, 10, 29);
  CHECK(median.day(observed).f107_obs == file.day(observed).f107_obs);
  CHECK(median.day(observed).ap == file.day(observed).ap);
  // A month of the file's monthly predictions: its F10.7 (SW-All.csv, the PRM row of 2030-01).
  const int predicted = mjd_of(2030, 1, 15);
  CHECK(median.day(predicted).f107_obs == shipped().find_monthly(predicted)->f107_obs);
  // The extension starts the month after the last monthly prediction (2041-10 in the shipped file).
  CHECK(median.extension_start_mjd() == mjd_of(2041, 11, 1));
  // Past it, the percentile cycle: the 5 % day below the 95 % day, and each the curve value times
  // the Earth-Sun distance factor.
  solar_activity_scenario_settings low_settings, high_settings;
  low_settings.percentile = 5.0;
  high_settings.percentile = 95.0;
  const solar_activity_scenario low(shipped(), low_settings), high(shipped(), high_settings);
  for (int day = median.extension_start_mjd(); day < median.extension_start_mjd() + 30 * 365; day += 97) {
    CHECK(low.day(day).f107_obs <= median.day(day).f107_obs);
    CHECK(median.day(day).f107_obs <= high.day(day).f107_obs);
    const double phase = median.record().phase_of(day);
    CHECK(median.day(day).f107_obs ==
          Approx(median.record().f107_adjusted_percentile(phase, 50.0) * earth_sun_flux_factor(day)).epsilon(1e-12));
    CHECK(median.day(day).ap_daily == Approx(median.record().ap_percentile(phase, 50.0)).epsilon(1e-12));
  }
  // Before the file: an error naming the date and the file.
  CHECK_THROWS_WITH(median.day(mjd_of(1950, 1, 1)), Catch::Contains("1950-01-01") && Catch::Contains("SW-All.csv"));
  CHECK_THAT(median.describe(), Catch::Contains("then the 50 % cycle of its 5 complete cycles"));
}

TEST_CASE("solar-activity scenario: replayed cycles repeat with the record's span and follow the phase shift", "[space_weather][scenario]") {
  solar_activity_scenario_settings replay;
  replay.extension = solar_activity_extension::repeat_cycles;
  const solar_activity_scenario s(shipped(), replay);
  const int span = s.record().last_minimum_mjd() - s.record().cycles().front().start_mjd;
  const int day = s.extension_start_mjd() + 100;
  // The same day of the replay a span later, up to the distance factor of the two dates.
  CHECK(s.day(day + span).f107_obs / earth_sun_flux_factor(day + span) ==
        Approx(s.day(day).f107_obs / earth_sun_flux_factor(day)).epsilon(1e-12));
  CHECK(s.day(day + span).ap == s.day(day).ap);
  // A shift of exactly the span changes nothing; a shift of half a cycle does.
  replay.phase_shift_years = span / 365.25;
  const solar_activity_scenario shifted(shipped(), replay);
  CHECK(shifted.day(day).f107_obs == s.day(day).f107_obs);
  replay.phase_shift_years = 5.5;
  const solar_activity_scenario half(shipped(), replay);
  double differences = 0.0;
  for (int d = day; d < day + 365; d += 30) differences += std::abs(half.day(d).f107_obs - s.day(d).f107_obs);
  CHECK(differences > 100.0);  // months of a minimum against months of a maximum
  CHECK_THAT(s.describe(), Catch::Contains("replayed in phase"));
}

TEST_CASE("solar-activity scenario: the Earth-Sun flux factor and bad input", "[space_weather][scenario]") {
  // Observed F10.7 is +-3.4 % about the 1 au value over the year (Tapping 2013, sec. 2):
  // (1 -+ 0.01671)^-2 at perihelion (MJD 51546) and aphelion.
  CHECK(earth_sun_flux_factor(51546) == Approx(1.0 / std::pow(1.0 - 0.01671, 2)).epsilon(1e-9));
  CHECK(earth_sun_flux_factor(51546 + 183) == Approx(1.0 / std::pow(1.0 + 0.01671, 2)).epsilon(1e-4));
  solar_activity_scenario_settings bad;
  bad.percentile = 101.0;
  CHECK_THROWS_WITH(solar_activity_scenario(shipped(), bad), Catch::Contains("percentile 101"));
  // A record of less than two complete cycles (the first ten years of the file).
  std::vector<space_weather_record> rows(shipped().daily().begin(), shipped().daily().begin() + 3650);
  CHECK_THROWS_WITH(solar_cycle_record(space_weather_table(rows, "ten-years.csv")),
                    Catch::Contains("ten-years.csv") && Catch::Contains("expected at least 2"));
}
