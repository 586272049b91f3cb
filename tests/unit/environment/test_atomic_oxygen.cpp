// Atomic-oxygen flux (cold and with the thermal-speed correction), surface orientations, the
// erosion-yield table, and the fluence bookkeeping along an orbit.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "satforge/atmosphere/nrlmsise00.hpp"
#include "satforge/atmosphere/space_weather.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/environment/atomic_oxygen.hpp"
#include "satforge/environment/erosion_materials.hpp"
#include "satforge/propagation/kepler_propagator.hpp"

using namespace satforge;

namespace {

const nrlmsise00& msis() {
  static const nrlmsise00 m(std::string(SATFORGE_SOURCE_DIR) + "/data/nrlmsise00");
  return m;
}

/// Circular equatorial prograde orbit of radius r (two-body, GCRF).
orbit_function circular_orbit(double r) {
  const double v = std::sqrt(constants::earth_gm / r);
  const cartesian_state s0{vec3(r, 0.0, 0.0), vec3(0.0, v, 0.0)};
  return [s0](double t) { return propagate_kepler(s0, t, constants::earth_gm); };
}

}  // namespace

TEST_CASE("cold atomic-oxygen flux is n_O times the normal relative speed", "[environment][atomic_oxygen]") {
  const vec3 v(7500.0, 0.0, 0.0);
  CHECK(atomic_oxygen_flux(1e14, v, vec3(1, 0, 0), 900.0, false) == Approx(7.5e17).epsilon(1e-15));
  CHECK(atomic_oxygen_flux(1e14, v, vec3(2, 0, 0), 900.0, false) == Approx(7.5e17).epsilon(1e-15));  // normalised
  CHECK(atomic_oxygen_flux(1e14, v, vec3(1, 1, 0), 900.0, false) == Approx(7.5e17 / std::sqrt(2.0)).epsilon(1e-14));
  CHECK(atomic_oxygen_flux(1e14, v, vec3(0, 1, 0), 900.0, false) == 0.0);
  CHECK(atomic_oxygen_flux(1e14, v, vec3(-1, 0, 0), 900.0, false) == 0.0);
  CHECK_THROWS_AS(atomic_oxygen_flux(-1.0, v, vec3(1, 0, 0), 900.0, false), invalid_input);
  CHECK_THROWS_AS(atomic_oxygen_flux(1e14, v, vec3::Zero(), 900.0, false), invalid_input);
  CHECK_THROWS_AS(atomic_oxygen_flux(1e14, v, vec3(1, 0, 0), 0.0, true), invalid_input);
}

TEST_CASE("thermal atomic-oxygen flux against numerical integration of the Maxwellian", "[environment][atomic_oxygen]") {
  // tests/data/environment/environment_reference.csv (ao_thermal rows): n int_0^inf w f(w) dw of
  // a 1-D drifting Maxwellian, scipy 1.17.1 quad (tests/validation/generate_environment_reference.py).
  std::ifstream in(std::string(SATFORGE_TEST_DATA_DIR) + "/environment/environment_reference.csv");
  REQUIRE(in.good());
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (line.rfind("ao_thermal,", 0) != 0) continue;
    std::stringstream ss(line.substr(11));
    double n_o = 0, vn = 0, t = 0, expected = 0;
    char comma = 0;
    ss >> n_o >> comma >> vn >> comma >> t >> comma >> comma >> comma >> expected;
    CHECK(atomic_oxygen_flux(n_o, vec3(vn, 0, 0), vec3(1, 0, 0), t, true) == Approx(expected).epsilon(1e-9));
    ++n;
  }
  CHECK(n == 4);
  // Limits: at rest the flux is n <c>/4 with <c> = sqrt(8kT/(pi m)) (kinetic theory).
  const double t = 1000.0;
  const double mean_speed = std::sqrt(8.0 * constants::boltzmann * t / (pi * oxygen_atom_mass));
  CHECK(atomic_oxygen_flux(1e14, vec3::Zero(), vec3(1, 0, 0), t, true) == Approx(1e14 * mean_speed / 4.0).epsilon(1e-12));
}

TEST_CASE("the erosion-yield table", "[environment][atomic_oxygen]") {
  const erosion_material_table table = erosion_material_table::load_default();
  // Kapton H: 3.0e-24 cm^3/atom = 3.0e-30 m^3/atom (Banks et al. 2004, NASA/TM-2004-213223).
  CHECK(table.find("kapton_h").yield == Approx(3.0e-30).epsilon(1e-15));
  CHECK(table.find("kapton_h").density == Approx(1420.0).epsilon(1e-15));
  CHECK(table.materials().size() >= 10);
  for (const erosion_material& m : table.materials()) CHECK_FALSE(m.source.empty());
  CHECK_THROWS_WITH(table.find("unobtainium"), Catch::Contains("kapton_h") && Catch::Contains("unobtainium"));
  // 1e21 atoms/cm^2 on Kapton erode 30 um.
  CHECK(erosion_depth(1e25, table.find("kapton_h").yield) == Approx(3e-5).epsilon(1e-14));
  CHECK_THROWS_AS(erosion_material_table::load("/nonexistent/yields.csv"), invalid_input);
}

TEST_CASE("fluence along an equatorial orbit: flux, orientation and bookkeeping", "[environment][atomic_oxygen]") {
  const constant_space_weather weather(100.0, 100.0, 15.0);
  const double r = constants::wgs84_a + 400e3;
  atomic_oxygen_exposure_settings s;
  s.start = epoch::from_calendar(2005, 12, 31, 20, 0, 0.0, time_scale::utc);
  s.duration = 8.0 * 3600.0;  // crosses a day and a year boundary
  s.step = 60.0;
  s.keep_samples = true;
  const atomic_oxygen_exposure ram = integrate_atomic_oxygen(msis(), weather, circular_orbit(r), s);
  REQUIRE(ram.samples == 480);
  REQUIRE(ram.days.size() == 2);
  REQUIRE(ram.years.size() == 2);
  CHECK(ram.years[0].year == 2005);
  CHECK(ram.years[1].year == 2006);
  CHECK(ram.years[0].duration == Approx(4.0 * 3600.0).epsilon(1e-12));
  CHECK(ram.duration == Approx(s.duration).epsilon(1e-14));
  CHECK(ram.years[0].fluence + ram.years[1].fluence == Approx(ram.fluence).epsilon(1e-12));
  CHECK(ram.days[0].fluence + ram.days[1].fluence == Approx(ram.fluence).epsilon(1e-12));
  CHECK(ram.years[0].mean_f107 == Approx(100.0).epsilon(1e-14));
  // Ram flux on an equatorial prograde circular orbit: n_O (v - omega r), v - omega r the speed
  // relative to the co-rotating atmosphere (the inertial speed less the Earth's rotation).
  const double v_rel = std::sqrt(constants::earth_gm / r) - constants::earth_rotation_rate * r;
  for (const atomic_oxygen_sample& k : ram.kept) {
    CHECK(k.altitude == Approx(400e3).epsilon(1e-6));
    CHECK(k.flux == Approx(k.o_density * v_rel).epsilon(1e-5));
  }
  // +S of RSW is the along-track direction: the ram face of an equatorial circular orbit.
  s.surface = surface_orientation::fixed_in(local_frame::rsw, vec3(0, 1, 0));
  CHECK(integrate_atomic_oxygen(msis(), weather, circular_orbit(r), s).fluence == Approx(ram.fluence).epsilon(1e-5));
  // The wake (-S) and zenith (+R) faces see nothing without thermal motion, a little with it.
  s.surface = surface_orientation::fixed_in(local_frame::rsw, vec3(0, -1, 0));
  CHECK(integrate_atomic_oxygen(msis(), weather, circular_orbit(r), s).fluence == 0.0);
  s.surface = surface_orientation::fixed_in(local_frame::rsw, vec3(1, 0, 0));
  s.thermal = true;
  const double zenith = integrate_atomic_oxygen(msis(), weather, circular_orbit(r), s).fluence;
  CHECK(zenith > 0.0);
  CHECK(zenith < 0.1 * ram.fluence);  // thermal speed ~1 km/s vs 7.2 km/s ram: n <c>/4 / (n v)
  // On the ram face the correction vanishes: s = v/c ~ 7 and the Maxwellian flux is
  // n v (1 + erf s)/2 + n c exp(-s^2)/(2 sqrt(pi)) = n v to 1e-20.
  s.surface = surface_orientation::ram_facing();
  CHECK(integrate_atomic_oxygen(msis(), weather, circular_orbit(r), s).fluence == Approx(ram.fluence).epsilon(1e-12));
  // A custom normal equal to the GCRF velocity direction is close to ram (differs by omega x r).
  s.thermal = false;
  s.surface = surface_orientation::custom_normal([](const epoch&, const cartesian_state& x) { return x.v; });
  CHECK(integrate_atomic_oxygen(msis(), weather, circular_orbit(r), s).fluence == Approx(ram.fluence).epsilon(1e-5));
  // Bad settings.
  s.step = 0.0;
  CHECK_THROWS_AS(integrate_atomic_oxygen(msis(), weather, circular_orbit(r), s), invalid_input);
  CHECK_THROWS_AS(surface_orientation::fixed_in(local_frame::rsw, vec3::Zero()), invalid_input);
}

TEST_CASE("surface_facing: ram, or the local orbital frames by their own names", "[environment][atomic_oxygen]") {
  CHECK(surface_orientation_of(surface_facing::ram, vec3::Zero()).type == surface_orientation::kind::ram);
  for (const auto& [facing, name] : surface_facing_names.entries) {
    if (facing == surface_facing::ram) continue;
    const surface_orientation s = surface_orientation_of(facing, vec3(0, 2, 0));
    CHECK(s.type == surface_orientation::kind::local_frame);
    CHECK(to_string(s.frame) == name);  // the surface's names are local_frame's names
    CHECK(s.normal_local == vec3(0, 1, 0));
  }
  // The aliases of rsw are parse_local_frame's.
  CHECK(surface_facing_names.find("qsw") == surface_facing::rsw);
  CHECK(parse_local_frame("qsw") == local_frame::rsw);
  CHECK_THROWS_AS(surface_orientation_of(surface_facing::vnc, vec3::Zero()), invalid_input);
}
