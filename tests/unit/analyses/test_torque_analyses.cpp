// The disturbance_torques and actuator_sizing analyses on the shipped cases: the acceptance
// figures of issue 5 from cases/microsat-leo-meo.yaml against the IAC 2004 microsatellite paper
// ("Microsatellite in LEO to MEO orbits: mission analysis and control stability", IAC-04-IAF-W.P.03; equation numbers at each check), and the
// HAUSAT-1 case (cases/hausat1.yaml) beside its Table IV.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "satforge/analyses/run_case.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/io/case_loader.hpp"

using namespace satforge;

namespace {

const std::string cases_dir = std::string(SATFORGE_SOURCE_DIR) + "/cases/";

const report_section& section(const report& r, const std::string& title, int occurrence = 0) {
  for (const report_section& s : r.sections) {
    if (s.title == title && occurrence-- == 0) return s;
  }
  FAIL("no section " << title);
  throw;
}

double number(const report_section& s, const std::string& name) {
  for (const report_scalar& v : s.scalars) {
    if (v.name == name) return std::get<double>(v.value);
  }
  FAIL("no scalar " << name);
  throw;
}

const report& microsat() {
  static const report r = run_case(load_case_file(cases_dir + "microsat-leo-meo.yaml"));
  return r;
}

}  // namespace

TEST_CASE("microsat case: centre of mass, drag, SRP and their torques as the paper", "[analyses][torques][microsat]") {
  const report_section& w = section(microsat(), "Disturbance torques (worst case)");
  // Sec. A.4: centre of mass (22.04, 24.66, 33.14) cm from the component boxes (the assumed layout
  // of the case reproduces it within 0.1 mm).
  CHECK(number(w, "centre of mass x") == Approx(22.04).margin(0.01));
  CHECK(number(w, "centre of mass y") == Approx(24.66).margin(0.01));
  CHECK(number(w, "centre of mass z") == Approx(33.14).margin(0.01));
  CHECK(number(w, "mass") == Approx(55.0).epsilon(1e-12));
  // Eq. 5: 7.67 km/s (the model's GM and radius: 7.6686 km/s; the paper's constants: 7.6685).
  CHECK(number(w, "flow speed") == Approx(7.67).epsilon(0.01));
  // Sec. D.1: 2.8031e-12 kg/m^3 at 400 km (US 1976, the paper's ref. 7).
  CHECK(number(w, "density") == Approx(2.8031e-12).epsilon(0.01));
  CHECK(number(w, "aerodynamic force") == Approx(5.56e-5).epsilon(0.01));    // eq. 9 (with the paper's S = 0.337 m^2)
  // The paper prints 24.79 cm, but its own CP (46.8, 23.4, 34) cm and CM (22.04, 24.66, 33.14) cm
  // give 24.807 cm: the paper is inconsistent by 0.07 %; we check the value of its inputs.
  CHECK(number(w, "aerodynamic arm") == Approx(24.807).epsilon(2e-4));
  CHECK(number(w, "aerodynamic torque") == Approx(1.378e-5).epsilon(0.01));  // eq. 10
  CHECK(number(w, "solar radiation force") == Approx(1.517e-6).epsilon(0.01));  // eq. 12
  CHECK(number(w, "solar radiation arm") == Approx(24.71).epsilon(1e-3));       // footnote to D.2
  CHECK(number(w, "solar radiation torque") == Approx(3.747e-7).epsilon(0.01)); // eq. 13
  // Sec. D.4 read 0.22 G to 0.35 G off a SPENVIS plot of the 400 km orbit in 2005 (plot reading,
  // not a computed value: checked to 5 %). IGRF-14 on the equatorial 400 km orbit over one day.
  CHECK(number(w, "geomagnetic field min") == Approx(2.2e-5).epsilon(0.05));
  CHECK(number(w, "geomagnetic field max") == Approx(3.5e-5).epsilon(0.05));
}

TEST_CASE("microsat case: wheel saturation, unloading and magnetorquers as the paper", "[analyses][actuators][microsat]") {
  const report_section& a = section(microsat(), "Actuator sizing");
  // Sec. D.5, eq. 15: about 80 h, once every 52 orbits, for 4 N m s.
  CHECK(number(a, "wheel time to saturation") == Approx(80.0).epsilon(0.01));
  CHECK(number(a, "wheel orbits to saturation") == Approx(52.0).epsilon(0.01));
  // Eq. 19: 3.60e-4 N m to unload 4 N m s in two orbits.
  CHECK(number(a, "unloading torque") == Approx(3.60e-4).epsilon(0.01));
  // Eqs. 18 and 20 with the paper's B_min = 2.2e-5 T: 0.017 A m^2 and 17 A m^2.
  CHECK(number(a, "magnetorquer dipole, axes without a wheel (given B_min)") == Approx(0.017).epsilon(0.01));
  CHECK(number(a, "unloading dipole (given B_min)") == Approx(17.0).epsilon(0.01));
  // With the model's B_min the same formulas: (T_A + T_W) / B_min and T_S / B_min.
  const double b_min = number(a, "orbit field min (model)");
  CHECK(number(a, "unloading dipole (model B_min)") ==
        Approx((number(a, "wheel disturbance torque") + number(a, "unloading torque")) / b_min).epsilon(1e-12));
}

TEST_CASE("microsat case: the time history stays below the hand budget", "[analyses][torques][microsat]") {
  const report_section& w = section(microsat(), "Disturbance torques (worst case)");
  const report_section& h = section(microsat(), "Disturbance torques (time history)");
  // The hand budget F |CP - CM| bounds the panel model's torque in any attitude.
  CHECK(number(h, "aerodynamic max |T|") < number(w, "aerodynamic torque"));
  CHECK(number(h, "solar radiation max |T|") < number(w, "solar radiation torque"));
  CHECK(number(h, "gravity gradient max |T|") <= number(w, "gravity gradient torque") * (1.0 + 1e-9));
  CHECK(number(h, "aerodynamic max |T|") > 0.0);
}

TEST_CASE("HAUSAT-1 case: the four torques beside Table IV", "[analyses][torques][hausat]") {
  const report r = run_case(load_case_file(cases_dir + "hausat1.yaml"));
  const report_section& w = section(r, "Disturbance torques (worst case)");
  const report_table* table = nullptr;
  for (const report_table& t : w.tables) {
    if (t.name == "worst_case_torques") table = &t;
  }
  REQUIRE(table != nullptr);
  REQUIRE(table->rows.size() == 5);  // four torques and the total
  // Every line has its published value (Table IV) and a ratio; the assumptions the case states
  // (cases/hausat1.yaml) bring each within a factor 3 of the paper's.
  for (std::size_t i = 0; i < 4; ++i) {
    const double ratio = std::get<double>(table->rows[i].back());
    CHECK(ratio > 1.0 / 3.0);
    CHECK(ratio < 3.0);
  }
  // Magnetic: |m| B_max exactly (0.02 A m^2 assumed).
  CHECK(number(w, "magnetic torque") == Approx(0.02 * number(w, "geomagnetic field max")).epsilon(1e-12));
}

TEST_CASE("HAUSAT-1 case: the torques read the case's one trajectory, numerical point mass as Kepler",
          "[analyses][torques][hausat][trajectory]") {
  // The same case on a numerical two-body propagation: the torque analysis asks the trajectory
  // for its 15-orbit, 30 s samples before the one integration, and reads them back. Expected: the
  // Kepler figures within the integrator's error (position tolerance 1e-5 m: millimetres over
  // 15 orbits; the field and density change far less than 1e-9 relative over that).
  const case_settings kepler_case = load_case_file(cases_dir + "hausat1.yaml");
  case_settings numerical_case = kepler_case;
  numerical_case.propagation.propagator = propagator_kind::numerical;
  numerical_case.forces.gravity.model = gravity_model_kind::point_mass;
  const report kepler = run_case(kepler_case);
  const report numerical = run_case(numerical_case);
  const report_section& k = section(kepler, "Disturbance torques (worst case)");
  const report_section& n = section(numerical, "Disturbance torques (worst case)");
  for (const char* name : {"geomagnetic field min", "geomagnetic field max", "lowest orbit radius", "aerodynamic torque",
                           "magnetic torque", "total worst-case torque"}) {
    CAPTURE(name);
    CHECK(number(n, name) == Approx(number(k, name)).epsilon(1e-9));
  }
  bool names_trajectory = false;
  for (const std::string& note : n.notes) names_trajectory = names_trajectory || note.find("numerical (CVODE Adams") != std::string::npos;
  CHECK(names_trajectory);
}

TEST_CASE("torque analyses: settings errors name the key", "[analyses][torques]") {
  case_settings c = load_case_file(cases_dir + "microsat-leo-meo.yaml");
  c.spacecraft.mass = 50.0;  // the components sum to 55 kg
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("spacecraft.mass") && Catch::Contains("components' total"));
  c = load_case_file(cases_dir + "microsat-leo-meo.yaml");
  std::get<disturbance_torques_settings>(c.analyses[2].parameters).orbits = 0.5;
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("analyses[2].disturbance_torques.orbits"));
  c = load_case_file(cases_dir + "microsat-leo-meo.yaml");
  c.analyses.erase(c.analyses.begin());
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("no earlier disturbance_torques"));
}
