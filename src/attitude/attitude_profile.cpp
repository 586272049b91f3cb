/// @file attitude_profile.cpp  Pointing profiles (attitude_profile.hpp).
#include "satforge/attitude/attitude_profile.hpp"

#include <cmath>
#include <string>

#include "satforge/core/errors.hpp"
#include "satforge/frames/local_orbital.hpp"

namespace satforge {

mat3 triad_rotation(const vec3& body_primary, const vec3& body_secondary, const vec3& reference_primary,
                    const vec3& reference_secondary) {
  // Orthonormal triads t1 = v1^, t2 = (v1 x v2)^, t3 = t1 x t2 in each frame; R = T_ref T_body^T.
  auto triad = [](const vec3& v1, const vec3& v2, const char* what) {
    if (!(v1.norm() > 0.0) || !(v2.norm() > 0.0) || !v1.allFinite() || !v2.allFinite()) {
      throw invalid_input(std::string("triad_rotation: ") + what + " directions must be finite and non-zero");
    }
    const vec3 t1 = v1.normalized();
    const vec3 c = t1.cross(v2.normalized());
    if (!(c.norm() > 1e-12)) {
      throw invalid_input(std::string("triad_rotation: ") + what + " primary and secondary directions are parallel");
    }
    mat3 t;
    t.col(0) = t1;
    t.col(1) = c.normalized();
    t.col(2) = t.col(0).cross(t.col(1));
    return t;
  };
  return triad(reference_primary, reference_secondary, "reference") *
         triad(body_primary, body_secondary, "body").transpose();
}

mat3 body_to_gcrf(const attitude_profile_settings& settings, const cartesian_state& state, const vec3& r_sun_gcrf) {
  switch (settings.profile) {
    case attitude_profile::nadir:
      // inertial_to_local rows are the local axes in GCRF: its transpose has them as columns.
      return inertial_to_local_matrix(local_frame::lvlh_ccsds, state).transpose();
    case attitude_profile::inertial: {
      const mat3& m = settings.inertial_body_to_gcrf;
      if (!m.allFinite() || (m.transpose() * m - mat3::Identity()).norm() > 1e-9 || !(m.determinant() > 0.0)) {
        throw invalid_input("body_to_gcrf: the inertial profile's rotation is not a proper rotation (orthonormal "
                            "within 1e-9, determinant +1)");
      }
      return m;
    }
    case attitude_profile::sun_pointing: {
      const vec3 sun = r_sun_gcrf - state.r;
      vec3 north = vec3::UnitZ();
      if (sun.normalized().cross(north).norm() < 1e-6) north = vec3::UnitX();
      return triad_rotation(settings.sun_axis, settings.secondary_axis, sun, north);
    }
  }
  throw invalid_input("body_to_gcrf: unknown attitude profile");
}

}  // namespace satforge
