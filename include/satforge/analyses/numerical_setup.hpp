#pragma once
/// @file numerical_setup.hpp  The numerical propagator of a set of settings (forces, spacecraft,
/// environment, propagation): the force model, the integrator settings, the environment and the
/// settings' events, built once for the case propagator (case_propagator.hpp) and for Python's
/// propagate_numerical, so that the two propagate the same settings identically.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "satforge/analyses/case_settings.hpp"
#include "satforge/forces/force_factory.hpp"
#include "satforge/propagation/numerical_propagator.hpp"
#include "satforge/time/eop.hpp"

namespace satforge {

/// A numerical propagator ready to run and what it is made of.
struct numerical_setup {
  std::unique_ptr<numerical_propagator<force_model_set>> propagator;
  numerical_propagator_settings integrator;  ///< equations, position tolerance, central GM
  std::vector<std::string> force_model;      ///< built_force_model::description: one line per term
  std::vector<orbit_event> events;           ///< the detectors of propagation.events, in order
};

/// Builds the propagator of `forces`, `spacecraft` and `environment` (make_force_model) with
/// `propagation`'s equations and position tolerance, the Earth orientation `eop` and the Sun and
/// Moon of forces.ephemeris, which must cover `span` ([first, last] epoch) when the force model
/// uses them (none: not checked); and the detectors of propagation.events (make_orbit_events,
/// with the force model's ephemeris and shadow radius). The settings are not validated here.
/// Throws invalid_input for settings the factories cannot build.
numerical_setup make_numerical_setup(const force_settings& forces, const spacecraft_settings& spacecraft,
                                     const environment_settings& environment, const propagation_settings& propagation,
                                     const eop_table& eop, const epoch& start,
                                     const std::optional<std::pair<epoch, epoch>>& span);

}  // namespace satforge
