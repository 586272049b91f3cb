/// @file eop.cpp  EOP file readers (CelesTrak CSV, IERS finals2000A) and interpolation.
#include "satforge/time/eop.hpp"

#include <erfa.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string_view>

#include "satforge/core/constants.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"

namespace satforge {
namespace {

constexpr double milli = 1e-3;

/// TAI - UTC [s] at 0h UTC of a whole MJD (ERFA's leap-second table, as epoch uses).
double tai_minus_utc_at_mjd(double mjd) {
  int y = 0, m = 0, d = 0;
  double fd = 0.0;
  if (eraJd2cal(constants::mjd_offset, std::floor(mjd), &y, &m, &d, &fd) != 0) {
    throw invalid_input("EOP: MJD " + std::to_string(mjd) + " outside ERFA's calendar range");
  }
  double dat = 0.0;
  if (eraDat(y, m, d, mjd - std::floor(mjd), &dat) < 0) {
    throw invalid_input("EOP: no TAI-UTC for MJD " + std::to_string(mjd));
  }
  return dat;
}

std::string where(const std::string& path, std::size_t line) {
  return path + ":" + std::to_string(line);
}

/// Parses a whole field as a double; throws invalid_input naming the file, line and column.
double parse_number(std::string_view field, const std::string& path, std::size_t line,
                    const char* column) {
  std::string s(field);
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  char* end = nullptr;
  errno = 0;
  const double v = s.empty() ? 0.0 : std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
    throw invalid_input("EOP file " + where(path, line) + ": column " + column + ": '" + s +
                        "' is not a number");
  }
  return v;
}

bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

eop_table::row make_row(double mjd, double ut1_minus_utc, double lod, double x, double y,
                        double dx, double dy) {
  eop_table::row r;
  r.mjd_utc = mjd;
  r.ut1_minus_tai = ut1_minus_utc - tai_minus_utc_at_mjd(mjd);
  r.lod = lod;
  r.x_pole = x;
  r.y_pole = y;
  r.dx = dx;
  r.dy = dy;
  return r;
}

/// CelesTrak EOP-All.csv: columns located by their header names.
std::vector<eop_table::row> read_celestrak(std::ifstream& in, const std::string& header,
                                           const std::string& path) {
  const auto names = split_csv(header);
  auto column = [&](std::string_view name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      std::string_view n = names[i];
      while (!n.empty() && (n.back() == '\r' || n.back() == ' ')) n.remove_suffix(1);
      if (n == name) return i;
    }
    throw invalid_input("EOP file " + path + ": CSV header lacks the column " + std::string(name) +
                        " (expected CelesTrak's DATE,MJD,X,Y,UT1-UTC,LOD,DPSI,DEPS,DX,DY,DAT,DATA_TYPE)");
  };
  const std::size_t c_mjd = column("MJD"), c_x = column("X"), c_y = column("Y"),
                    c_dut = column("UT1-UTC"), c_lod = column("LOD"), c_dx = column("DX"),
                    c_dy = column("DY");
  const std::size_t needed = std::max({c_mjd, c_x, c_y, c_dut, c_lod, c_dx, c_dy}) + 1;
  std::vector<eop_table::row> rows;
  std::string line;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (blank(line)) continue;
    const auto f = split_csv(line);
    if (f.size() < needed) {
      throw invalid_input("EOP file " + where(path, number) + ": expected at least " +
                          std::to_string(needed) + " comma-separated fields, found " +
                          std::to_string(f.size()));
    }
    rows.push_back(make_row(parse_number(f[c_mjd], path, number, "MJD"),
                            parse_number(f[c_dut], path, number, "UT1-UTC"),
                            parse_number(f[c_lod], path, number, "LOD"),
                            parse_number(f[c_x], path, number, "X") * arcsec,
                            parse_number(f[c_y], path, number, "Y") * arcsec,
                            parse_number(f[c_dx], path, number, "DX") * arcsec,
                            parse_number(f[c_dy], path, number, "DY") * arcsec));
  }
  return rows;
}

/// A fixed-width field by 1-based inclusive byte columns (empty when the line is shorter).
std::string_view field(const std::string& line, std::size_t first, std::size_t last) {
  if (line.size() < first) return {};
  return std::string_view(line).substr(first - 1, std::min(last, line.size()) - first + 1);
}

/// IERS finals2000A (Bulletin A columns; readme.finals2000A).
std::vector<eop_table::row> read_finals(std::ifstream& in, std::string first_line, const std::string& path) {
  std::vector<eop_table::row> rows;
  std::string line = std::move(first_line);
  std::size_t number = 1;
  do {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (blank(line)) continue;
    const auto ut1 = field(line, 59, 68);
    if (blank(ut1)) break;  // past the predictions
    const double mjd = parse_number(field(line, 8, 15), path, number, "MJD (bytes 8-15)");
    const double x = parse_number(field(line, 19, 27), path, number, "PM-x (bytes 19-27)");
    const double y = parse_number(field(line, 38, 46), path, number, "PM-y (bytes 38-46)");
    const double dut = parse_number(ut1, path, number, "UT1-UTC (bytes 59-68)");
    const auto lod_f = field(line, 80, 86), dx_f = field(line, 98, 106), dy_f = field(line, 117, 125);
    const double lod = blank(lod_f) ? 0.0 : parse_number(lod_f, path, number, "LOD (bytes 80-86)");
    const double dx = blank(dx_f) ? 0.0 : parse_number(dx_f, path, number, "dX (bytes 98-106)");
    const double dy = blank(dy_f) ? 0.0 : parse_number(dy_f, path, number, "dY (bytes 117-125)");
    rows.push_back(make_row(mjd, dut, lod * milli, x * arcsec, y * arcsec, dx * milli * arcsec,
                            dy * milli * arcsec));
  } while ((++number, std::getline(in, line)));
  return rows;
}

/// True when a line looks like a finals2000A record (YYMMDD, blank, MJD with 2 decimals).
bool looks_like_finals(const std::string& line) {
  if (line.size() < 68) return false;
  for (std::size_t i = 0; i < 6; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(line[i])) && line[i] != ' ') return false;
  }
  return line[6] == ' ' && line[12] == '.';
}

std::string utc_text_of_mjd(double mjd) {
  return epoch::from_mjd(mjd, time_scale::utc).to_iso8601(time_scale::utc, 0);
}

}  // namespace

eop_table::eop_table(std::vector<row> rows, std::string source)
    : m_rows(std::move(rows)), m_source(std::move(source)) {
  for (std::size_t i = 1; i < m_rows.size(); ++i) {
    if (!(m_rows[i].mjd_utc > m_rows[i - 1].mjd_utc)) {
      throw invalid_input("EOP table " + (m_source.empty() ? std::string("<memory>") : m_source) +
                          ": MJD must increase strictly (row " + std::to_string(i + 1) + ": " +
                          std::to_string(m_rows[i].mjd_utc) + " after " +
                          std::to_string(m_rows[i - 1].mjd_utc) + ")");
    }
  }
}

eop_table eop_table::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw invalid_input("EOP file " + path + ": cannot be opened");
  std::string first;
  if (!std::getline(in, first)) throw invalid_input("EOP file " + path + ": is empty");
  std::vector<row> rows;
  if (first.rfind("DATE,MJD", 0) == 0) {
    rows = read_celestrak(in, first, path);
  } else if (looks_like_finals(first)) {
    rows = read_finals(in, first, path);
  } else {
    throw invalid_input("EOP file " + path +
                        ": unknown format (expected a CelesTrak EOP CSV with header DATE,MJD,... "
                        "or an IERS finals2000A file)");
  }
  if (rows.empty()) throw invalid_input("EOP file " + path + ": holds no EOP rows");
  return eop_table(std::move(rows), path);
}

eop_table eop_table::load_default() { return load(data_path("eop/EOP-All.csv")); }

eop_settings eop_settings::parse(std::string_view text) {
  if (text.empty()) throw invalid_input("EOP: value '' is empty: expected default, none or the path of an EOP file");
  if (const auto source = eop_source_names.find(text)) return {*source, {}};
  return {eop_source::file, std::string(text)};
}

std::string eop_settings::text() const { return source == eop_source::file ? file : std::string(eop_source_names.to_string(source)); }

eop_table eop_settings::load() const {
  switch (source) {
    case eop_source::none: return {};
    case eop_source::shipped: return eop_table::load_default();
    case eop_source::file: break;
  }
  return eop_table::load(file);
}

double eop_table::first_mjd() const {
  if (m_rows.empty()) throw invalid_input("EOP table is empty: it has no first MJD");
  return m_rows.front().mjd_utc;
}

double eop_table::last_mjd() const {
  if (m_rows.empty()) throw invalid_input("EOP table is empty: it has no last MJD");
  return m_rows.back().mjd_utc;
}

eop_values eop_table::at(const epoch& t) const {
  if (m_rows.empty()) return {};
  const double mjd = t.to_mjd(time_scale::utc);
  if (!(mjd >= m_rows.front().mjd_utc && mjd <= m_rows.back().mjd_utc)) {
    char range[64];
    std::snprintf(range, sizeof range, "MJD %.2f to %.2f", m_rows.front().mjd_utc, m_rows.back().mjd_utc);
    throw invalid_input("EOP table " + (m_source.empty() ? std::string("<memory>") : m_source) +
                        " has no values for " + t.to_iso8601(time_scale::utc, 3) + ": it covers " +
                        utc_text_of_mjd(m_rows.front().mjd_utc) + " to " +
                        utc_text_of_mjd(m_rows.back().mjd_utc) + " (" + range + ")");
  }
  auto hi = std::upper_bound(m_rows.begin(), m_rows.end(), mjd,
                             [](double v, const row& r) { return v < r.mjd_utc; });
  if (hi == m_rows.end()) --hi;  // mjd == last row
  const auto lo = hi == m_rows.begin() ? hi : hi - 1;
  const double span = hi->mjd_utc - lo->mjd_utc;
  const double w = span > 0.0 ? (mjd - lo->mjd_utc) / span : 0.0;
  auto lerp = [w](double a, double b) { return a + w * (b - a); };
  eop_values v;
  v.ut1_minus_utc = lerp(lo->ut1_minus_tai, hi->ut1_minus_tai) + t.tai_minus_utc();
  v.lod = lerp(lo->lod, hi->lod);
  v.x_pole = lerp(lo->x_pole, hi->x_pole);
  v.y_pole = lerp(lo->y_pole, hi->y_pole);
  v.dx = lerp(lo->dx, hi->dx);
  v.dy = lerp(lo->dy, hi->dy);
  return v;
}

}  // namespace satforge
