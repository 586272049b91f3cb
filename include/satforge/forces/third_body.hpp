#pragma once
/// @file third_body.hpp  Third-body attraction of the Sun or the Moon on an Earth satellite:
/// direct and indirect terms, a = GM [ (s - r)/|s - r|^3 - s/|s|^3 ] (Montenbruck & Gill,
/// Satellite Orbits (2000), eq. 3.37), the body's position s from the context (GCRF).
#include <string>

#include "satforge/core/constants.hpp"
#include "satforge/core/name_table.hpp"
#include "satforge/forces/eval_context.hpp"

namespace satforge {

/// Which third body.
enum class third_body_id { sun, moon };

/// The one name table of third_body_id (forces.third_body, Python's `third_bodies=`).
inline constexpr name_table<third_body_id, 2> third_body_names{
    {{{third_body_id::sun, "sun"}, {third_body_id::moon, "moon"}}}, "a third body"};

/// "sun" or "moon".
inline std::string_view to_string(third_body_id body) { return third_body_names.to_string(body); }

struct third_body_term {
  third_body_id body = third_body_id::sun;
  double gm = constants::sun_gm;  ///< [m^3/s^2]; use constants::moon_gm for the Moon
  unsigned requirements() const { return body == third_body_id::sun ? needs_sun : needs_moon; }
  vec3 acceleration(const eval_context& c) const {
    const vec3& s = body == third_body_id::sun ? c.sun_gcrf : c.moon_gcrf;
    const vec3 d = s - c.r;
    const double dn = d.norm(), sn = s.norm();
    return gm * (d / (dn * dn * dn) - s / (sn * sn * sn));
  }
  std::string name() const { return body == third_body_id::sun ? "Sun third body" : "Moon third body"; }
};

}  // namespace satforge
