/// @file case_trajectory.cpp  The case's one trajectory (see case_trajectory.hpp).
#include "satforge/analyses/case_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace satforge {

std::vector<double> output_grid(double duration, double step) {
  std::vector<double> t;
  const auto n = static_cast<std::size_t>(std::floor(duration / step + 1e-9));
  t.reserve(n + 2);
  for (std::size_t k = 0; k <= n; ++k) t.push_back(static_cast<double>(k) * step);
  if (duration - t.back() > 1e-9 * step) t.push_back(duration);
  return t;
}

case_trajectory::case_trajectory(std::unique_ptr<case_propagator> propagator, const epoch& start,
                                 std::vector<double> requested)
    : m_propagator(std::move(propagator)), m_start(start), m_end(std::numeric_limits<double>::infinity()) {
  if (m_propagator->analytic()) return;
  std::sort(requested.begin(), requested.end());
  requested.erase(std::unique(requested.begin(), requested.end()), requested.end());
  if (requested.empty()) requested.push_back(0.0);
  m_samples = m_propagator->propagate(requested);
  m_end = m_samples.times.empty() ? 0.0 : m_samples.times.back();
}

std::optional<cartesian_state> case_trajectory::state_at(double t) const {
  if (m_propagator->analytic()) return m_propagator->state_at(t);
  // A requested time, matched within 1 us (an analysis may recompute its times with round-off).
  constexpr double match = 1e-6;
  const auto it = std::lower_bound(m_samples.times.begin(), m_samples.times.end(), t - match);
  if (it != m_samples.times.end() && std::abs(*it - t) <= match) {
    return m_samples.states_gcrf[static_cast<std::size_t>(it - m_samples.times.begin())];
  }
  if (t > m_end) return std::nullopt;
  throw std::logic_error("case_trajectory: t = " + std::to_string(t) +
                         " s was not requested before the numerical propagation (an analysis must request its times)");
}

trajectory case_trajectory::sample(const std::vector<double>& times, std::string* end_note) const {
  trajectory out;
  out.times.reserve(times.size());
  out.epochs.reserve(times.size());
  out.states_gcrf.reserve(times.size());
  std::string why;
  for (double t : times) {
    std::optional<cartesian_state> s;
    if (m_propagator->analytic()) {
      s = m_propagator->state_at(t, &why);
    } else {
      s = state_at(t);
      if (!s) why = m_samples.end_note;
    }
    if (!s) break;
    out.times.push_back(t);
    out.epochs.push_back(m_start + t);
    out.states_gcrf.push_back(*s);
  }
  if (end_note != nullptr) *end_note = out.times.size() < times.size() ? why : std::string();
  return out;
}

std::string case_trajectory::used_note() const {
  return "Orbit: the case's trajectory, " + description().summary + ".";
}

}  // namespace satforge
