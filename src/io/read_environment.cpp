/// @file read_environment.cpp  The case file's `environment:`: the atmosphere, its parameters and
/// the space weather (case_reader.hpp).
#include <exception>
#include <stdexcept>

#include "case_reader.hpp"
#include "did_you_mean.hpp"
#include "satforge/analyses/analysis_registry.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"

namespace satforge::io_detail {

void case_reader::read_environment(const std::optional<yaml_value>& v) {
  environment_settings& env = m_out.environment;
  atmosphere_settings& d = env.atmosphere;
  const atmosphere_settings defaults;
  const std::string key = "environment";
  env.where = v ? v->location() : input_location{m_out.file, 0, 0, key};
  std::optional<yaml_map> m;
  if (v && !v->is_null()) {
    m = v->as_map({"atmosphere", "rho0", "h0", "scale_height", "harris_priester_exponent", "space_weather"},
                  "a map with atmosphere (exponential | simple_exponential (rho0, h0, scale_height) | us1976 | "
                  "harris_priester (harris_priester_exponent) | nrlmsise00 | jb2008) and space_weather");
  }
  if (auto a = entry(m, "atmosphere")) {
    d.model = read_choice(*a, atmosphere_kind_names);
    env.where = a->location();
  } else {
    note_default(key + ".atmosphere", std::string(to_string(d.model)));
  }
  const std::string model(to_string(d.model));
  // Each atmosphere's own parameters, and only those.
  struct parameter {
    std::string_view name;
    atmosphere_kind atmosphere;
  };
  for (const parameter& p : {parameter{"rho0", atmosphere_kind::simple_exponential},
                             parameter{"h0", atmosphere_kind::simple_exponential},
                             parameter{"scale_height", atmosphere_kind::simple_exponential},
                             parameter{"harris_priester_exponent", atmosphere_kind::harris_priester}}) {
    if (auto given = entry(m, p.name); given && d.model != p.atmosphere) {
      given->fail("value '" + given->written() + "' is given for atmosphere " + model,
                  std::string(p.name) + " only with atmosphere: " + std::string(to_string(p.atmosphere)));
    }
  }
  const bool uses_space_weather = atmosphere_uses_space_weather(d.model);
  if (auto w = entry(m, "space_weather")) {
    if (!uses_space_weather && !m_space_weather_analysis && d.model != atmosphere_kind::jb2008) {
      std::vector<std::string_view> users;  // the models that read indices
      for (const auto& [kind, name] : atmosphere_kind_names.entries) {
        if (atmosphere_uses_space_weather(kind)) users.push_back(name);
      }
      w->fail("value '" + w->written() + "' is given for atmosphere " + model + ", which uses no space weather",
              "space_weather only with atmosphere: " + io_detail::join_names(users) + ", or with an analysis that " +
                  "reads it: " + analyses_where(&analysis_info::reads_f107_ap) +
                  (w->node().IsMap() && w->node()["jb2008"] ? "; {jb2008: ...} only with atmosphere: jb2008" : ""));
    }
    read_space_weather(*w);
    if (d.model == atmosphere_kind::jb2008 && env.space_weather.kind != space_weather_settings::source::jb2008 &&
        !m_space_weather_analysis) {
      w->fail("value '" + w->written() + "' is a CSSI source (F10.7, Ap) given for atmosphere jb2008, which reads "
              "SOLFSMY.TXT and DTCFILE.TXT", std::string(jb2008_space_weather_expected));
    }
  } else if (uses_space_weather) {
    note_default(key + ".space_weather", "default (data/space_weather/SW-All.csv, no fallback to predictions)");
  } else if (d.model == atmosphere_kind::jb2008) {
    note_default(key + ".space_weather", m_space_weather_analysis
                                             ? "default (data/space_weather/SW-All.csv for the analyses; JB2008 "
                                               "reads data/space_weather/SOLFSMY.TXT and DTCFILE.TXT)"
                                             : "{jb2008: default} (data/space_weather/SOLFSMY.TXT and DTCFILE.TXT)");
  }
  if (d.model == atmosphere_kind::harris_priester) {
    d.harris_priester_exponent = optional_quantity(m, key, "harris_priester_exponent", dimension::dimensionless, "", defaults.harris_priester_exponent);
    return;
  }
  if (d.model != atmosphere_kind::simple_exponential) return;
  const std::string needed = " for atmosphere simple_exponential, e.g. ";
  d.rho0 = read_density(m->require("rho0", "a density > 0" + needed + "3.614e-13 kg/m^3"));
  d.h0 = m->require("h0", "a height >= 0" + needed + "700 km")
             .as_quantity(dimension::length, length_unit);
  d.scale_height = m->require("scale_height", "a length > 0" + needed + "88.667 km")
                       .as_quantity(dimension::length, length_unit);
}

void case_reader::read_scenario_space_weather(const yaml_value& form) {
  space_weather_settings& w = m_out.environment.space_weather;
  w.kind = space_weather_settings::source::scenario;
  solar_activity_scenario_settings& s = w.scenario;
  const std::string key = form.key();
  bool file_given = false;
  if (!form.node().IsMap()) {
    s.extension = read_choice(form, solar_activity_extension_names);
  } else {
    const yaml_map m = form.as_map({"extension", "percentile", "phase_shift", "file", "monthly_predictions"},
                                   "a map {extension: percentile | repeat_cycles, percentile: 50, phase_shift: 0 years, "
                                   "file: default, monthly_predictions: true}");
    if (auto e = m.find("extension")) s.extension = read_choice(*e, solar_activity_extension_names);
    if (auto p = m.find("percentile")) {
      if (s.extension != solar_activity_extension::percentile) {
        p->fail("value '" + p->written() + "' is given with extension repeat_cycles", "percentile only with extension percentile");
      }
      s.percentile = p->as_quantity(dimension::dimensionless, "");
    }
    if (auto shift = m.find("phase_shift")) {
      if (s.extension != solar_activity_extension::repeat_cycles) {
        shift->fail("value '" + shift->written() + "' is given with extension percentile",
                    "phase_shift only with extension repeat_cycles");
      }
      s.phase_shift_years = shift->as_quantity(dimension::time, "yr") / constants::julian_year;
    }
    if (auto file = m.find("file")) {
      w.file = data_file(file->as_nonempty_text("default or the path of a space-weather file"));
      file_given = true;
    }
    s.use_monthly_predictions = optional_bool(m, key, "monthly_predictions", s.use_monthly_predictions);
  }
  if (!file_given) note_default(key + ".file", "default (data/space_weather/SW-All.csv)");
}

void case_reader::read_space_weather(const yaml_value& v) {
  space_weather_settings& w = m_out.environment.space_weather;
  using source = space_weather_settings::source;
  const std::string expected =
      "default, the path of a space-weather file (SW-All.csv or SpaceWeather-All v1.2 text), {file: <path>, "
      "fallback_to_predictions: true, predicted_ap: 15}, {constant: {f107: 150, f107a: 150, ap: 15}} or "
      "{monthly_f107: {2005: [12 values], ...}, ap: 15}, {scenario: percentile | repeat_cycles | {extension, "
      "percentile, phase_shift, file, monthly_predictions}}, or for atmosphere jb2008 " +
      std::string(jb2008_space_weather_expected);
  if (!v.node().IsMap()) {
    w.kind = source::file;
    w.file = data_file(v.as_nonempty_text(expected));
    return;
  }
  const yaml_map m = v.as_map({"file", "fallback_to_predictions", "predicted_ap", "constant", "monthly_f107", "ap",
                               "jb2008", "scenario"},
                              expected);
  std::optional<yaml_value> form;
  source kind = source::file;
  for (const auto& [k, name] : space_weather_source_names.entries) {
    if (auto given = m.find(name)) {
      if (form) given->fail("a second space-weather source (" + form->key() + " is given at " + form->position() + ")", expected);
      form = given;
      kind = k;
    }
  }
  if (!form) v.fail("no space-weather source is given", expected);
  const std::string name(space_weather_source_names.to_string(kind));
  // Keys that belong to one form only.
  struct option {
    std::string_view name;
    source form;
  };
  for (const option& o : {option{"fallback_to_predictions", source::file}, option{"predicted_ap", source::file},
                          option{"ap", source::monthly_table}}) {
    if (auto given = m.find(o.name); given && kind != o.form) {
      given->fail("value '" + given->written() + "' is given with " + name,
                  std::string(o.name) + " only with " + std::string(space_weather_source_names.to_string(o.form)));
    }
  }
  const std::string key = v.key();
  if (kind == source::jb2008) {
    read_jb2008_space_weather(*form);
    return;
  }
  if (kind == source::file) {
    w.kind = source::file;
    w.file = data_file(form->as_nonempty_text("default or the path of a space-weather file"));
    if (auto f = m.find("fallback_to_predictions")) {
      w.fallback_to_predictions = f->as_bool();
    } else {
      note_default(key + ".fallback_to_predictions", "false");
    }
    if (auto ap = m.find("predicted_ap")) {
      if (!w.fallback_to_predictions) {
        ap->fail("value '" + ap->written() + "' is given without the fallback to predictions",
                 "predicted_ap only with fallback_to_predictions: true");
      }
      w.predicted_ap = ap->as_quantity(dimension::dimensionless, "");
    }
    return;
  }
  if (kind == source::scenario) {
    read_scenario_space_weather(*form);
    return;
  }
  if (kind == source::constant) {
    w.kind = source::constant;
    const yaml_map c = form->as_map({"f107", "f107a", "ap"}, "a map {f107: 150, f107a: 150, ap: 15}");
    const space_weather_settings defaults;
    const std::optional<yaml_map> cm = c;
    w.f107 = optional_quantity(cm, form->key(), "f107", dimension::dimensionless, "", defaults.f107, "sfu");
    w.f107a = optional_quantity(cm, form->key(), "f107a", dimension::dimensionless, "", defaults.f107a, "sfu");
    w.ap = optional_quantity(cm, form->key(), "ap", dimension::dimensionless, "", defaults.ap);
    return;
  }
  w.kind = source::monthly_table;
  const yaml_map years = form->as_any_map("a map of years to 12 monthly mean F10.7 values, e.g. {2005: [102, 97, ...]}");
  if (years.entries().empty()) form->fail("value '" + form->written() + "' has no years", "at least one year of 12 values");
  int previous = 0;
  for (std::size_t i = 0; i < years.entries().size(); ++i) {
    const yaml_value& row = years.entries()[i];
    const std::string& year_text = years.name(i);
    int year = 0;
    try {
      std::size_t used = 0;
      year = std::stoi(year_text, &used);
      if (used != year_text.size()) throw std::invalid_argument(year_text);
    } catch (const std::exception&) {
      row.fail("year '" + year_text + "' is not a year", "an integer year, e.g. 2005");
    }
    if (i > 0 && year != previous + 1) {
      row.fail("year " + year_text + " does not follow " + std::to_string(previous), "consecutive years in order");
    }
    previous = year;
    const std::vector<yaml_value> values = row.as_list("a list of 12 monthly mean F10.7 values [sfu], January first");
    if (values.size() != 12) {
      row.fail("value '" + row.written() + "' has " + std::to_string(values.size()) + " values",
               "12 monthly mean F10.7 values [sfu], January first");
    }
    std::array<double, 12> f107{};
    for (std::size_t k = 0; k < 12; ++k) f107[k] = values[k].as_quantity(dimension::dimensionless, "");
    w.monthly_f107[year] = f107;
  }
  w.ap = optional_quantity(m, key, "ap", dimension::dimensionless, "",
                           space_weather_settings{}.ap);
}

void case_reader::read_jb2008_space_weather(const yaml_value& v) {
  space_weather_settings& w = m_out.environment.space_weather;
  const atmosphere_kind model = m_out.environment.atmosphere.model;
  const std::string expected(jb2008_space_weather_expected);
  if (model != atmosphere_kind::jb2008) {
    v.fail("value '" + v.written() + "' is given for atmosphere " + std::string(to_string(model)),
           "space_weather: {jb2008: ...} only with atmosphere: jb2008");
  }
  if (m_space_weather_analysis) {
    v.fail("value '" + v.written() + "' is given with an analysis that reads F10.7 and Ap from space_weather (" +
               analyses_where(&analysis_info::reads_f107_ap) + ")",
           "a CSSI source (default, a file, {constant: {f107, f107a, ap}} or {monthly_f107: ...}); JB2008 then "
           "reads the shipped SOLFSMY.TXT and DTCFILE.TXT");
  }
  w.kind = space_weather_settings::source::jb2008;
  const std::string key = v.key();
  if (!v.node().IsMap()) {
    const std::string text = v.as_nonempty_text(expected);
    if (!is_shipped_file(text)) v.fail("value '" + text + "' is not default", expected);
    return;
  }
  const yaml_map m = v.as_map({"solfsmy", "dtcfile", "constant"}, expected);
  if (auto c = m.find("constant")) {
    for (std::string_view name : {"solfsmy", "dtcfile"}) {
      if (auto f = m.find(name)) {
        f->fail("value '" + f->written() + "' is given with constant (at " + c->position() + ")",
                "either the files or constant indices");
      }
    }
    w.jb2008_constant = read_jb2008_indices(*c);
    return;
  }
  struct file {
    std::string_view name, shipped;
    std::string space_weather_settings::*path;
  };
  for (const file& f : {file{"solfsmy", "SOLFSMY.TXT", &space_weather_settings::jb2008_solfsmy},
                        file{"dtcfile", "DTCFILE.TXT", &space_weather_settings::jb2008_dtcfile}}) {
    if (auto given = m.find(f.name)) {
      w.*f.path = data_file(given->as_nonempty_text("default or the path of a " + std::string(f.shipped) + " file"));
    } else {
      w.*f.path = shipped_file_word;
      note_default(key + "." + std::string(f.name), "default (data/space_weather/" + std::string(f.shipped) + ")");
    }
  }
}

jb2008_indices case_reader::read_jb2008_indices(const yaml_value& v) {
  const yaml_map c = v.as_map({"f10", "f10b", "s10", "s10b", "m10", "m10b", "y10", "y10b", "dstdtc"},
                              "a map {f10: 150, s10: 140, m10: 145, y10: 130} and optionally f10b, s10b, m10b, "
                              "y10b (81-day means, default the daily value) and dstdtc (default 0 K)");
  const std::optional<yaml_map> cm = c;
  const std::string key = v.key();
  jb2008_indices x;
  struct index {
    std::string_view daily, mean, what;
    double jb2008_indices::*value, jb2008_indices::*centred;
  };
  for (const index& i : {index{"f10", "f10b", "F10.7", &jb2008_indices::f10, &jb2008_indices::f10b},
                         index{"s10", "s10b", "S10.7 (EUV 26-34 nm)", &jb2008_indices::s10, &jb2008_indices::s10b},
                         index{"m10", "m10b", "M10.7 (Mg II)", &jb2008_indices::m10, &jb2008_indices::m10b},
                         index{"y10", "y10b", "Y10.7 (X-ray and Lyman-alpha)", &jb2008_indices::y10,
                               &jb2008_indices::y10b}}) {
    x.*i.value = c.require(i.daily, std::string(i.what) + " [sfu] in (0, 1000], e.g. 150")
                     .as_quantity(dimension::dimensionless, "");
    x.*i.centred = optional_quantity(cm, key, i.mean, dimension::dimensionless, "", x.*i.value, "sfu");
  }
  x.dstdtc = optional_quantity(cm, key, "dstdtc", dimension::dimensionless, "", 0.0, "K");
  return x;
}

}  // namespace satforge::io_detail
