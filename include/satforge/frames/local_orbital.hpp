#pragma once
/// @file local_orbital.hpp  Local orbital frames of a state (RSW, LVLH, LVLH_CCSDS, VNC), their
/// rotation from the inertial frame, their angular velocity, and relative states in them.
///
/// Definitions (h = r x v; unit vectors written ^):
/// - rsw: R = r^, W = h^, S = W x R (Vallado 4th ed. section 3.3, "RSW"; also Orekit QSW);
/// - lvlh: X = r^, Z = h^, Y = Z x X (Orekit LOFType.LVLH; the same axes as rsw);
/// - lvlh_ccsds: Z = -r^, Y = -h^, X = Y x Z (CCSDS 500.0-G-4 OEM/OPM "LVLH", Orekit
///   LOFType.LVLH_CCSDS: X ~ along velocity for a near-circular orbit);
/// - vnc: V = v^, N = h^, C = V x N (Vallado 4th ed. section 3.3 "NTW/VNC"; Orekit LOFType.VNC).
#include <string_view>

#include "satforge/core/constants.hpp"
#include "satforge/core/name_table.hpp"
#include "satforge/core/types.hpp"

namespace satforge {

/// A local orbital frame type (see the file comment for the axis definitions).
enum class local_frame { rsw, lvlh, lvlh_ccsds, vnc };

/// The one name table of local_frame ("qsw" and "ric" are accepted for rsw).
inline constexpr name_table<local_frame, 4, 2> local_frame_names{
    {{{local_frame::rsw, "rsw"}, {local_frame::lvlh, "lvlh"}, {local_frame::lvlh_ccsds, "lvlh_ccsds"}, {local_frame::vnc, "vnc"}}},
    "a local orbital frame",
    {{{local_frame::rsw, "qsw"}, {local_frame::rsw, "ric"}}}};

/// Lower-case name: "rsw", "lvlh", "lvlh_ccsds", "vnc".
inline std::string_view to_string(local_frame frame) { return local_frame_names.to_string(frame); }
/// Parses a local frame name (case-insensitive; "qsw" and "ric" are accepted for rsw);
/// throws invalid_input listing the accepted names.
local_frame parse_local_frame(std::string_view name);

/// Inertial -> local rotation for `state` (position m, velocity m/s, in any inertial frame):
/// the rows are the local axes in inertial coordinates, so x_local = M x_inertial.
/// Throws domain_error when r and v are parallel or zero (the frame is undefined).
mat3 inertial_to_local_matrix(local_frame frame, const cartesian_state& state);

/// Angular velocity [rad/s] of the local frame with respect to the inertial frame, in inertial
/// coordinates, for a state with acceleration `acceleration` [m/s^2] (inertial). Exact for any
/// acceleration: r-based frames (rsw, lvlh, lvlh_ccsds): omega = |h|/r^2 h^ + r (a.h^)/|h| r^;
/// vnc: omega = ((r x a).C^/|h|) V^ - (a.C^/|v|) N^ + (a.N^/|v|) C^ (derivation in
/// local_orbital.cpp). Throws domain_error when the frame is undefined.
vec3 local_frame_angular_velocity(local_frame frame, const cartesian_state& state, const vec3& acceleration);

/// Same, with the two-body acceleration -mu r/r^3 (Keplerian motion; mu in m^3/s^2).
vec3 local_frame_angular_velocity(local_frame frame, const cartesian_state& state,
                                  double mu = constants::earth_gm);

/// Relative state of `deputy` with respect to `chief` in the chief's local frame (both states
/// inertial, same frame): rho = M (r_d - r_c), rho_dot = M (v_d - v_c - omega x (r_d - r_c)),
/// omega = local_frame_angular_velocity(frame, chief, chief_acceleration).
cartesian_state to_local_relative(local_frame frame, const cartesian_state& chief,
                                  const cartesian_state& deputy, const vec3& chief_acceleration);
/// Same with the chief's two-body acceleration (mu in m^3/s^2).
cartesian_state to_local_relative(local_frame frame, const cartesian_state& chief,
                                  const cartesian_state& deputy, double mu = constants::earth_gm);

/// Inertial state of a deputy from its relative state in the chief's local frame (the inverse
/// of to_local_relative).
cartesian_state from_local_relative(local_frame frame, const cartesian_state& chief,
                                    const cartesian_state& relative, const vec3& chief_acceleration);
/// Same with the chief's two-body acceleration (mu in m^3/s^2).
cartesian_state from_local_relative(local_frame frame, const cartesian_state& chief,
                                    const cartesian_state& relative, double mu = constants::earth_gm);

}  // namespace satforge
