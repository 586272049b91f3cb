/// @file bind_frames.cpp  Python bindings of the frames layer: frame transforms on numpy arrays,
/// rotation matrices, geodetic coordinates, NED and local orbital frames.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "enum_arg.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/frames/frame_id.hpp"
#include "satforge/frames/geodetic.hpp"
#include "satforge/frames/local_orbital.hpp"
#include "satforge/frames/transforms.hpp"

namespace satforge::python {
namespace {

using array = input_array;
using frame_arg = enum_arg<frame_id, &parse_frame_id>;
using local_arg = enum_arg<local_frame, &parse_local_frame>;

/// The instants of a call: one Epoch for all rows, or a sequence of N epochs (one per row).
std::vector<epoch> epochs_for(const py::object& when, py::ssize_t count) {
  if (py::isinstance<epoch>(when)) return std::vector<epoch>(static_cast<std::size_t>(count), when.cast<epoch>());
  std::vector<epoch> list = when.cast<std::vector<epoch>>();
  if (static_cast<py::ssize_t>(list.size()) != count) {
    throw invalid_input("epoch: " + std::to_string(list.size()) + " epochs given for " + std::to_string(count) +
                        " rows (give one Epoch, or one per row)");
  }
  return list;
}

/// The EOP at each instant: None (zeros), one EopValues, or an EopTable evaluated per instant.
std::vector<eop_values> eop_for(const py::object& eop, const std::vector<epoch>& when) {
  std::vector<eop_values> out(when.size());
  if (eop.is_none()) return out;
  if (py::isinstance<eop_values>(eop)) {
    std::fill(out.begin(), out.end(), eop.cast<eop_values>());
    return out;
  }
  const eop_table& table = eop.cast<const eop_table&>();
  for (std::size_t i = 0; i < when.size(); ++i) out[i] = table.at(when[i]);
  return out;
}

/// Transforms positions (N, 3) or states (N, 6) [m, m/s] from one frame to another.
array transform_rows(const array& values, frame_id from, frame_id to, const py::object& when, const py::object& eop) {
  const bool states = values.ndim() >= 1 && values.shape(values.ndim() - 1) == 6;
  const py::ssize_t width = states ? 6 : 3;
  const rows_view in = rows_of(values, width, "positions (N, 3) or states (N, 6)");
  const std::vector<epoch> t = epochs_for(when, in.count);
  const std::vector<eop_values> e = eop_for(eop, t);
  array out = rows_like(in);
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < in.count; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      if (states) {
        store(transform(in.state(i), from, to, t[k], e[k]), o + 6 * i);
      } else {
        store(vec3(rotation_matrix(from, to, t[k], e[k]) * in.vector(i)), o + 3 * i);
      }
    }
  }
  return out;
}

cartesian_state state_of(const Eigen::Matrix<double, 6, 1>& y) { return cartesian_state::from_stacked(y); }

const char* const frames_doc =
    "values: one position (3,) [m] or state (6,) [m, m/s], or arrays (N, 3) / (N, 6); epoch: one Epoch "
    "or a sequence of N; eop: None (zeros), EopValues, or an EopTable evaluated at each epoch. "
    "Positions are rotated; states also get the Earth-rotation velocity term for ITRF. Returns the "
    "same shape.";

}  // namespace

void bind_frames(py::module_& m) {
  py::enum_<frame_id> frame(m, "Frame", "Reference frames: GCRF, EME2000 (J2000), ITRF (ECEF), TEME. Wherever a "
                                        "frame is expected its name is accepted too ('gcrf', 'j2000', 'ecef', ...).");
  frame.value("GCRF", frame_id::gcrf, "Geocentric Celestial Reference Frame")
      .value("EME2000", frame_id::eme2000, "mean equator and equinox of J2000.0 (GCRF + frame bias)")
      .value("ITRF", frame_id::itrf, "International Terrestrial Reference Frame (IAU 2006/2000A, CIO based)")
      .value("TEME", frame_id::teme, "True Equator Mean Equinox (SGP4 output)");
  frame.def(py::init([](const std::string& name) { return parse_frame_id(name); }), py::arg("name"));

  py::enum_<local_frame> local(m, "LocalFrame", "Local orbital frames: RSW (= LVLH, Orekit's), LVLH_CCSDS, VNC.");
  local.value("RSW", local_frame::rsw, "R = r/|r|, W = h/|h|, S = W x R")
      .value("LVLH", local_frame::lvlh, "X = r/|r|, Z = h/|h| (Orekit LVLH, same axes as RSW)")
      .value("LVLH_CCSDS", local_frame::lvlh_ccsds, "Z = -r/|r|, Y = -h/|h|, X = Y x Z")
      .value("VNC", local_frame::vnc, "V = v/|v|, N = h/|h|, C = V x N");
  local.def(py::init([](const std::string& name) { return parse_local_frame(name); }), py::arg("name"));

  m.def(
      "transform",
      [](const array& values, frame_arg from, frame_arg to, const py::object& when, const py::object& eop) {
        return transform_rows(values, from.value, to.value, when, eop);
      },
      py::arg("values"), py::arg("from_frame"), py::arg("to_frame"), py::arg("epoch"),
        py::arg("eop") = py::none(), (std::string("Transforms between any two frames. ") + frames_doc).c_str());
  struct pair_def {
    const char* name;
    frame_id from, to;
  };
  for (const pair_def& p : {pair_def{"gcrf_to_itrf", frame_id::gcrf, frame_id::itrf},
                            pair_def{"itrf_to_gcrf", frame_id::itrf, frame_id::gcrf},
                            pair_def{"teme_to_gcrf", frame_id::teme, frame_id::gcrf},
                            pair_def{"gcrf_to_teme", frame_id::gcrf, frame_id::teme},
                            pair_def{"teme_to_itrf", frame_id::teme, frame_id::itrf},
                            pair_def{"itrf_to_teme", frame_id::itrf, frame_id::teme},
                            pair_def{"gcrf_to_eme2000", frame_id::gcrf, frame_id::eme2000},
                            pair_def{"eme2000_to_gcrf", frame_id::eme2000, frame_id::gcrf}}) {
    const frame_id from = p.from, to = p.to;
    m.def(
        p.name,
        [from, to](const array& values, const py::object& when, const py::object& eop) {
          return transform_rows(values, from, to, when, eop);
        },
        py::arg("values"), py::arg("epoch"), py::arg("eop") = py::none(),
        (std::string(p.name) + ": " + frames_doc).c_str());
  }

  m.def(
      "rotation_matrix",
      [](frame_arg from, frame_arg to, const epoch& t, const eop_values& e) {
        return rotation_matrix(from.value, to.value, t, e);
      },
      py::arg("from_frame"), py::arg("to_frame"), py::arg("epoch"),
        py::arg_v("eop", eop_values{}, "EopValues()"), "3x3 position rotation r_to = M r_from at `epoch`.");
  m.def("gcrf_to_itrf_matrix", &gcrf_to_itrf_matrix, py::arg("epoch"), py::arg_v("eop", eop_values{}, "EopValues()"),
        "GCRF -> ITRF rotation (IAU 2006/2000A, CIO based; ~40 us, ~0.3 us again at the same epoch).");
  m.def("itrf_to_gcrf_matrix", &itrf_to_gcrf_matrix, py::arg("epoch"), py::arg_v("eop", eop_values{}, "EopValues()"),
        "ITRF -> GCRF rotation.");
  m.def("teme_to_itrf_matrix", &teme_to_itrf_matrix, py::arg("epoch"), py::arg_v("eop", eop_values{}, "EopValues()"),
        "TEME -> ITRF rotation (GMST 1982 and polar motion, AIAA 2006-6753).");
  m.def("gcrf_to_eme2000_matrix", &gcrf_to_eme2000_matrix, "GCRF -> EME2000 frame-bias rotation (~23 mas).");
  m.def("earth_rotation_angle", &earth_rotation_angle, py::arg("epoch"), py::arg_v("eop", eop_values{}, "EopValues()"),
        "Earth rotation angle [rad] (IERS TN 36 eq. 5.15).");
  m.def("earth_angular_velocity", &earth_angular_velocity, py::arg("lod") = 0.0,
        "Earth angular velocity [rad/s] for an excess length of day `lod` [s].");

  m.def(
      "itrf_to_geodetic",
      [](const array& r) {
        const rows_view in = rows_of(r, 3, "itrf_to_geodetic: positions [m]");
        array out = rows_like(in);
        double* o = out.mutable_data();
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < in.count; ++i) {
          const geodetic_coordinates g = itrf_to_geodetic(in.vector(i));
          o[3 * i] = g.latitude;
          o[3 * i + 1] = g.longitude;
          o[3 * i + 2] = g.height;
        }
        return out;
      },
      py::arg("r_itrf"),
      "ITRF positions (3,) or (N, 3) [m] -> [latitude, longitude [rad], height [m]] on WGS-84 "
      "(Vermeille 2011 closed form, valid everywhere). Same shape as the input.");
  m.def(
      "geodetic_to_itrf",
      [](const array& lat_lon_h) {
        const rows_view in = rows_of(lat_lon_h, 3, "geodetic_to_itrf: [latitude, longitude, height]");
        array out = rows_like(in);
        double* o = out.mutable_data();
        py::gil_scoped_release release;
        for (py::ssize_t i = 0; i < in.count; ++i) {
          const double* p = in.row(i);
          store(geodetic_to_itrf({p[0], p[1], p[2]}), o + 3 * i);
        }
        return out;
      },
      py::arg("lat_lon_h"),
      "[latitude, longitude [rad], height [m]] (3,) or (N, 3) on WGS-84 -> ITRF positions [m].");
  m.def("itrf_to_ned_matrix", py::overload_cast<const vec3&>(&itrf_to_ned_matrix), py::arg("r_itrf"),
        "ITRF -> north-east-down rotation at an ITRF position [m] (rows N, E, D; D along the inward normal).");

  m.def(
      "inertial_to_local_matrix",
      [](local_arg f, const Eigen::Matrix<double, 6, 1>& state) {
        return inertial_to_local_matrix(f.value, state_of(state));
      },
      py::arg("frame"), py::arg("state"),
      "Inertial -> local rotation for a state [m, m/s] (6,): rows are the local axes.");
  m.def(
      "local_frame_angular_velocity",
      [](local_arg f, const Eigen::Matrix<double, 6, 1>& state, double mu) {
        return local_frame_angular_velocity(f.value, state_of(state), mu);
      },
      py::arg("frame"), py::arg("state"), py::arg("mu") = constants::earth_gm,
      "Angular velocity [rad/s] (inertial axes) of the local frame for two-body motion (mu [m^3/s^2]).");
  m.def(
      "to_local_relative",
      [](local_arg f, const Eigen::Matrix<double, 6, 1>& chief, const array& deputies, double mu) {
        const rows_view in = rows_of(deputies, 6, "to_local_relative: deputy states");
        array out = rows_like(in);
        double* o = out.mutable_data();
        const cartesian_state c = state_of(chief);
        for (py::ssize_t i = 0; i < in.count; ++i) {
          store(to_local_relative(f.value, c, in.state(i), mu), o + 6 * i);
        }
        return out;
      },
      py::arg("frame"), py::arg("chief"), py::arg("deputy"), py::arg("mu") = constants::earth_gm,
      "Relative state(s) (6,) or (N, 6) [m, m/s] of deputies in the chief's local frame (rotating "
      "with it, two-body angular velocity).");
  m.def(
      "from_local_relative",
      [](local_arg f, const Eigen::Matrix<double, 6, 1>& chief, const array& relative, double mu) {
        const rows_view in = rows_of(relative, 6, "from_local_relative: relative states");
        array out = rows_like(in);
        double* o = out.mutable_data();
        const cartesian_state c = state_of(chief);
        for (py::ssize_t i = 0; i < in.count; ++i) {
          store(from_local_relative(f.value, c, in.state(i), mu), o + 6 * i);
        }
        return out;
      },
      py::arg("frame"), py::arg("chief"), py::arg("relative"), py::arg("mu") = constants::earth_gm,
      "Inertial state(s) of deputies from relative states in the chief's local frame (inverse of "
      "to_local_relative).");
}

}  // namespace satforge::python
