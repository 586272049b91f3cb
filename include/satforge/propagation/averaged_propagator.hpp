#pragma once
/// @file averaged_propagator.hpp  Semi-analytic (orbit-averaged) propagation of the slow mean
/// equinoctial elements (a, h, k, p, q) for lifetime and long-term evolution, with steps of hours
/// to days.
///
/// The rates are Gauss's equations in equinoctial elements (Walker, Ireland & Owens, "A set of
/// modified equinoctial orbit elements", Celestial Mechanics 36, 1985, eqs. 9, written for the
/// classical set of equinoctial.hpp: f = k, g = h, h = q, k = p) averaged over one revolution of
/// the mean orbit, <dX/dt> = 1/(2 pi) Int dX/dt dM, by the trapezoidal rule in eccentric longitude
/// (dM = (r / a) dF), which converges exponentially for smooth periodic integrands. The
/// perturbing acceleration at each node is any force_model_set (the numerical propagator's own
/// force terms, built by make_force_model) minus its central point mass, evaluated at the node's
/// position and velocity on the mean orbit at the current instant: drag in any atmosphere (the
/// rotating atmosphere and the diurnal and latitude variations of the model are kept), the zonal
/// harmonics (J2 secular and the J3.. long-period terms at first order), Sun and Moon, SRP with
/// its shadow function. This is the "Gaussian" averaging of Orekit's DSST (Danielson et al.,
/// "Semianalytic Satellite Theory", NPS-MA-95-002, 1995, sec. 3.1) applied to every force;
/// second-order (J2^2) secular terms and the short-period terms are not included, so the initial
/// state should be a mean state (e.g. Brouwer-Lyddane, meanelements/brouwer_lyddane.hpp).
/// The mean longitude is not propagated: lifetime and decay need only the slow elements.
#include <vector>

#include "satforge/core/constants.hpp"
#include "satforge/elements/keplerian.hpp"
#include "satforge/forces/force_model_set.hpp"
#include "satforge/integrate/ode_integrator.hpp"
#include "satforge/propagation/numerical_propagator.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// The slow mean equinoctial elements (Broucke & Cefola 1972, direct set I = +1):
/// h = e sin(omega + Omega), k = e cos(omega + Omega), p = tan(i/2) sin Omega, q = tan(i/2) cos Omega.
struct averaged_elements {
  double semi_major_axis = 0.0;  ///< mean a [m]
  double h = 0.0;
  double k = 0.0;
  double p = 0.0;
  double q = 0.0;

  double eccentricity() const;
  double inclination() const;                 ///< [rad]
  double raan() const;                        ///< [rad], (-pi, pi]
  double argument_of_periapsis() const;       ///< [rad], (-pi, pi]
  double perigee_radius() const { return semi_major_axis * (1.0 - eccentricity()); }
  double apogee_radius() const { return semi_major_axis * (1.0 + eccentricity()); }
  /// The slow elements of mean Keplerian elements (direct set; throws domain_error for i = pi).
  static averaged_elements from_keplerian(const keplerian_elements& mean);
};

/// Orbit-averaged rates of the slow elements [m/s, 1/s].
struct averaged_rates {
  double semi_major_axis = 0.0;
  double h = 0.0;
  double k = 0.0;
  double p = 0.0;
  double q = 0.0;
};

/// Settings of the averaged propagator.
struct averaged_propagator_settings {
  int quadrature_points = 64;              ///< nodes per revolution in eccentric longitude, >= 8
  double relative_tolerance = 1e-10;       ///< CVODE's relative tolerance
  double semi_major_axis_tolerance = 1e-3; ///< absolute tolerance of a [m]
  double element_tolerance = 1e-12;        ///< absolute tolerance of h, k, p, q [-]
  double max_step = 0.0;                   ///< largest step [s]; 0 for no limit
  /// Stop (re-entry) when the mean perigee altitude a (1 - e) - reference_radius falls to this [m].
  double stop_perigee_altitude = 120e3;
  double reference_radius = constants::wgs84_a;  ///< radius of the perigee altitude [m]

  /// Throws invalid_input for fewer than 8 nodes, non-positive tolerances or radius, a negative step.
  void validate() const;
};

/// Result of an averaged propagation.
struct averaged_propagation_result {
  std::vector<double> times;                  ///< [s since start]: the output times reached
  std::vector<averaged_elements> elements;    ///< mean elements at `times`
  bool reentered = false;                     ///< stopped at the perigee altitude
  double final_time = 0.0;                    ///< [s since start]: the stop or the last output time
  averaged_elements final_elements;
  solver_statistics statistics;
};

/// Orbit-averaged rates of `mean` at the instant `at` for a spacecraft of `mass` [kg] under
/// `forces` minus the point mass `central_gm` [m^3/s^2], with the environment (Earth orientation,
/// Sun, Moon) of `environment` filled once for the instant, over `quadrature_points` nodes.
/// Throws domain_error for a <= 0 or e >= 1.
averaged_rates averaged_element_rates(const averaged_elements& mean, const epoch& at, double mass,
                                      const force_model_set& forces, double central_gm,
                                      environment_provider& environment, int quadrature_points);

/// Propagates mean elements with the averaged rates on the CVODE wrapper (Adams), stopping at the
/// perigee altitude of the settings (a re-entry: an outcome, not an error).
class averaged_propagator {
 public:
  averaged_propagator(force_model_set forces, double central_gm, averaged_propagator_settings settings = {},
                      environment_provider environment = environment_provider{});

  /// From (start, mean elements, mass [kg]) over `output_times` [s since start, increasing, >= 0;
  /// the last is the end]. Throws invalid_input for bad arguments or a mean perigee already at or
  /// below the stop altitude, propagation_error with the instant for a numerical failure.
  averaged_propagation_result propagate(const epoch& start, const averaged_elements& mean, double mass,
                                        const std::vector<double>& output_times);

 private:
  force_model_set m_forces;
  double m_central_gm;
  averaged_propagator_settings m_settings;
  environment_provider m_environment;
};

}  // namespace satforge
