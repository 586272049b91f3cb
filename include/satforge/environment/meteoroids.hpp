#pragma once
/// @file meteoroids.hpp  The Grün et al. (1985) interplanetary meteoroid flux as the ECSS space
/// environment standard defines it, with the Earth's gravitational focusing, the Earth's
/// shielding and the spacecraft-motion factor at an orbit's altitude.
///
/// References:
/// - Grün, Zook, Fechtig and Giese (1985), "Collisional balance of the meteoritic complex",
///   Icarus 62, 244-272 (the interplanetary flux at 1 AU).
/// - ECSS-E-ST-10-04C (15 Nov 2008), "Space environment", section 10.2.4.1 eq. (101): the
///   unshielded isotropic flux F_met,0(m) of particles of mass m or larger on a one-sided,
///   randomly oriented flat plate, F_met,0 = 3.15576e7 (F1 + F2 + F3) m^-2 yr^-1 with
///   F1 = (2.2e3 m^0.306 + 15)^-4.38, F2 = 1.3e-9 (m + 1e11 m^2 + 1e27 m^4)^-0.36,
///   F3 = 1.3e-16 (m + 1e6 m^2)^-0.85, m in g; Annex C.1.3 eqs. (C-13), (C-14): the Earth
///   shielding factor sf = (1 + cos eta)/2, sin eta = (R_E + 100 km)/(R_E + h), R_E = 6378 km
///   (100 km for the atmosphere); Annex C.1.3.2: the spacecraft-motion enhancement K, the mean
///   over the velocity distribution of v_rel / v.
/// - Velocity distribution: the NASA SSP 30425 Rev. B analytic distribution of meteoroid speeds
///   at the top of the atmosphere (Anderson and Smith 1994, NASA TM-4527): n(v) = 0.112 for 11.1 <= v < 16.3 km/s, 3.328e5 v^-5.34 for
///   16.3 <= v < 55 km/s, 1.695e-4 for 55 <= v <= 72.2 km/s, normalised here over
///   [11.1, 72.2] km/s. NOTE: this is not the standard's distribution. ECSS-E-ST-10-04C Rev. 1
///   (2020) Table C-1 is the HRMP distribution (Taylor 1995) at infinity, 0.5-71.5 km/s, whose
///   mean speed at 400 km is 19.7 km/s (Fig. J-4 note) against 16.7 km/s here; its G at 400 km
///   by eq. (C-18) is 2.30 against 2.07 here (Table J-6 itself says 2.00, see the tests).
/// - Gravitational focusing (Öpik 1951, written here from energy conservation; the same law as
///   ECSS-E-ST-10-04C Rev. 1 Annex C.1.5.1 eqs. (C-13)-(C-18), G(v_inf) = 1 + v_esc^2 / v_inf^2
///   weighted over the distribution at infinity): a
///   meteoroid of speed v at 100 km altitude has the speed at infinity v_inf^2 = v^2 -
///   v_esc(100 km)^2 and v_h^2 = v_inf^2 + v_esc(h)^2 at altitude h; the flux onto an
///   isotropically exposed surface scales as v_h^2 / v_inf^2 = 1 + v_esc(h)^2 / v_inf^2
///   (energy conservation and Liouville's theorem for an isotropic population). The flux at
///   1 AU is the 100-km distribution unfocused: weights n(v) / G(v, 100 km), normalised.
///
/// Units: masses in kg at this interface (the formula's grams are internal), fluxes in
/// m^-2 s^-1 (per_year() converts), speeds in m/s, altitudes in m.
/// Validity: the Grün fit covers 1e-18 g to 1e2 g (Grün et al. 1985, Fig. 1); ECSS applies it
/// near 1 AU. Masses outside [1e-21 kg, 1e-1 kg] (1e-18 g .. 100 g) throw invalid_input.
#include <vector>

#include "satforge/core/constants.hpp"

namespace satforge {

/// Seconds in the Julian year that converts the ECSS per-year fluxes (3.15576e7 s).
inline constexpr double seconds_per_julian_year = constants::julian_year;

/// Lower and upper mass limits [kg] of the Grün flux as implemented here (1e-18 g, 100 g).
inline constexpr double grun_min_mass = 1e-21;
inline constexpr double grun_max_mass = 1e-1;

/// Cumulative interplanetary meteoroid flux at 1 AU [m^-2 s^-1] of particles of mass >= `mass`
/// [kg] onto a one-sided randomly oriented flat plate, no Earth focusing or shielding
/// (ECSS-E-ST-10-04C eq. 101). Throws invalid_input outside [grun_min_mass, grun_max_mass].
double grun_interplanetary_flux(double mass);

/// The meteoroid speed distribution used with the Grün flux.
struct meteoroid_velocity_bin {
  double speed = 0.0;   ///< bin centre [m/s]
  double weight = 0.0;  ///< fraction of the flux in the bin (the bins sum to 1)
};

/// The SSP 30425 speed distribution at 100 km altitude (see the file comment), in bins of
/// `bin_width` [m/s] (default 0.1 km/s) over [11.1, 72.2] km/s, weights normalised to 1.
/// Throws invalid_input for a bin width <= 0 or > 10 km/s.
std::vector<meteoroid_velocity_bin> ssp30425_velocity_distribution(double bin_width = 100.0);

/// Earth escape speed [m/s] at altitude `altitude` [m] above R_E = 6378 km (ECSS's radius)
/// for GM = constants::earth_gm.
double earth_escape_speed(double altitude);

/// Earth shielding factor (1 + cos eta)/2, sin eta = (R_E + 100 km)/(R_E + h), R_E = 6378 km
/// (ECSS-E-ST-10-04C eqs. C-13, C-14), for altitude h [m]. Throws invalid_input for h < 100 km
/// (below the atmosphere's 100 km the formula is undefined).
double earth_shielding_factor(double altitude);

/// Meteoroid environment at an orbit altitude, for a randomly oriented (tumbling) flat plate.
struct meteoroid_environment {
  double altitude = 0.0;                ///< [m]
  double spacecraft_speed = 0.0;        ///< speed of the spacecraft used for K [m/s]
  double focusing_factor = 1.0;         ///< gravitational enhancement G(h) relative to 1 AU [-]
  double shielding_factor = 1.0;        ///< Earth shielding sf(h) [-]
  double motion_factor = 1.0;           ///< spacecraft-motion enhancement K [-]
  double mean_impact_speed = 0.0;       ///< flux-weighted mean relative impact speed [m/s]
  /// Speed distribution at the altitude (focused, before the spacecraft motion), weights sum to 1.
  std::vector<meteoroid_velocity_bin> velocity_distribution;

  /// Total factor G sf K applied to the interplanetary flux.
  double total_factor() const { return focusing_factor * shielding_factor * motion_factor; }
};

/// The focusing, shielding and motion factors at `altitude` [m] for a spacecraft moving at
/// `spacecraft_speed` [m/s] (e.g. the circular speed; 0 ignores the motion). The motion factor
/// of a tumbling plate in an isotropic stream of speed v is the direction-mean of |v - u| / v:
/// 1 + u^2/(3 v^2) for u <= v (the exact average over the sphere), weighted by the focused
/// distribution; the mean impact speed is sum w_k <|v_k - u|> weighted by the flux. Throws
/// invalid_input for altitude < 100 km or a negative or non-finite speed. (For u > v the mean
/// is u + v^2/(3u); both branches are used.)
meteoroid_environment meteoroid_environment_at(double altitude, double spacecraft_speed,
                                               double bin_width = 100.0);

/// Cumulative meteoroid flux [m^-2 s^-1] of mass >= `mass` [kg] on a randomly oriented plate in
/// the environment `env`: F_met,0(m) G sf K (ECSS-E-ST-10-04C eq. C-15).
double meteoroid_flux(const meteoroid_environment& env, double mass);

/// Mass [kg] of a sphere of `diameter` [m] and `density` [kg/m^3] (pi/6 rho d^3); throws
/// invalid_input for non-positive values.
double sphere_mass(double diameter, double density);
/// Diameter [m] of a sphere of `mass` [kg] and `density` [kg/m^3]; throws invalid_input for
/// non-positive values.
double sphere_diameter(double mass, double density);

}  // namespace satforge
