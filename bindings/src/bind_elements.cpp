/// @file bind_elements.cpp  satforge._core: classical and equinoctial elements, anomalies,
/// Kepler's equation. State arrays are [x, y, z, vx, vy, vz] in m and m/s, shape (6,) or (N, 6).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/elements/anomalies.hpp"
#include "satforge/elements/equinoctial.hpp"
#include "satforge/elements/kepler_equation.hpp"
#include "satforge/elements/keplerian.hpp"

namespace satforge::python {
namespace {

keplerian_elements keplerian_of(const double* row) { return {row[0], row[1], row[2], row[3], row[4], row[5]}; }

void store(const keplerian_elements& k, double* row) {
  const double values[] = {k.semi_latus_rectum, k.eccentricity, k.inclination, k.raan, k.argument_of_periapsis,
                           k.true_anomaly};
  std::copy(values, values + 6, row);
}

py::array_t<double> as_array(const keplerian_elements& k) {
  py::array_t<double> out(std::vector<py::ssize_t>{6});
  store(k, out.mutable_data());
  return out;
}

constexpr const char* gm_doc = "gm: gravitational parameter [m^3/s^2] (default: EGM96 Earth, 3.986004415e14).";

}  // namespace

void bind_elements(py::module_& m) {
  m.attr("CIRCULAR_ECCENTRICITY_THRESHOLD") = circular_eccentricity_threshold;
  m.attr("EQUATORIAL_INCLINATION_THRESHOLD") = equatorial_inclination_threshold;
  const double earth_gm = constants::earth_gm;

  // --- classical elements -----------------------------------------------------------------------
  py::class_<keplerian_elements>(m, "KeplerianElements",
                                 "Classical orbital elements of any conic (Vallado 4th ed., section 2.4). Lengths in m, "
                                 "angles in rad. For circular/equatorial orbits see cartesian_to_keplerian.")
      .def(py::init([](double p, double e, double i, double raan, double argp, double nu) {
             return keplerian_elements{p, e, i, raan, argp, nu};
           }),
           py::arg("semi_latus_rectum"), py::arg("eccentricity"), py::arg("inclination"), py::arg("raan"),
           py::arg("argument_of_periapsis"), py::arg("true_anomaly"),
           "Elements from p [m], e [-], i, raan, argp, nu [rad].")
      .def_readwrite("semi_latus_rectum", &keplerian_elements::semi_latus_rectum, "p [m]")
      .def_readwrite("eccentricity", &keplerian_elements::eccentricity, "e [-]")
      .def_readwrite("inclination", &keplerian_elements::inclination, "i [rad]")
      .def_readwrite("raan", &keplerian_elements::raan, "right ascension of the ascending node [rad]")
      .def_readwrite("argument_of_periapsis", &keplerian_elements::argument_of_periapsis, "omega [rad]")
      .def_readwrite("true_anomaly", &keplerian_elements::true_anomaly, "nu [rad]")
      .def_property_readonly("semi_major_axis", &keplerian_elements::semi_major_axis,
                             "a = p / (1 - e^2) [m]: negative for hyperbolas, inf for a parabola")
      .def_static("from_semi_major_axis", &keplerian_elements::from_semi_major_axis, py::arg("a"), py::arg("e"),
                  py::arg("i"), py::arg("raan"), py::arg("argp"), py::arg("nu"),
                  "Elements from a [m] (a > 0 for e < 1, a < 0 for e > 1; e = 1 is rejected), angles [rad].")
      .def_static(
          "from_state",
          [](const input_array& state, double gm) { return cartesian_to_keplerian(state_of(state, "from_state"), gm); },
          py::arg("state"), py::arg("gm") = earth_gm,
          (std::string("Elements of a state [x, y, z, vx, vy, vz] (m, m/s). ") + gm_doc).c_str())
      .def(
          "to_state", [](const keplerian_elements& k, double gm) { return state_array(keplerian_to_cartesian(k, gm)); },
          py::arg("gm") = earth_gm, (std::string("The state [m, m/s] as a (6,) array. ") + gm_doc).c_str())
      .def("to_array", [](const keplerian_elements& k) { return as_array(k); },
           "[p, e, i, raan, argp, nu] as a (6,) array (m, -, rad).")
      .def("__repr__", [](const keplerian_elements& k) {
        std::ostringstream out;
        out.precision(17);
        out << "KeplerianElements(semi_latus_rectum=" << k.semi_latus_rectum << ", eccentricity=" << k.eccentricity
            << ", inclination=" << k.inclination << ", raan=" << k.raan
            << ", argument_of_periapsis=" << k.argument_of_periapsis << ", true_anomaly=" << k.true_anomaly << ")";
        return out.str();
      });

  m.def(
      "cartesian_to_keplerian",
      [](const input_array& states, double gm) {
        return map_rows(states, 6, "cartesian_to_keplerian",
                        [gm](const double* in, double* out) { store(cartesian_to_keplerian(state_of(in), gm), out); });
      },
      py::arg("states"), py::arg("gm") = earth_gm,
      (std::string("Classical elements [p (m), e, i, raan, argp, nu (rad)] of states [x, y, z, vx, vy, vz] (m, m/s), "
                   "shape (6,) or (N, 6). Every conic. Circular orbits (e < CIRCULAR_ECCENTRICITY_THRESHOLD): argp = 0, "
                   "nu = argument of latitude; equatorial (sin i < EQUATORIAL_INCLINATION_THRESHOLD): raan = 0, argp = "
                   "longitude of periapsis; both: nu = true longitude (Vallado 4th ed., Algorithm 9). ") +
       gm_doc)
          .c_str());
  m.def(
      "keplerian_to_cartesian",
      [](const input_array& elements, double gm) {
        return map_rows(elements, 6, "keplerian_to_cartesian",
                        [gm](const double* in, double* out) { store(keplerian_to_cartesian(keplerian_of(in), gm), out); });
      },
      py::arg("elements"), py::arg("gm") = earth_gm,
      (std::string("States [x, y, z, vx, vy, vz] (m, m/s) of elements [p (m), e, i, raan, argp, nu (rad)], shape (6,) or "
                   "(N, 6) (Vallado 4th ed., Algorithm 10). ") +
       gm_doc)
          .c_str());

  m.def(
      "specific_energy",
      [](const keplerian_elements& k, double gm) { return specific_energy(k, gm); }, py::arg("elements"),
      py::arg("gm") = earth_gm, "Specific orbital energy -gm (1 - e^2) / (2 p) [m^2/s^2].");
  m.def(
      "mean_motion", [](const keplerian_elements& k, double gm) { return mean_motion(k, gm); }, py::arg("elements"),
      py::arg("gm") = earth_gm, "Mean motion [rad/s]: sqrt(gm/|a|^3), or 2 sqrt(gm/p^3) for a parabola (e = 1).");
  m.def(
      "orbital_period", [](const keplerian_elements& k, double gm) { return orbital_period(k, gm); },
      py::arg("elements"), py::arg("gm") = earth_gm, "Orbital period [s] of an ellipse (ValueError for e >= 1).");
  m.def("periapsis_radius", &periapsis_radius, py::arg("elements"), "Periapsis radius p / (1 + e) [m].");
  m.def("apoapsis_radius", &apoapsis_radius, py::arg("elements"),
        "Apoapsis radius p / (1 - e) [m] of an ellipse (ValueError for e >= 1).");
  m.def(
      "rv2coe_auxiliary_angles",
      [](const input_array& state, double gm) {
        const auxiliary_angles a = rv2coe_auxiliary_angles(state_of(state, "rv2coe_auxiliary_angles"), gm);
        return py::make_tuple(a.argument_of_latitude, a.true_longitude_of_periapsis, a.true_longitude);
      },
      py::arg("state"), py::arg("gm") = earth_gm,
      "(argument of latitude, true longitude of periapsis, true longitude) [rad] of a state, as Vallado's RV2COE "
      "prints them (4th ed., Algorithm 9, Example 2-5).");

  // --- anomalies and Kepler's equation (numpy-broadcasting) -------------------------------------
  m.def("true_to_eccentric", py::vectorize(&true_to_eccentric), py::arg("true_anomaly"), py::arg("eccentricity"),
        "Eccentric anomaly E [rad] from the true anomaly [rad], 0 <= e < 1 (revolution count kept).");
  m.def("eccentric_to_true", py::vectorize(&eccentric_to_true), py::arg("eccentric_anomaly"), py::arg("eccentricity"),
        "True anomaly [rad] from the eccentric anomaly E [rad], 0 <= e < 1.");
  m.def("eccentric_to_mean", py::vectorize(&eccentric_to_mean), py::arg("eccentric_anomaly"), py::arg("eccentricity"),
        "Mean anomaly M = E - e sin E [rad], 0 <= e < 1.");
  m.def("true_to_hyperbolic", py::vectorize(&true_to_hyperbolic), py::arg("true_anomaly"), py::arg("eccentricity"),
        "Hyperbolic anomaly H [rad] from the true anomaly [rad] (inside the asymptotes), e > 1.");
  m.def("hyperbolic_to_true", py::vectorize(&hyperbolic_to_true), py::arg("hyperbolic_anomaly"), py::arg("eccentricity"),
        "True anomaly [rad] from the hyperbolic anomaly H [rad], e > 1.");
  m.def("hyperbolic_to_mean", py::vectorize(&hyperbolic_to_mean), py::arg("hyperbolic_anomaly"), py::arg("eccentricity"),
        "Hyperbolic mean anomaly M = e sinh H - H [rad], e > 1.");
  m.def("true_to_parabolic", py::vectorize(&true_to_parabolic), py::arg("true_anomaly"),
        "Parabolic anomaly B = tan(nu/2) [-] from the true anomaly [rad].");
  m.def("parabolic_to_true", py::vectorize(&parabolic_to_true), py::arg("parabolic_anomaly"),
        "True anomaly 2 atan(B) [rad] from the parabolic anomaly B [-].");
  m.def("parabolic_to_mean", py::vectorize(&parabolic_to_mean), py::arg("parabolic_anomaly"),
        "Parabolic mean anomaly M = B + B^3/3 [rad] (Barker's equation).");
  m.def("true_to_mean", py::vectorize(&true_to_mean), py::arg("true_anomaly"), py::arg("eccentricity"),
        "Mean anomaly [rad] from the true anomaly [rad] for any e >= 0 (Barker's for e == 1).");
  m.def("mean_to_true", py::vectorize(&mean_to_true), py::arg("mean_anomaly"), py::arg("eccentricity"),
        "True anomaly [rad] from the mean anomaly [rad] for any e >= 0.");
  m.def("solve_kepler_elliptic", py::vectorize(&solve_kepler_elliptic), py::arg("mean_anomaly"), py::arg("eccentricity"),
        "Eccentric anomaly E [rad] solving M = E - e sin E, 0 <= e < 1 (Markley starter, bracketed Halley; "
        "implied error <= 4 eps |E|).");
  m.def("solve_kepler_hyperbolic", py::vectorize(&solve_kepler_hyperbolic), py::arg("mean_anomaly"),
        py::arg("eccentricity"), "Hyperbolic anomaly H [rad] solving M = e sinh H - H, e > 1.");
  m.def("solve_kepler_parabolic", py::vectorize(&solve_kepler_parabolic), py::arg("mean_anomaly"),
        "Parabolic anomaly B solving Barker's equation M = B + B^3/3 (closed form).");

  // --- equinoctial elements ---------------------------------------------------------------------
  py::class_<equinoctial_elements>(m, "EquinoctialElements",
                                   "Classical equinoctial elements (Broucke & Cefola 1972), ellipses: a [m], "
                                   "h, k, p, q [-], mean longitude [rad], retrograde factor +1/-1.")
      .def(py::init([](double a, double h, double k, double p, double q, double lambda, int factor) {
             return equinoctial_elements{a, h, k, p, q, lambda, factor};
           }),
           py::arg("semi_major_axis"), py::arg("h"), py::arg("k"), py::arg("p"), py::arg("q"),
           py::arg("mean_longitude"), py::arg("retrograde_factor") = 1)
      .def_readwrite("semi_major_axis", &equinoctial_elements::semi_major_axis, "a [m]")
      .def_readwrite("h", &equinoctial_elements::h, "e sin(omega + I Omega)")
      .def_readwrite("k", &equinoctial_elements::k, "e cos(omega + I Omega)")
      .def_readwrite("p", &equinoctial_elements::p, "tan^I(i/2) sin Omega")
      .def_readwrite("q", &equinoctial_elements::q, "tan^I(i/2) cos Omega")
      .def_readwrite("mean_longitude", &equinoctial_elements::mean_longitude, "lambda = M + omega + I Omega [rad]")
      .def_readwrite("retrograde_factor", &equinoctial_elements::retrograde_factor, "I: +1 direct, -1 retrograde");
  py::class_<modified_equinoctial_elements>(m, "ModifiedEquinoctialElements",
                                            "Modified equinoctial elements (Walker, Ireland & Owens 1985), any conic: "
                                            "p [m], f, g, h, k [-], true longitude L [rad].")
      .def(py::init([](double p, double f, double g, double h, double k, double l) {
             return modified_equinoctial_elements{p, f, g, h, k, l};
           }),
           py::arg("semi_latus_rectum"), py::arg("f"), py::arg("g"), py::arg("h"), py::arg("k"),
           py::arg("true_longitude"))
      .def_readwrite("semi_latus_rectum", &modified_equinoctial_elements::semi_latus_rectum, "p [m]")
      .def_readwrite("f", &modified_equinoctial_elements::f, "e cos(omega + Omega)")
      .def_readwrite("g", &modified_equinoctial_elements::g, "e sin(omega + Omega)")
      .def_readwrite("h", &modified_equinoctial_elements::h, "tan(i/2) cos Omega")
      .def_readwrite("k", &modified_equinoctial_elements::k, "tan(i/2) sin Omega")
      .def_readwrite("true_longitude", &modified_equinoctial_elements::true_longitude, "L = Omega + omega + nu [rad]");

  m.def(
      "cartesian_to_equinoctial",
      [](const input_array& states, double gm, int factor) {
        return map_rows(states, 6, "cartesian_to_equinoctial", [gm, factor](const double* in, double* out) {
          const equinoctial_elements eq = cartesian_to_equinoctial(state_of(in), gm, factor);
          const double values[] = {eq.semi_major_axis, eq.h, eq.k, eq.p, eq.q, eq.mean_longitude};
          std::copy(values, values + 6, out);
        });
      },
      py::arg("states"), py::arg("gm") = earth_gm, py::arg("retrograde_factor") = 1,
      (std::string("Equinoctial elements [a (m), h, k, p, q, mean longitude (rad)] of states (6,) or (N, 6) [m, m/s] "
                   "(ellipses; retrograde_factor +1 or -1). ") +
       gm_doc)
          .c_str());
  m.def(
      "equinoctial_to_cartesian",
      [](const input_array& elements, double gm, int factor) {
        return map_rows(elements, 6, "equinoctial_to_cartesian", [gm, factor](const double* in, double* out) {
          store(equinoctial_to_cartesian({in[0], in[1], in[2], in[3], in[4], in[5], factor}, gm), out);
        });
      },
      py::arg("elements"), py::arg("gm") = earth_gm, py::arg("retrograde_factor") = 1,
      (std::string("States [m, m/s] of equinoctial elements [a, h, k, p, q, mean longitude], shape (6,) or (N, 6). ") +
       gm_doc)
          .c_str());
  m.def(
      "cartesian_to_modified_equinoctial",
      [](const input_array& states, double gm) {
        return map_rows(states, 6, "cartesian_to_modified_equinoctial", [gm](const double* in, double* out) {
          const modified_equinoctial_elements e = cartesian_to_modified_equinoctial(state_of(in), gm);
          const double values[] = {e.semi_latus_rectum, e.f, e.g, e.h, e.k, e.true_longitude};
          std::copy(values, values + 6, out);
        });
      },
      py::arg("states"), py::arg("gm") = earth_gm,
      (std::string("Modified equinoctial elements [p (m), f, g, h, k, L (rad)] of states (6,) or (N, 6) [m, m/s] "
                   "(any conic; singular at i = pi). ") +
       gm_doc)
          .c_str());
  m.def(
      "modified_equinoctial_to_cartesian",
      [](const input_array& elements, double gm) {
        return map_rows(elements, 6, "modified_equinoctial_to_cartesian", [gm](const double* in, double* out) {
          store(modified_equinoctial_to_cartesian({in[0], in[1], in[2], in[3], in[4], in[5]}, gm), out);
        });
      },
      py::arg("elements"), py::arg("gm") = earth_gm,
      (std::string("States [m, m/s] of modified equinoctial elements [p, f, g, h, k, L], shape (6,) or (N, 6). ") +
       gm_doc)
          .c_str());
  m.def("keplerian_to_equinoctial", &keplerian_to_equinoctial, py::arg("elements"), py::arg("retrograde_factor") = 1,
        "EquinoctialElements of KeplerianElements (ellipses).");
  m.def("equinoctial_to_keplerian", &equinoctial_to_keplerian, py::arg("elements"),
        "KeplerianElements of EquinoctialElements.");
  m.def("keplerian_to_modified_equinoctial", &keplerian_to_modified_equinoctial, py::arg("elements"),
        "ModifiedEquinoctialElements of KeplerianElements (any conic, i < pi).");
  m.def("modified_equinoctial_to_keplerian", &modified_equinoctial_to_keplerian, py::arg("elements"),
        "KeplerianElements of ModifiedEquinoctialElements.");
}

}  // namespace satforge::python
