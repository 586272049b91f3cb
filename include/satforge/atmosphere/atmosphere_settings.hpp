#pragma once
/// @file atmosphere_settings.hpp  Plain settings of an atmosphere model and of its space-weather
/// source, built by the case loader (the case's `environment:` section), Python or C++, and
/// turned into live models by the atmosphere factory (atmosphere_factory.hpp). SI units.
#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "satforge/atmosphere/jb2008_indices.hpp"
#include "satforge/atmosphere/solar_activity_settings.hpp"
#include "satforge/core/name_table.hpp"

namespace satforge {

/// Every atmosphere the factory builds (atmosphere_settings::model; with_atmosphere in
/// atmosphere_factory.hpp has one branch per model).
enum class atmosphere_kind {
  exponential,         ///< Vallado Table 8-4
  simple_exponential,  ///< rho0, h0, scale_height
  us1976,              ///< US Standard Atmosphere 1976
  harris_priester,     ///< Montenbruck & Gill Table 3.8
  nrlmsise00,          ///< NRLMSISE-00 with the CSSI space weather
  jb2008,              ///< JB2008 with its own indices
};

/// The one name table of atmosphere_kind (environment.atmosphere, Python's model names).
inline constexpr name_table<atmosphere_kind, 6> atmosphere_kind_names{
    {{{atmosphere_kind::exponential, "exponential"},
      {atmosphere_kind::simple_exponential, "simple_exponential"},
      {atmosphere_kind::us1976, "us1976"},
      {atmosphere_kind::harris_priester, "harris_priester"},
      {atmosphere_kind::nrlmsise00, "nrlmsise00"},
      {atmosphere_kind::jb2008, "jb2008"}}},
    "a known atmosphere"};

/// "exponential", "simple_exponential", "us1976", "harris_priester", "nrlmsise00" or "jb2008".
inline std::string_view to_string(atmosphere_kind kind) { return atmosphere_kind_names.to_string(kind); }

/// The word that names a shipped data file in place of a path (space_weather_settings::file,
/// jb2008_solfsmy, jb2008_dtcfile).
inline constexpr std::string_view shipped_file_word = "default";
/// Whether `path` is shipped_file_word: the shipped file.
inline bool is_shipped_file(std::string_view path) { return path == shipped_file_word; }

/// Where the daily solar and geomagnetic indices come from (space_weather.hpp).
struct space_weather_settings {
  enum class source {
    file,           ///< a CelesTrak/CSSI file (space_weather_file)
    constant,       ///< the same indices every day (constant_space_weather)
    monthly_table,  ///< monthly mean F10.7 per year and a constant Ap (monthly_f107_table)
    /// JB2008's own indices (atmosphere "jb2008" only): SOLFSMY.TXT and DTCFILE.TXT files or
    /// constant jb2008_indices; not a space_weather_provider (make_space_weather rejects it).
    /// With the other kinds "jb2008" reads the shipped files.
    jb2008,
    /// A CelesTrak/CSSI file (`file`) with a solar-activity scenario past its predictions
    /// (solar_activity_scenario.hpp: the percentile cycle or the record's cycles replayed): for
    /// lifetimes of decades.
    scenario,
  };
  source kind = source::file;

  /// source::file and source::scenario: "default" (the shipped data/space_weather/SW-All.csv) or
  /// the path of a SW-All.csv or SpaceWeather-All v1.2 text file (recognised from its first line).
  std::string file = "default";
  /// source::scenario: what follows the file's predictions.
  solar_activity_scenario_settings scenario;
  /// source::file: past the file's daily rows use its monthly predictions (see
  /// space_weather_file_options); false: such a date is an error naming it and the file.
  bool fallback_to_predictions = false;
  /// source::file with the fallback: Ap [-] for predicted monthly rows without one (SW-All.csv
  /// leaves it blank); NaN: such a row is an error.
  double predicted_ap = std::numeric_limits<double>::quiet_NaN();

  /// source::constant: F10.7 of the previous day and the 81-day centred mean [sfu], daily Ap [-].
  double f107 = 150.0;
  double f107a = 150.0;
  /// source::constant: daily Ap [-]; source::monthly_table: the constant Ap [-] of the table.
  double ap = 15.0;

  /// source::monthly_table: 12 monthly mean F10.7 values [sfu] per year, consecutive years.
  std::map<int, std::array<double, 12>> monthly_f107;

  /// source::jb2008: "default" (the shipped data/space_weather/SOLFSMY.TXT, DTCFILE.TXT) or the
  /// path of a SOLFSMY.TXT (daily F10, S10, M10, Y10 and 81-day means) and of a DTCFILE.TXT
  /// (hourly dTc), read by jb2008_atmosphere::load.
  std::string jb2008_solfsmy = "default";
  std::string jb2008_dtcfile = "default";
  /// source::jb2008: constant JB2008 indices [sfu, K] in place of the files (the files are then
  /// not read); checked as jb2008_evaluate checks them.
  std::optional<jb2008_indices> jb2008_constant;
};

/// The one name table of the space-weather sources, as a case's environment.space_weather map
/// names them ({file: ...}, {constant: ...}, {monthly_f107: ...}, {jb2008: ...}, {scenario: ...}).
inline constexpr name_table<space_weather_settings::source, 5> space_weather_source_names{
    {{{space_weather_settings::source::file, "file"},
      {space_weather_settings::source::constant, "constant"},
      {space_weather_settings::source::monthly_table, "monthly_f107"},
      {space_weather_settings::source::jb2008, "jb2008"},
      {space_weather_settings::source::scenario, "scenario"}}},
    "a space-weather source"};

/// Which atmosphere model and its own parameters.
struct atmosphere_settings {
  /// The model (atmosphere_factory.hpp): exponential (Vallado Table 8-4), simple_exponential
  /// (rho0, h0, scale_height), us1976, harris_priester (Montenbruck & Gill Table 3.8, exponent
  /// below), nrlmsise00 (GTD7D density, indices from the space weather source) or jb2008 (JB2008,
  /// indices from the shipped SOLFSMY.TXT and DTCFILE.TXT, or from
  /// space_weather_settings::source::jb2008: other files or constant indices).
  atmosphere_kind model = atmosphere_kind::exponential;
  double rho0 = 0.0;          ///< [kg/m^3] (simple_exponential)
  double h0 = 0.0;            ///< [m] (simple_exponential)
  double scale_height = 0.0;  ///< [m] (simple_exponential)
  /// Cosine exponent n of cos^n(psi/2) (harris_priester), > 0: M&G recommend 2 for low
  /// inclinations, 6 for polar orbits; default 4 (Orekit's default).
  double harris_priester_exponent = 4.0;
};

}  // namespace satforge
