#pragma once
/// @file force_settings.hpp  Plain settings of a force model and of the spacecraft properties it
/// needs, built by the case loader, Python or C++, and turned into a force_model_set by
/// make_force_model (force_factory.hpp). SI units.
#include <string>
#include <utility>
#include <vector>

#include "satforge/bodies/ephemeris_settings.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/input_location.hpp"
#include "satforge/forces/gravity_model.hpp"
#include "satforge/forces/solar_radiation_pressure.hpp"
#include "satforge/forces/third_body.hpp"

namespace satforge {

/// Earth gravity.
struct gravity_settings {
  /// point_mass (GM only), zonal (closed-form J2..J6, `degree` 2..6), a shipped
  /// spherical-harmonic field: egm96 (to degree 120) or jgm3 (to 70), or file: the ICGEM
  /// .gfc file `file` (to its max_degree; its GM and radius).
  gravity_model_kind model = gravity_model_kind::egm96;
  int degree = 2;  ///< maximum degree
  int order = 0;   ///< maximum order (<= degree; 0 for zonal terms only)
  /// model file: the path of an ICGEM .gfc gravity-field file (a case file's is relative to
  /// its folder, resolved by the loader).
  std::string file;
  input_location where;  ///< where the gravity was given (for messages)

  gravity_settings() = default;
  /// `model` to `degree` and `order` (and for model file, the file).
  gravity_settings(gravity_model_kind model_, int degree_, int order_, std::string file_ = {})
      : model(model_), degree(degree_), order(order_), file(std::move(file_)) {}
};

/// Atmospheric drag (cannonball). The atmosphere and its space weather are not drag settings:
/// they are the environment's (atmosphere_settings.hpp), passed to make_force_model.
struct drag_settings {
  bool enabled = false;
};

/// Solar radiation pressure (cannonball).
struct srp_settings {
  bool enabled = false;
  shadow_model shadow = shadow_model::conical;  ///< none, cylindrical or conical (with penumbra)
  bool moon_shadow = false;        ///< also the Moon's conical shadow
  /// Radiation pressure on a perfect absorber at 1 au (constants::au) [N/m^2]: the total solar
  /// irradiance over c. Default constants::solar_pressure_1au = 1361 W/m^2 / c = 4.5398e-6 N/m^2
  /// (IAU 2015 B3); Orekit's default is 4.56e-6 N/m^2 (at 149597870000 m, 9.4e-9 from the au),
  /// the older flux 1367 W/m^2 gives 4.5598e-6 N/m^2.
  double solar_pressure = constants::solar_pressure_1au;
  /// Radius of the Earth sphere of the shadow [m], for the SRP shadow function and the eclipse
  /// events (orbit_events.hpp). Default constants::earth_radius (6378136.3 m, EGM96); Orekit's
  /// spherical Earth is 6378137 m (WGS-84 a).
  double earth_radius = constants::earth_radius;
};

/// Everything the force model is made of.
struct force_settings {
  gravity_settings gravity;
  drag_settings drag;
  srp_settings srp;
  std::vector<third_body_id> third_bodies;  ///< each at most once
  bool relativity = false;                ///< Schwarzschild term
  /// The Sun and Moon of the third-body and SRP terms, of the Harris-Priester drag bulge and of
  /// the eclipse events (given to make_environment, propagation/numerical_propagator.hpp).
  ephemeris_settings ephemeris;
};

/// The spacecraft as the orbit's force model sees it (cannonball).
struct spacecraft_settings {
  double mass = 100.0;                    ///< [kg], > 0
  double drag_area = 1.0;                 ///< [m^2], >= 0
  double drag_coefficient = 2.2;          ///< Cd [-], >= 0
  double srp_area = 1.0;                  ///< [m^2], >= 0
  double reflectivity_coefficient = 1.3;  ///< Cr [-], 0..2 (1 absorbing, 2 specular mirror)
};

}  // namespace satforge
