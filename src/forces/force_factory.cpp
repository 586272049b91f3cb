/// @file force_factory.cpp  Settings -> force_model_set (force_factory.hpp).
#include "satforge/forces/force_factory.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/forces/drag.hpp"
#include "satforge/forces/gravity_terms.hpp"
#include "satforge/forces/relativity.hpp"
#include "satforge/forces/solar_radiation_pressure.hpp"
#include "satforge/forces/third_body.hpp"
#include "satforge/gravity/gravity_coefficients.hpp"

namespace satforge {
namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, pattern, a, b, c);
  return buf;
}

void add_gravity(const gravity_settings& g, built_force_model& out) {
  const std::string name(to_string(g.model));
  if (g.model == gravity_model_kind::point_mass) {
    out.forces.add(point_mass_term{constants::egm96_gm});
    out.central_gm = constants::egm96_gm;
    out.description.push_back("gravity: point mass, GM = 3.986004415e14 m^3/s^2 (EGM96)");
    return;
  }
  if (g.model == gravity_model_kind::zonal) {
    if (g.degree < 2 || g.degree > 6 || g.order != 0)
      throw invalid_input("forces.gravity: zonal model needs degree 2..6 and order 0, got degree " +
                          std::to_string(g.degree) + " order " + std::to_string(g.order));
    out.forces.add(point_mass_term{constants::egm96_gm});
    zonal_term z;
    z.max_degree = g.degree;
    out.forces.add(z);
    out.central_gm = constants::egm96_gm;
    out.description.push_back("gravity: point mass + closed-form zonals J2..J" + std::to_string(g.degree) +
                              " (EGM96 values) about the ITRF pole");
    return;
  }
  if (g.model == gravity_model_kind::egm96 || g.model == gravity_model_kind::jgm3 || g.model == gravity_model_kind::file) {
    const bool from_file = g.model == gravity_model_kind::file;
    const gravity_coefficients coefficients =
        from_file ? read_icgem(g.file, g.degree, g.order) : load_gravity_model(name, g.degree, g.order);
    auto field = std::make_shared<spherical_harmonic_gravity>(coefficients, g.degree, g.order);
    out.central_gm = field->gm();
    out.forces.add(harmonic_gravity_term{field});
    const std::string shown =
        from_file ? (coefficients.model_name.empty() ? std::string("ICGEM file") : coefficients.model_name) + " (" + g.file + ")"
                  : name;
    out.description.push_back("gravity: " + shown + " spherical harmonics " + std::to_string(g.degree) + "x" +
                              std::to_string(g.order) + " in ITRF (Holmes-Featherstone), GM = " +
                              format("%.10g", field->gm()) + " m^3/s^2, R = " + format("%.8g", field->radius()) + " m");
    return;
  }
  throw invalid_input("forces.gravity.model: value " + std::to_string(static_cast<int>(g.model)) + " is not " +
                      std::string(gravity_model_names.what) + ": expected " + gravity_model_names.one_of());
}

}  // namespace

built_force_model make_force_model(const force_settings& forces, const spacecraft_settings& spacecraft,
                                   const atmosphere_settings& atmosphere, const space_weather_settings& space_weather,
                                   std::shared_ptr<const space_weather_provider> provider) {
  if (!(spacecraft.mass > 0.0)) throw invalid_input("spacecraft.mass must be > 0 kg");
  built_force_model out;
  add_gravity(forces.gravity, out);
  for (const third_body_id body : forces.third_bodies) {
    switch (body) {
      case third_body_id::sun:
        out.forces.add(third_body_term{third_body_id::sun, constants::sun_gm});
        out.description.push_back("third body: Sun, GM = 1.32712440018e20 m^3/s^2 (DE421)");
        break;
      case third_body_id::moon:
        out.forces.add(third_body_term{third_body_id::moon, constants::moon_gm});
        out.description.push_back("third body: Moon, GM = 4.902800066e12 m^3/s^2 (DE421)");
        break;
    }
  }
  if (forces.drag.enabled) {
    const double cd = spacecraft.drag_coefficient, area = spacecraft.drag_area;
    // by value: each copy of the force model owns its model (Harris-Priester's Earth-orientation
    // cache is not thread-safe)
    with_atmosphere(
        atmosphere, space_weather,
        [&](auto model, const std::string& description) {
          out.forces.add(drag_term<decltype(model)>{std::move(model), cd, area});
          out.description.push_back(format("drag: cannonball Cd = %g, A = %g m^2, ", cd, area) + description);
        },
        std::move(provider));
  }
  if (forces.srp.enabled) {
    solar_radiation_pressure_term srp;
    srp.reflectivity_coefficient = spacecraft.reflectivity_coefficient;
    srp.area = spacecraft.srp_area;
    srp.moon_shadow = forces.srp.moon_shadow;
    if (!(forces.srp.solar_pressure >= 0.0) || !std::isfinite(forces.srp.solar_pressure))
      throw invalid_input("forces.srp.solar_pressure: value " + format("%g", forces.srp.solar_pressure) +
                          " N/m^2: expected a pressure >= 0, e.g. 4.56e-6 N/m^2");
    if (!(forces.srp.earth_radius > 0.0) || !std::isfinite(forces.srp.earth_radius))
      throw invalid_input("forces.srp.earth_radius: value " + format("%g", forces.srp.earth_radius) +
                          " m: expected a radius > 0, e.g. 6378137 m");
    srp.pressure_at_1au = forces.srp.solar_pressure;
    srp.occulting_radius = forces.srp.earth_radius;
    srp.shadow = forces.srp.shadow;
    out.forces.add(srp);
    out.description.push_back(format("solar radiation pressure: cannonball Cr = %g, A = %g m^2, P(1 AU) = %.6g N/m^2, shadow ",
                                     srp.reflectivity_coefficient, srp.area, srp.pressure_at_1au) +
                              std::string(to_string(srp.shadow)) + (srp.moon_shadow ? " (Earth and Moon)" : " (Earth)") +
                              (srp.shadow == shadow_model::none ? std::string()
                                                                : format(", Earth radius %.10g m", srp.occulting_radius)));
  }
  if (forces.relativity) {
    out.forces.add(relativity_term{out.central_gm});
    out.description.push_back("relativity: Schwarzschild term (IERS 2010 eq. 10.12)");
  }
  if (out.forces.requirements() & (needs_sun | needs_moon)) {
    out.description.push_back("Sun and Moon: " + describe_ephemeris(forces.ephemeris));
  }
  return out;
}

}  // namespace satforge
