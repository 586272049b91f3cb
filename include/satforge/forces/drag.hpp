#pragma once
/// @file drag.hpp  Atmospheric drag on a cannonball (Cd, area, mass) in the atmosphere rotating
/// with the Earth: a = -1/2 rho Cd (A / m) |v_rel| v_rel, v_rel = v - omega x r (Vallado 4th ed.
/// eq. 8-25 and 8-31; Montenbruck & Gill eq. 3.97), omega along the ITRF pole. Any atmosphere
/// with `double density(const epoch&, const vec3& r_itrf) const` (atmosphere/), erased form
/// drag_term<shared_atmosphere>. An atmosphere that also has
/// `double density(const epoch&, const vec3& r_itrf, const vec3& sun_itrf) const` (Harris-Priester)
/// gets the Sun of the propagation's environment (the force model's ephemeris, rotated into ITRF
/// with the context's Earth orientation) instead of its own.
#include <string>
#include <type_traits>
#include <utility>

#include "satforge/forces/eval_context.hpp"

namespace satforge {

/// Whether `Atmosphere` takes the Sun from its caller: `density(epoch, r_itrf, sun_itrf)`.
template <class Atmosphere, class = void>
struct atmosphere_takes_sun : std::false_type {};
template <class Atmosphere>
struct atmosphere_takes_sun<Atmosphere,
                            std::void_t<decltype(std::declval<const Atmosphere&>().density(
                                std::declval<const epoch&>(), std::declval<const vec3&>(), std::declval<const vec3&>()))>>
    : std::true_type {};

/// Velocity [m/s] relative to the atmosphere co-rotating with the Earth, v - omega x r, in GCRF:
/// omega = `rotation_rate` [rad/s] about the ITRF pole (row 2 of `gcrf_to_itrf`).
inline vec3 velocity_relative_to_atmosphere(const vec3& r_gcrf, const vec3& v_gcrf, const mat3& gcrf_to_itrf,
                                            double rotation_rate) {
  const vec3 pole_gcrf = gcrf_to_itrf.row(2).transpose();  // ITRF z axis in GCRF
  return v_gcrf - rotation_rate * pole_gcrf.cross(r_gcrf);
}

template <class Atmosphere>
struct drag_term {
  Atmosphere atmosphere;
  double drag_coefficient = 2.2;  ///< Cd [-]
  double area = 1.0;              ///< cross-section [m^2]
  static constexpr bool takes_sun = atmosphere_takes_sun<Atmosphere>::value;
  unsigned requirements() const { return needs_earth_orientation | (takes_sun ? needs_sun : 0u); }
  vec3 acceleration(const eval_context& c) const {
    const vec3 v_rel = velocity_relative_to_atmosphere(c.r, c.v, c.gcrf_to_itrf, c.earth_rotation_rate);
    double rho = 0.0;
    if constexpr (takes_sun) {
      rho = atmosphere.density(c.at, c.gcrf_to_itrf * c.r, c.gcrf_to_itrf * c.sun_gcrf);
    } else {
      rho = atmosphere.density(c.at, c.gcrf_to_itrf * c.r);
    }
    return (-0.5 * rho * drag_coefficient * area / c.mass * v_rel.norm()) * v_rel;
  }
  std::string name() const { return "drag (" + atmosphere.name() + ")"; }
};

}  // namespace satforge
