#pragma once
/// @file sgp4.hpp  The SGP4/SDP4 analytic propagator of NORAD mean elements (two-line element
/// sets), near-Earth (SGP4) and deep-space (SDP4: lunar-solar periodics and secular rates,
/// 12-hour and 24-hour resonances) in one model, with output in the TEME frame.
///
/// References: Hoots & Roehrich, "Models for Propagation of NORAD Element Sets", Spacetrack
/// Report #3 (1980, reissued 1988); Vallado, Crawford, Hujsak & Kelso, "Revisiting Spacetrack
/// Report #3", AIAA 2006-6753 (2006), which fixes the one consolidated definition used by
/// every modern implementation (the "improved" operation mode, the WGS-72/WGS-84 constant
/// sets, the Lyddane choice at low inclination, the error codes). Section numbers below refer
/// to AIAA 2006-6753; the model equations are those of Spacetrack Report #3 sections 6 (SGP4)
/// and 10 (SDP4 deep-space terms) as consolidated there.
///
/// Verification (tests/validation/test_sgp4_vallado.cpp): the 33 element sets of AIAA
/// 2006-6753's verification file reproduce its tcppver.out at all 666 listed times to 1.2e-7 km
/// and 5e-10 km/s (the file's printed digits), with the same error codes at the same times in
/// the 7 cases that end early; against python-sgp4 2.27 (Vallado's C++) at full precision the
/// WGS-72, WGS-84 and WGS-72-old results are identical to the last bit.
///
/// Units: the model works internally in the SGP4 canonical units (Earth radii, minutes,
/// radians); the API takes SI (rad, rad/s, s, m, m/s) except where stated, and the raw
/// `propagate_minutes` answer is in km and km/s like the published verification output.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "satforge/core/name_table.hpp"
#include "satforge/core/types.hpp"
#include "satforge/frames/frame_id.hpp"
#include "satforge/time/eop.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// The gravitational constant sets SGP4 can run with (AIAA 2006-6753 section "Constants",
/// table 1): the historical WGS-72 set with the rounded xke of the original code, WGS-72
/// (the set NORAD element sets are fitted with, the default) and WGS-84.
enum class sgp4_gravity_model {
  wgs72_old,  ///< WGS-72 with xke = 0.0743669161 (Spacetrack Report #3 value)
  wgs72,      ///< WGS-72: mu 398600.8 km^3/s^2, Re 6378.135 km (the default, the one TLEs fit)
  wgs84,      ///< WGS-84: mu 398600.5 km^3/s^2, Re 6378.137 km, EGM-96 J2, J3, J4
};

/// The one name table of sgp4_gravity_model (propagation.sgp4_constants, Python's `gravity=`),
/// in the order messages list them: the default first.
inline constexpr name_table<sgp4_gravity_model, 3> sgp4_gravity_model_names{
    {{{sgp4_gravity_model::wgs72, "wgs72"},
      {sgp4_gravity_model::wgs84, "wgs84"},
      {sgp4_gravity_model::wgs72_old, "wgs72old"}}},
    "an SGP4 constant set"};

/// Parses "wgs72old", "wgs72" or "wgs84" (case-insensitive); throws invalid_input otherwise.
sgp4_gravity_model parse_sgp4_gravity_model(std::string_view name);
/// The name of a constant set ("wgs72old", "wgs72", "wgs84").
inline std::string_view to_string(sgp4_gravity_model model) { return sgp4_gravity_model_names.to_string(model); }

/// One SGP4 constant set in the model's units (AIAA 2006-6753 table 1 / getgravconst).
struct sgp4_constants {
  double mu = 0.0;         ///< gravitational parameter [km^3/s^2]
  double radius = 0.0;     ///< equatorial radius Re [km]
  double xke = 0.0;        ///< sqrt(mu / Re^3) in Earth radii^1.5 per minute [1/min]
  double tumin = 0.0;      ///< minutes per canonical time unit, 1 / xke [min]
  double j2 = 0.0;         ///< unnormalised zonal J2
  double j3 = 0.0;         ///< unnormalised zonal J3
  double j4 = 0.0;         ///< unnormalised zonal J4
  double j3oj2 = 0.0;      ///< J3 / J2
};

/// The constants of a set (AIAA 2006-6753 table 1).
sgp4_constants sgp4_gravity_constants(sgp4_gravity_model model);

/// The Brouwer mean motion n0'' [rad/min] from the Kozai mean motion n0 [rad/min] of an element
/// set (Spacetrack Report #3 section 6 eqs. for a1, delta1, a0, delta0, n0''; AIAA 2006-6753
/// initl): a1 = (xke/n0)^(2/3), d1 = (3/4) J2 (3 cos^2 i - 1) / (1 - e^2)^(3/2), delta1 = d1/a1^2,
/// a0 = a1 (1 - delta1/3 - delta1^2 - 134/81 delta1^3), delta0 = d1/a0^2, n0'' = n0/(1 + delta0).
/// Exactly the arithmetic of the SGP4 initialisation. Valid for 0 <= e < 1, n0 > 0.
double sgp4_brouwer_mean_motion(double n_kozai, double eccentricity, double inclination,
                                const sgp4_constants& k);

/// Operation mode (AIAA 2006-6753 section "Operation mode"): `improved` ('i', the default) uses
/// the IAU-82 GMST for the Greenwich sidereal angle at epoch and no forced wrap of the node in
/// the Lyddane branch; `afspc` ('a') reproduces the AFSPC code: the 1970-based sidereal angle
/// formula and the node wrapped to [0, 2 pi) in the low-inclination Lyddane branch. (The 2020
/// reference code shipped in python-sgp4 2.27 computes the 1970-based angle but then uses the
/// IAU-82 one in both modes; here 'a' follows AIAA 2006-6753. The two angles differ by < 1e-6
/// rad, a few metres at geostationary distance; near-Earth satellites do not use the angle.)
enum class sgp4_opsmode { improved, afspc };

/// The one name table of sgp4_opsmode (propagation.sgp4_opsmode; Python's `opsmode=` also takes
/// the reference code's letters 'i' and 'a').
inline constexpr name_table<sgp4_opsmode, 2, 2> sgp4_opsmode_names{
    {{{sgp4_opsmode::improved, "improved"}, {sgp4_opsmode::afspc, "afspc"}}},
    "an SGP4 operation mode",
    {{{sgp4_opsmode::improved, "i"}, {sgp4_opsmode::afspc, "a"}}}};

/// "improved" or "afspc".
inline std::string_view to_string(sgp4_opsmode mode) { return sgp4_opsmode_names.to_string(mode); }

/// Outcome of one SGP4 evaluation: the published error codes (AIAA 2006-6753 section
/// "Error codes"; the numbers are those of the reference code). A failed evaluation is an
/// outcome, not an exception: the state is then NaN.
enum class sgp4_status : int {
  ok = 0,                      ///< valid state
  mean_eccentricity = 1,       ///< mean eccentricity outside [-0.001, 1) after drag (em >= 1 or < -0.001)
  mean_motion = 2,             ///< mean motion <= 0 (from deep-space resonance integration)
  perturbed_eccentricity = 3,  ///< eccentricity after lunar-solar periodics outside [0, 1]
  semi_latus_rectum = 4,       ///< semi-latus rectum < 0
  decayed = 6,                 ///< the satellite has decayed: radius below one Earth radius
};
/// A short description of a status ("ok", "decayed", ...).
std::string_view to_string(sgp4_status status);

/// NORAD mean elements as SGP4 takes them (the Kozai-form mean motion of a TLE or OMM).
/// Angles in radians, mean motion in rad/s; B* in inverse Earth radii as in a TLE.
struct sgp4_elements {
  /// Epoch of the elements as a two-part UTC Julian date: whole part (ending in .5) and the
  /// fraction of the day, as a TLE defines it (AIAA 2006-6753 twoline2rv: jdsatepoch,
  /// jdsatepochF). Times since epoch are taken from both parts exactly; the model's own epoch
  /// (Greenwich angle, lunar-solar arguments) is (epoch_jd + epoch_jd_fraction) - 2433281.5
  /// days since 1949-12-31 00:00 UTC, rounded as the reference code rounds it.
  double epoch_jd = 2451544.5;
  double epoch_jd_fraction = 0.0;  ///< fraction of the day, [0, 1)
  double mean_motion = 0.0;       ///< Kozai mean motion n0 [rad/s] (> 0)
  double eccentricity = 0.0;      ///< e0, in [0, 1)
  double inclination = 0.0;       ///< i0 [rad], in [0, pi]
  double raan = 0.0;              ///< right ascension of the ascending node [rad] (TEME)
  double arg_perigee = 0.0;       ///< argument of perigee [rad]
  double mean_anomaly = 0.0;      ///< mean anomaly [rad]
  double bstar = 0.0;             ///< drag term B* [1/Earth radii]
  std::int64_t catalog_number = 0;  ///< NORAD catalogue number (for messages only)
};

/// The epoch of elements as an `epoch` (UTC), from epoch_jd and epoch_jd_fraction.
epoch sgp4_epoch(const sgp4_elements& elements);
/// Sets elements.epoch_jd and epoch_jd_fraction from an epoch (UTC; the inverse of sgp4_epoch).
void set_sgp4_epoch(sgp4_elements& elements, const epoch& t);

/// The answer of one evaluation in SGP4's own units.
struct sgp4_result {
  sgp4_status status = sgp4_status::ok;
  vec3 r_km;        ///< TEME position [km] (NaN unless ok)
  vec3 v_km_s;      ///< TEME velocity [km/s] (NaN unless ok)
};

/// A state answer in SI with its status.
struct sgp4_state {
  sgp4_status status = sgp4_status::ok;
  cartesian_state teme;  ///< TEME position [m] and velocity [m/s] (NaN unless ok)
};

/// A state answer in a chosen frame, SI, with its status.
struct sgp4_frame_state {
  sgp4_status status = sgp4_status::ok;
  frame_id frame = frame_id::teme;
  cartesian_state state;  ///< position [m] and velocity [m/s] in `frame` (NaN unless ok)
};

/// Lunar or solar periodic coefficients of SDP4 (Spacetrack Report #3 section 10, dscom): of
/// eccentricity (e2, e3), inclination (i2, i3), mean longitude (l2, l3, l4), perigee (gh2, gh3,
/// gh4) and node (h2, h3); the reference code's se2.. (Sun) and ee2, e3, xi2.. (Moon).
struct sgp4_lunisolar_terms {
  double e2 = 0, e3 = 0, i2 = 0, i3 = 0, l2 = 0, l3 = 0, l4 = 0, gh2 = 0, gh3 = 0, gh4 = 0, h2 = 0, h3 = 0;
};

/// The per-satellite quantities SGP4 initialisation derives from the elements (the reference
/// code's `elsetrec`, less the time-dependent scratch): secular rates, drag coefficients and,
/// for deep space, the lunar-solar and resonance coefficients. Produced by sgp4_initialise;
/// plain data, so that many of them can be laid out as a structure of arrays.
struct sgp4_model {
  // Inputs (SGP4 units: radians, radians per minute, days since 1950).
  double epoch_jd = 0.0, epoch_jd_fraction = 0.0;  ///< element epoch, UTC Julian date in two parts
  double epoch = 0.0, ecco = 0.0, inclo = 0.0, nodeo = 0.0, argpo = 0.0, mo = 0.0, bstar = 0.0;
  double no_kozai = 0.0, no_unkozai = 0.0;
  sgp4_constants k;
  sgp4_opsmode opsmode = sgp4_opsmode::improved;
  std::int64_t catalog_number = 0;
  // Near-Earth coefficients (Spacetrack Report #3 section 6).
  bool isimp = false;      ///< simplified drag (perigee below 220 km or deep space)
  bool deep_space = false; ///< period >= 225 min: SDP4 terms apply
  double aycof = 0, con41 = 0, cc1 = 0, cc4 = 0, cc5 = 0, d2 = 0, d3 = 0, d4 = 0, delmo = 0,
         eta = 0, argpdot = 0, omgcof = 0, sinmao = 0, t2cof = 0, t3cof = 0, t4cof = 0, t5cof = 0,
         x1mth2 = 0, x7thm1 = 0, mdot = 0, nodedot = 0, xlcof = 0, xmcof = 0, nodecf = 0;
  // Deep-space coefficients (Spacetrack Report #3 section 10; dscom, dsinit).
  int irez = 0;  ///< resonance: 0 none, 1 one-day (synchronous), 2 half-day (Molniya)
  double d2201 = 0, d2211 = 0, d3210 = 0, d3222 = 0, d4410 = 0, d4422 = 0, d5220 = 0, d5232 = 0,
         d5421 = 0, d5433 = 0, dedt = 0, del1 = 0, del2 = 0, del3 = 0, didt = 0, dmdt = 0,
         dnodt = 0, domdt = 0, peo = 0, pgho = 0, pho = 0, pinco = 0, plo = 0, gsto = 0, xfact = 0,
         xlamo = 0, zmol = 0, zmos = 0;
  sgp4_lunisolar_terms solar, lunar;  ///< periodic coefficients of the Sun and the Moon
  /// Status of the evaluation at epoch done by the initialisation (the reference code's
  /// sgp4init ends with one sgp4 call at t = 0): not ok means the element set cannot be used.
  sgp4_status init_status = sgp4_status::ok;
};

/// Initialises SGP4/SDP4 for one element set (sgp4init and initl of AIAA 2006-6753 appendix B:
/// recovery of the Brouwer mean motion and semi-major axis from the Kozai mean motion,
/// atmospheric drag coefficients with the perigee-dependent s and q0 parameters, secular rates
/// of M, omega, Omega to second order in J2 and first in J4, and for periods >= 225 min the
/// deep-space terms: lunar-solar coefficients (dscom), resonance coefficients (dsinit)).
/// Throws invalid_input for non-finite elements, mean motion <= 0, e outside [0, 1) or i outside
/// [0, pi] (naming the element, the value and the catalogue number). An element set whose
/// evaluation at epoch fails (e.g. already below the surface) returns with init_status set.
sgp4_model sgp4_initialise(const sgp4_elements& elements,
                           sgp4_gravity_model gravity = sgp4_gravity_model::wgs72,
                           sgp4_opsmode opsmode = sgp4_opsmode::improved);

/// State of the deep-space resonance integrator (Spacetrack Report #3 section 10, the
/// "dspace" Euler-Maclaurin integration with 720-minute steps from epoch). Passing the same
/// object to successive evaluations of one satellite resumes the integration instead of
/// restarting it at epoch; the answer is the same to the last bit either way (the steps are
/// always the same multiples of 720 min), only faster for increasing times.
struct sgp4_resonance_state {
  double atime = 0.0, xli = 0.0, xni = 0.0;
};

/// Evaluates SGP4/SDP4 at tsince minutes after the epoch of `model` (the sgp4 routine of
/// AIAA 2006-6753): TEME position [km] and velocity [km/s], or a status with NaN state.
/// `resonance` (optional) carries the resonance integrator between calls for one satellite.
/// Throws invalid_input for a non-finite time.
sgp4_result sgp4_propagate_minutes(const sgp4_model& model, double tsince_minutes,
                                   sgp4_resonance_state* resonance = nullptr);

/// An SGP4/SDP4 propagator for one element set: the TEME state at any time, with its status.
class sgp4_propagator {
 public:
  /// Initialises the model (sgp4_initialise); same exceptions.
  explicit sgp4_propagator(const sgp4_elements& elements,
                           sgp4_gravity_model gravity = sgp4_gravity_model::wgs72,
                           sgp4_opsmode opsmode = sgp4_opsmode::improved);

  /// State [m, m/s] in TEME `seconds` after the element epoch (either sign).
  sgp4_state state_after(double seconds) const;
  /// State [m, m/s] in TEME at `t` (UTC time difference to the epoch).
  sgp4_state state_at(const epoch& t) const;
  /// State [m, m/s] at `t` in `frame` (TEME as computed; GCRF, EME2000 and ITRF through
  /// frames/transforms.hpp: TEME -> PEF -> ITRF -> GCRF, AIAA 2006-6753 appendix C, with `eop`).
  sgp4_frame_state state_at(const epoch& t, frame_id frame, const eop_values& eop = {}) const;
  /// The raw evaluation in SGP4 units (minutes since epoch; km, km/s).
  sgp4_result propagate_minutes(double tsince_minutes) const {
    return sgp4_propagate_minutes(m_model, tsince_minutes);
  }

  /// The element epoch.
  const epoch& element_epoch() const noexcept { return m_epoch; }
  /// The initialised model.
  const sgp4_model& model() const noexcept { return m_model; }
  /// The elements it was built from.
  const sgp4_elements& elements() const noexcept { return m_elements; }

 private:
  sgp4_elements m_elements;
  sgp4_model m_model;
  epoch m_epoch;
};

}  // namespace satforge
