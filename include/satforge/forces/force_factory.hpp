#pragma once
/// @file force_factory.hpp  Settings -> force model: the runtime force_model_set the case files
/// and Python use (DESIGN.md, "settings -> factory -> models").
#include <memory>
#include <string>
#include <vector>

#include "satforge/atmosphere/atmosphere_settings.hpp"
#include "satforge/atmosphere/space_weather.hpp"
#include "satforge/forces/force_model_set.hpp"
#include "satforge/forces/force_settings.hpp"

namespace satforge {

/// A built force model and what it is.
struct built_force_model {
  force_model_set forces;
  double central_gm = 0.0;                ///< GM of the gravity model's central term [m^3/s^2]
  std::vector<std::string> description;   ///< one line per term, with its parameters
};

/// Builds the force model; drag (when forces.drag.enabled) in the atmosphere of `atmosphere` with
/// the indices of `space_weather`, built by the atmosphere factory (atmosphere_factory.hpp), or of
/// `provider` when given (built once and shared by many force models, e.g. a Monte Carlo's).
/// Throws invalid_input for settings it cannot build (unknown model or atmosphere names, degree
/// out of the field's range, a bad third body, an unreadable space-weather file).
built_force_model make_force_model(const force_settings& forces, const spacecraft_settings& spacecraft,
                                   const atmosphere_settings& atmosphere = {},
                                   const space_weather_settings& space_weather = {},
                                   std::shared_ptr<const space_weather_provider> provider = nullptr);

}  // namespace satforge
