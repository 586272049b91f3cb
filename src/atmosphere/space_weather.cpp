/// @file space_weather.cpp  CSSI/CelesTrak space-weather readers (space_weather_table.hpp),
/// providers (space_weather.hpp) and the NRLMSISE-00 index assembly (nrlmsise00_indices.hpp).
#include "satforge/atmosphere/nrlmsise00_indices.hpp"
#include "satforge/atmosphere/space_weather.hpp"
#include "satforge/atmosphere/space_weather_table.hpp"

#include <erfa.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string_view>
#include <utility>

#include "satforge/core/constants.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

int mjd_of(int year, int month, int day) {
  double jd0 = 0.0, mjd = 0.0;
  if (eraCal2jd(year, month, day, &jd0, &mjd) != 0) {
    throw invalid_input("space weather: invalid date " + std::to_string(year) + "-" +
                        std::to_string(month) + "-" + std::to_string(day));
  }
  return static_cast<int>(mjd);
}

/// The UTC calendar date of an MJD, YYYY-MM-DD (for messages).
std::string date_of(int mjd) {
  return epoch::from_mjd(static_cast<double>(mjd), time_scale::utc).to_iso8601(time_scale::utc, 0).substr(0, 10);
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

/// A field as a number; blank -> NaN; anything else unparsable throws naming file:line, column.
double number(std::string_view field, const std::string& where, const char* column) {
  const std::string s = trim(field);
  if (s.empty()) return nan;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
    throw invalid_input("space weather file " + where + ": column " + column + ": '" + s +
                        "' is not a number");
  }
  return v;
}

int integer(std::string_view field, const std::string& where, const char* column) {
  const double v = number(field, where, column);
  if (std::isnan(v) || v != std::floor(v)) {
    throw invalid_input("space weather file " + where + ": column " + column +
                        ": expected an integer, got '" + trim(field) + "'");
  }
  return static_cast<int>(v);
}

std::string_view columns(std::string_view line, std::size_t first, std::size_t width) {
  if (first >= line.size()) return {};
  return line.substr(first, width);
}

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos
                                                                     : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

/// SpaceWeather-All v1.2 fixed columns: FORMAT(I4,I3,I3,I5,I3,8I3,I4,8I4,I4,F4.1,I2,I4,F6.1,I2,5F6.1).
space_weather_record parse_txt_row(std::string_view line, const std::string& where,
                                   space_weather_data_type type) {
  space_weather_record r;
  r.type = type;
  r.year = integer(columns(line, 0, 4), where, "year");
  r.month = integer(columns(line, 4, 3), where, "month");
  r.day = integer(columns(line, 7, 3), where, "day");
  r.mjd = mjd_of(r.year, r.month, r.day);
  for (std::size_t i = 0; i < 8; ++i) {
    r.kp[i] = number(columns(line, 18 + 3 * i, 3), where, "Kp") / 10.0;
    r.ap[i] = number(columns(line, 46 + 4 * i, 4), where, "Ap");
  }
  r.ap_daily = number(columns(line, 78, 4), where, "Ap Avg");
  r.f107_adj = number(columns(line, 92, 6), where, "Adj F10.7");
  r.f107_adj_center81 = number(columns(line, 100, 6), where, "Adj Ctr81");
  r.f107_adj_last81 = number(columns(line, 106, 6), where, "Adj Lst81");
  r.f107_obs = number(columns(line, 112, 6), where, "Obs F10.7");
  r.f107_obs_center81 = number(columns(line, 118, 6), where, "Obs Ctr81");
  r.f107_obs_last81 = number(columns(line, 124, 6), where, "Obs Lst81");
  return r;
}

std::vector<space_weather_record> read_txt(std::istream& in, const std::string& source) {
  std::vector<space_weather_record> rows;
  std::string line;
  std::size_t n = 1;  // the DATATYPE line has been read
  bool in_section = false;
  space_weather_data_type type = space_weather_data_type::observed;
  while (std::getline(in, line)) {
    ++n;
    const std::string t = trim(line);
    if (t.rfind("BEGIN ", 0) == 0) {
      const std::string name = trim(t.substr(6));
      in_section = true;
      if (name == "OBSERVED") {
        type = space_weather_data_type::observed;
      } else if (name == "DAILY_PREDICTED") {
        type = space_weather_data_type::daily_predicted;
      } else if (name == "MONTHLY_PREDICTED") {
        type = space_weather_data_type::monthly_predicted;
      } else {
        in_section = false;  // MONTHLY_FIT and anything else: skipped
      }
      continue;
    }
    if (t.rfind("END ", 0) == 0) {
      in_section = false;
      continue;
    }
    if (!in_section || t.empty() || t[0] == '#') continue;
    rows.push_back(parse_txt_row(line, source + ":" + std::to_string(n), type));
  }
  if (rows.empty()) throw invalid_input("space weather file " + source + ": no data rows");
  return rows;
}

std::vector<space_weather_record> read_csv(std::istream& in, const std::string& header,
                                           const std::string& source) {
  const auto names = split_csv(header);
  auto col = [&](const char* name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (trim(names[i]) == name) return i;
    }
    throw invalid_input("space weather file " + source + ":1: no column " + name +
                        " in the header");
  };
  const std::size_t c_date = col("DATE"), c_type = col("F10.7_DATA_TYPE"),
                    c_ap_avg = col("AP_AVG"), c_obs = col("F10.7_OBS"), c_adj = col("F10.7_ADJ"),
                    c_oc = col("F10.7_OBS_CENTER81"), c_ol = col("F10.7_OBS_LAST81"),
                    c_ac = col("F10.7_ADJ_CENTER81"), c_al = col("F10.7_ADJ_LAST81");
  std::array<std::size_t, 8> c_kp{}, c_ap{};
  const char* kp_names[8] = {"KP1", "KP2", "KP3", "KP4", "KP5", "KP6", "KP7", "KP8"};
  const char* ap_names[8] = {"AP1", "AP2", "AP3", "AP4", "AP5", "AP6", "AP7", "AP8"};
  for (std::size_t i = 0; i < 8; ++i) {
    c_kp[i] = col(kp_names[i]);
    c_ap[i] = col(ap_names[i]);
  }
  std::vector<space_weather_record> rows;
  std::string line;
  std::size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (trim(line).empty()) continue;
    const std::string where = source + ":" + std::to_string(n);
    const auto f = split_csv(line);
    if (f.size() != names.size()) {
      throw invalid_input("space weather file " + where + ": " + std::to_string(f.size()) +
                          " fields, the header has " + std::to_string(names.size()));
    }
    space_weather_record r;
    const std::string date = trim(f[c_date]);
    if (date.size() != 10 || date[4] != '-' || date[7] != '-') {
      throw invalid_input("space weather file " + where + ": DATE '" + date +
                          "' is not YYYY-MM-DD");
    }
    r.year = integer(std::string_view(date).substr(0, 4), where, "DATE");
    r.month = integer(std::string_view(date).substr(5, 2), where, "DATE");
    r.day = integer(std::string_view(date).substr(8, 2), where, "DATE");
    r.mjd = mjd_of(r.year, r.month, r.day);
    const std::string type = trim(f[c_type]);
    if (type == "OBS" || type == "INT") {
      r.type = space_weather_data_type::observed;
    } else if (type == "PRD") {
      r.type = space_weather_data_type::daily_predicted;
    } else if (type == "PRM") {
      r.type = space_weather_data_type::monthly_predicted;
    } else {
      throw invalid_input("space weather file " + where + ": F10.7_DATA_TYPE '" + type +
                          "' (expected OBS, INT, PRD or PRM)");
    }
    for (std::size_t i = 0; i < 8; ++i) {
      r.kp[i] = number(f[c_kp[i]], where, kp_names[i]) / 10.0;
      r.ap[i] = number(f[c_ap[i]], where, ap_names[i]);
    }
    r.ap_daily = number(f[c_ap_avg], where, "AP_AVG");
    r.f107_obs = number(f[c_obs], where, "F10.7_OBS");
    r.f107_adj = number(f[c_adj], where, "F10.7_ADJ");
    r.f107_obs_center81 = number(f[c_oc], where, "F10.7_OBS_CENTER81");
    r.f107_obs_last81 = number(f[c_ol], where, "F10.7_OBS_LAST81");
    r.f107_adj_center81 = number(f[c_ac], where, "F10.7_ADJ_CENTER81");
    r.f107_adj_last81 = number(f[c_al], where, "F10.7_ADJ_LAST81");
    rows.push_back(r);
  }
  if (rows.empty()) throw invalid_input("space weather file " + source + ": no data rows");
  return rows;
}

std::string range_text(const space_weather_table& t) {
  std::string s = "daily rows " + date_of(t.daily().front().mjd) + " to " +
                  date_of(t.daily().back().mjd);
  if (!t.monthly().empty()) {
    const auto& last = t.monthly().back();
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04d-%02d", last.year, last.month);
    s += ", monthly predictions " + date_of(t.monthly().front().mjd).substr(0, 7) + " to " + buf;
  }
  return s;
}

double require(double v, int mjd, const std::string& source, const char* what) {
  if (std::isnan(v)) {
    throw invalid_input("space weather: " + std::string(what) + " of " + date_of(mjd) +
                        " is blank in " + source);
  }
  return v;
}

}  // namespace

// --- table ---------------------------------------------------------------------------------

space_weather_table::space_weather_table(std::vector<space_weather_record> records,
                                         std::string source)
    : m_source(std::move(source)) {
  for (auto& r : records) {
    if (r.type == space_weather_data_type::monthly_predicted) {
      if (!m_monthly.empty()) {
        const auto& p = m_monthly.back();
        const int ny = p.month == 12 ? p.year + 1 : p.year, nm = p.month == 12 ? 1 : p.month + 1;
        if (r.year != ny || r.month != nm) {
          throw invalid_input("space weather " + m_source + ": monthly row " + date_of(r.mjd) +
                              " does not follow " + date_of(p.mjd));
        }
      } else if (!m_daily.empty() && r.mjd <= m_daily.back().mjd) {
        throw invalid_input("space weather " + m_source + ": monthly row " + date_of(r.mjd) +
                            " is not after the last daily row " + date_of(m_daily.back().mjd));
      }
      m_monthly.push_back(r);
    } else {
      if (!m_monthly.empty()) {
        throw invalid_input("space weather " + m_source + ": daily row " + date_of(r.mjd) +
                            " after the monthly predictions");
      }
      if (!m_daily.empty() && r.mjd != m_daily.back().mjd + 1) {
        throw invalid_input("space weather " + m_source + ": daily row " + date_of(r.mjd) +
                            " does not follow " + date_of(m_daily.back().mjd) +
                            " (rows must be consecutive days)");
      }
      m_daily.push_back(r);
    }
  }
  if (m_daily.empty()) throw invalid_input("space weather " + m_source + ": no daily rows");
}

space_weather_table space_weather_table::parse(std::istream& in, const std::string& source) {
  std::string first;
  if (!std::getline(in, first)) throw invalid_input("space weather file " + source + ": empty");
  const std::string t = trim(first);
  if (t.rfind("DATATYPE CssiSpaceWeather", 0) == 0) {
    return space_weather_table(read_txt(in, source), source);
  }
  if (t.rfind("DATE,", 0) == 0) return space_weather_table(read_csv(in, t, source), source);
  throw invalid_input("space weather file " + source + ":1: neither a CSSI SpaceWeather-All "
                      "v1.2 file ('DATATYPE CssiSpaceWeather') nor a CelesTrak SW-All.csv "
                      "(header 'DATE,...'): '" + t.substr(0, 60) + "'");
}

space_weather_table space_weather_table::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw invalid_input("space weather file " + path + ": cannot be opened");
  return parse(in, path);
}

space_weather_table space_weather_table::load_default() {
  return load(data_path("space_weather/SW-All.csv"));
}

const space_weather_record* space_weather_table::find_daily(int mjd) const {
  const long i = static_cast<long>(mjd) - m_daily.front().mjd;
  if (i < 0 || i >= static_cast<long>(m_daily.size())) return nullptr;
  return &m_daily[static_cast<std::size_t>(i)];
}

const space_weather_record* space_weather_table::find_monthly(int mjd) const {
  if (m_monthly.empty()) return nullptr;
  int y = 0, m = 0, d = 0;
  double fd = 0.0;
  eraJd2cal(constants::mjd_offset, static_cast<double>(mjd), &y, &m, &d, &fd);
  const long i = (y - m_monthly.front().year) * 12L + (m - m_monthly.front().month);
  if (i < 0 || i >= static_cast<long>(m_monthly.size())) return nullptr;
  return &m_monthly[static_cast<std::size_t>(i)];
}

// --- providers -----------------------------------------------------------------------------

constant_space_weather::constant_space_weather(double f107, double f107a, double ap) {
  if (!std::isfinite(f107) || f107 <= 0.0 || !std::isfinite(f107a) || f107a <= 0.0) {
    throw invalid_input("constant space weather: F10.7 " + std::to_string(f107) + " and F10.7a " +
                        std::to_string(f107a) + " must be finite and > 0 sfu");
  }
  if (!std::isfinite(ap) || ap < 0.0) {
    throw invalid_input("constant space weather: Ap " + std::to_string(ap) +
                        " must be finite and >= 0");
  }
  m_day.f107_obs = f107;
  m_day.f107_obs_center81 = f107a;
  m_day.ap_daily = ap;
  m_day.ap.fill(ap);
}

space_weather_day constant_space_weather::day(int) const { return m_day; }

space_weather_file::space_weather_file(space_weather_table table,
                                       space_weather_file_options options)
    : m_table(std::move(table)), m_options(options) {}

space_weather_day space_weather_file::day(int mjd) const {
  const std::string& src = m_table.source();
  if (const auto* r = m_table.find_daily(mjd)) {
    space_weather_day d;
    d.type = r->type;
    d.f107_obs = require(r->f107_obs, mjd, src, "observed F10.7");
    d.f107_obs_center81 = require(r->f107_obs_center81, mjd, src, "centred 81-day F10.7");
    d.ap_daily = require(r->ap_daily, mjd, src, "daily Ap");
    for (std::size_t i = 0; i < 8; ++i) d.ap[i] = require(r->ap[i], mjd, src, "3-hour ap");
    return d;
  }
  const bool after = mjd > m_table.daily().back().mjd;
  if (after && m_options.fallback_to_predictions) {
    if (const auto* r = m_table.find_monthly(mjd)) {
      space_weather_day d;
      d.type = r->type;
      d.f107_obs = require(r->f107_obs, mjd, src, "predicted F10.7");
      d.f107_obs_center81 = require(r->f107_obs_center81, mjd, src, "predicted centred F10.7");
      double ap = r->ap_daily;
      if (std::isnan(ap)) ap = m_options.predicted_ap;
      if (std::isnan(ap)) {
        throw invalid_input("space weather: the monthly prediction for " + date_of(mjd) + " in " +
                            src + " has no Ap: set predicted_ap (space_weather_file_options)");
      }
      d.ap_daily = ap;
      d.ap.fill(ap);
      return d;
    }
  }
  throw invalid_input("space weather: " + date_of(mjd) + " is outside " + src + " (" +
                      range_text(m_table) + ")" +
                      (after && !m_options.fallback_to_predictions && !m_table.monthly().empty()
                           ? "; set fallback_to_predictions to use the file's monthly predictions"
                           : ""));
}

monthly_f107_table::monthly_f107_table(std::map<int, std::array<double, 12>> f107_by_year,
                                       double ap)
    : m_f107(std::move(f107_by_year)), m_ap(ap) {
  if (m_f107.empty()) throw invalid_input("monthly F10.7 table: no years");
  int expect = m_f107.begin()->first;
  for (const auto& [year, values] : m_f107) {
    if (year != expect) {
      throw invalid_input("monthly F10.7 table: years must be consecutive, " +
                          std::to_string(expect) + " is missing");
    }
    ++expect;
    for (std::size_t m = 0; m < 12; ++m) {
      if (!std::isfinite(values[m]) || values[m] <= 0.0) {
        throw invalid_input("monthly F10.7 table: " + std::to_string(year) + " month " +
                            std::to_string(m + 1) + ": F10.7 " + std::to_string(values[m]) +
                            " must be finite and > 0 sfu");
      }
    }
  }
  if (!std::isfinite(ap) || ap < 0.0) {
    throw invalid_input("monthly F10.7 table: Ap " + std::to_string(ap) +
                        " must be finite and >= 0");
  }
  m_first_mjd = mjd_of(m_f107.begin()->first, 1, 1);
  m_end_mjd = mjd_of(m_f107.rbegin()->first + 1, 1, 1);
}

double monthly_f107_table::f107_of_day(int mjd) const {
  if (mjd < m_first_mjd) return m_f107.begin()->second[0];
  if (mjd >= m_end_mjd) return m_f107.rbegin()->second[11];
  int y = 0, m = 0, d = 0;
  double fd = 0.0;
  eraJd2cal(constants::mjd_offset, static_cast<double>(mjd), &y, &m, &d, &fd);
  return m_f107.at(y)[static_cast<std::size_t>(m - 1)];
}

space_weather_day monthly_f107_table::day(int mjd) const {
  if (mjd < m_first_mjd - edge_days || mjd >= m_end_mjd + edge_days) {
    throw invalid_input("monthly F10.7 table: " + date_of(mjd) + " is outside the table (" +
                        std::to_string(m_f107.begin()->first) + " to " +
                        std::to_string(m_f107.rbegin()->first) + ", held " +
                        std::to_string(edge_days) + " days beyond each end)");
  }
  space_weather_day d;
  d.f107_obs = f107_of_day(mjd);
  double sum = 0.0;
  for (int k = -40; k <= 40; ++k) sum += f107_of_day(mjd + k);
  d.f107_obs_center81 = sum / 81.0;
  d.ap_daily = m_ap;
  d.ap.fill(m_ap);
  return d;
}

// --- NRLMSISE-00 inputs --------------------------------------------------------------------

int utc_day_mjd(const epoch& t) {
  const calendar_time c = t.to_calendar(time_scale::utc);
  return mjd_of(c.year, c.month, c.day);
}

nrlmsise00_indices nrlmsise00_indices_at(const space_weather_provider& provider, const epoch& t) {
  const calendar_time c = t.to_calendar(time_scale::utc);
  const int mjd = mjd_of(c.year, c.month, c.day);
  // The 3-hour interval of the instant (a leap second 23:59:60 stays in the last interval).
  const int interval = std::min(7, c.hour / 3);

  // Days mjd-3 .. mjd cover the 20 intervals the history reaches (57 h before + the current).
  std::array<space_weather_day, 4> days;
  try {
    for (int k = 0; k < 4; ++k) days[static_cast<std::size_t>(k)] = provider.day(mjd - 3 + k);
  } catch (const invalid_input& e) {
    throw invalid_input("NRLMSISE-00 indices at " + t.to_iso8601(time_scale::utc, 0) +
                        " (F10.7 of the day before, Ap history 3 days back): " + e.what());
  }
  const space_weather_day& today = days[3];
  auto ap_back = [&](int steps) {  // ap of the interval `steps` 3-hour intervals before
    const int linear = 3 * 8 + interval - steps;  // index into the 4 days, 8 per day
    return days[static_cast<std::size_t>(linear / 8)].ap[static_cast<std::size_t>(linear % 8)];
  };

  nrlmsise00_indices out;
  out.f107 = days[2].f107_obs;  // the previous UTC day
  out.f107a = today.f107_obs_center81;
  out.ap = today.ap_daily;
  out.ap_history[0] = today.ap_daily;
  for (int j = 0; j < 4; ++j) out.ap_history[static_cast<std::size_t>(1 + j)] = ap_back(j);
  double s12 = 0.0, s36 = 0.0;
  for (int j = 4; j < 12; ++j) s12 += ap_back(j);
  for (int j = 12; j < 20; ++j) s36 += ap_back(j);
  out.ap_history[5] = s12 / 8.0;
  out.ap_history[6] = s36 / 8.0;
  return out;
}

nrlmsise00_conditions nrlmsise00_conditions_at(const space_weather_provider& provider,
                                               const epoch& t) {
  const nrlmsise00_indices idx = nrlmsise00_indices_at(provider, t);
  nrlmsise00_conditions c;
  c.day_of_year = nrlmsise00_time_of(t).day_of_year;
  c.f107 = idx.f107;
  c.f107a = idx.f107a;
  c.ap = idx.ap;
  c.ap_history = idx.ap_history;
  c.use_ap_history = true;
  return c;
}

}  // namespace satforge
