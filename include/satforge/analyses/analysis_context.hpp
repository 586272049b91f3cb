#pragma once
/// @file analysis_context.hpp  What every analysis runner receives besides its own settings: the
/// case, the case's Earth orientation, its one trajectory and space weather (each built once, on
/// first use), and the typed results of earlier analyses. An analysis never calls another.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "satforge/analyses/case_settings.hpp"
#include "satforge/analyses/case_trajectory.hpp"
#include "satforge/analyses/torque_results.hpp"
#include "satforge/atmosphere/space_weather.hpp"
#include "satforge/environment/debris.hpp"
#include "satforge/propagation/event_settings.hpp"
#include "satforge/time/eop.hpp"

namespace satforge {

/// What the analyses ask of a numerical trajectory before it is propagated (run_case collects it
/// from the registry).
struct trajectory_request {
  std::vector<double> times;           ///< [s since the case epoch], any order
  std::vector<event_settings> events;  ///< events besides propagation.events (e.g. a re-entry stop)
};

/// The run of one case: shared inputs built once, earlier results, the analysis being run.
class analysis_context {
 public:
  /// `request` gives, when asked, every time [s since the case epoch] the analyses will read from a
  /// numerical trajectory and the events they add to it (run_case collects them from the registry).
  analysis_context(const case_settings& settings, std::function<trajectory_request()> request);

  const case_settings& settings() const { return m_settings; }
  /// The Earth orientation parameters of propagation.eop (loaded on first use).
  const eop_table& eop();
  /// The case's one trajectory (propagated on first use).
  const case_trajectory& trajectory();
  /// The case's space-weather provider, environment.space_weather (built on first use).
  const space_weather_provider& space_weather();

  /// The analysis being run: its entry in the case and its position.
  const analysis_settings& analysis() const { return *m_analysis; }
  std::size_t analysis_index() const { return m_index; }
  /// "x.yaml:12:5: analyses[2].atomic_oxygen": the prefix of this analysis's run-time errors.
  std::string analysis_key() const;
  void begin(const analysis_settings& analysis, std::size_t index) {
    m_analysis = &analysis;
    m_index = index;
  }

  /// The NASA-91 inputs of the last `debris` analysis (the `impacts` analysis uses its flux).
  std::optional<nasa91_inputs> debris;
  /// The torques of the latest disturbance_torques analysis (actuator_sizing uses them).
  std::optional<disturbance_torque_result> torques;

 private:
  const case_settings& m_settings;
  std::function<trajectory_request()> m_request;
  std::optional<eop_table> m_eop;
  std::unique_ptr<case_trajectory> m_trajectory;
  std::shared_ptr<const space_weather_provider> m_space_weather;
  const analysis_settings* m_analysis = nullptr;
  std::size_t m_index = 0;
};

}  // namespace satforge
