/// @file nrlmsise00_series.cpp  NRLMSISE-00 over many instants, prepared per day (nrlmsise00_series.hpp).
#include "satforge/atmosphere/nrlmsise00_series.hpp"

#include <algorithm>
#include <utility>

#include "satforge/atmosphere/nrlmsise00_indices.hpp"
#include "satforge/core/errors.hpp"

namespace satforge {

nrlmsise00_series::nrlmsise00_series(std::shared_ptr<const nrlmsise00> model, const epoch& start,
                                     nrlmsise00_series_inputs inputs)
    : m_model(std::move(model)), m_start(start), m_inputs(std::move(inputs)) {
  if (!m_model) throw invalid_input("nrlmsise00_series: no NRLMSISE-00 model given");
  m_inputs.constant.validate();
  const bool history = m_inputs.provider ? m_inputs.provider_history : m_inputs.constant.use_ap_history;
  if (history) m_inputs.switches.sw[9] = -1;
  m_inputs.switches.validate();
  m_interval_keys = m_inputs.provider && m_inputs.provider_history;
}

nrlmsise00_output nrlmsise00_series::at(double seconds, double altitude, double latitude, double longitude,
                                        double local_solar_time) {
  const utc_day_position day = m_clock.locate(m_start, seconds);
  long key = static_cast<long>(day.mjd) * 8;
  if (m_interval_keys) key += std::min(7L, static_cast<long>(day.seconds_of_day / 10800.0));
  if (key != m_last_key) {
    auto it = m_prepared.find(key);
    if (it == m_prepared.end()) {
      nrlmsise00_conditions c = m_inputs.constant;
      if (m_inputs.provider) {
        c = nrlmsise00_conditions_at(*m_inputs.provider, m_start + seconds);
        c.use_ap_history = m_inputs.provider_history;
      } else {
        c.day_of_year = day.day_of_year;
      }
      it = m_prepared.emplace(key, m_model->prepare(c, m_inputs.switches)).first;
    }
    m_current = &it->second;
    m_last_key = key;
  }
  return m_model->evaluate(*m_current, {day.seconds_of_day, altitude, latitude, longitude, local_solar_time});
}

}  // namespace satforge
