#pragma once
/// @file numerical_propagator.hpp  The numerical orbit propagator: any force model (a
/// `composite` or a `force_model_set`) integrated by CVODE (integrate/ode_integrator.hpp) in
/// Cowell (Cartesian) form or in modified equinoctial elements, with dense output and orbit events
/// (Orekit semantics), output on a time grid.
///
/// The state carries the mass as a 7th component (thrust). Equations of motion:
///  - Cowell: r' = v, v' = a(t, r, v, m), m' = mdot;
///  - modified equinoctial (p, f, g, h, k, L): Gauss's variational equations with the force
///    model's acceleration minus the central term -GM r / r^3 resolved in RSW (Walker, Ireland &
///    Owens, Celestial Mechanics 36, 1985, eq. 9; Betts, Practical Methods for Optimal Control,
///    2nd ed. 2010, sec. 6.3.1);
///  - Encke: the deviation d = r - rho from an osculating Kepler orbit rho(t) (propagation/
///    kepler_propagator.hpp), d'' = (GM / rho^3)(f(q) r - d) + a_perturbing with Battin's
///    f(q) = q (3 + 3q + q^2) / ((1 + q)^1.5 (1 + (1 + q)^1.5)), q = d.(d + 2 rho) / rho^2
///    (Battin, An Introduction to the Mathematics and Methods of Astrodynamics, 1999, sec. 9.3;
///    Vallado 4th ed. sec. 8.5), rectified (a new osculating reference, d = 0) when |d| exceeds
///    encke_rectification |rho|.
/// The same force terms serve all forms.
#include <functional>
#include <string>
#include <vector>

#include "satforge/bodies/ephemeris_settings.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/forces/force_model_set.hpp"
#include "satforge/frames/earth_orientation_cache.hpp"
#include "satforge/integrate/ode_integrator.hpp"
#include "satforge/propagation/equations_form.hpp"

namespace satforge {

/// Settings of a numerical propagation.
struct numerical_propagator_settings {
  /// Modified equinoctial by default: measured here, J2 over a day at 500 km agrees with Orekit
  /// to 0.6 mm in ~3,500 steps at the default tolerances, where Cowell with the same CVODE Adams
  /// gives 0.28 m in ~2,750 steps (tests/validation/test_propagator_orekit.cpp; DESIGN.md "Speed").
  equations_form form = equations_form::modified_equinoctial;
  /// Central-body GM used by the modified-equinoctial form for its Keplerian part [m^3/s^2];
  /// the force model should contain the same central attraction.
  double central_gm = constants::egm96_gm;
  /// Position tolerance [m] (default: sub-centimetre after a day in LEO for fields up to 70x70,
  /// measured against Orekit; 1e-3 gives ~0.1-1 m for less work): absolute tolerances of every component are derived from it (velocity
  /// tol_r * n, elements tol_r / a); relative tolerance `relative_tolerance`.
  double position_tolerance = 1e-5;
  /// Small, so that the absolute tolerances govern (the elements differ in scale by 1e7).
  double relative_tolerance = 1e-15;
  /// Encke form: rectify when |d| / |rho| exceeds this. Measured for J2 over a day at the default
  /// tolerance (against the equinoctial form at 1e-7 m): 1e-3 gives 12 cm with 63 restarts,
  /// 1e-2 1.5 cm with 30, 3e-2 3 mm with 10 (Battin's f(q) keeps large deviations exact).
  double encke_rectification = 3e-2;
  /// Other CVODE settings (method, steps, max step); its tolerances are replaced by the above.
  /// dense_output is off by default (the output grid is evaluated during the integration;
  /// keeping every step's interpolant costs ~20 % more): turn it on for state_at().
  /// A speed lever measured against Orekit: nonlinear_convergence_coefficient 0.3 (CVODE's
  /// default is 0.1) halves the RHS evaluations per step (one fixed-point iteration instead of
  /// two) at metre-level tolerances, e.g. EGM96 70x70 over a day at 1e-3 m: 0.17 m with 5,900
  /// evaluations instead of 2.8 m with 8,300; but at tight tolerances it costs accuracy (30-day
  /// two-body 0.2 m instead of 0.5 mm), so the default stays CVODE's.
  integrator_settings integrator = [] {
    integrator_settings s;
    s.dense_output = false;
    return s;
  }();
};

/// An event on the orbit: g(epoch, GCRF state, mass) with Orekit's semantics.
struct orbit_event {
  std::string name;
  std::function<double(const epoch&, const cartesian_state&, double mass)> g;
  event_direction direction = event_direction::both;
  /// May change the state and mass (impulsive manoeuvre: return reset_state). Empty: continue.
  std::function<event_action(const epoch&, cartesian_state&, double& mass, bool increasing)> handler;
};

/// An orbit event that occurred.
struct orbit_event_occurrence {
  std::string name;
  epoch at;
  double t = 0.0;  ///< [s] since the start
  bool increasing = false;
  cartesian_state state_gcrf;  ///< before any reset
  double mass = 0.0;
  event_action action = event_action::continue_integration;
};

/// The result of a propagation: states on the requested grid (GCRF), events, statistics.
struct numerical_propagation_result {
  epoch start;
  std::vector<double> times;                 ///< [s] since start (only those reached)
  std::vector<cartesian_state> states_gcrf;  ///< [m], [m/s]
  std::vector<double> masses;                ///< [kg]
  std::vector<orbit_event_occurrence> events;
  solver_statistics statistics;
  bool stopped_by_event = false;
  double final_time = 0.0;                   ///< [s] since start
  cartesian_state final_state_gcrf;
  double final_mass = 0.0;
};

/// Fills an evaluation context's environment (Earth orientation, Sun, Moon) as the force model
/// requires. The Sun and Moon default to the analytic ephemerides of bodies/.
class environment_provider {
 public:
  explicit environment_provider(earth_orientation_cache orientation = earth_orientation_cache{});
  void fill(eval_context& c, unsigned requirements);
  /// Replaces the Sun / Moon ephemeris (GCRF, m) used by third-body and SRP terms.
  void set_sun(std::function<vec3(const epoch&)> sun) { m_sun = std::move(sun); }
  void set_moon(std::function<vec3(const epoch&)> moon) { m_moon = std::move(moon); }
  earth_orientation_cache& orientation() { return m_orientation; }

 private:
  earth_orientation_cache m_orientation;
  std::function<vec3(const epoch&)> m_sun, m_moon;
};

/// An environment with the given EOP table (empty: zero EOP) and Sun/Moon ephemerides
/// (ephemeris_source::file needs a path: use the ephemeris_settings overload).
environment_provider make_environment(const eop_table& eop, ephemeris_source ephemeris = ephemeris_source::de421);

/// An environment with the given EOP table and the Sun and Moon of `ephemeris` (bodies/
/// ephemeris_settings.hpp; a JPL file is read now, its positions evaluated at TDB from the fast
/// series, < 1e-5 s). Throws invalid_input naming `ephemeris.where` (when known), the key
/// forces.ephemeris and the file when the file cannot be read or is not an SPK file from which
/// the geocentric Sun and Moon follow.
environment_provider make_environment(const eop_table& eop, const ephemeris_settings& ephemeris);

/// As make_environment(eop, ephemeris), and when `requirements` (force_requirement flags, e.g.
/// a force model's requirements()) include the Sun or the Moon, a JPL ephemeris must cover
/// [from, to]: else invalid_input naming the location, the file, its coverage and the span, before
/// anything is propagated.
environment_provider make_environment(const eop_table& eop, const ephemeris_settings& ephemeris, unsigned requirements,
                                      const epoch& from, const epoch& to);

/// The propagator over a force model type (composite<...> or force_model_set).
template <class Forces>
class numerical_propagator {
 public:
  numerical_propagator(Forces forces, numerical_propagator_settings settings = {},
                       environment_provider environment = environment_provider{});

  /// Propagates from (start, initial GCRF state, mass [kg]) over `output_times` [s since start,
  /// monotonic, same sign] (the last is the end), with the given events. Throws invalid_input for
  /// bad arguments and propagation_error with context for numerical failure.
  numerical_propagation_result propagate(const epoch& start, const cartesian_state& initial, double mass,
                                         const std::vector<double>& output_times,
                                         const std::vector<orbit_event>& events = {});

  /// GCRF state at `t` [s since the last propagation's start] from its dense output.
  cartesian_state state_at(double t) const;

  /// Acceleration of the force model at a state (GCRF) - for tests and reports.
  vec3 acceleration(const epoch& at, const cartesian_state& s, double mass);

  const Forces& forces() const { return m_forces; }
  const numerical_propagator_settings& settings() const { return m_settings; }

 private:
  void rhs(double t, const double* y, double* dy);
  /// The evaluation context at (t, y) with its environment filled.
  eval_context context_at(double t, const double* y);
  cartesian_state to_cartesian(double t, const double* y) const;
  void to_state_vector(double t, const cartesian_state& s, double mass, double* y);
  /// Encke: the osculating reference orbit's state at t (the latest reference started at or before t).
  cartesian_state encke_reference(double t) const;
  integrator_settings integrator_for(const cartesian_state& initial) const;

  Forces m_forces;
  numerical_propagator_settings m_settings;
  environment_provider m_environment;
  unsigned m_requirements = 0;
  double m_mean_motion = 0.0;  ///< n0 of the equinoctial form's lambda = L - n0 t [rad/s]
  /// Encke: the osculating references (start time [s], state) in order.
  std::vector<std::pair<double, cartesian_state>> m_encke_references;
  epoch m_start;
  std::unique_ptr<ode_integrator> m_integrator;
};

extern template class numerical_propagator<force_model_set>;

/// Propagates many satellites with the same force model on `threads` workers (one propagator,
/// CVODE context and environment cache per worker). Results are in the input order.
std::vector<numerical_propagation_result> propagate_batch(
    const force_model_set& forces, const numerical_propagator_settings& settings, const epoch& start,
    const std::vector<cartesian_state>& initial_states, const std::vector<double>& masses,
    const std::vector<double>& output_times, unsigned threads, const eop_table& eop = {},
    ephemeris_source ephemeris = ephemeris_source::de421);

}  // namespace satforge
