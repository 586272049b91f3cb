/// @file analysis_context.cpp  The shared inputs of a case run, built once on first use.
#include "satforge/analyses/analysis_context.hpp"

#include "satforge/atmosphere/atmosphere_factory.hpp"

namespace satforge {

analysis_context::analysis_context(const case_settings& settings, std::function<trajectory_request()> request)
    : m_settings(settings), m_request(std::move(request)) {}

const eop_table& analysis_context::eop() {
  if (!m_eop) m_eop = case_eop(m_settings.propagation);
  return *m_eop;
}

const case_trajectory& analysis_context::trajectory() {
  if (!m_trajectory) {
    trajectory_request request;
    if (m_settings.propagation.propagator == propagator_kind::numerical && m_request) request = m_request();
    std::unique_ptr<case_propagator> propagator = make_case_propagator(m_settings, eop(), request.events);
    m_trajectory = std::make_unique<case_trajectory>(std::move(propagator), m_settings.start, std::move(request.times));
  }
  return *m_trajectory;
}

const space_weather_provider& analysis_context::space_weather() {
  if (!m_space_weather) m_space_weather = make_space_weather(m_settings.environment.space_weather);
  return *m_space_weather;
}

std::string analysis_context::analysis_key() const {
  if (m_analysis == nullptr) return "analyses";
  return m_analysis->where.describe() + ": analyses[" + std::to_string(m_index) + "]." + std::string(m_analysis->type());
}

}  // namespace satforge
