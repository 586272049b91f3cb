#pragma once
/// @file harris_priester.hpp  The modified Harris-Priester atmosphere: a static density table
/// for mean solar activity with the diurnal bulge.
///
/// Reference: O. Montenbruck & E. Gill, Satellite Orbits: Models, Methods and Applications
/// (Springer, 2000), section 3.5.2 and Table 3.8 (after Harris & Priester 1962, as modified
/// there). Density at height h above the reference ellipsoid and angle psi from the apex of the
/// diurnal bulge:
///   rho = rho_min(h) + (rho_max(h) - rho_min(h)) cos^n(psi/2),
///   cos^n(psi/2) = ((1 + cos psi) / 2)^(n/2),
/// with rho_min (antapex) and rho_max (apex) interpolated exponentially between the table rows
/// h_i <= h < h_(i+1): rho(h) = rho(h_i) exp((h_i - h) / H_i), H_i = (h_i - h_(i+1)) /
/// ln(rho(h_(i+1)) / rho(h_i)). The apex lies at the Sun's declination, lagging it by 30 deg in
/// right ascension (towards the afternoon: RA_apex = RA_sun + 30 deg). M&G recommend n = 2 for
/// low-inclination orbits and n = 6 for polar orbits (harris_priester_exponent_for_inclination).
///
/// Frames: M&G work in the true-of-date frame; here the bulge rotation (+30 deg) is about the
/// ITRF z axis, which differs from the true pole only by polar motion (< 1"), so this is their
/// form. (Rotating about the GCRF z axis instead would put the apex ~0.3 deg off in 2026.) The
/// Sun: in the drag force term (forces/drag.hpp), the propagation's own (its ephemeris, by
/// default DE421, rotated into ITRF with its Earth orientation), through
/// density(t, r_itrf, sun_itrf); in the standalone density(t, r_itrf) (the Python and analysis
/// API), sun_position_low_precision (M&G eqs. 3.38-3.45, worst 0.6' in direction) rotated into
/// ITRF with an owned earth_orientation_cache: the two differ by up to 8.6e-5 relative in density
/// (measured over a day at 500 km, tests/unit/forces/test_force_constants.cpp; with Orekit's DE440
/// Sun the DE421 one agrees far closer, tests/validation/test_harris_priester_sun.cpp).
///
/// Validity: heights from the first to the last row (100 to 1000 km for M&G's table). Below the
/// first row density() throws domain_error (as Orekit's HarrisPriester); above the last it is 0
/// (M&G's and Orekit's choice). Heights are geodetic (WGS-84, frames/geodetic.hpp).
/// The model has no solar-cycle or geomagnetic dependence: the table is for mean activity.
/// Cost: ~0.5 us per density(epoch, r_itrf) call (Release, measured on the project's loaded
/// 2-core machine: the Sun series, the cached rotation, the geodetic height and two pow calls).
#include <string>
#include <vector>

#include "satforge/core/types.hpp"
#include "satforge/frames/earth_orientation_cache.hpp"
#include "satforge/time/eop.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// One row of a Harris-Priester table (SI).
struct harris_priester_row {
  double height = 0.0;   ///< height above the reference ellipsoid [m]
  double rho_min = 0.0;  ///< antapex (minimum) density [kg/m^3], > 0
  double rho_max = 0.0;  ///< apex (maximum) density [kg/m^3], >= rho_min
};

/// The cosine exponent n for an orbit of `inclination` [rad], 0..pi: M&G (sec. 3.5.2) give n = 2
/// for low inclinations and n = 6 for polar orbits; between them satforge interpolates linearly
/// in the inclination folded to 0..90 deg: n = 2 + 4 i'/90 deg, i' = min(i, 180 deg - i) (so 4,
/// Orekit's default, at 45 deg). Throws invalid_input outside [0, pi] or for a non-finite value.
double harris_priester_exponent_for_inclination(double inclination);

/// The modified Harris-Priester model (see the file comment). Copyable. Not thread-safe: density()
/// updates the owned (mutable) Earth-orientation cache; use one copy per thread (force_model_set
/// copies clone it).
class harris_priester_atmosphere {
 public:
  /// Orekit's default exponent (HarrisPriester.N_DEFAULT), between M&G's 2 and 6.
  static constexpr double default_exponent = 4.0;

  /// `data_directory()`/atmosphere/harris_priester_mg2000.csv (M&G Table 3.8).
  static std::string default_table_path();

  /// Reads a table file: '#' comment lines, a header line, then `height_km, rho_min, rho_max`
  /// rows with densities in g/km^3 (M&G's units; 1 g/km^3 = 1e-12 kg/m^3). Throws invalid_input
  /// naming the file and line when it cannot be read or a row is invalid (see the constructor).
  static std::vector<harris_priester_row> load_table(const std::string& path);

  /// M&G's table (default_table_path()) with cosine exponent `exponent` (> 0; M&G: 2..6) and the
  /// EOP used to rotate the Sun into ITRF (empty: zero EOP; UT1-UTC < 0.9 s moves the bulge by
  /// < 0.004 deg).
  explicit harris_priester_atmosphere(double exponent = default_exponent, eop_table eop = {});

  /// A given table: at least 2 rows, heights strictly increasing, 0 < rho_min <= rho_max.
  /// Throws invalid_input otherwise or for an exponent that is not finite and > 0.
  harris_priester_atmosphere(std::vector<harris_priester_row> table, double exponent, eop_table eop = {});

  /// Density [kg/m^3] at geodetic `height` [m] and cos(psi) of the angle from the bulge apex.
  /// Throws domain_error below the first row; 0 above the last.
  double density_at(double height, double cos_psi) const;

  /// Density [kg/m^3] at the ITRF position `r_itrf` [m] with the Sun at `sun_itrf` (any length).
  double density_with_sun(const vec3& r_itrf, const vec3& sun_itrf) const;

  /// Density [kg/m^3] at `t` and the ITRF position [m] (Sun from sun_position_low_precision).
  double density(const epoch& t, const vec3& r_itrf) const;

  /// Density [kg/m^3] at the ITRF position [m] with the Sun at `sun_itrf` [m, ITRF] given by the
  /// caller (the drag term passes its environment's Sun); density_with_sun (the model is static:
  /// `t` is not used).
  double density(const epoch& t, const vec3& r_itrf, const vec3& sun_itrf) const {
    (void)t;
    return density_with_sun(r_itrf, sun_itrf);
  }

  /// Unit vector towards the bulge apex, in the frame of `sun` (ITRF: rotated by +30 deg about z).
  static vec3 bulge_apex_direction(const vec3& sun);

  /// The minimum (antapex) and maximum (apex) densities [kg/m^3] at geodetic `height` [m].
  /// Throws domain_error below the first row; both 0 above the last.
  void limits_at(double height, double& rho_min, double& rho_max) const;

  double exponent() const { return m_exponent; }
  const std::vector<harris_priester_row>& table() const { return m_table; }
  std::string name() const;

 private:
  std::vector<harris_priester_row> m_table;
  double m_exponent;
  mutable earth_orientation_cache m_orientation;
};

}  // namespace satforge
