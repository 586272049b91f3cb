#pragma once
/// @file case_propagator.hpp  One interface over the propagators a case can choose (Kepler,
/// J2 secular, SGP4, numerical) and the one factory that builds it from the case's settings
/// (orbit, propagation, forces, spacecraft, environment) with the case's Earth orientation.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "satforge/analyses/case_settings.hpp"
#include "satforge/analyses/report.hpp"
#include "satforge/core/types.hpp"
#include "satforge/propagation/numerical_propagator.hpp"
#include "satforge/time/eop.hpp"

namespace satforge {

/// What a propagator says about itself in a report: the propagate section's title and its
/// propagator-specific scalars and notes.
struct propagator_description {
  std::string title;                   ///< e.g. "kepler, two-body"
  std::string summary;                 ///< one line naming the propagator (analysis notes)
  std::vector<report_scalar> scalars;  ///< e.g. the SGP4 element set, the numerical integrator
  std::vector<std::string> notes;
};

/// The states of one propagation at requested times, ending early where the propagator stopped.
struct propagated_samples {
  std::vector<double> times;                  ///< [s] since the case epoch, those reached
  std::vector<cartesian_state> states_gcrf;   ///< [m], [m/s]
  std::vector<orbit_event_occurrence> events; ///< numerical: the case's events that occurred
  bool stopped_by_event = false;              ///< numerical: a stopping event ended it
  std::string end_note;                       ///< why it ended before the last time ("" if it did not)
  solver_statistics statistics;               ///< numerical: CVODE's counters
  double final_mass = 0.0;                    ///< [kg] numerical
  double final_time = 0.0;                    ///< [s] numerical: where the integration ended (a stop)
  cartesian_state final_state_gcrf;           ///< numerical: the state there (after any burn)
};

/// A case's propagator. Analytic propagators evaluate any time on its own; the numerical one
/// integrates once over a sorted list of times.
class case_propagator {
 public:
  virtual ~case_propagator() = default;
  /// True when state_at() can evaluate any time independently (Kepler, J2 secular, SGP4).
  virtual bool analytic() const = 0;
  /// Analytic propagators: the GCRF state `t` [s] after the case epoch, or nullopt (with the reason
  /// in `why` when given) where the model cannot evaluate it (SGP4 after decay).
  virtual std::optional<cartesian_state> state_at(double t, std::string* why = nullptr) const = 0;
  /// The states at `times` [s since the case epoch, ascending, >= 0]: one integration for the
  /// numerical propagator (with the case's events), evaluations for the analytic ones (ending at
  /// the first time they cannot evaluate). Throws propagation_error for numerical failure.
  virtual propagated_samples propagate(const std::vector<double>& times) const = 0;
  /// The GCRF state at the case epoch as this propagator starts from it (SGP4: its own constants).
  const cartesian_state& initial_state() const { return m_initial; }
  const propagator_description& description() const { return m_description; }

 protected:
  cartesian_state m_initial;
  propagator_description m_description;
};

/// The Earth orientation parameters a case asks for (propagation.eop: default, none or a path;
/// empty table for none). Throws invalid_input naming propagation.eop for an unreadable file.
eop_table case_eop(const propagation_settings& propagation);

/// Builds the case's propagator (propagation.propagator) with the case's Earth orientation `eop`.
/// Numerical: the force model of forces/spacecraft/environment; a space-weather or JB2008 source
/// that does not cover the propagation is reported here (invalid_input naming
/// environment.space_weather), before anything is integrated.
std::unique_ptr<case_propagator> make_case_propagator(const case_settings& settings, const eop_table& eop,
                                                      const std::vector<event_settings>& further_events = {});

}  // namespace satforge
