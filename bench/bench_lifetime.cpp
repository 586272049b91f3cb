// Averaged (semi-analytic) lifetime: wall time of a decades-long decay with NRLMSISE-00 and
// J2..J3, against the numerical propagator over the first year of the same case. Prints JSON.
// HAUSAT-1's ballistic coefficient (1 kg, 0.01 m^2, Cd 2.2; "HAUSAT-1 CubeSat design", sec. on
// the structure) at 550 km circular, 97.6 deg, constant indices F10.7 = 150, Ap = 15.
#include <chrono>
#include <cstdio>

#include "satforge/core/math.hpp"
#include "satforge/forces/force_factory.hpp"
#include "satforge/meanelements/brouwer_lyddane.hpp"
#include "satforge/meanelements/brouwer_secular.hpp"
#include "satforge/propagation/averaged_propagator.hpp"
#include "satforge/propagation/numerical_propagator_impl.hpp"

using namespace satforge;

int main() {
  force_settings forces;
  forces.gravity = {gravity_model_kind::zonal, 3, 0};
  forces.drag.enabled = true;
  spacecraft_settings sc{1.0, 0.01, 2.2, 0.01, 1.3};
  atmosphere_settings air;
  air.model = atmosphere_kind::nrlmsise00;
  space_weather_settings sw;
  sw.kind = space_weather_settings::source::constant;
  sw.f107 = sw.f107a = 150.0;
  sw.ap = 15.0;
  const built_force_model model = make_force_model(forces, sc, air, sw);
  const epoch start = epoch::parse("2024-01-01T00:00:00Z");
  const cartesian_state s0 = keplerian_to_cartesian(
      keplerian_elements::from_semi_major_axis(constants::wgs84_a + 550e3, 0.001, 97.6 * deg, 0.0, 90 * deg, 0.0),
      model.central_gm);
  const averaged_elements x0 = averaged_elements::from_keplerian(mean_as_keplerian(cartesian_to_brouwer_mean(s0)));
  std::vector<double> days;
  for (int d = 0; d <= 100 * 365; ++d) days.push_back(d * 86400.0);

  struct variant {
    int nodes;
    bool day_average;
    double a_tol, element_tol, rel_tol;
  };
  for (const variant v : {variant{32, true, 1e-3, 1e-12, 1e-10}, variant{32, true, 1.0, 1e-9, 1e-8},
                          variant{32, false, 1.0, 1e-9, 1e-8}, variant{32, true, 10.0, 1e-8, 1e-7},
                          variant{16, true, 1.0, 1e-9, 1e-8}}) {
    const int nodes = v.nodes;
    averaged_propagator_settings settings;
    settings.quadrature_points = nodes;
    settings.day_average = v.day_average;
    settings.semi_major_axis_tolerance = v.a_tol;
    settings.element_tolerance = v.element_tol;
    settings.relative_tolerance = v.rel_tol;
    averaged_propagator p(model.forces, model.central_gm, settings, make_environment(eop_table{}, ephemeris_source::analytic));
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = p.propagate(start, x0, sc.mass, days);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("{\"case\": \"averaged lifetime, 550 km, nrlmsise00\", \"nodes\": %d, \"day_average\": %s, "
                "\"a_tol_m\": %g, \"element_tol\": %g, \"rel_tol\": %g, \"lifetime_days\": %.3f, "
                "\"reentered\": %s, \"steps\": %ld, \"rhs\": %ld, \"wall_s\": %.4f}\n",
                nodes, v.day_average ? "true" : "false", v.a_tol, v.element_tol, v.rel_tol, r.final_time / 86400.0, r.reentered ? "true" : "false", r.statistics.steps,
                r.statistics.rhs_evaluations, seconds);
  }
  numerical_propagator<force_model_set> numerical(model.forces, {}, make_environment(eop_table{}, ephemeris_source::analytic));
  const auto t0 = std::chrono::steady_clock::now();
  const auto n = numerical.propagate(start, s0, sc.mass, {0.0, 30 * 86400.0});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("{\"case\": \"numerical, the same model, first 30 days\", \"wall_s\": %.4f, \"final_altitude_km\": %.3f}\n",
              seconds, (n.final_state_gcrf.r.norm() - constants::wgs84_a) / 1e3);
  return 0;
}
