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
/// With steps of a day or more the rates are also averaged over one sidereal day (settings
/// day_average): node j of N sits at eccentric longitude 2 pi j / N and at the time offset
/// frac(j G / N) of a sidereal day (G ~ N / golden ratio, coprime to N: a rank-1 lattice rule on
/// the torus of orbit phase and Earth rotation angle, Sloan & Joe, "Lattice Methods for Multiple
/// Integration", 1994), so the longitude dependence of the atmosphere and the day-to-day steps of
/// the space-weather indices average out instead of forcing sub-day steps; the local solar time
/// of a node (its position relative to the Sun) is kept, the Sun moving ~1 deg in a day.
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
  /// Nodes per revolution in eccentric longitude, >= 8. Measured (bench/bench_lifetime.cpp,
  /// HAUSAT-1 at 550 km, NRLMSISE-00, 5.6-year life): 32 and 64 nodes agree to 5e-6 in lifetime;
  /// 16 nodes alias the day average (3.5x the steps).
  int quadrature_points = 32;
  /// Spread the nodes over one sidereal day (see the file comment); false: every node at the
  /// instant (an instantaneous orbit average; with NRLMSISE-00 its daily longitude terms then
  /// force ~6 steps a day, and the lifetime above moves by 0.12 %).
  bool day_average = true;
  /// CVODE's relative tolerance, and the absolute ones of a [m] and of h, k, p, q [-]. Lifetime
  /// needs metres in a: at these defaults the case above takes ~2,800 steps and its lifetime is
  /// within 2e-5 of a run at 1e-10, 1 mm, 1e-12 (191,000 steps).
  double relative_tolerance = 1e-8;
  double semi_major_axis_tolerance = 1.0;
  double element_tolerance = 1e-9;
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
/// Sun, Moon) of `environment`, over `quadrature_points` nodes, each at `at` plus its lattice
/// offset within `time_spread` [s] (0: all at `at`; a sidereal day: the day average).
/// Throws domain_error for a <= 0 or e >= 1.
averaged_rates averaged_element_rates(const averaged_elements& mean, const epoch& at, double mass,
                                      const force_model_set& forces, double central_gm,
                                      environment_provider& environment, int quadrature_points,
                                      double time_spread = 0.0);

/// The generator G of the rank-1 lattice of `nodes` points: the integer nearest nodes / golden
/// ratio that is coprime to `nodes`.
int lattice_generator(int nodes);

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
