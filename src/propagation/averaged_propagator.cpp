/// @file averaged_propagator.cpp  Orbit-averaged Gauss equations in equinoctial elements and their
/// integration (averaged_propagator.hpp).
#include "satforge/propagation/averaged_propagator.hpp"

#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"

namespace satforge {

double averaged_elements::eccentricity() const { return std::hypot(h, k); }
double averaged_elements::inclination() const { return 2.0 * std::atan(std::hypot(p, q)); }
double averaged_elements::raan() const { return std::atan2(p, q); }
double averaged_elements::argument_of_periapsis() const { return wrap_pi(std::atan2(h, k) - raan()); }

averaged_elements averaged_elements::from_keplerian(const keplerian_elements& mean) {
  if (!(mean.inclination < pi)) throw domain_error("averaged elements: the direct equinoctial set is singular at i = pi");
  const double longitude_of_periapsis = mean.argument_of_periapsis + mean.raan;
  const double t = std::tan(0.5 * mean.inclination);
  return {mean.semi_major_axis(), mean.eccentricity * std::sin(longitude_of_periapsis),
          mean.eccentricity * std::cos(longitude_of_periapsis), t * std::sin(mean.raan), t * std::cos(mean.raan)};
}

void averaged_propagator_settings::validate() const {
  const auto fail = [](const std::string& what, double value, const std::string& expected) {
    throw invalid_input("averaged propagator: " + what + " " + std::to_string(value) + ": expected " + expected);
  };
  if (quadrature_points < 8) fail("quadrature_points", quadrature_points, "at least 8 nodes per revolution");
  if (!(relative_tolerance > 0.0)) fail("relative_tolerance", relative_tolerance, "a tolerance > 0");
  if (!(semi_major_axis_tolerance > 0.0)) fail("semi_major_axis_tolerance", semi_major_axis_tolerance, "a length > 0 m");
  if (!(element_tolerance > 0.0)) fail("element_tolerance", element_tolerance, "a tolerance > 0");
  if (!(max_step >= 0.0)) fail("max_step", max_step, "a step >= 0 s (0: no limit)");
  if (!std::isfinite(stop_perigee_altitude)) fail("stop_perigee_altitude", stop_perigee_altitude, "a finite altitude");
  if (!(reference_radius > 0.0)) fail("reference_radius", reference_radius, "a radius > 0 m");
}

namespace {
/// x with (g x) mod n = 1, for g coprime to n (extended Euclid).
long modular_inverse(long g, long n) {
  long r0 = n, r1 = g % n, t0 = 0, t1 = 1;
  while (r1 != 0) {
    const long q = r0 / r1;
    r0 -= q * r1;
    std::swap(r0, r1);
    t0 -= q * t1;
    std::swap(t0, t1);
  }
  return ((t0 % n) + n) % n;
}
}  // namespace

int lattice_generator(int nodes) {
  const double golden = 0.5 * (1.0 + std::sqrt(5.0));
  const int nearest = static_cast<int>(std::lround(nodes / golden));
  for (int offset = 0; offset < nodes; ++offset) {
    for (const int g : {nearest - offset, nearest + offset}) {
      if (g >= 1 && g < nodes && std::gcd(g, nodes) == 1) return g;
    }
  }
  return 1;
}

averaged_rates averaged_element_rates(const averaged_elements& mean, const epoch& at, double mass,
                                      const force_model_set& forces, double central_gm,
                                      environment_provider& environment, int quadrature_points, double time_spread) {
  const double a = mean.semi_major_axis, h = mean.h, k = mean.k, p = mean.p, q = mean.q;
  const double e2 = h * h + k * k;
  if (!(a > 0.0) || !(e2 < 1.0)) {
    throw domain_error("averaged rates at " + at.to_iso8601() + ": a = " + std::to_string(a) + " m, e = " +
                       std::to_string(std::sqrt(e2)) + " (an ellipse needs a > 0 and e < 1)");
  }
  const double mu = central_gm;
  const double beta = std::sqrt(1.0 - e2);
  const double b = 1.0 / (1.0 + beta);
  const double n = std::sqrt(mu / (a * a * a));
  const double semi_latus_rectum = a * (1.0 - e2);
  const double root_p_over_mu = std::sqrt(semi_latus_rectum / mu);
  // The equinoctial frame (f, g, w) of the direct set (Broucke & Cefola 1972).
  const double s2 = 1.0 + p * p + q * q;
  const vec3 f = vec3(1.0 - p * p + q * q, 2.0 * p * q, -2.0 * p) / s2;
  const vec3 g = vec3(2.0 * p * q, 1.0 + p * p - q * q, 2.0 * q) / s2;
  const vec3 w = vec3(2.0 * p, -2.0 * q, 1.0 - p * p - q * q) / s2;

  eval_context c;
  c.at = at;
  c.mass = mass;
  const unsigned requirements = forces.requirements();
  environment.fill(c, requirements);

  averaged_rates sum;
  const int nodes = quadrature_points;
  const int generator = time_spread > 0.0 ? lattice_generator(nodes) : 1;
  // Node j sits at time offset (j G mod N) / N of the spread: visit them in time order (m = j G
  // mod N, j = m G^-1 mod N), so that consecutive nodes share the atmosphere's per-interval cache.
  const long inverse = modular_inverse(generator, nodes);
  for (int m = 0; m < nodes; ++m) {
    const int j = static_cast<int>((static_cast<long>(m) * inverse) % nodes);
    if (time_spread > 0.0) {
      c.at = at + time_spread * static_cast<double>(m) / nodes;
      environment.fill(c, requirements);
    }
    // Eccentric longitude F = E + omega + Omega; position and velocity in the equinoctial frame.
    const double F = two_pi * j / nodes;
    const double cF = std::cos(F), sF = std::sin(F);
    const double X = a * ((1.0 - h * h * b) * cF + h * k * b * sF - k);
    const double Y = a * ((1.0 - k * k * b) * sF + h * k * b * cF - h);
    const double r = a * (1.0 - k * cF - h * sF);
    const double v_scale = a * a * n / r;
    const double Xdot = v_scale * (h * k * b * cF - (1.0 - h * h * b) * sF);
    const double Ydot = v_scale * ((1.0 - k * k * b) * cF - h * k * b * sF);
    c.r = X * f + Y * g;
    c.v = Xdot * f + Ydot * g;
    const vec3 perturbation = forces.acceleration(c) + (mu / (r * r * r)) * c.r;
    // Radial, transverse and normal components.
    const vec3 radial = c.r / r;
    const double dr = perturbation.dot(radial);
    const double dt = perturbation.dot(w.cross(radial));
    const double dn = perturbation.dot(w);
    const double cL = X / r, sL = Y / r;  // true longitude L = omega + Omega + nu
    const double ww = 1.0 + k * cL + h * sL;  // p / r
    const double z = q * sL - p * cL;
    const double weight = r / a;  // dM = (r / a) dF
    sum.semi_major_axis += weight * (2.0 * a * a / std::sqrt(mu * semi_latus_rectum)) * ((k * sL - h * cL) * dr + ww * dt);
    sum.k += weight * root_p_over_mu * (dr * sL + ((ww + 1.0) * cL + k) * dt / ww - z * h * dn / ww);
    sum.h += weight * root_p_over_mu * (-dr * cL + ((ww + 1.0) * sL + h) * dt / ww + z * k * dn / ww);
    sum.q += weight * root_p_over_mu * s2 * cL * dn / (2.0 * ww);
    sum.p += weight * root_p_over_mu * s2 * sL * dn / (2.0 * ww);
  }
  const double scale = 1.0 / nodes;
  return {sum.semi_major_axis * scale, sum.h * scale, sum.k * scale, sum.p * scale, sum.q * scale};
}

averaged_propagator::averaged_propagator(force_model_set forces, double central_gm, averaged_propagator_settings settings,
                                         environment_provider environment)
    : m_forces(std::move(forces)), m_central_gm(central_gm), m_settings(settings), m_environment(std::move(environment)) {
  m_settings.validate();
  if (!(central_gm > 0.0)) throw invalid_input("averaged propagator: central_gm must be > 0 m^3/s^2");
}

averaged_propagation_result averaged_propagator::propagate(const epoch& start, const averaged_elements& mean, double mass,
                                                           const std::vector<double>& output_times) {
  if (!(mass > 0.0)) throw invalid_input("averaged propagator: mass " + std::to_string(mass) + " kg: expected a mass > 0");
  if (output_times.empty()) throw invalid_input("averaged propagator: no output times");
  for (std::size_t i = 0; i < output_times.size(); ++i) {
    if (!(output_times[i] >= 0.0) || (i > 0 && !(output_times[i] > output_times[i - 1]))) {
      throw invalid_input("averaged propagator: output time [" + std::to_string(i) + "] = " +
                          std::to_string(output_times[i]) + " s: expected increasing times >= 0 s");
    }
  }
  if (!(mean.semi_major_axis > 0.0) || !(mean.eccentricity() < 1.0)) {
    throw invalid_input("averaged propagator: a = " + std::to_string(mean.semi_major_axis) + " m, e = " +
                        std::to_string(mean.eccentricity()) + ": expected an ellipse (a > 0, e < 1)");
  }
  const double stop_radius = m_settings.reference_radius + m_settings.stop_perigee_altitude;
  if (!(mean.perigee_radius() > stop_radius)) {
    throw invalid_input("averaged propagator: mean perigee altitude " +
                        std::to_string((mean.perigee_radius() - m_settings.reference_radius) / 1e3) +
                        " km is not above the stop altitude " + std::to_string(m_settings.stop_perigee_altitude / 1e3) +
                        " km");
  }

  const int nodes = m_settings.quadrature_points;
  const double time_spread = m_settings.day_average ? two_pi / constants::earth_rotation_rate : 0.0;
  const auto elements_of = [](const double* y) { return averaged_elements{y[0], y[1], y[2], y[3], y[4]}; };
  const ode_rhs rhs = [&](double t, const double* y, double* dy) {
    const averaged_rates r = averaged_element_rates(elements_of(y), start + t, mass, m_forces, m_central_gm,
                                                    m_environment, nodes, time_spread);
    dy[0] = r.semi_major_axis;
    dy[1] = r.h;
    dy[2] = r.k;
    dy[3] = r.p;
    dy[4] = r.q;
  };
  integrator_settings integration;
  integration.method = integration_method::adams;
  integration.relative_tolerance = m_settings.relative_tolerance;
  integration.absolute_tolerances = {m_settings.semi_major_axis_tolerance, m_settings.element_tolerance,
                                     m_settings.element_tolerance, m_settings.element_tolerance,
                                     m_settings.element_tolerance};
  integration.max_step = m_settings.max_step;
  integration.dense_output = false;
  ode_integrator integrator(5, rhs, integration);
  ode_event reentry;
  reentry.name = "re-entry";
  reentry.direction = event_direction::decreasing;
  reentry.g = [&](double, const double* y) { return elements_of(y).perigee_radius() - stop_radius; };
  reentry.handler = [](double, double*, bool) { return event_action::stop; };
  integrator.set_events({reentry});

  const std::vector<double> y0{mean.semi_major_axis, mean.h, mean.k, mean.p, mean.q};
  ode_result run;
  try {
    run = integrator.integrate(0.0, y0, output_times.back(), {}, output_times);
  } catch (const domain_error& e) {
    throw propagation_error(std::string("averaged propagator from ") + start.to_iso8601() + ": " + e.what());
  }
  averaged_propagation_result out;
  out.times = run.output_times;
  for (std::size_t i = 0; i < run.output_times.size(); ++i) out.elements.push_back(elements_of(&run.outputs[5 * i]));
  out.reentered = run.stopped_by_event;
  out.final_time = run.t_final;
  out.final_elements = elements_of(run.y_final.data());
  out.statistics = run.statistics;
  return out;
}

}  // namespace satforge
