#pragma once
/// @file attitude_profile.hpp  Pointing profiles: the body -> GCRF rotation of a spacecraft that
/// follows a nadir (LVLH), inertial or Sun-pointing attitude along its orbit.
#include <string_view>

#include "satforge/core/name_table.hpp"
#include "satforge/core/types.hpp"

namespace satforge {

/// How the body axes are held along the orbit.
enum class attitude_profile {
  /// Nadir / LVLH pointing: body x along the velocity (for a circular orbit; exactly: completes
  /// the triad), body z towards the Earth's centre (-r^), body y = z x x = -h^ (the negative orbit
  /// normal). These are the CCSDS LVLH axes (frames/local_orbital.hpp, local_frame::lvlh_ccsds)
  /// and the roll (x), pitch (y), yaw (z) axes of Fig. 8 of the IAC 2004 microsatellite paper.
  nadir,
  /// Inertial: body axes fixed in GCRF (body_to_gcrf = the profile's fixed rotation).
  inertial,
  /// Sun pointing: a chosen body axis points at the Sun; the rotation about it puts a second
  /// body axis as close as possible to the GCRF north pole (Z), or to GCRF X when the Sun is
  /// within 1e-6 rad of the pole (TRIAD construction, Markley & Crassidis, Fundamentals of
  /// Spacecraft Attitude Determination and Control, 2014, sec. 5.2.1).
  sun_pointing,
};

/// The one name table of attitude_profile ("lvlh" is accepted for nadir).
inline constexpr name_table<attitude_profile, 3, 1> attitude_profile_names{
    {{{attitude_profile::nadir, "nadir"},
      {attitude_profile::inertial, "inertial"},
      {attitude_profile::sun_pointing, "sun_pointing"}}},
    "an attitude profile",
    {{{attitude_profile::nadir, "lvlh"}}}};

/// "nadir", "inertial", "sun_pointing".
inline std::string_view to_string(attitude_profile profile) { return attitude_profile_names.to_string(profile); }

/// Parses "nadir" (also "lvlh"), "inertial", "sun_pointing"; invalid_input naming the value and
/// listing the accepted names otherwise.
inline attitude_profile parse_attitude_profile(std::string_view name) {
  return attitude_profile_names.parse(name, "attitude profile");
}

/// Parameters of a profile.
struct attitude_profile_settings {
  attitude_profile profile = attitude_profile::nadir;
  /// inertial: the fixed body -> GCRF rotation (columns: body axes in GCRF); must be a proper
  /// rotation.
  mat3 inertial_body_to_gcrf = mat3::Identity();
  /// sun_pointing: the body axis that points at the Sun (unit or any non-zero length).
  vec3 sun_axis = vec3::UnitZ();
  /// sun_pointing: the body axis held towards GCRF north (not parallel to sun_axis; see
  /// default_secondary_axis).
  vec3 secondary_axis = vec3::UnitX();
};

/// The secondary axis of a sun_pointing profile when none is chosen: body x, or body y when
/// `sun_axis` is within 1e-6 rad of +-x (the TRIAD needs two axes that are not parallel). Case
/// files (disturbance_torques.attitude) and Python's torque_history use it.
inline vec3 default_secondary_axis(const vec3& sun_axis) {
  return sun_axis.normalized().cross(vec3::UnitX()).norm() < 1e-6 ? vec3::UnitY() : vec3::UnitX();
}

/// The rotation that takes body primary/secondary directions to reference ones (TRIAD, Markley
/// & Crassidis 2014, sec. 5.2.1): the result R satisfies R b1^ = r1^ exactly and R b2 is as close
/// to r2 as the first constraint allows. Columns of R are the body axes in the reference frame.
/// invalid_input for a zero vector or parallel pairs (within 1e-12 of the sine).
mat3 triad_rotation(const vec3& body_primary, const vec3& body_secondary, const vec3& reference_primary,
                    const vec3& reference_secondary);

/// Body -> GCRF rotation (x_gcrf = R x_body; columns: body axes in GCRF) of `settings` at a
/// GCRF state `state` [m, m/s] with the Sun at `r_sun_gcrf` [m, geocentric GCRF].
/// domain_error when the profile is undefined there (r parallel to v for nadir); invalid_input
/// for an inertial rotation that is not proper or Sun-pointing axes that are zero or parallel.
mat3 body_to_gcrf(const attitude_profile_settings& settings, const cartesian_state& state, const vec3& r_sun_gcrf);

}  // namespace satforge
