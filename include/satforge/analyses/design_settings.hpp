#pragma once
/// @file design_settings.hpp  Settings of the orbit-design analyses (design_sso, design_rgt,
/// design_frozen, design_walker), shared by case files (analyses: [{design_sso: {...}}]), the
/// CLI (`satforge design sso|rgt|frozen|walker`) and Python. SI units (m, rad); "not given" is
/// NaN where a value may be omitted.
#include <limits>
#include <string>

#include "satforge/core/name_table.hpp"

namespace satforge {

/// NaN: a value that was not given.
inline constexpr double design_not_given = std::numeric_limits<double>::quiet_NaN();

/// design_sso: a sun-synchronous orbit from its altitude (-> inclination) or its inclination
/// (-> altitude), optionally its node placed at a local time, and the beta angle and eclipse
/// over `beta_days` from the case epoch.
struct design_sso_settings {
  double altitude = design_not_given;     ///< mean a - R [m] (exactly one of altitude, inclination)
  double inclination = design_not_given;  ///< mean i [rad]
  double eccentricity = 0.0;              ///< mean e [-]
  double ltan_hours = design_not_given;   ///< local time of the ascending node [h], optional
  double beta_days = 365.0;               ///< beta-angle history length [days] (0: none)
};

/// design_rgt: one repeat ground track (revolutions and days given) or every one in an altitude
/// range repeating within max_days.
struct design_rgt_settings {
  int revolutions = 0;                  ///< k (0: search the range)
  int days = 0;                         ///< m (0: search the range)
  double min_altitude = 400e3;          ///< [m] (search)
  double max_altitude = 1000e3;         ///< [m] (search)
  int max_days = 3;                     ///< [1, 100] (search)
  bool sun_synchronous = true;          ///< false: use `inclination`
  double inclination = design_not_given;  ///< mean i [rad] when not sun-synchronous
  double eccentricity = 0.0;            ///< mean e [-]
};

/// design_frozen: the J2/J3 frozen eccentricity and perigee at an altitude and inclination
/// (sun-synchronous when the inclination is not given).
struct design_frozen_settings {
  double altitude = design_not_given;     ///< mean a - R [m], required
  double inclination = design_not_given;  ///< mean i [rad]; not given: sun-synchronous
};

/// The Walker pattern types (design_walker.type): delta (nodes over 360 deg) or star (over 180
/// deg), as design_walker_settings::star.
inline constexpr name_table<bool, 2> walker_type_names{{{{false, "delta"}, {true, "star"}}}, "a Walker pattern type"};

/// design_walker: every satellite's mean elements of a Walker pattern i:t/p/f.
struct design_walker_settings {
  std::string pattern;                ///< "i:t/p/f" (i in deg) or "t/p/f" with `inclination`
  double inclination = design_not_given;  ///< [rad] when the pattern has no "i:"
  double altitude = design_not_given;     ///< mean a - R [m], required
  bool star = false;                  ///< star pattern (nodes over 180 deg)
  double raan0 = 0.0;                 ///< node of plane 0 [rad]
};

}  // namespace satforge
