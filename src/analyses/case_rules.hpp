#pragma once
/// @file case_rules.hpp  (internal to src/) The value rules of a case: the allowed range of each
/// setting, the accepted names and the limits. case_settings::validate() checks settings against
/// them, and the case loader (src/io/) checks each value against the same rules as it reads it,
/// so that a case-file error points at the exact line and column.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>

#include "../core/number_text.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/math.hpp"
#include "satforge/forces/gravity_model.hpp"
#include "satforge/frames/frame_id.hpp"

namespace satforge::case_rules {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

/// An interval of allowed SI values (always finite), how to show a value, and what to tell the user.
struct value_range {
  double lower = -infinity;
  bool lower_open = false;  ///< true: lower itself is excluded
  double upper = infinity;
  bool upper_open = false;
  double display_factor = 1.0;    ///< SI value of one display unit (deg: pi/180)
  std::string_view display_unit;  ///< unit used when showing a value ("km", "deg", "" for numbers)
  std::string_view expected;      ///< e.g. "a number >= 0", "an angle in [0, 180] deg"

  /// Whether `x` is finite and inside the interval.
  bool contains(double x) const {
    if (!std::isfinite(x)) return false;
    const bool above = lower_open ? x > lower : x >= lower;
    const bool below = upper_open ? x < upper : x <= upper;
    return above && below;
  }
};

/// Numbers in messages (core/number_text.hpp).
using text_detail::number_text;

/// `si` shown in the range's display unit, e.g. "6878.137 km", "97.4 deg", "0.001".
inline std::string shown(double si, const value_range& range) {
  std::string s = number_text(si / range.display_factor);
  if (!range.display_unit.empty()) s += " " + std::string(range.display_unit);
  return s;
}

inline constexpr value_range any_length{-infinity, false, infinity, false, 1e3, "km", "a finite length, e.g. 6878.137 km"};
inline constexpr value_range any_velocity{-infinity, false, infinity, false, 1e3, "km/s", "a finite velocity, e.g. 7.6 km/s"};
inline constexpr value_range any_angle{-infinity, false, infinity, false, deg, "deg", "a finite angle, e.g. 30 deg"};
inline constexpr value_range eccentricity{0.0, false, infinity, false, 1.0, "", "a number >= 0"};
inline constexpr value_range inclination{0.0, false, pi, false, deg, "deg", "an angle in [0, 180] deg"};
inline constexpr value_range altitude{0.0, true, infinity, false, 1e3, "km",
                                      "a length > 0 (the height above the Earth's equatorial radius)"};
inline constexpr value_range gm{0.0, true, infinity, false, 1.0, "m^3/s^2", "a gravitational parameter > 0"};
inline constexpr value_range duration{0.0, true, infinity, false, 1.0, "s", "a time > 0, e.g. 1 day"};
inline constexpr value_range step{0.0, true, infinity, false, 1.0, "s", "a time > 0, e.g. 10 min"};

// Orbit design (design_sso, design_rgt, design_frozen, design_walker).
inline constexpr value_range design_eccentricity{0.0, false, 0.9, false, 1.0, "", "a number in [0, 0.9], e.g. 0.001"};
inline constexpr value_range design_sso_inclination{90.0 * deg, true, pi, false, deg, "deg",
                                                    "an angle in (90, 180] deg (a sun-synchronous orbit is retrograde)"};
inline constexpr value_range local_time{0.0, false, 24.0, true, 1.0, "h", "a local time in [00:00, 24:00), e.g. 10:30"};
inline constexpr value_range beta_days{0.0, false, 3660.0, false, 1.0, "days", "a number of days in [0, 3660], e.g. 365"};

/// Most output rows a propagation may ask for (duration / step).
inline constexpr double max_output_steps = 1e6;

// The numerical propagator, its force model and the spacecraft it needs.
inline constexpr value_range position_tolerance{0.0, true, 1e3, false, 1.0, "m",
                                                "a length > 0 and <= 1000 m, e.g. 1e-5 m"};
inline constexpr value_range mass{0.0, true, infinity, false, 1.0, "kg", "a mass > 0, e.g. 100 kg"};
inline constexpr value_range area{0.0, false, infinity, false, 1.0, "m^2", "an area >= 0, e.g. 1 m^2"};
inline constexpr value_range drag_coefficient{0.0, false, infinity, false, 1.0, "", "a number >= 0, e.g. 2.2"};
inline constexpr value_range reflectivity_coefficient{0.0, false, 2.0, false, 1.0, "",
                                                      "a number in [0, 2] (1 absorbing, 2 specular mirror), e.g. 1.3"};
inline constexpr value_range density{0.0, true, infinity, false, 1.0, "kg/m^3",
                                     "a density > 0, e.g. 3.614e-13 kg/m^3"};
inline constexpr value_range reference_height{0.0, false, infinity, false, 1e3, "km", "a height >= 0, e.g. 700 km"};
inline constexpr value_range scale_height{0.0, true, infinity, false, 1e3, "km", "a length > 0, e.g. 88.667 km"};
inline constexpr value_range solar_flux{0.0, true, 1000.0, false, 1.0, "sfu", "a solar flux index in (0, 1000] sfu, e.g. 150"};
inline constexpr value_range geomagnetic_index{0.0, false, 400.0, false, 1.0, "", "an Ap index in [0, 400], e.g. 15"};
inline constexpr value_range jb2008_temperature_change{0.0, false, 1000.0, false, 1.0, "K",
                                                      "a dTc in [0, 1000] K, e.g. 0 (quiet) or 270 (a storm)"};
inline constexpr value_range cosine_exponent{0.0, true, 20.0, false, 1.0, "", "an exponent in (0, 20], e.g. 4"};

// The spacecraft model and the torque and actuator analyses.
inline constexpr value_range body_size{0.0, true, infinity, false, 1.0, "m", "a length > 0, e.g. 46.8 cm"};
inline constexpr value_range component_size{0.0, false, infinity, false, 1.0, "m", "a length >= 0, e.g. 20 cm"};
inline constexpr value_range body_position{-infinity, false, infinity, false, 1.0, "m", "a finite position, e.g. 23.4 cm"};
inline constexpr value_range component_mass{0.0, false, infinity, false, 1.0, "kg", "a mass >= 0, e.g. 5.9 kg"};
inline constexpr value_range fraction{0.0, false, 1.0, false, 1.0, "", "a fraction in [0, 1], e.g. 0.3"};
inline constexpr value_range direction_component{-infinity, false, infinity, false, 1.0, "",
                                                 "a finite number (a direction's component), e.g. 1"};
inline constexpr value_range any_dipole{-infinity, false, infinity, false, 1.0, "A m^2", "a finite dipole, e.g. 0.1 A m^2"};
inline constexpr value_range solar_pressure{0.0, false, 1e-3, false, 1.0, "N/m^2",
                                            "a pressure in [0, 1e-3] N/m^2, e.g. 4.56e-6 N/m^2"};
/// forces.srp.solar_irradiance: the same range as solar_pressure, times c.
inline constexpr value_range solar_irradiance{0.0, false, 1e-3 * constants::speed_of_light, false, 1.0, "W/m^2",
                                              "an irradiance in [0, 299792.458] W/m^2 (at 1 au), e.g. 1361 W/m^2"};
/// forces.srp.earth_radius: the Earth sphere of the shadow models (a range that catches unit slips).
inline constexpr value_range shadow_earth_radius{6.0e6, false, 7.0e6, false, 1e3, "km",
                                                 "a radius in [6000, 7000] km, e.g. 6378.137 km"};
inline constexpr value_range worst_density{0.0, false, infinity, false, 1.0, "kg/m^3",
                                           "a density >= 0 (0: from the atmosphere), e.g. 2.8e-12 kg/m^3"};
inline constexpr value_range reference_area{0.0, false, infinity, false, 1.0, "m^2",
                                            "an area >= 0 (0: the panels' projected area), e.g. 0.337 m^2"};
inline constexpr value_range tilt_angle{0.0, false, pi / 2.0, false, deg, "deg", "an angle in [0, 90] deg, e.g. 45 deg"};
inline constexpr value_range orbit_count{0.0, true, 1000.0, false, 1.0, "", "a number of orbits in (0, 1000], e.g. 15"};
inline constexpr value_range history_step{0.0, true, infinity, false, 1.0, "s", "a time > 0, e.g. 30 s"};
inline constexpr value_range compared_torque{0.0, false, infinity, false, 1.0, "N m", "a torque >= 0, e.g. 1.378e-5 N m"};
inline constexpr value_range momentum_capacity{0.0, true, infinity, false, 1.0, "N m s", "a momentum > 0, e.g. 4 N m s"};
inline constexpr value_range optional_torque{0.0, false, infinity, false, 1.0, "N m", "a torque >= 0 (0: not given), e.g. 12 mN m"};
inline constexpr value_range optional_mass{0.0, false, infinity, false, 1.0, "kg", "a mass >= 0 (0: not given), e.g. 1.6 kg"};
inline constexpr value_range margin{0.0, false, 100.0, false, 1.0, "", "a margin in [0, 100] (0.5 = 50 %), e.g. 0.5"};
inline constexpr value_range optional_time{0.0, false, infinity, false, 1.0, "s", "a time >= 0 (0: use unloading_orbits), e.g. 3 h"};
inline constexpr value_range optional_field{0.0, false, 1e-3, false, 1.0, "T", "a field in [0, 1e-3] T (0: not given), e.g. 2.2e-5 T"};
inline constexpr value_range optional_dipole{0.0, false, infinity, false, 1.0, "A m^2", "a dipole >= 0 (0: not given), e.g. 30 A m^2"};
inline constexpr value_range rate{0.0, false, infinity, false, deg, "deg/s", "an angular rate >= 0, e.g. 10 deg/s"};
inline constexpr value_range torquer_count{0.0, false, 100.0, false, 1.0, "", "an integer in [0, 100], e.g. 3"};

/// A gravity model and the degrees it offers.
struct gravity_model_rule {
  gravity_model_kind model;
  bool has_degree;   ///< false: GM only (no degree, no order)
  int min_degree;
  int max_degree;
  bool zonal_only;   ///< order must be 0
};
/// Gravity models a case may name (forces.gravity.model), and file (forces.gravity.file:
/// spherical harmonics of an ICGEM file, to its max_degree, checked by validate()).
inline constexpr std::array<gravity_model_rule, 5> gravity_model_rules{{
    {gravity_model_kind::point_mass, false, 0, 0, false},
    {gravity_model_kind::zonal, true, 2, 6, true},    // closed-form J2..J6
    {gravity_model_kind::egm96, true, 2, 120, false}, // spherical harmonics, to degree 120
    {gravity_model_kind::jgm3, true, 2, 70, false},   // spherical harmonics, to degree 70
    {gravity_model_kind::file, true, 2, 2700, false}, // an ICGEM file: to its max_degree (read_icgem holds 2700)
}};

/// The rule of `model`.
inline const gravity_model_rule& find_gravity_model(gravity_model_kind model) {
  for (const gravity_model_rule& r : gravity_model_rules) {
    if (r.model == model) return r;
  }
  return gravity_model_rules.front();  // not reached: every model has a row
}

/// "an integer in [2, 120] for model egm96".
inline std::string degree_expected(const gravity_model_rule& r) {
  return "an integer in [" + std::to_string(r.min_degree) + ", " + std::to_string(r.max_degree) + "] for model " +
         std::string(to_string(r.model));
}

/// "an integer in [0, 8] (<= degree)", or "0 for model zonal (zonal terms only)".
inline std::string order_expected(const gravity_model_rule& r, int degree) {
  if (r.zonal_only) return "0 for model " + std::string(to_string(r.model)) + " (zonal terms only)";
  return "an integer in [0, " + std::to_string(degree) + "] (0 <= order <= degree)";
}

// The environment analyses (atomic_oxygen, meteoroids, debris, impacts).
inline constexpr value_range erosion_depth{0.0, true, infinity, false, 1e-2, "cm", "a depth > 0, e.g. 3.79e-3 cm"};
inline constexpr value_range meteoroid_mass{0.0, true, infinity, false, 1e-3, "g", "a mass > 0, e.g. 1e-5 g"};
inline constexpr value_range debris_diameter{0.0, true, infinity, false, 1e-2, "cm", "a diameter > 0, e.g. 0.01 cm"};
inline constexpr value_range impact_speed{0.0, true, infinity, false, 1e3, "km/s", "a speed > 0, e.g. 10 km/s"};
inline constexpr value_range impact_strength{0.0, true, infinity, false, 1.0, "J", "an energy > 0, e.g. 0.78 J"};
inline constexpr value_range exposed_area{0.0, true, infinity, false, 1.0, "m^2", "an area > 0, e.g. 1 m^2"};
inline constexpr value_range wall_thickness{0.0, false, infinity, false, 1e-3, "mm", "a thickness >= 0, e.g. 2 mm (0: none)"};
/// Frames a Cartesian initial state may be given in (the others need Earth orientation at the
/// epoch, not wired into the initial state yet).
inline constexpr std::array<frame_id, 2> initial_state_frames{frame_id::gcrf, frame_id::eme2000};
/// Every frame, in the order messages list them.
inline constexpr std::array<frame_id, 4> all_frames{frame_id::gcrf, frame_id::eme2000, frame_id::itrf, frame_id::teme};

/// Whether `name` is one of `names`.
template <std::size_t N>
bool is_one_of(std::string_view name, const std::array<std::string_view, N>& names) {
  for (std::string_view n : names) {
    if (n == name) return true;
  }
  return false;
}

/// "a, b or c".
template <std::size_t N>
std::string one_of(const std::array<std::string_view, N>& names) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) s += (i + 1 == N) ? " or " : ", ";
    s += names[i];
  }
  return s;
}

/// Names of frames, as in messages.
template <std::size_t N>
std::array<std::string_view, N> frame_names(const std::array<frame_id, N>& frames) {
  std::array<std::string_view, N> names{};
  for (std::size_t i = 0; i < N; ++i) names[i] = to_string(frames[i]);
  return names;
}

/// Outer limit of the true anomaly of a hyperbolic orbit (e > 1): |nu| < acos(-1/e) [rad], from
/// the conic equation r = p / (1 + e cos nu), which needs 1 + e cos nu > 0 for r > 0.
inline double hyperbolic_true_anomaly_limit(double e) { return std::acos(-1.0 / e); }

}  // namespace satforge::case_rules
