#pragma once
/// @file solar_radiation_pressure.hpp  Solar radiation pressure on a cannonball:
/// a = nu P (AU / |r - s|)^2 Cr (A / m) (r - s) / |r - s|, P = solar flux at 1 AU / c, nu the
/// shadow function (bodies/shadow.hpp: none, cylindrical, or conical with penumbra; the Moon's
/// conical shadow optional), s the geocentric Sun (Montenbruck & Gill, Satellite Orbits (2000),
/// eq. 3.75 and sec. 3.4.2). The shadow's event functions are in bodies/shadow.hpp (umbra_g,
/// penumbra_g) and serve as eclipse events.
#include <algorithm>
#include <string>
#include <vector>

#include "satforge/bodies/shadow.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/name_table.hpp"
#include "satforge/forces/force_term.hpp"

namespace satforge {

/// Earth shadow model for SRP.
enum class shadow_model { none, cylindrical, conical };

/// The one name table of shadow_model (forces.srp.shadow, Python's `shadow=`).
inline constexpr name_table<shadow_model, 3> shadow_model_names{
    {{{shadow_model::none, "none"}, {shadow_model::cylindrical, "cylindrical"}, {shadow_model::conical, "conical"}}},
    "a known shadow model"};

/// "none", "cylindrical" or "conical".
inline std::string_view to_string(shadow_model shadow) { return shadow_model_names.to_string(shadow); }

struct solar_radiation_pressure_term {
  double reflectivity_coefficient = 1.3;  ///< Cr [-]
  double area = 1.0;                      ///< [m^2]
  shadow_model shadow = shadow_model::conical;
  bool moon_shadow = false;
  double pressure_at_1au = constants::solar_pressure_1au;  ///< [N/m^2]
  double occulting_radius = constants::earth_radius;       ///< Earth radius for the shadow [m]

  unsigned requirements() const { return needs_sun | (moon_shadow ? needs_moon : 0u); }

  /// Fraction of the Sun seen (1 = full sunlight).
  double sunlit(const eval_context& c) const {
    double nu = 1.0;
    if (shadow == shadow_model::cylindrical) nu = cylindrical_shadow(c.r, c.sun_gcrf, occulting_radius);
    if (shadow == shadow_model::conical) nu = conical_shadow(c.r, c.sun_gcrf, occulting_radius);
    if (moon_shadow && nu > 0.0)
      nu = std::min(nu, conical_shadow(c.r - c.moon_gcrf, c.sun_gcrf - c.moon_gcrf, constants::moon_radius));
    return nu;
  }

  vec3 acceleration(const eval_context& c) const {
    const double nu = sunlit(c);
    if (nu <= 0.0) return vec3::Zero();
    const vec3 d = c.r - c.sun_gcrf;  // from the Sun to the satellite
    const double dn = d.norm();
    const double scale = constants::au / dn;
    return (nu * pressure_at_1au * scale * scale * reflectivity_coefficient * area / c.mass / dn) * d;
  }
  /// Shadow boundaries (penumbra and umbra of the conical model, the cylinder's edge): the
  /// propagator restarts there instead of stepping across the jump in the acceleration's slope.
  std::vector<switching_function> switching_functions() const {
    const double radius = occulting_radius;
    if (shadow == shadow_model::cylindrical)
      return {[radius](const eval_context& c) { return cylindrical_shadow_g(c.r, c.sun_gcrf, radius); }};
    if (shadow == shadow_model::conical)
      return {[radius](const eval_context& c) { return penumbra_g(c.r, c.sun_gcrf, radius); },
              [radius](const eval_context& c) { return umbra_g(c.r, c.sun_gcrf, radius); }};
    return {};
  }
  std::string name() const { return "solar radiation pressure"; }
};

}  // namespace satforge
