#pragma once
/// @file case_trajectory.hpp  The case's one trajectory: the case's propagator (case_propagator.hpp)
/// with the case's Earth orientation, run once and shared by every analysis through the context.
/// Analytic propagators answer any time directly; the numerical one is integrated once over the
/// union of the times every analysis asked for before the run (analysis_entry::request).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "satforge/analyses/case_propagator.hpp"
#include "satforge/core/types.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// A propagated orbit on a time grid: epochs and GCRF states.
struct trajectory {
  std::vector<double> times;                 ///< [s] since the case epoch
  std::vector<epoch> epochs;
  std::vector<cartesian_state> states_gcrf;  ///< [m], [m/s]
};

/// The case's trajectory.
class case_trajectory {
 public:
  /// Runs `propagator` from `start`; the numerical one over `requested` [s since start, any order,
  /// duplicates allowed], the analytic ones on demand.
  case_trajectory(std::unique_ptr<case_propagator> propagator, const epoch& start, std::vector<double> requested);

  const epoch& start() const { return m_start; }
  const case_propagator& propagator() const { return *m_propagator; }
  const propagator_description& description() const { return m_propagator->description(); }

  /// The GCRF state `t` [s] after the case epoch; nullopt past the end of the trajectory (a
  /// stopping event, SGP4 decay). Numerical: `t` must be one of the requested times, within 1 us (throws
  /// std::logic_error naming t otherwise: an analysis that did not request its times).
  std::optional<cartesian_state> state_at(double t) const;

  /// The states at `times` (ascending) up to the first past the end; `end_note` (when given)
  /// receives why it ended early ("" if it did not).
  trajectory sample(const std::vector<double>& times, std::string* end_note = nullptr) const;

  /// Numerical: the last integrated time [s] (the end, or where a stopping event ended it);
  /// analytic: +infinity (SGP4 ends where state_at says so).
  double end_time() const { return m_end; }
  /// Numerical: what one run over every requested time returned (events, statistics).
  const propagated_samples& integrated() const { return m_samples; }

  /// "numerical (CVODE Adams, modified equinoctial elements), the case's one trajectory" for
  /// the notes of the analyses that use it.
  std::string used_note() const;

 private:
  std::unique_ptr<case_propagator> m_propagator;
  epoch m_start;
  propagated_samples m_samples;  ///< numerical only
  double m_end;
};

/// Output times [s from the case epoch]: 0, step, 2 step, ... and `duration` itself.
std::vector<double> output_grid(double duration, double step);

}  // namespace satforge
