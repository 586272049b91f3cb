/// @file bind_environment.cpp  satforge._core: the environment layer - Grün meteoroid flux with
/// focusing/shielding/motion factors, NASA-91 debris flux, impact checks (energy, Poisson,
/// Cour-Palais), atomic-oxygen flux, the erosion-yield table and the fluence along a two-body
/// orbit. SI everywhere (kg, m, s, m^-2 s^-1); the flux functions take a scalar or an array of
/// masses/diameters and return the same shape.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/atmosphere/space_weather.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/environment/atomic_oxygen.hpp"
#include "satforge/environment/debris.hpp"
#include "satforge/environment/erosion_materials.hpp"
#include "satforge/environment/impacts.hpp"
#include "satforge/environment/meteoroids.hpp"
#include "satforge/frames/local_orbital.hpp"
#include "satforge/propagation/kepler_propagator.hpp"

namespace satforge::python {
namespace {

single_wall_target wall_of(double thickness, double density, double brinell_hardness, double sound_speed, double k) {
  single_wall_target t;
  t.thickness = thickness;
  t.density = density;
  t.brinell_hardness = brinell_hardness;
  t.sound_speed = sound_speed;
  t.k = k;
  return t;
}

py::dict period_dict(const atomic_oxygen_period& p) {
  py::dict d;
  d["year"] = p.year;
  d["month"] = p.month;
  d["day"] = p.day;
  d["duration"] = p.duration;
  d["fluence"] = p.fluence;
  d["mean_flux"] = p.mean_flux;
  d["mean_o_density"] = p.mean_o_density;
  d["mean_f107"] = p.mean_f107;
  d["mean_f107a"] = p.mean_f107a;
  return d;
}

}  // namespace

void bind_environment(py::module_& m) {
  m.attr("SECONDS_PER_JULIAN_YEAR") = seconds_per_julian_year;
  m.def(
      "grun_flux", [](const input_array& mass) { return map_values(mass, grun_interplanetary_flux); }, py::arg("mass"),
      "Grün et al. (1985) cumulative interplanetary meteoroid flux at 1 AU [m^-2 s^-1] of particles of mass >= `mass` "
      "[kg] on a one-sided randomly oriented plate (ECSS-E-ST-10-04C eq. 101). Valid 1e-21 kg (1e-18 g) to 0.1 kg.");

  py::class_<meteoroid_environment>(m, "MeteoroidEnvironment",
                                    "Meteoroid focusing G, Earth shielding sf and spacecraft-motion factor K at an altitude "
                                    "(environment/meteoroids.hpp).")
      .def_readonly("altitude", &meteoroid_environment::altitude, "[m]")
      .def_readonly("spacecraft_speed", &meteoroid_environment::spacecraft_speed, "[m/s]")
      .def_readonly("focusing_factor", &meteoroid_environment::focusing_factor, "G [-]")
      .def_readonly("shielding_factor", &meteoroid_environment::shielding_factor, "sf [-]")
      .def_readonly("motion_factor", &meteoroid_environment::motion_factor, "K [-]")
      .def_readonly("mean_impact_speed", &meteoroid_environment::mean_impact_speed, "[m/s]")
      .def_property_readonly("total_factor", &meteoroid_environment::total_factor, "G sf K")
      .def(
          "flux", [](const meteoroid_environment& env, const input_array& mass) {
            return map_values(mass, [&](double x) { return meteoroid_flux(env, x); });
          },
          py::arg("mass"), "Cumulative flux [m^-2 s^-1] of mass >= `mass` [kg]: Grün x G sf K (ECSS eq. C-15).");
  m.def("meteoroid_environment", &meteoroid_environment_at, py::arg("altitude"), py::arg("spacecraft_speed"),
        py::arg("bin_width") = 100.0,
        "The meteoroid environment at `altitude` [m] for a spacecraft speed [m/s] (SSP 30425 speeds, Öpik focusing, "
        "ECSS shielding, direction-mean motion factor).");

  m.def(
      "nasa91_flux",
      [](const input_array& diameter, double altitude, double inclination, double year, double solar_flux,
         bool clamp_low_inclination, double surface_factor, double mass_growth_rate, double fragment_growth_rate) {
        nasa91_inputs in;
        in.mass_growth_rate = mass_growth_rate;
        in.fragment_growth_rate = fragment_growth_rate;
        in.altitude = altitude;
        in.inclination = inclination;
        in.year = year;
        in.solar_flux = solar_flux;
        in.clamp_low_inclination = clamp_low_inclination;
        in.surface_factor = surface_factor;
        validate_nasa91_inputs(in);
        return map_values(diameter, [&](double d) { return nasa91_flux(in, d); });
      },
      py::arg("diameter"), py::arg("altitude"), py::arg("inclination"), py::arg("year"), py::arg("solar_flux"),
      py::arg("clamp_low_inclination") = false, py::arg("surface_factor") = 1.0, py::arg("mass_growth_rate") = 0.05,
      py::arg("fragment_growth_rate") = 0.02,
      "NASA-91 (Kessler et al. 1991) cumulative debris flux [m^-2 s^-1] of diameter >= `diameter` [m] at `altitude` "
      "[m] (200-2000 km), `inclination` [rad] (28.5-120 deg, or below with clamp_low_inclination), decimal `year` "
      "(>= 1988), `solar_flux` S = F10.7 of year - 1 [sfu]; surface_factor 1 tumbling plate, 4 sphere cross-section; growth rates p and q (q' = 0.04 after 2011).");

  m.def("particle_kinetic_energy", &particle_kinetic_energy, py::arg("mass"), py::arg("speed"),
        "m v^2 / 2 [J] for mass [kg] and speed [m/s].");
  m.def("sphere_mass", &sphere_mass, py::arg("diameter"), py::arg("density"), "pi/6 rho d^3 [kg] (d in m, rho in kg/m^3).");
  m.def("sphere_diameter", &sphere_diameter, py::arg("mass"), py::arg("density"), "Diameter [m] of a sphere of mass [kg].");
  m.def("expected_impacts", &expected_impacts, py::arg("flux"), py::arg("area"), py::arg("duration"),
        "N = flux [m^-2 s^-1] x area [m^2] x duration [s].");
  m.def("probability_of_no_impact", &probability_of_no_impact, py::arg("expected"), "Poisson exp(-N).");
  m.def(
      "cour_palais_penetration_depth",
      [](double diameter, double density, double normal_speed, double wall_density, double brinell_hardness,
         double sound_speed) {
        return cour_palais_penetration_depth(wall_of(1.0, wall_density, brinell_hardness, sound_speed, 1.8), diameter,
                                             density, normal_speed);
      },
      py::arg("diameter"), py::arg("density"), py::arg("normal_speed"), py::arg("wall_density") = 2713.0,
      py::arg("brinell_hardness") = 95.0, py::arg("sound_speed") = 5100.0,
      "Cour-Palais (1987) penetration depth P_inf [m] of a sphere (diameter m, density kg/m^3, normal speed m/s) in a "
      "semi-infinite wall (default Al 6061-T6).");
  m.def(
      "cour_palais_critical_diameter",
      [](double thickness, double density, double normal_speed, double k, double wall_density, double brinell_hardness,
         double sound_speed) {
        return cour_palais_critical_diameter(wall_of(thickness, wall_density, brinell_hardness, sound_speed, k), density,
                                             normal_speed);
      },
      py::arg("thickness"), py::arg("density"), py::arg("normal_speed"), py::arg("k") = 1.8,
      py::arg("wall_density") = 2713.0, py::arg("brinell_hardness") = 95.0, py::arg("sound_speed") = 5100.0,
      "Ballistic-limit diameter [m] of a wall of `thickness` [m]: the sphere reaching t = k P_inf (k 1.8 perforation, "
      "3 spall; Christiansen 1993).");

  m.def(
      "atomic_oxygen_flux",
      [](double n_o, const input_array& v_rel, const input_array& normal, double temperature, bool thermal) {
        return atomic_oxygen_flux(n_o, vec3_of(v_rel, "v_rel"), vec3_of(normal, "normal"), temperature, thermal);
      },
      py::arg("n_o"), py::arg("v_rel"), py::arg("normal"), py::arg("temperature") = 1000.0, py::arg("thermal") = false,
      "Atomic-oxygen flux [m^-2 s^-1] on a surface (outward normal) moving at v_rel [m/s] relative to the atmosphere, "
      "O density n_o [m^-3]; thermal=True adds the Maxwellian thermal speed at temperature [K].");
  m.def(
      "erosion_materials",
      []() {
        py::list out;
        const erosion_material_table table = erosion_material_table::load_default();
        for (const erosion_material& e : table.materials()) {
          py::dict d;
          d["key"] = e.key;
          d["name"] = e.name;
          d["yield"] = e.yield;
          d["density"] = e.density;
          d["source"] = e.source;
          out.append(d);
        }
        return out;
      },
      "The shipped erosion-yield table (data/environment/erosion_yields.csv): dicts with key, name, yield [m^3/atom], "
      "density [kg/m^3], source.");

  m.def(
      "atomic_oxygen_exposure",
      [](const input_array& state, const epoch& state_epoch, const epoch& start, double duration, double step,
         const py::dict& space_weather, const std::string& surface, const py::object& normal, bool thermal) {
        const cartesian_state s0 = state_of(state, "atomic_oxygen_exposure");
        space_weather_settings w;
        if (space_weather.contains("monthly_f107")) {
          w.kind = space_weather_settings::source::monthly_table;
          w.monthly_f107 = space_weather["monthly_f107"].cast<std::map<int, std::array<double, 12>>>();
          w.ap = space_weather.contains("ap") ? space_weather["ap"].cast<double>() : 15.0;
        } else if (space_weather.contains("f107")) {
          w.kind = space_weather_settings::source::constant;
          w.f107 = space_weather["f107"].cast<double>();
          w.f107a = space_weather.contains("f107a") ? space_weather["f107a"].cast<double>() : w.f107;
          w.ap = space_weather.contains("ap") ? space_weather["ap"].cast<double>() : 15.0;
        } else {
          w.kind = space_weather_settings::source::file;
          w.file = space_weather.contains("file") ? space_weather["file"].cast<std::string>() : std::string("default");
        }
        const std::shared_ptr<const space_weather_provider> provider = make_space_weather(w);
        atomic_oxygen_exposure_settings settings;
        settings.start = start;
        settings.duration = duration;
        settings.step = step;
        settings.thermal = thermal;
        // Any case, as parse_local_frame accepts the frames.
        const surface_facing facing = surface_facing_names.parse(ascii_lower(surface), "surface");
        const vec3 n = facing == surface_facing::ram || normal.is_none() ? vec3(0, 1, 0)
                                                                         : vec3_of(normal.cast<input_array>(), "normal");
        settings.surface = surface_orientation_of(facing, n);
        const double offset = start - state_epoch;
        atomic_oxygen_exposure e;
        {
          py::gil_scoped_release release;
          e = integrate_atomic_oxygen(*detail::shipped_nrlmsise00(), *provider,
                                      [&](double t) { return propagate_kepler(s0, offset + t, constants::earth_gm); },
                                      settings);
        }
        py::dict out;
        out["fluence"] = e.fluence;
        out["duration"] = e.duration;
        out["samples"] = e.samples;
        py::list years, days;
        for (const auto& y : e.years) years.append(period_dict(y));
        for (const auto& d : e.days) days.append(period_dict(d));
        out["years"] = years;
        out["days"] = days;
        return out;
      },
      py::arg("state"), py::arg("state_epoch"), py::arg("start"), py::arg("duration"), py::arg("step") = 60.0,
      py::arg("space_weather") = py::dict(), py::arg("surface") = "ram", py::arg("normal") = py::none(),
      py::arg("thermal") = false,
      "Atomic-oxygen fluence [atoms/m^2] along the two-body orbit of `state` (GCRF [m, m/s] at state_epoch) from "
      "`start` over `duration` [s] every `step` [s], NRLMSISE-00 O density with `space_weather` ({'f107', 'f107a', "
      "'ap'} constant, {'monthly_f107': {year: [12]}, 'ap'} or {'file': path or 'default'}); surface 'ram' or a local "
      "frame name ('rsw', ...) with `normal`. Returns fluence, duration, samples and per-year and per-day dicts.");
}

}  // namespace satforge::python
