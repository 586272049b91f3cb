/// @file bind_atmosphere.cpp  satforge._core._atmosphere: every atmosphere model evaluated over
/// numpy arrays with the GIL released, and the space-weather sources. The functions here take
/// flat float64 arrays, each of length n or 1 (a scalar for every point); the Python wrapper
/// satforge/atmosphere.py broadcasts the user's arrays and reshapes the results. SI units:
/// heights in m (geodetic, WGS-84), latitudes and longitudes in rad, densities in kg/m^3, number
/// densities in m^-3, temperatures in K, pressures in Pa.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "settings_class.hpp"
#include "space_weather_source.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/atmosphere/nrlmsise00_indices.hpp"
#include "satforge/atmosphere/nrlmsise00_series.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/frames/geodetic.hpp"

namespace satforge::python {
namespace {

space_weather_settings file_settings(const std::string& path, bool fallback, const std::optional<double>& predicted_ap) {
  space_weather_settings s;
  s.kind = space_weather_settings::source::file;
  s.file = path;
  s.fallback_to_predictions = fallback;
  if (predicted_ap) s.predicted_ap = *predicted_ap;
  return s;
}

py::dict day_dict(const space_weather_day& d) {
  py::dict out;
  out["f107_obs"] = d.f107_obs;
  out["f107_obs_center81"] = d.f107_obs_center81;
  out["ap_daily"] = d.ap_daily;
  out["ap"] = std::vector<double>(d.ap.begin(), d.ap.end());
  out["type"] = d.type == space_weather_data_type::observed          ? "observed"
                : d.type == space_weather_data_type::daily_predicted ? "daily_predicted"
                                                                     : "monthly_predicted";
  return out;
}

/// The US 1976 tables are integrated once (~50 ms); every call shares them.
const us_standard_atmosphere_1976& us1976_model() {
  static const us_standard_atmosphere_1976 model;
  return model;
}

/// The model of `settings` for this thread: built once (the Earth-orientation cache of
/// Harris-Priester, the prepared NRLMSISE-00 terms) and reused by the thread's later calls with
/// the same settings and source. Per thread because the models keep mutable caches and the
/// loops run with the GIL released.
shared_atmosphere cached_atmosphere(const atmosphere_settings& settings,
                                    const std::shared_ptr<space_weather_source>& space_weather) {
  struct entry {
    std::shared_ptr<space_weather_source> space_weather;  // keeps the source (and its address) alive
    shared_atmosphere model;
  };
  thread_local std::map<std::string, entry> models;
  char key[256];
  std::snprintf(key, sizeof key, "%d|%.17g|%.17g|%.17g|%.17g|%p", static_cast<int>(settings.model), settings.rho0, settings.h0,
                settings.scale_height, settings.harris_priester_exponent, static_cast<const void*>(space_weather.get()));
  if (auto it = models.find(key); it != models.end()) return it->second.model;
  if (models.size() >= 16) models.clear();
  if (settings.model == atmosphere_kind::jb2008 && space_weather &&
      space_weather->settings.kind != space_weather_settings::source::jb2008) {
    throw invalid_input("space_weather: " + describe_space_weather(space_weather->settings) +
                        " is given for jb2008, which reads SOLFSMY.TXT and DTCFILE.TXT: expected SpaceWeather.jb2008(), "
                        "SpaceWeather.jb2008(solfsmy, dtcfile), SpaceWeather.jb2008_constant(Jb2008Indices) or None");
  }
  shared_atmosphere model = space_weather ? make_atmosphere(settings, space_weather->settings, space_weather->provider())
                                          : make_atmosphere(settings);
  models.emplace(key, entry{space_weather, model});
  return model;
}

/// Names of the NRLMSISE-00 outputs, in the order of nrlmsise00_output's fields.
constexpr const char* msis_names[12] = {"he", "o", "n2", "o2", "ar", "h", "n", "anomalous_o",
                                        "density", "density_with_anomalous_o", "exospheric_temperature",
                                        "temperature"};

/// What one NRLMSISE-00 call asks for: the points (views of n or 1 values) and the indices.
struct msis_request {
  epoch start;
  values seconds, altitude, latitude, longitude, local_solar_time;
  std::optional<nrlmsise00_series> series;  ///< the model with the call's indices and switches
};

msis_request make_request(const epoch& start, double f107, double f107a, double ap,
                          const std::optional<std::vector<double>>& ap_history,
                          const std::shared_ptr<space_weather_source>& space_weather,
                          const std::optional<bool>& use_ap_history, const std::optional<std::vector<int>>& switches) {
  msis_request r;
  r.start = start;
  nrlmsise00_series_inputs in;
  if (switches) {
    if (switches->size() != 24) throw invalid_input("switches: expected 24 values (index 0 unused), got " + std::to_string(switches->size()));
    for (std::size_t i = 0; i < 24; ++i) in.switches.sw[i] = (*switches)[i];
  }
  // Constant indices, or the provider's at each instant.
  in.constant.f107 = f107;
  in.constant.f107a = f107a;
  in.constant.ap = ap;
  if (ap_history) {
    if (space_weather) throw invalid_input("ap_history: give either constant indices or space_weather, not both");
    if (ap_history->size() != 7) throw invalid_input("ap_history: expected 7 values, got " + std::to_string(ap_history->size()));
    for (std::size_t i = 0; i < 7; ++i) in.constant.ap_history[i] = (*ap_history)[i];
    in.constant.use_ap_history = true;
  }
  in.constant.validate();
  if (space_weather) {
    (void)space_weather->cssi();  // a JB2008 source: the error naming it
    in.provider = space_weather->provider();
    // From a file the 3-hourly history by default (as the factory), else the daily Ap.
    in.provider_history = use_ap_history.value_or(space_weather->settings.kind == space_weather_settings::source::file);
  }
  r.series.emplace(detail::shipped_nrlmsise00(), start, std::move(in));  // checks the switches
  return r;
}

/// Evaluates the n points of `r` into out[k][i] (k in the order of msis_names), the
/// date-and-indices terms prepared once per UTC day or 3-hour interval (nrlmsise00_series).
void run_msis(msis_request& r, std::size_t n, double* const* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const nrlmsise00_output o = r.series->at(r.seconds[i], r.altitude[i], r.latitude[i], r.longitude[i], r.local_solar_time[i]);
    const double v[12] = {o.he, o.o, o.n2, o.o2, o.ar, o.h, o.n, o.anomalous_o, o.density,
                          o.density_with_anomalous_o, o.exospheric_temperature, o.temperature};
    for (int k = 0; k < 12; ++k) out[k][i] = v[k];
  }
}

py::dict nrlmsise00_arrays(const epoch& start, const input_array& seconds, const input_array& altitude,
                           const input_array& latitude, const input_array& longitude,
                           const input_array& local_solar_time, double f107, double f107a,
                           double ap, const std::optional<std::vector<double>>& ap_history,
                           const std::shared_ptr<space_weather_source>& space_weather,
                           const std::optional<bool>& use_ap_history,
                           const std::optional<std::vector<int>>& switches) {
  const broadcast points("", {{"seconds", seconds}, {"altitude", altitude}, {"latitude", latitude},
                               {"longitude", longitude}, {"local_solar_time", local_solar_time}}, /*empty_allowed=*/true);
  const std::size_t n = points.size();
  msis_request r = make_request(start, f107, f107a, ap, ap_history, space_weather, use_ap_history, switches);
  r.seconds = points.view(0), r.altitude = points.view(1), r.latitude = points.view(2), r.longitude = points.view(3);
  r.local_solar_time = points.view(4);
  std::vector<py::array_t<double>> out;
  double* o[12];
  for (int k = 0; k < 12; ++k) {
    out.emplace_back(static_cast<py::ssize_t>(n));
    o[k] = out.back().mutable_data();
  }
  {
    py::gil_scoped_release release;
    run_msis(r, n, o);
  }
  py::dict result;
  for (int k = 0; k < 12; ++k) result[msis_names[k]] = out[static_cast<std::size_t>(k)];
  return result;
}

/// One point, the outputs as floats (no arrays: the single-call path).
py::dict nrlmsise00_point_dict(const epoch& start, double seconds, double altitude, double latitude, double longitude,
                               double local_solar_time, double f107, double f107a, double ap,
                               const std::optional<std::vector<double>>& ap_history,
                               const std::shared_ptr<space_weather_source>& space_weather,
                               const std::optional<bool>& use_ap_history,
                               const std::optional<std::vector<int>>& switches) {
  msis_request r = make_request(start, f107, f107a, ap, ap_history, space_weather, use_ap_history, switches);
  r.seconds = {&seconds, 1}, r.altitude = {&altitude, 1}, r.latitude = {&latitude, 1}, r.longitude = {&longitude, 1};
  r.local_solar_time = {&local_solar_time, 1};
  double v[12];
  double* o[12];
  for (int k = 0; k < 12; ++k) o[k] = &v[k];
  run_msis(r, 1, o);
  py::dict result;
  for (int k = 0; k < 12; ++k) result[msis_names[k]] = v[k];
  return result;
}

}  // namespace

void bind_atmosphere(py::module_& parent) {
  py::module_ m = parent.def_submodule("_atmosphere", "Atmosphere models over numpy arrays (use satforge.atmosphere)");

  py::class_<space_weather_source, std::shared_ptr<space_weather_source>>(m, "SpaceWeather", R"doc(
A source of daily solar and geomagnetic indices (F10.7, its 81-day centred mean, Ap and the
3-hourly ap), as a case file's environment.space_weather, or JB2008's own indices (jb2008,
jb2008_constant: only density('jb2008', ...) and jb2008 drag read them). Build it with one of
the static methods; a file is read once, when the source is made.)doc")
      .def_static(
          "default",
          [](bool fallback_to_predictions, std::optional<double> predicted_ap) {
            return std::make_shared<space_weather_source>(file_settings("default", fallback_to_predictions, predicted_ap));
          },
          py::arg("fallback_to_predictions") = false, py::arg("predicted_ap") = py::none(),
          "The shipped CelesTrak SW-All.csv; past its daily rows optionally its monthly predictions\n"
          "(predicted_ap: their Ap, which the file leaves blank).")
      .def_static(
          "file",
          [](const std::string& path, bool fallback_to_predictions, std::optional<double> predicted_ap) {
            return std::make_shared<space_weather_source>(file_settings(path, fallback_to_predictions, predicted_ap));
          },
          py::arg("path"), py::arg("fallback_to_predictions") = false, py::arg("predicted_ap") = py::none(),
          "A CelesTrak SW-All.csv or CSSI SpaceWeather-All v1.2 text file (recognised from its first line).")
      .def_static(
          "constant",
          [](double f107, double f107a, double ap) {
            space_weather_settings s;
            s.kind = space_weather_settings::source::constant;
            s.f107 = f107;
            s.f107a = f107a;
            s.ap = ap;
            return std::make_shared<space_weather_source>(s);
          },
          py::arg("f107") = 150.0, py::arg("f107a") = 150.0, py::arg("ap") = 15.0,
          "The same indices every day: F10.7 [sfu], its 81-day centred mean [sfu], daily Ap.")
      .def_static(
          "monthly",
          [](const std::map<int, std::array<double, 12>>& f107_by_year, double ap) {
            space_weather_settings s;
            s.kind = space_weather_settings::source::monthly_table;
            s.monthly_f107 = f107_by_year;
            s.ap = ap;
            return std::make_shared<space_weather_source>(s);
          },
          py::arg("f107_by_year"), py::arg("ap") = 15.0,
          "The mission-study form: {year: [12 monthly mean F10.7 values]} for consecutive years and a\n"
          "constant Ap.")
      .def_static(
          "jb2008",
          [](const std::string& solfsmy, const std::string& dtcfile) {
            space_weather_settings s;
            s.kind = space_weather_settings::source::jb2008;
            s.jb2008_solfsmy = solfsmy;
            s.jb2008_dtcfile = dtcfile;
            (void)make_jb2008_atmosphere(s);  // read now: a file error names the file and line here
            return std::make_shared<space_weather_source>(s);
          },
          py::arg("solfsmy") = "default", py::arg("dtcfile") = "default",
          "JB2008's own indices (only density('jb2008', ...) and drag with jb2008 read them): the\n"
          "SOLFSMY.TXT and DTCFILE.TXT files, 'default' the shipped data/space_weather ones, as a\n"
          "case's environment.space_weather: {jb2008: {solfsmy: ..., dtcfile: ...}}.")
      .def_static(
          "jb2008_constant",
          [](const jb2008_indices& indices) {
            space_weather_settings s;
            s.kind = space_weather_settings::source::jb2008;
            s.jb2008_constant = indices;
            (void)make_jb2008_atmosphere(s);  // the model's checks of the indices, now
            return std::make_shared<space_weather_source>(s);
          },
          py::arg("indices"),
          "Constant JB2008 indices (a Jb2008Indices) at every instant, as a case's\n"
          "environment.space_weather: {jb2008: {constant: {f10: ..., ...}}}.")
      .def(
          "day", [](const space_weather_source& w, const epoch& t) { return day_dict(w.cssi().day(utc_day_mjd(t))); },
          py::arg("epoch"), "Indices of the UTC day of `epoch` (dict); ValueError naming the date outside the data.")
      .def(
          "nrlmsise00_indices",
          [](const space_weather_source& w, const epoch& t) {
            const nrlmsise00_indices idx = nrlmsise00_indices_at(w.cssi(), t);
            py::dict out;
            out["f107"] = idx.f107;
            out["f107a"] = idx.f107a;
            out["ap"] = idx.ap;
            out["ap_history"] = std::vector<double>(idx.ap_history.begin(), idx.ap_history.end());
            return out;
          },
          py::arg("epoch"),
          "NRLMSISE-00 inputs at `epoch`: previous-day F10.7, centred 81-day mean, daily Ap and the\n"
          "7-element 3-hourly Ap history.")
      .def("__repr__", [](const space_weather_source& w) { return "SpaceWeather(" + describe_space_weather(w.settings) + ")"; });

  m.attr("model_names") = [] {
    std::vector<std::string> names;
    for (std::string_view n : atmosphere_kind_names.names()) names.emplace_back(n);
    return names;
  }();

  m.def(
      "_exponential",
      [](const input_array& altitude) {
        const values h = values_of(altitude);
        py::array_t<double> out(static_cast<py::ssize_t>(h.size));
        double* o = out.mutable_data();
        {
          py::gil_scoped_release release;
          for (std::size_t i = 0; i < h.size; ++i) o[i] = vallado_exponential_atmosphere::density_at_height(h[i]);
        }
        return out;
      },
      py::arg("altitude"));

  m.def(
      "_us1976",
      [](const input_array& altitude) {
        const values h = values_of(altitude);
        const us_standard_atmosphere_1976& model = us1976_model();
        constexpr const char* names[10] = {"temperature", "pressure", "density", "mean_molecular_weight", "n2",
                                           "o",           "o2",       "ar",      "he",                    "h"};
        std::vector<py::array_t<double>> out;
        std::vector<double*> o;
        for (int k = 0; k < 10; ++k) {
          out.emplace_back(static_cast<py::ssize_t>(h.size));
          o.push_back(out.back().mutable_data());
        }
        {
          py::gil_scoped_release release;
          for (std::size_t i = 0; i < h.size; ++i) {
            const auto s = model.at_geometric_height(h[i]);
            const double v[10] = {s.temperature, s.pressure, s.density, s.mean_molecular_weight, s.n2, s.o, s.o2,
                                  s.ar,          s.he,       s.h};
            for (int k = 0; k < 10; ++k) o[static_cast<std::size_t>(k)][i] = v[k];
          }
        }
        py::dict result;
        for (int k = 0; k < 10; ++k) result[names[k]] = out[static_cast<std::size_t>(k)];
        return result;
      },
      py::arg("altitude"));

  // Registered before _density so that its signature (and the type stubs) name AtmosphereSettings.
  settings_class<atmosphere_settings>(m, "AtmosphereSettings", R"doc(An atmosphere model and its parameters, as a case
file's environment.atmosphere: model (one of model_names), rho0 [kg/m^3], h0 [m] and scale_height
[m] of simple_exponential, harris_priester_exponent (cos^n, default 4).)doc")
      .choice("model", &atmosphere_settings::model, atmosphere_kind_names, "The model's name, one of model_names.",
              "atmosphere")
      .value("rho0", &atmosphere_settings::rho0, "simple_exponential: density at h0 [kg/m^3].")
      .value("h0", &atmosphere_settings::h0, "simple_exponential: reference height [m].")
      .value("scale_height", &atmosphere_settings::scale_height, "simple_exponential: [m].")
      .value("harris_priester_exponent", &atmosphere_settings::harris_priester_exponent,
             "harris_priester: the cosine exponent n.")
      .finish(true);

  m.def(
      "_density",
      [](const atmosphere_settings& settings, const std::shared_ptr<space_weather_source>& space_weather,
         const epoch& start, const input_array& seconds, const input_array& altitude, const input_array& latitude,
         const input_array& longitude) {
        const broadcast points("", {{"seconds", seconds}, {"altitude", altitude}, {"latitude", latitude},
                                     {"longitude", longitude}}, /*empty_allowed=*/true);
        const std::size_t n = points.size();
        const shared_atmosphere model = cached_atmosphere(settings, space_weather);
        const values s = points.view(0), h = points.view(1), la = points.view(2), lo = points.view(3);
        py::array_t<double> out(static_cast<py::ssize_t>(n));
        double* o = out.mutable_data();
        {
          py::gil_scoped_release release;
          for (std::size_t i = 0; i < n; ++i) o[i] = model.density(start + s[i], geodetic_to_itrf({la[i], lo[i], h[i]}));
        }
        return out;
      },
      py::arg("settings"), py::arg("space_weather"), py::arg("epoch"), py::arg("seconds"), py::arg("altitude"),
      py::arg("latitude"), py::arg("longitude"));

  m.def("_nrlmsise00", &nrlmsise00_arrays, py::arg("epoch"), py::arg("seconds"), py::arg("altitude"),
        py::arg("latitude"), py::arg("longitude"), py::arg("local_solar_time"), py::arg("f107"), py::arg("f107a"), py::arg("ap"),
        py::arg("ap_history"), py::arg("space_weather"), py::arg("use_ap_history"), py::arg("switches"));
  m.def("_nrlmsise00_point", &nrlmsise00_point_dict, py::arg("epoch"), py::arg("seconds"), py::arg("altitude"),
        py::arg("latitude"), py::arg("longitude"), py::arg("local_solar_time"), py::arg("f107"), py::arg("f107a"),
        py::arg("ap"), py::arg("ap_history"), py::arg("space_weather"), py::arg("use_ap_history"), py::arg("switches"));
}

}  // namespace satforge::python
