#pragma once
/// @file atmosphere_factory.hpp  Settings -> atmosphere: the one place that turns
/// atmosphere_settings and space_weather_settings (atmosphere_settings.hpp) into a live model
/// with its space-weather provider (DESIGN.md, "settings -> factory -> models"). The drag force
/// term (forces/force_factory.cpp) and the environment analyses use it.
///
/// Two forms of the same choice: `with_atmosphere(settings, space_weather, f)` calls `f` with
/// the concrete model (so drag_term<Model> keeps the model by value and inlined, and models with
/// a mutable cache such as Harris-Priester get one copy per force model), and
/// `make_atmosphere` returns the erased shared_atmosphere.
///
/// A new model plugs in with its value and name in atmosphere_kind (atmosphere_settings.hpp), one
/// branch in with_atmosphere and, if it reads indices, a line in atmosphere_uses_space_weather.
#include <memory>
#include <string>
#include <utility>

#include "satforge/atmosphere/atmosphere_model.hpp"
#include "satforge/atmosphere/atmosphere_settings.hpp"
#include "satforge/atmosphere/exponential.hpp"
#include "satforge/atmosphere/harris_priester.hpp"
#include "satforge/atmosphere/jb2008_atmosphere.hpp"
#include "satforge/atmosphere/nrlmsise00_atmosphere.hpp"
#include "satforge/atmosphere/space_weather.hpp"
#include "satforge/atmosphere/us_standard_atmosphere_1976.hpp"
#include "satforge/core/errors.hpp"

namespace satforge {

/// Whether the named model reads the CSSI space-weather indices (F10.7, Ap; only then is the
/// provider built): nrlmsise00. jb2008 reads its own (space_weather_settings::source::jb2008,
/// make_jb2008_atmosphere).
bool atmosphere_uses_space_weather(atmosphere_kind model);

/// The provider of `settings`: the file (the shipped SW-All.csv for "default") with its
/// fallback options, constant indices, or the monthly table. Throws invalid_input naming the
/// file when it cannot be read, or the value that the provider rejects.
std::shared_ptr<const space_weather_provider> make_space_weather(const space_weather_settings& settings);

/// One line saying what the source is, e.g. "space-weather file default
/// (data/space_weather/SW-All.csv), observed and daily predicted rows only" or "constant F10.7 =
/// 150, F10.7A = 150 sfu, Ap = 15".
std::string describe_space_weather(const space_weather_settings& settings);

/// Throws invalid_input naming the first UTC day in [from - 3 days, to] (the NRLMSISE-00 Ap
/// history reaches 57 h back; the F10.7 one day) that `provider` cannot answer, with the
/// provider's message (the date and, for a file, the file and its range).
void check_space_weather_covers(const space_weather_provider& provider, const epoch& from, const epoch& to);

/// The JB2008 model of `settings`: for source::jb2008 the constant indices (jb2008_atmosphere's
/// constant constructor) or the SOLFSMY.TXT and DTCFILE.TXT files ("default": the shipped ones,
/// jb2008_atmosphere::load_default, read once per process; else jb2008_atmosphere::load, read
/// now); for every other kind (a CSSI source, which JB2008 does not read) the shipped files.
/// Zero EOP for the Sun's rotation into ITRF. Throws invalid_input naming the file and line, or
/// the index the model rejects.
jb2008_atmosphere make_jb2008_atmosphere(const space_weather_settings& settings);

/// Throws invalid_input naming the first instant of [from, to] (every hour and `to`) whose
/// JB2008 indices `model` cannot give: the instant, the missing day and the file with its range
/// (SOLFSMY.TXT is read up to 5 days before the instant, Y10's lag; DTCFILE.TXT at its hour).
/// Constant indices always cover.
void check_jb2008_covers(const jb2008_atmosphere& model, const epoch& from, const epoch& to);

namespace detail {
/// Where JB2008's indices come from for `settings` (as make_jb2008_atmosphere reads them), e.g.
/// "indices from data/space_weather/SOLFSMY.TXT and DTCFILE.TXT (...)" or "constant indices F10 = ...".
std::string jb2008_inputs_text(const space_weather_settings& settings);
std::string atmosphere_text(const char* pattern, double a, double b = 0.0, double c = 0.0);
/// The NRLMSISE-00 model of data_directory()/nrlmsise00, loaded once per folder and shared.
std::shared_ptr<const nrlmsise00> shipped_nrlmsise00();
[[noreturn]] void unknown_atmosphere(atmosphere_kind model);
}  // namespace detail

/// Calls `f(model, description)` with the concrete model of `settings` (by value) and a one-line
/// description of it and its parameters, and returns what `f` returns. Builds the space-weather
/// provider only for the models that use it, unless `provider` (built from `space_weather` by
/// make_space_weather, e.g. to read a file once for several models) is given. Throws
/// invalid_input for an unknown model or parameters the model rejects.
template <class F>
decltype(auto) with_atmosphere(const atmosphere_settings& settings, const space_weather_settings& space_weather,
                               F&& f, std::shared_ptr<const space_weather_provider> provider = nullptr) {
  using detail::atmosphere_text;
  switch (settings.model) {
    case atmosphere_kind::exponential:
      return f(vallado_exponential_atmosphere{}, std::string("exponential atmosphere (Vallado Table 8-4)"));
    case atmosphere_kind::us1976: return f(us_standard_atmosphere_1976(), std::string("US Standard Atmosphere 1976"));
    case atmosphere_kind::simple_exponential:
      return f(simple_exponential_atmosphere(settings.rho0, settings.h0, settings.scale_height),
               atmosphere_text("rho = %g kg/m^3 exp(-(h - %g m) / %g m)", settings.rho0, settings.h0, settings.scale_height));
    case atmosphere_kind::harris_priester:
      return f(harris_priester_atmosphere(settings.harris_priester_exponent),
               atmosphere_text("Harris-Priester atmosphere (Montenbruck & Gill Table 3.8, mean solar activity), n = %g",
                               settings.harris_priester_exponent));
    case atmosphere_kind::nrlmsise00: {
      // From a file the 7-element 3-hourly Ap history; constant or monthly indices: the daily Ap.
      const bool history = space_weather.kind == space_weather_settings::source::file ||
                           space_weather.kind == space_weather_settings::source::scenario;
      if (!provider) provider = make_space_weather(space_weather);
      return f(nrlmsise00_atmosphere(detail::shipped_nrlmsise00(), std::move(provider), history),
               "NRLMSISE-00 atmosphere (GTD7D density), " + describe_space_weather(space_weather) +
                   (history ? ", 3-hourly Ap history" : ", daily Ap"));
    }
    case atmosphere_kind::jb2008:
      // JB2008 reads its own indices (SOLFSMY.TXT and DTCFILE.TXT, or constant), not the CSSI source.
      return f(make_jb2008_atmosphere(space_weather),
               "JB2008 atmosphere (Bowman et al. 2008), " + detail::jb2008_inputs_text(space_weather));
  }
  detail::unknown_atmosphere(settings.model);
}

/// The erased model of `settings` (with_atmosphere wrapped in shared_atmosphere::of); `provider`
/// as for with_atmosphere.
shared_atmosphere make_atmosphere(const atmosphere_settings& settings, const space_weather_settings& space_weather = {},
                                  std::shared_ptr<const space_weather_provider> provider = nullptr);

}  // namespace satforge
