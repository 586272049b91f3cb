#pragma once
/// @file nrlmsise00_series.hpp  NRLMSISE-00 (nrlmsise00.hpp) at many instants after one epoch,
/// every output and any switches, as array evaluations need it (Python's
/// satforge.atmosphere.nrlmsise00): the terms that depend only on the date and the indices
/// (nrlmsise00::prepare, about a third of a call) are prepared once per UTC day, or with a
/// space-weather provider's 3-hourly Ap history once per 3-hour interval, and shared by every
/// point of that day or interval whatever the order of the points.
#include <cstddef>
#include <map>
#include <memory>

#include "satforge/atmosphere/nrlmsise00.hpp"
#include "satforge/atmosphere/space_weather.hpp"
#include "satforge/atmosphere/utc_day_clock.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// The indices and switches of a series.
struct nrlmsise00_series_inputs {
  /// The indices when there is no provider (its day_of_year is replaced by each point's UTC day;
  /// its use_ap_history selects its 7-element history).
  nrlmsise00_conditions constant;
  /// A space-weather source read at each instant (nrlmsise00_conditions_at), or null.
  std::shared_ptr<const space_weather_provider> provider;
  /// With a provider: its 3-hourly Ap history instead of the daily Ap.
  bool provider_history = false;
  /// The model's switches; switch 9 is set to -1 when a history is used (constant.use_ap_history,
  /// or a provider with provider_history), as the reference requires.
  nrlmsise00_switches switches;
};

/// NRLMSISE-00 at start + seconds. Not thread-safe (it keeps the prepared days): one per loop.
class nrlmsise00_series {
 public:
  /// `model` not null (else invalid_input); the switches and the constant indices are checked
  /// here (invalid_input, see their validate()).
  nrlmsise00_series(std::shared_ptr<const nrlmsise00> model, const epoch& start, nrlmsise00_series_inputs inputs);
  // Movable (the prepared days move with it), not copyable (it points into its own days).
  nrlmsise00_series(nrlmsise00_series&&) = default;
  nrlmsise00_series& operator=(nrlmsise00_series&&) = default;
  nrlmsise00_series(const nrlmsise00_series&) = delete;
  nrlmsise00_series& operator=(const nrlmsise00_series&) = delete;

  /// Every output at `seconds` [s] after the start, geodetic altitude [m], latitude and
  /// longitude [rad] and local solar time [h] (NaN: from UT and longitude). Throws what the
  /// model throws for the point and what the provider throws for the date.
  nrlmsise00_output at(double seconds, double altitude, double latitude, double longitude, double local_solar_time);

  /// How many days (or 3-hour intervals) have been prepared so far.
  std::size_t prepared_count() const { return m_prepared.size(); }

 private:
  std::shared_ptr<const nrlmsise00> m_model;
  epoch m_start;
  nrlmsise00_series_inputs m_inputs;
  bool m_interval_keys = false;  ///< a provider's history: one preparation per 3-hour interval
  utc_day_clock m_clock;
  std::map<long, nrlmsise00_prepared> m_prepared;
  long m_last_key = -1;
  const nrlmsise00_prepared* m_current = nullptr;
};

}  // namespace satforge
