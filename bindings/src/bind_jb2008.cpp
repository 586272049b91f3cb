/// @file bind_jb2008.cpp  satforge._core: the JB2008 thermospheric density model
/// (atmosphere/jb2008.hpp) on raw inputs, scalar or vectorised over numpy arrays (GIL released),
/// and its atmosphere adapter with the shipped SOLFSMY.TXT / DTCFILE.TXT (jb2008_atmosphere.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "satforge/atmosphere/jb2008.hpp"
#include "satforge/atmosphere/jb2008_atmosphere.hpp"
#include "satforge/core/errors.hpp"

namespace satforge::python {
namespace {

/// The six point inputs of jb2008 and jb2008_density broadcast (numbers or arrays of size 1 or N).
broadcast point_inputs(const py::object& mjd, const py::object& sun_ra, const py::object& sun_dec, const py::object& lon,
                       const py::object& lat, const py::object& alt) {
  return broadcast("jb2008: ", {{"mjd", mjd}, {"sun_right_ascension", sun_ra}, {"sun_declination", sun_dec},
                                {"longitude", lon}, {"latitude", lat}, {"altitude", alt}});
}

jb2008_point point_at(const broadcast& p, std::size_t i) {
  jb2008_point point;
  point.mjd = p(0, i);
  point.sun_right_ascension = p(1, i);
  point.sun_declination = p(2, i);
  point.longitude = p(3, i);
  point.latitude = p(4, i);
  point.altitude = p(5, i);
  return point;
}

}  // namespace

void bind_jb2008(py::module_& m) {
  py::class_<jb2008_indices>(m, "Jb2008Indices", R"doc(The JB2008 solar and geomagnetic inputs at an instant:
F10, S10 (of the UTC day before) and M10 (2 days before), Y10 (5 days before) [sfu], each with its
81-day centred mean with the same lag (f10b, s10b, m10b, y10b), and dstdtc, the Dst-derived
exospheric temperature change [K] of the UTC hour (Bowman et al. 2008, AIAA 2008-6438).)doc")
      .def(py::init([](double f10, double f10b, double s10, double s10b, double m10, double m10b, double y10, double y10b,
                       double dstdtc) { return jb2008_indices{f10, f10b, s10, s10b, m10, m10b, y10, y10b, dstdtc}; }),
           py::arg("f10"), py::arg("f10b"), py::arg("s10"), py::arg("s10b"), py::arg("m10"), py::arg("m10b"),
           py::arg("y10"), py::arg("y10b"), py::arg("dstdtc") = 0.0)
      .def_readwrite("f10", &jb2008_indices::f10)
      .def_readwrite("f10b", &jb2008_indices::f10b)
      .def_readwrite("s10", &jb2008_indices::s10)
      .def_readwrite("s10b", &jb2008_indices::s10b)
      .def_readwrite("m10", &jb2008_indices::m10)
      .def_readwrite("m10b", &jb2008_indices::m10b)
      .def_readwrite("y10", &jb2008_indices::y10)
      .def_readwrite("y10b", &jb2008_indices::y10b)
      .def_readwrite("dstdtc", &jb2008_indices::dstdtc)
      .def("__repr__", [](const jb2008_indices& x) {
        std::ostringstream s;
        s << "Jb2008Indices(f10=" << x.f10 << ", f10b=" << x.f10b << ", s10=" << x.s10 << ", s10b=" << x.s10b
          << ", m10=" << x.m10 << ", m10b=" << x.m10b << ", y10=" << x.y10 << ", y10b=" << x.y10b
          << ", dstdtc=" << x.dstdtc << ")";
        return s.str();
      });

  m.def(
      "jb2008_density",
      [](const py::object& mjd, const py::object& sun_ra, const py::object& sun_dec, const py::object& lon,
         const py::object& lat, const py::object& alt, const jb2008_indices& indices) -> py::object {
        const broadcast p = point_inputs(mjd, sun_ra, sun_dec, lon, lat, alt);
        if (p.scalar()) return py::float_(jb2008_density(point_at(p, 0), indices));
        py::array_t<double> out = p.output();
        double* o = out.mutable_data();
        {
          py::gil_scoped_release release;
          std::vector<jb2008_point> points(p.size());
          for (std::size_t i = 0; i < p.size(); ++i) points[i] = point_at(p, i);
          jb2008_density(points.data(), p.size(), indices, o);
        }
        return std::move(out);
      },
      py::arg("mjd"), py::arg("sun_right_ascension"), py::arg("sun_declination"), py::arg("longitude"),
      py::arg("latitude"), py::arg("altitude"), py::arg("indices"),
      R"doc(JB2008 total mass density [kg/m^3] (Bowman et al. 2008, AIAA 2008-6438).

mjd: UTC modified Julian date and fraction; sun_right_ascension, sun_declination [rad]; longitude:
the position's right ascension [rad] (or the Earth-fixed longitudes of both the position and the
Sun: only the hour angle enters); latitude [rad]; altitude [m], >= 90 km; indices: Jb2008Indices.
Each of the six may be a number or an array (size 1 or N, broadcast); arrays give an array of
the first array's shape, computed with the GIL released. ValueError for invalid inputs or heights
below 90 km (naming the point's index).)doc");

  m.def(
      "jb2008",
      [](const py::object& mjd, const py::object& sun_ra, const py::object& sun_dec, const py::object& lon,
         const py::object& lat, const py::object& alt, const jb2008_indices& indices) {
        const broadcast p = point_inputs(mjd, sun_ra, sun_dec, lon, lat, alt);
        py::array_t<double> rho = p.output(), t_exo = p.output(), t_inf = p.output(), t = p.output();
        py::array_t<double> n = p.output(6);
        double *o_rho = rho.mutable_data(), *o_exo = t_exo.mutable_data(), *o_inf = t_inf.mutable_data(),
               *o_t = t.mutable_data(), *o_n = n.mutable_data();
        {
          py::gil_scoped_release release;
          for (std::size_t i = 0; i < p.size(); ++i) {
            jb2008_output r;
            try {
              r = jb2008_evaluate(point_at(p, i), indices);
            } catch (const invalid_input& e) {
              throw invalid_input("point " + std::to_string(i) + ": " + e.what());
            } catch (const domain_error& e) {
              throw domain_error("point " + std::to_string(i) + ": " + e.what());
            }
            o_rho[i] = r.density;
            o_exo[i] = r.exospheric_temperature;
            o_inf[i] = r.profile_exospheric_temperature;
            o_t[i] = r.temperature;
            for (std::size_t k = 0; k < 6; ++k) o_n[6 * i + k] = r.number_density[k];
          }
        }
        py::dict out;
        out["density"] = scalar_or_array(rho, p.scalar());
        out["exospheric_temperature"] = scalar_or_array(t_exo, p.scalar());
        out["profile_exospheric_temperature"] = scalar_or_array(t_inf, p.scalar());
        out["temperature"] = scalar_or_array(t, p.scalar());
        out["number_density"] = n;
        return out;
      },
      py::arg("mjd"), py::arg("sun_right_ascension"), py::arg("sun_declination"), py::arg("longitude"),
      py::arg("latitude"), py::arg("altitude"), py::arg("indices"),
      R"doc(Every JB2008 output, with the inputs of jb2008_density: a dict with density [kg/m^3],
exospheric_temperature (the reference routine's TEMP(1), Tl + dTc(Dst)) [K],
profile_exospheric_temperature (Tinf of the profile, with the local dTc correction) [K],
temperature at the position [K], and number_density [1/m^3] of N2, O2, O, Ar, He, H (last axis
of length 6). Floats for scalar inputs, arrays otherwise (GIL released).)doc");

  py::class_<jb2008_atmosphere>(m, "Jb2008Atmosphere", R"doc(JB2008 at an epoch and an ITRF position [m]: geodetic
(WGS-84) latitude, longitude and height of the position, the Sun's Earth-fixed direction from the
low-precision series (Montenbruck & Gill), UTC MJD, and the indices from SOLFSMY.TXT / DTCFILE.TXT
with the JB2008 lags (load_default(): the shipped files, 1997-01-06 to 2026-01-30 UTC; ValueError
naming the instant, the missing day and the file outside them) or constant (Jb2008Atmosphere(indices)).)doc")
      .def(py::init<const jb2008_indices&, eop_table>(), py::arg("indices"), py::arg_v("eop", eop_table{}, "EopTable()"),
           "Constant indices (ValueError if not finite or a solar index is not > 0).")
      .def_static("load_default", &jb2008_atmosphere::load_default, py::arg_v("eop", eop_table{}, "EopTable()"),
                  "The shipped data/space_weather/SOLFSMY.TXT and DTCFILE.TXT (loaded once and shared).")
      .def_static("load", &jb2008_atmosphere::load, py::arg("solfsmy_path"), py::arg("dtcfile_path"),
                  py::arg_v("eop", eop_table{}, "EopTable()"),
                  "Other SOLFSMY.TXT and DTCFILE.TXT files (ValueError naming the file and line).")
      .def_static("default_solar_path", &jb2008_atmosphere::default_solar_path)
      .def_static("default_dtc_path", &jb2008_atmosphere::default_dtc_path)
      .def("indices_at", &jb2008_atmosphere::indices_at, py::arg("epoch"), "The Jb2008Indices at an epoch.")
      .def(
          "density",
          [](const jb2008_atmosphere& self, const py::object& when, const input_array& r_itrf) -> py::object {
            const rows_view r = rows_of(r_itrf, 3, "r_itrf");
            std::vector<epoch> t;
            if (py::isinstance<epoch>(when)) t.assign(1, when.cast<epoch>());
            else t = when.cast<std::vector<epoch>>();
            const auto count = static_cast<std::size_t>(r.count);
            if (t.size() != 1 && t.size() != count)
              throw invalid_input("epochs: " + std::to_string(t.size()) + " for " + std::to_string(count) +
                                  " positions (give one epoch, or one per position)");
            if (r.single && t.size() == 1) return py::float_(self.density(t[0], r.vector(0)));
            py::array_t<double> out(std::vector<py::ssize_t>{r.count});
            double* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              jb2008_atmosphere local = self;  // an own Earth-orientation cache (not thread-safe)
              for (std::size_t i = 0; i < count; ++i)
                o[i] = local.density(t[t.size() == 1 ? 0 : i], r.vector(static_cast<py::ssize_t>(i)));
            }
            return std::move(out);
          },
          py::arg("epoch"), py::arg("r_itrf"),
          "Total density [kg/m^3] at an Epoch (or one per position) and ITRF positions [m], shape (3,) or (N, 3).")
      .def("name", &jb2008_atmosphere::name);
}

}  // namespace satforge::python
