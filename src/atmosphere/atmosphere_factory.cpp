/// @file atmosphere_factory.cpp  Settings -> atmosphere and space-weather provider
/// (atmosphere_factory.hpp).
#include "satforge/atmosphere/atmosphere_factory.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "satforge/atmosphere/solar_activity_scenario.hpp"
#include "satforge/core/data_directory.hpp"

namespace satforge {
namespace detail {

std::string atmosphere_text(const char* pattern, double a, double b, double c) {
  char buf[200];
  std::snprintf(buf, sizeof buf, pattern, a, b, c);
  return buf;
}

std::shared_ptr<const nrlmsise00> shipped_nrlmsise00() {
  // Loaded once per data folder (the model is immutable and thread-safe: every user shares it).
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const nrlmsise00>> loaded;
  const std::string folder = data_path("nrlmsise00");
  const std::lock_guard<std::mutex> lock(mutex);
  auto& model = loaded[folder];
  if (!model) model = std::make_shared<const nrlmsise00>(folder);
  return model;
}

std::string jb2008_inputs_text(const space_weather_settings& s) {
  if (s.kind == space_weather_settings::source::jb2008 && s.jb2008_constant) {
    const jb2008_indices& c = *s.jb2008_constant;
    return atmosphere_text("constant indices F10 = %g, F10B = %g, S10 = %g, ", c.f10, c.f10b, c.s10) +
           atmosphere_text("S10B = %g, M10 = %g, M10B = %g, ", c.s10b, c.m10, c.m10b) +
           atmosphere_text("Y10 = %g, Y10B = %g sfu, dTc = %g K", c.y10, c.y10b, c.dstdtc);
  }
  const bool shipped = s.kind != space_weather_settings::source::jb2008 ||
                       (is_shipped_file(s.jb2008_solfsmy) && is_shipped_file(s.jb2008_dtcfile));
  if (shipped) {
    return "indices from data/space_weather/SOLFSMY.TXT and DTCFILE.TXT (Space Environment Technologies, "
           "1997-01-06 to 2026-01-30)";
  }
  auto name = [](const std::string& path, const char* shipped_name) {
    return is_shipped_file(path) ? "default (data/space_weather/" + std::string(shipped_name) + ")" : path;
  };
  return "indices from SOLFSMY " + name(s.jb2008_solfsmy, "SOLFSMY.TXT") + " and DTCFILE " +
         name(s.jb2008_dtcfile, "DTCFILE.TXT");
}

void unknown_atmosphere(atmosphere_kind model) {
  throw invalid_input("atmosphere: value " + std::to_string(static_cast<int>(model)) + " is not " +
                      std::string(atmosphere_kind_names.what) + ": expected " + atmosphere_kind_names.one_of());
}

}  // namespace detail

namespace {

std::string file_path(const space_weather_settings& s) {
  return is_shipped_file(s.file) ? data_path("space_weather/SW-All.csv") : s.file;
}

}  // namespace

bool atmosphere_uses_space_weather(atmosphere_kind model) { return model == atmosphere_kind::nrlmsise00; }

std::shared_ptr<const space_weather_provider> make_space_weather(const space_weather_settings& s) {
  switch (s.kind) {
    case space_weather_settings::source::constant:
      return std::make_shared<const constant_space_weather>(s.f107, s.f107a, s.ap);
    case space_weather_settings::source::monthly_table:
      return std::make_shared<const monthly_f107_table>(s.monthly_f107, s.ap);
    case space_weather_settings::source::jb2008:
      throw invalid_input("space weather: the JB2008 indices (SOLFSMY/DTCFILE or constant) are read by atmosphere "
                          "jb2008 only: expected a CSSI source (default, a file, constant F10.7/Ap or a monthly "
                          "F10.7 table) for NRLMSISE-00 and the analyses that read F10.7 and Ap");
    case space_weather_settings::source::scenario:
      if (s.file.empty()) throw invalid_input("space weather: the file name is empty: expected default or a path");
      return std::make_shared<const solar_activity_scenario>(space_weather_table::load(file_path(s)), s.scenario);
    case space_weather_settings::source::file: {
      if (s.file.empty()) throw invalid_input("space weather: the file name is empty: expected default or a path");
      space_weather_file_options options;
      options.fallback_to_predictions = s.fallback_to_predictions;
      options.predicted_ap = s.predicted_ap;
      return std::make_shared<const space_weather_file>(space_weather_table::load(file_path(s)), options);
    }
  }
  throw invalid_input("space weather: unknown source kind");
}

std::string describe_space_weather(const space_weather_settings& s) {
  using detail::atmosphere_text;
  switch (s.kind) {
    case space_weather_settings::source::constant:
      return atmosphere_text("constant F10.7 = %g, F10.7A = %g sfu, Ap = %g", s.f107, s.f107a, s.ap);
    case space_weather_settings::source::monthly_table: {
      const int first = s.monthly_f107.empty() ? 0 : s.monthly_f107.begin()->first;
      const int last = s.monthly_f107.empty() ? 0 : s.monthly_f107.rbegin()->first;
      return "monthly mean F10.7 table " + std::to_string(first) + "-" + std::to_string(last) +
             atmosphere_text(", Ap = %g", s.ap);
    }
    case space_weather_settings::source::jb2008:
      return "JB2008 " + detail::jb2008_inputs_text(s);
    case space_weather_settings::source::scenario: {
      const std::string file = is_shipped_file(s.file) ? std::string("default (data/space_weather/SW-All.csv)") : s.file;
      std::string text = "space-weather file " + file + (s.scenario.use_monthly_predictions ? ", its monthly predictions" : "") +
                         ", then ";
      if (s.scenario.extension == solar_activity_extension::percentile) {
        return text + atmosphere_text("the %g %% solar cycle of its complete cycles", s.scenario.percentile);
      }
      return text + atmosphere_text("its complete solar cycles replayed in phase (shifted %g years)", s.scenario.phase_shift_years);
    }
    case space_weather_settings::source::file: {
      std::string text = "space-weather file " + (is_shipped_file(s.file) ? std::string("default (data/space_weather/SW-All.csv)") : s.file);
      if (!s.fallback_to_predictions) return text + ", observed and daily predicted rows only";
      text += ", monthly predictions past the daily rows";
      if (std::isfinite(s.predicted_ap)) text += atmosphere_text(" (predicted Ap = %g)", s.predicted_ap);
      return text;
    }
  }
  return "space weather";
}

void check_space_weather_covers(const space_weather_provider& provider, const epoch& from, const epoch& to) {
  const int first = utc_day_mjd(from) - 3;
  const int last = utc_day_mjd(to);
  for (int mjd = first; mjd <= last; ++mjd) (void)provider.day(mjd);
}

jb2008_atmosphere make_jb2008_atmosphere(const space_weather_settings& s) {
  if (s.kind != space_weather_settings::source::jb2008) return jb2008_atmosphere::load_default();
  if (s.jb2008_constant) return jb2008_atmosphere(*s.jb2008_constant);
  for (const std::string* path : {&s.jb2008_solfsmy, &s.jb2008_dtcfile}) {
    if (path->empty()) throw invalid_input("JB2008 space weather: a file name is empty: expected default or a path");
  }
  if (is_shipped_file(s.jb2008_solfsmy) && is_shipped_file(s.jb2008_dtcfile)) return jb2008_atmosphere::load_default();
  return jb2008_atmosphere::load(is_shipped_file(s.jb2008_solfsmy) ? jb2008_atmosphere::default_solar_path() : s.jb2008_solfsmy,
                                 is_shipped_file(s.jb2008_dtcfile) ? jb2008_atmosphere::default_dtc_path() : s.jb2008_dtcfile);
}

void check_jb2008_covers(const jb2008_atmosphere& model, const epoch& from, const epoch& to) {
  // Every UTC hour the interval touches (dTc is hourly, the daily indices change at 0h UTC).
  for (double dt = 0.0; from + dt < to; dt += 3600.0) (void)model.indices_at(from + dt);
  (void)model.indices_at(to);
}

shared_atmosphere make_atmosphere(const atmosphere_settings& settings, const space_weather_settings& space_weather,
                                  std::shared_ptr<const space_weather_provider> provider) {
  return with_atmosphere(
      settings, space_weather, [](auto model, const std::string&) { return shared_atmosphere::of(std::move(model)); },
      std::move(provider));
}

}  // namespace satforge
