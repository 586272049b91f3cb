/// @file local_orbital.cpp  Local orbital frames (local_orbital.hpp).
#include "satforge/frames/local_orbital.hpp"

#include <string>

#include "satforge/core/errors.hpp"

namespace satforge {

local_frame parse_local_frame(std::string_view name) {
  if (const auto frame = local_frame_names.find(ascii_lower(name))) return *frame;
  throw invalid_input("unknown local orbital frame '" + std::string(name) + "'" +
                      did_you_mean(name, local_frame_names.names()) + ", expected " + local_frame_names.one_of());
}

namespace {

/// Unit vectors r^, v^, h^ and |h|; throws domain_error when the frame is undefined.
struct orbit_axes {
  vec3 r_hat, v_hat, h_hat;
  double h = 0.0;
};

orbit_axes axes_of(const cartesian_state& s) {
  const vec3 h = s.r.cross(s.v);
  const double hn = h.norm();
  if (!(hn > 0.0) || !(hn > 1e-12 * s.r.norm() * s.v.norm())) {
    throw domain_error("local orbital frame undefined: position and velocity are zero or parallel");
  }
  return {s.r.normalized(), s.v.normalized(), h / hn, hn};
}

}  // namespace

mat3 inertial_to_local_matrix(local_frame frame, const cartesian_state& state) {
  const orbit_axes a = axes_of(state);
  mat3 m;
  switch (frame) {
    case local_frame::rsw:
    case local_frame::lvlh:
      m.row(0) = a.r_hat;
      m.row(1) = a.h_hat.cross(a.r_hat);
      m.row(2) = a.h_hat;
      break;
    case local_frame::lvlh_ccsds:
      m.row(2) = -a.r_hat;
      m.row(1) = -a.h_hat;
      m.row(0) = (-a.h_hat).cross(-a.r_hat);
      break;
    case local_frame::vnc:
      m.row(0) = a.v_hat;
      m.row(1) = a.h_hat;
      m.row(2) = a.v_hat.cross(a.h_hat);
      break;
  }
  return m;
}

// Derivation (x, y, z the frame's unit vectors, omega = wx x + wy y + wz z, d(e)/dt = omega x e):
// r-based frames (x = r^, z = h^): d(r^)/dt = (v - r^(r^.v))/r gives wz = (v.y)/r = |h|/r^2 and
// wy = 0; d(h^)/dt = (h_dot - h^(h^.h_dot))/|h| with h_dot = r x a gives wx = r (a.z)/|h|.
// lvlh_ccsds is rsw turned by a constant rotation, so it has the same omega.
// vnc (x = v^, y = h^, z = x x y): d(v^)/dt = (a - v^(v^.a))/|v| gives wz = (a.y)/|v|,
// wy = -(a.z)/|v|; d(h^)/dt gives wx = ((r x a).z)/|h|. wy and the d(h^)/dt component along x
// agree (both follow from the same a), so omega is fully determined.
vec3 local_frame_angular_velocity(local_frame frame, const cartesian_state& state, const vec3& acceleration) {
  const orbit_axes a = axes_of(state);
  switch (frame) {
    case local_frame::rsw:
    case local_frame::lvlh:
    case local_frame::lvlh_ccsds: {
      const double r = state.r.norm();
      return a.h / (r * r) * a.h_hat + r * acceleration.dot(a.h_hat) / a.h * a.r_hat;
    }
    case local_frame::vnc: {
      const vec3 c_hat = a.v_hat.cross(a.h_hat);
      const double v = state.v.norm();
      const double wx = state.r.cross(acceleration).dot(c_hat) / a.h;
      const double wy = -acceleration.dot(c_hat) / v;
      const double wz = acceleration.dot(a.h_hat) / v;
      return wx * a.v_hat + wy * a.h_hat + wz * c_hat;
    }
  }
  return vec3::Zero();
}

namespace {
vec3 two_body(const vec3& r, double mu) { return -mu / (r.squaredNorm() * r.norm()) * r; }
}  // namespace

vec3 local_frame_angular_velocity(local_frame frame, const cartesian_state& state, double mu) {
  return local_frame_angular_velocity(frame, state, two_body(state.r, mu));
}

cartesian_state to_local_relative(local_frame frame, const cartesian_state& chief,
                                  const cartesian_state& deputy, const vec3& chief_acceleration) {
  const mat3 m = inertial_to_local_matrix(frame, chief);
  const vec3 omega = local_frame_angular_velocity(frame, chief, chief_acceleration);
  const vec3 dr = deputy.r - chief.r;
  return {m * dr, m * (deputy.v - chief.v - omega.cross(dr))};
}

cartesian_state to_local_relative(local_frame frame, const cartesian_state& chief,
                                  const cartesian_state& deputy, double mu) {
  return to_local_relative(frame, chief, deputy, two_body(chief.r, mu));
}

cartesian_state from_local_relative(local_frame frame, const cartesian_state& chief,
                                    const cartesian_state& relative, const vec3& chief_acceleration) {
  const mat3 mt = inertial_to_local_matrix(frame, chief).transpose();
  const vec3 omega = local_frame_angular_velocity(frame, chief, chief_acceleration);
  const vec3 dr = mt * relative.r;
  return {chief.r + dr, chief.v + mt * relative.v + omega.cross(dr)};
}

cartesian_state from_local_relative(local_frame frame, const cartesian_state& chief,
                                    const cartesian_state& relative, double mu) {
  return from_local_relative(frame, chief, relative, two_body(chief.r, mu));
}

}  // namespace satforge
