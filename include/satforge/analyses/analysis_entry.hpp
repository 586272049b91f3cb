#pragma once
/// @file analysis_entry.hpp  The registry entry of one analysis (analysis_registry.hpp): the
/// primary template, specialised beside each analysis's runner, and what its validate() receives.
#include <string>
#include <string_view>

#include "satforge/analyses/analysis_context.hpp"
#include "satforge/analyses/case_settings.hpp"
#include "satforge/analyses/report.hpp"
#include "satforge/core/input_location.hpp"

namespace satforge {

/// Where an analysis's settings are checked: the case, the analysis's position and location, and
/// its key prefix ("analyses[2].atomic_oxygen").
struct analysis_check {
  const case_settings& settings;
  std::size_t index;
  const input_location& where;
  std::string key;
};

/// What the registry knows of an analysis besides its functions.
struct analysis_info {
  std::string_view name;               ///< the case-file name, e.g. "atomic_oxygen"
  bool uses_orbit = false;             ///< reads the case's trajectory
  bool uses_spacecraft_model = false;  ///< needs the spacecraft geometry and mass model (torque analyses)
  bool reads_f107_ap = false;          ///< reads F10.7 and Ap (a CSSI space-weather source)
  /// builds the case's force model itself (spacecraft, forces, environment: the averaged
  /// lifetime), so those sections go with any propagator
  bool uses_force_model = false;
};

/// The registry entry of the analysis whose settings type is `Settings`: `static constexpr
/// analysis_info info`, validate, run and (optional) request; see analysis_registry.hpp.
template <class Settings>
struct analysis_entry;

}  // namespace satforge
