/// @file bind_bodies.cpp  satforge._core: Sun and Moon positions (DE421 reader, analytic series)
/// and shadow functions. Positions in m (GCRF), velocities in m/s; one Epoch gives shape (3,)
/// or (6,), a sequence of N epochs gives (N, 3) or (N, 6).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "satforge/bodies/analytic_ephemeris.hpp"
#include "satforge/bodies/jpl_ephemeris.hpp"
#include "satforge/bodies/shadow.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"

namespace satforge::python {
namespace {

/// One Epoch, or a sequence of them; `single` tells which.
struct epochs_arg {
  std::vector<epoch> list;
  bool single = false;
};

epochs_arg epochs_of(const py::object& when) {
  if (py::isinstance<epoch>(when)) return {{when.cast<epoch>()}, true};
  return {when.cast<std::vector<epoch>>(), false};
}

/// Evaluates `f(epoch) -> double[width]` at each epoch with the GIL released.
template <int Width, class F>
py::array_t<double> over_epochs(const py::object& when, F&& f) {
  const epochs_arg e = epochs_of(when);
  const auto n = static_cast<py::ssize_t>(e.list.size());
  py::array_t<double> out = rows_output(n, Width, e.single);
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) f(e.list[static_cast<std::size_t>(i)], o + Width * i);
  }
  return out;
}

/// Applies a shadow function to satellite and Sun positions, row by row (a single Sun row is
/// used for every satellite row). Returns a float for single rows, else an (N,) array.
template <class F>
py::object shadow_rows(const input_array& r_sat, const input_array& r_sun, F&& f) {
  const rows_view sat = rows_of(r_sat, 3, "r_sat");
  const rows_view sun = rows_of(r_sun, 3, "r_sun");
  if (sun.count != 1 && sun.count != sat.count)
    throw invalid_input("r_sun: " + std::to_string(sun.count) + " rows for " + std::to_string(sat.count) +
                        " satellite rows (give one row, or one per satellite row)");
  if (sat.single && sun.single) return py::float_(f(sat.vector(0), sun.vector(0)));
  py::array_t<double> out(std::vector<py::ssize_t>{sat.count});
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < sat.count; ++i) o[i] = f(sat.vector(i), sun.vector(i));
  }
  return std::move(out);
}

}  // namespace

void bind_bodies(py::module_& m) {
  // --- JPL ephemeris ---------------------------------------------------------------------------
  py::class_<jpl_ephemeris> eph(m, "JplEphemeris", R"doc(A JPL ephemeris read from an SPK file (type 2 Chebyshev
segments, e.g. DE421). Positions [m] and velocities [m/s] on ICRF axes (GCRF for geocentric
vectors), at epochs converted to TDB. Bodies are NAIF ids: JplEphemeris.SUN (10), MOON (301),
EARTH (399), EARTH_MOON_BARYCENTER (3), SOLAR_SYSTEM_BARYCENTER (0). The shipped file is DE421
trimmed to 1999-12-28 .. 2051-01-01 TDB (JplEphemeris.load_default()). Epochs outside the
coverage raise ValueError naming the file and the epoch.)doc");
  eph.attr("SOLAR_SYSTEM_BARYCENTER") = naif_id::solar_system_barycenter;
  eph.attr("EARTH_MOON_BARYCENTER") = naif_id::earth_moon_barycenter;
  eph.attr("SUN") = naif_id::sun;
  eph.attr("MOON") = naif_id::moon;
  eph.attr("EARTH") = naif_id::earth;
  eph.def_static("load", &jpl_ephemeris::load, py::arg("path"), "Reads an SPK file (ValueError if unreadable or invalid).")
      .def_static("load_default", &jpl_ephemeris::load_default, "Reads the shipped DE421 extract (default_path()).")
      .def_static("default_path", &jpl_ephemeris::default_path,
                  "data directory + '/ephemeris/de421_2000_2050.bsp'.")
      .def_property_readonly("path", &jpl_ephemeris::path, "The file this ephemeris was read from.")
      .def(
          "segments",
          [](const jpl_ephemeris& e) {
            py::list out;
            for (const auto& s : e.segments()) {
              py::dict d;
              d["target"] = s.target;
              d["center"] = s.center;
              d["frame"] = s.frame;
              d["type"] = s.type;
              d["begin_tdb"] = s.begin_tdb;
              d["end_tdb"] = s.end_tdb;
              out.append(d);
            }
            return out;
          },
          "The file's segments as dicts (target, center, frame, type, begin_tdb, end_tdb [TDB s past J2000]).")
      .def(
          "position",
          [](const jpl_ephemeris& e, int target, int center, const py::object& when) {
            return over_epochs<3>(when, [&](const epoch& t, double* o) { store(e.position(target, center, t), o); });
          },
          py::arg("target"), py::arg("center"), py::arg("epoch"),
          "Position [m] of `target` relative to `center` at an Epoch (3,) or a sequence of epochs (N, 3).")
      .def(
          "state",
          [](const jpl_ephemeris& e, int target, int center, const py::object& when) {
            return over_epochs<6>(when, [&](const epoch& t, double* o) { store(e.state(target, center, t), o); });
          },
          py::arg("target"), py::arg("center"), py::arg("epoch"),
          "State [m, m/s] of `target` relative to `center`: (6,) or (N, 6).")
      .def(
          "sun_position",
          [](const jpl_ephemeris& e, const py::object& when) {
            return over_epochs<3>(when, [&](const epoch& t, double* o) { store(e.sun_position(t), o); });
          },
          py::arg("epoch"), "Geocentric Sun position [m], GCRF: (3,) or (N, 3).")
      .def(
          "moon_position",
          [](const jpl_ephemeris& e, const py::object& when) {
            return over_epochs<3>(when, [&](const epoch& t, double* o) { store(e.moon_position(t), o); });
          },
          py::arg("epoch"), "Geocentric Moon position [m], GCRF: (3,) or (N, 3).")
      .def(
          "sun_state",
          [](const jpl_ephemeris& e, const py::object& when) {
            return over_epochs<6>(when, [&](const epoch& t, double* o) { store(e.sun_state(t), o); });
          },
          py::arg("epoch"), "Geocentric Sun state [m, m/s], GCRF: (6,) or (N, 6).")
      .def(
          "moon_state",
          [](const jpl_ephemeris& e, const py::object& when) {
            return over_epochs<6>(when, [&](const epoch& t, double* o) { store(e.moon_state(t), o); });
          },
          py::arg("epoch"), "Geocentric Moon state [m, m/s], GCRF: (6,) or (N, 6).")
      .def("covers", &jpl_ephemeris::covers, py::arg("epoch"),
           "True when the geocentric Sun and Moon can be evaluated at the epoch.");

  // --- Analytic series -------------------------------------------------------------------------
  m.def(
      "sun_position_low_precision",
      [](const py::object& when) {
        return over_epochs<3>(when, [](const epoch& t, double* o) { store(sun_position_low_precision(t), o); });
      },
      py::arg("epoch"),
      "Geocentric Sun [m], GCRF, Montenbruck & Gill (2000) eqs. 3.38-3.45 with the perihelion motion "
      "term; worst 0.60 arcmin, 8.2e-5 in distance vs DE421 over 2000-2050. (3,) or (N, 3).");
  m.def(
      "moon_position_low_precision",
      [](const py::object& when) {
        return over_epochs<3>(when, [](const epoch& t, double* o) { store(moon_position_low_precision(t), o); });
      },
      py::arg("epoch"),
      "Geocentric Moon [m], GCRF, Montenbruck & Gill (2000) eqs. 3.46-3.47; worst 5.0 arcmin, 500 km "
      "vs DE421 over 2000-2050. (3,) or (N, 3).");
  m.def(
      "moon_position_meeus",
      [](const py::object& when) {
        return over_epochs<3>(when, [](const epoch& t, double* o) { store(moon_position_meeus(t), o); });
      },
      py::arg("epoch"),
      "Geocentric Moon [m], GCRF, Meeus (1998) ch. 47; worst 15.6 arcsec, 11.6 km vs DE421 over "
      "2000-2050. (3,) or (N, 3).");
  m.def(
      "moon_ecliptic_meeus",
      [](const epoch& t) {
        const ecliptic_coordinates e = moon_ecliptic_meeus(t);
        return py::make_tuple(e.longitude, e.latitude, e.distance);
      },
      py::arg("epoch"),
      "(longitude [rad], latitude [rad], distance [m]) of the Moon, mean ecliptic and equinox of date, "
      "Meeus (1998) ch. 47.");

  // --- Shadow ----------------------------------------------------------------------------------
  const char* positions_note =
      " r_sat and r_sun [m] are relative to the occulting body's centre, shape (3,) or (N, 3) (one "
      "r_sun row serves all); body_radius defaults to the Earth's 6378136.3 m (use "
      "constants moon_radius and r - r_moon for the Moon).";
  m.def(
      "conical_shadow",
      [](const input_array& r_sat, const input_array& r_sun, double body_radius, double sun_radius) {
        return shadow_rows(r_sat, r_sun, [=](const vec3& s, const vec3& u) { return conical_shadow(s, u, body_radius, sun_radius); });
      },
      py::arg("r_sat"), py::arg("r_sun"), py::arg("body_radius") = constants::earth_radius,
      py::arg("sun_radius") = constants::sun_radius,
      (std::string("Fraction of the solar disc visible (0 umbra .. 1 sunlit), Montenbruck & Gill (2000) "
                   "sec. 3.4.2, exact circle overlap.") +
       positions_note)
          .c_str());
  m.def(
      "cylindrical_shadow",
      [](const input_array& r_sat, const input_array& r_sun, double body_radius) {
        return shadow_rows(r_sat, r_sun, [=](const vec3& s, const vec3& u) { return cylindrical_shadow(s, u, body_radius); });
      },
      py::arg("r_sat"), py::arg("r_sun"), py::arg("body_radius") = constants::earth_radius,
      (std::string("Cylindrical shadow: 0 behind the body within its radius of the Sun line, else 1.") + positions_note)
          .c_str());
  m.def(
      "umbra_g",
      [](const input_array& r_sat, const input_array& r_sun, double body_radius, double sun_radius) {
        return shadow_rows(r_sat, r_sun, [=](const vec3& s, const vec3& u) { return umbra_g(s, u, body_radius, sun_radius); });
      },
      py::arg("r_sat"), py::arg("r_sun"), py::arg("body_radius") = constants::earth_radius,
      py::arg("sun_radius") = constants::sun_radius,
      (std::string("Umbra event function [rad]: separation - (body radius - Sun radius); < 0 in umbra.") + positions_note)
          .c_str());
  m.def(
      "penumbra_g",
      [](const input_array& r_sat, const input_array& r_sun, double body_radius, double sun_radius) {
        return shadow_rows(r_sat, r_sun, [=](const vec3& s, const vec3& u) { return penumbra_g(s, u, body_radius, sun_radius); });
      },
      py::arg("r_sat"), py::arg("r_sun"), py::arg("body_radius") = constants::earth_radius,
      py::arg("sun_radius") = constants::sun_radius,
      (std::string("Penumbra event function [rad]: separation - (body radius + Sun radius); < 0 while any "
                   "of the Sun is hidden.") +
       positions_note)
          .c_str());
}

}  // namespace satforge::python
