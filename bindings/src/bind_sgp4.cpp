/// @file bind_sgp4.cpp  satforge._core: TLEs, Kozai <-> Brouwer mean motion, SGP4/SDP4 for one
/// satellite and the batch kernel for many (numpy arrays in and out, the GIL released).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "enum_arg.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/frames/frame_id.hpp"
#include "satforge/time/eop.hpp"
#include "satforge/meanelements/mean_motion.hpp"
#include "satforge/meanelements/omm.hpp"
#include "satforge/meanelements/tle.hpp"
#include "satforge/propagation/sgp4.hpp"
#include "satforge/propagation/sgp4_batch.hpp"

namespace satforge::python {
namespace {

using gravity_arg = enum_arg<sgp4_gravity_model, &parse_sgp4_gravity_model>;

/// "improved" or "afspc" (or the reference code's 'i', 'a').
sgp4_opsmode parse_opsmode(std::string_view s) { return sgp4_opsmode_names.parse(s, "opsmode"); }

/// (status, r, v) for a batch over times [min]: shapes (n_sat, n_t), (n_sat, n_t, 3) x 2.
py::tuple run_batch(const sgp4_batch& b, const std::vector<double>& times, const double* offsets,
                    unsigned threads) {
  const auto ns = static_cast<py::ssize_t>(b.size());
  const auto nt = static_cast<py::ssize_t>(times.size());
  py::array_t<std::uint8_t> status({ns, nt});
  py::array_t<double> r({ns, nt, py::ssize_t{3}});
  py::array_t<double> v({ns, nt, py::ssize_t{3}});
  const sgp4_batch_output out{r.mutable_data(), v.mutable_data(), status.mutable_data()};
  {
    py::gil_scoped_release release;
    b.propagate_minutes(times.data(), times.size(), offsets, out, threads);
  }
  return py::make_tuple(status, r, v);
}

tle_parse_options checksum_options(bool verify_checksum) {
  tle_parse_options o;
  o.verify_checksum = verify_checksum;
  return o;
}

}  // namespace

void bind_sgp4(py::module_& m) {
  py::enum_<sgp4_gravity_model>(m, "Sgp4Gravity", "SGP4 constant sets (AIAA 2006-6753 table 1).")
      .value("WGS72_OLD", sgp4_gravity_model::wgs72_old)
      .value("WGS72", sgp4_gravity_model::wgs72, "the set element sets are fitted with (default)")
      .value("WGS84", sgp4_gravity_model::wgs84);
  py::enum_<sgp4_status>(m, "Sgp4Status", "Outcome of an SGP4 evaluation (the published error codes).")
      .value("OK", sgp4_status::ok)
      .value("MEAN_ECCENTRICITY", sgp4_status::mean_eccentricity)
      .value("MEAN_MOTION", sgp4_status::mean_motion)
      .value("PERTURBED_ECCENTRICITY", sgp4_status::perturbed_eccentricity)
      .value("SEMI_LATUS_RECTUM", sgp4_status::semi_latus_rectum)
      .value("DECAYED", sgp4_status::decayed);

  py::class_<tle>(m, "Tle",
                  "A two-line element set, fields in the format's own units (degrees, rev/day); "
                  "see satforge/meanelements/tle.hpp.")
      .def(py::init<>())
      .def_readwrite("name", &tle::name)
      .def_readwrite("catalog_number", &tle::catalog_number)
      .def_readwrite("classification", &tle::classification)
      .def_readwrite("international_designator", &tle::international_designator)
      .def_readwrite("epoch_year", &tle::epoch_year)
      .def_readwrite("epoch_day", &tle::epoch_day)
      .def_readwrite("mean_motion_dot", &tle::mean_motion_dot, "first derivative of mean motion / 2 [rev/day^2]")
      .def_readwrite("mean_motion_ddot", &tle::mean_motion_ddot, "second derivative / 6 [rev/day^3]")
      .def_readwrite("bstar", &tle::bstar, "B* [1/Earth radii]")
      .def_readwrite("ephemeris_type", &tle::ephemeris_type)
      .def_readwrite("element_set_number", &tle::element_set_number)
      .def_readwrite("inclination_deg", &tle::inclination_deg)
      .def_readwrite("raan_deg", &tle::raan_deg)
      .def_readwrite("eccentricity", &tle::eccentricity)
      .def_readwrite("arg_perigee_deg", &tle::arg_perigee_deg)
      .def_readwrite("mean_anomaly_deg", &tle::mean_anomaly_deg)
      .def_readwrite("mean_motion_rev_day", &tle::mean_motion_rev_day, "Kozai mean motion [rev/day]")
      .def_readwrite("revolution_number", &tle::revolution_number)
      .def_property_readonly("epoch", &tle_epoch, "The element epoch (Epoch, UTC).")
      .def("lines", [](const tle& t) { return format_tle(t); }, "The two lines (with checksums).")
      .def("__repr__", [](const tle& t) {
        const auto l = format_tle(t);
        return "Tle(" + (t.name.empty() ? std::string() : "'" + t.name + "', ") + "'" + l.first + "', '" +
               l.second + "')";
      });

  m.def(
      "parse_tle",
      [](const std::string& line1, const std::string& line2, const std::string& name, bool verify_checksum) {
        return parse_tle(line1, line2, name, checksum_options(verify_checksum));
      },
      py::arg("line1"), py::arg("line2"), py::arg("name") = "", py::arg("verify_checksum") = true,
      "Parses one element set; every field is validated (ValueError naming line, columns, field, text and "
      "what was expected). Alpha-5 catalogue numbers accepted.");
  m.def(
      "parse_tles",
      [](const std::string& text, bool verify_checksum) { return parse_tles(text, checksum_options(verify_checksum)); },
      py::arg("text"), py::arg("verify_checksum") = true,
      "Reads many element sets (2-line or 3-line with names) from text.");
  m.def(
      "read_tle_file",
      [](const std::string& path, bool verify_checksum) { return read_tle_file(path, checksum_options(verify_checksum)); },
      py::arg("path"), py::arg("verify_checksum") = true, "Reads a TLE file (errors name path:line:column).");
  py::class_<omm>(m, "Omm", "A CCSDS OMM with SGP4 mean elements (CCSDS 502.0-B-3 section 4); the elements as a Tle.")
      .def(py::init([](const tle& t, const std::string& originator, const std::string& creation_date) {
             return tle_to_omm(t, originator, creation_date);
           }),
           py::arg("tle"), py::arg("originator") = "satforge", py::arg("creation_date") = "",
           "The OMM of a TLE (OBJECT_ID from the international designator).")
      .def_readwrite("version", &omm::version)
      .def_readwrite("creation_date", &omm::creation_date)
      .def_readwrite("originator", &omm::originator)
      .def_readwrite("object_id", &omm::object_id)
      .def_readwrite("comments", &omm::comments)
      .def_readwrite("elements", &omm::elements)
      .def("to_kvn", &format_omm_kvn, "The message in KVN.");
  m.def("parse_omm_kvn", [](const std::string& text) { return parse_omm_kvn(text); }, py::arg("text"),
        "Every OMM of a KVN text (ValueError naming line, key, value and what was expected).");
  m.def("parse_omm_xml", [](const std::string& text) { return parse_omm_xml(text); }, py::arg("text"),
        "Every OMM of an XML text (<omm> or <ndm> of <omm>).");
  m.def("format_omm_xml", &format_omm_xml, py::arg("messages"), "OMMs as XML (several inside <ndm>).");
  m.def("read_omm_file", &read_omm_file, py::arg("path"), "Reads an OMM file, KVN or XML.");
  m.def("format_tles", &format_tles, py::arg("sets"), "Element sets as text (3-line where named).");
  m.def("tle_checksum", [](const std::string& line) { return tle_checksum(line); }, py::arg("line"),
        "Modulo-10 checksum of a TLE line's first 68 columns.");

  m.def(
      "brouwer_from_kozai_mean_motion",
      [](double n, double e, double i, gravity_arg g) {
        return brouwer_from_kozai_mean_motion(n, e, i, sgp4_mean_motion_gravity(g.value));
      },
      py::arg("n_kozai"), py::arg("eccentricity"), py::arg("inclination"), py::arg("gravity") = "wgs72",
      "Brouwer mean motion [rad/s] from a TLE's Kozai mean motion [rad/s] (Spacetrack Report #3 sec. 6).");
  m.def(
      "kozai_from_brouwer_mean_motion",
      [](double n, double e, double i, gravity_arg g) {
        return kozai_from_brouwer_mean_motion(n, e, i, sgp4_mean_motion_gravity(g.value));
      },
      py::arg("n_brouwer"), py::arg("eccentricity"), py::arg("inclination"), py::arg("gravity") = "wgs72",
      "Kozai mean motion [rad/s] from a Brouwer mean motion [rad/s] (inverse, by iteration).");

  py::class_<sgp4_propagator>(m, "Sgp4",
                              "SGP4/SDP4 for one element set (AIAA 2006-6753): TEME states with status codes.")
      .def(py::init([](const tle& t, gravity_arg g, const std::string& o) {
             return sgp4_propagator(to_sgp4_elements(t), g.value, parse_opsmode(o));
           }),
           py::arg("tle"), py::arg("gravity") = "wgs72", py::arg("opsmode") = "i",
           "From a Tle; gravity 'wgs72' (default), 'wgs84' or 'wgs72old'; opsmode 'i' (improved, default) or 'a'.")
      .def(py::init([](const std::string& l1, const std::string& l2, gravity_arg g, const std::string& o) {
             return sgp4_propagator(to_sgp4_elements(parse_tle(l1, l2)), g.value, parse_opsmode(o));
           }),
           py::arg("line1"), py::arg("line2"), py::arg("gravity") = "wgs72", py::arg("opsmode") = "i")
      .def_property_readonly("epoch", &sgp4_propagator::element_epoch, "Element epoch (UTC).")
      .def_property_readonly("catalog_number", [](const sgp4_propagator& p) { return p.elements().catalog_number; })
      .def_property_readonly("deep_space", [](const sgp4_propagator& p) { return p.model().deep_space; },
                             "True when the period is >= 225 min (SDP4 terms).")
      .def(
          "propagate_minutes",
          [](const sgp4_propagator& p, const input_array& t) -> py::tuple {
            const std::vector<double> times = vector_of(t, "propagate_minutes");
            const sgp4_batch b(std::vector<sgp4_model>{p.model()});
            py::tuple res = run_batch(b, times, nullptr, 1);
            if (t.ndim() == 0) {
              auto st = res[0].cast<py::array_t<std::uint8_t>>();
              auto r = res[1].cast<py::array_t<double>>();
              auto v = res[2].cast<py::array_t<double>>();
              return py::make_tuple(static_cast<int>(st.at(0, 0)), r.attr("reshape")(3), v.attr("reshape")(3));
            }
            return py::make_tuple(res[0].attr("reshape")(py::ssize_t(times.size())),
                                  res[1].attr("reshape")(py::ssize_t(times.size()), 3),
                                  res[2].attr("reshape")(py::ssize_t(times.size()), 3));
          },
          py::arg("tsince"),
          "Evaluates at tsince minutes after the epoch (scalar or 1-D array): (status, r [km], v [km/s]) in TEME; "
          "status 0 = ok, else the AIAA 2006-6753 error code with NaN state. Arrays use the batch kernel.")
      .def(
          "state_at",
          [](const sgp4_propagator& p, const epoch& t, enum_arg<frame_id, &parse_frame_id> frame, const eop_values& eop) {
            sgp4_frame_state s;
            {
              py::gil_scoped_release release;
              s = p.state_at(t, frame.value, eop);
            }
            py::array_t<double> y(6);
            for (int k = 0; k < 3; ++k) {
              y.mutable_at(k) = s.state.r[k];
              y.mutable_at(k + 3) = s.state.v[k];
            }
            return py::make_tuple(s.status, y);
          },
          py::arg("epoch"), py::arg("frame") = "teme", py::arg_v("eop", eop_values{}, "EopValues()"),
          "(status, state (6,) [m, m/s]) at an Epoch in a frame (teme, gcrf, eme2000, itrf; through the frames layer "
          "with `eop`).")
      .def(
          "state_after",
          [](const sgp4_propagator& p, double seconds) {
            const sgp4_state s = p.state_after(seconds);
            py::array_t<double> y(6);
            for (int k = 0; k < 3; ++k) {
              y.mutable_at(k) = s.teme.r[k];
              y.mutable_at(k + 3) = s.teme.v[k];
            }
            return py::make_tuple(s.status, y);
          },
          py::arg("seconds"), "(status, state (6,) [m, m/s] TEME) `seconds` after the epoch (scalar model).");

  py::class_<sgp4_batch>(m, "Sgp4Batch",
                         "SGP4/SDP4 for many element sets: a structure-of-arrays vector kernel (near-Earth) "
                         "and the scalar model (deep space), on threads, the GIL released.")
      .def(py::init([](const std::vector<tle>& sets, gravity_arg g, const std::string& o) {
             std::vector<sgp4_elements> e;
             e.reserve(sets.size());
             for (const tle& t : sets) e.push_back(to_sgp4_elements(t));
             return sgp4_batch(e, g.value, parse_opsmode(o));
           }),
           py::arg("tles"), py::arg("gravity") = "wgs72", py::arg("opsmode") = "i", "From a list of Tle.")
      .def("__len__", &sgp4_batch::size)
      .def_property_readonly("near_earth_count", &sgp4_batch::near_earth_count)
      .def(
          "propagate_minutes",
          [](const sgp4_batch& b, const input_array& t, unsigned threads) {
            return run_batch(b, vector_of(t, "propagate_minutes"), nullptr, threads);
          },
          py::arg("tsince"), py::arg("threads") = 0,
          "Every satellite at every tsince [min] after its own epoch: (status (n_sat, n_t) uint8, r (n_sat, n_t, 3) "
          "km, v (n_sat, n_t, 3) km/s), TEME. threads 0 = all cores.")
      .def(
          "propagate_jd",
          [](const sgp4_batch& b, const input_array& jd, const input_array& fr, unsigned threads) {
            const std::vector<double> j = vector_of(jd, "propagate_jd jd");
            const std::vector<double> f = vector_of(fr, "propagate_jd fr");
            if (j.size() != f.size() || j.empty())
              throw invalid_input("propagate_jd: jd and fr must be 1-D arrays of the same, non-zero length");
            // Minutes since a whole day T0 (days since 1950), each satellite offset by its epoch.
            const double t0 = std::floor(j[0] - 2433281.5);
            std::vector<double> times(j.size());
            for (std::size_t i = 0; i < j.size(); ++i) times[i] = ((j[i] - 2433281.5 - t0) + f[i]) * 1440.0;
            const std::vector<double> off = b.epoch_offsets_minutes(t0);
            return run_batch(b, times, off.data(), threads);
          },
          py::arg("jd"), py::arg("fr"), py::arg("threads") = 0,
          "Every satellite at the UTC Julian dates jd + fr (as python-sgp4's SatrecArray.sgp4): (status, r, v) "
          "as propagate_minutes.");
}

}  // namespace satforge::python
