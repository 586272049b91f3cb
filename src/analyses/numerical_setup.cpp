/// @file numerical_setup.cpp  Settings -> a numerical propagator (numerical_setup.hpp).
#include "satforge/analyses/numerical_setup.hpp"

#include "satforge/propagation/event_factory.hpp"

namespace satforge {

numerical_setup make_numerical_setup(const force_settings& forces, const spacecraft_settings& spacecraft,
                                     const environment_settings& environment, const propagation_settings& propagation,
                                     const eop_table& eop, const epoch& start,
                                     const std::optional<std::pair<epoch, epoch>>& span) {
  built_force_model model = make_force_model(forces, spacecraft, environment.atmosphere, environment.space_weather);
  numerical_setup out;
  out.integrator.form = propagation.equations;
  out.integrator.position_tolerance = propagation.position_tolerance;
  out.integrator.central_gm = model.central_gm;
  environment_provider env = span ? make_environment(eop, forces.ephemeris, model.forces.requirements(), span->first,
                                                     span->second)
                                  : make_environment(eop, forces.ephemeris);
  out.propagator =
      std::make_unique<numerical_propagator<force_model_set>>(std::move(model.forces), out.integrator, std::move(env));
  out.force_model = std::move(model.description);
  out.events = make_orbit_events(propagation.events, start, eop, forces.ephemeris, forces.srp.earth_radius);
  return out;
}

}  // namespace satforge
