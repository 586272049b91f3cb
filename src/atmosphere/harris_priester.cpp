/// @file harris_priester.cpp  The modified Harris-Priester atmosphere (harris_priester.hpp).
#include "satforge/atmosphere/harris_priester.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include "satforge/bodies/analytic_ephemeris.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/frames/geodetic.hpp"

namespace satforge {
namespace {

// Right-ascension lag of the bulge apex behind the Sun: 30 deg (M&G sec. 3.5.2).
constexpr double bulge_lag = 30.0 * deg;

void check_table(const std::vector<harris_priester_row>& table, const std::string& where) {
  if (table.size() < 2) throw invalid_input(where + ": a Harris-Priester table needs at least 2 rows");
  for (std::size_t i = 0; i < table.size(); ++i) {
    const harris_priester_row& r = table[i];
    if (!std::isfinite(r.height) || !(r.rho_min > 0.0) || !std::isfinite(r.rho_max) || !(r.rho_max >= r.rho_min))
      throw invalid_input(where + ": row " + std::to_string(i + 1) +
                          ": expected a finite height and 0 < rho_min <= rho_max");
    if (i > 0 && !(r.height > table[i - 1].height))
      throw invalid_input(where + ": row " + std::to_string(i + 1) + ": heights must increase strictly");
  }
}

}  // namespace

double harris_priester_exponent_for_inclination(double inclination) {
  if (!std::isfinite(inclination) || inclination < 0.0 || inclination > pi)
    throw invalid_input("harris_priester_exponent_for_inclination: inclination must be in [0, pi] rad");
  const double folded = std::min(inclination, pi - inclination);
  return 2.0 + 4.0 * folded / (0.5 * pi);
}

std::string harris_priester_atmosphere::default_table_path() {
  return data_path("atmosphere/harris_priester_mg2000.csv");
}

std::vector<harris_priester_row> harris_priester_atmosphere::load_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw invalid_input("Harris-Priester table: cannot open '" + path + "'");
  std::vector<harris_priester_row> rows;
  std::string line;
  bool header_seen = false;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {  // the column names
      header_seen = true;
      continue;
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double h_km = 0.0, rho_min = 0.0, rho_max = 0.0;
    std::string extra;
    if (!(fields >> h_km >> rho_min >> rho_max) || (fields >> extra))
      throw invalid_input(path + ":" + std::to_string(line_number) +
                          ": expected 'height_km, rho_min, rho_max' (g/km^3)");
    // km -> m; g/km^3 -> kg/m^3 (1e-3 kg / 1e9 m^3)
    rows.push_back({h_km * 1000.0, rho_min * 1e-12, rho_max * 1e-12});
  }
  check_table(rows, path);
  return rows;
}

harris_priester_atmosphere::harris_priester_atmosphere(double exponent, eop_table eop)
    : harris_priester_atmosphere(load_table(default_table_path()), exponent, std::move(eop)) {}

harris_priester_atmosphere::harris_priester_atmosphere(std::vector<harris_priester_row> table, double exponent,
                                                       eop_table eop)
    : m_table(std::move(table)), m_exponent(exponent), m_orientation(std::move(eop)) {
  check_table(m_table, "harris_priester_atmosphere");
  if (!std::isfinite(exponent) || !(exponent > 0.0))
    throw invalid_input("harris_priester_atmosphere: the cosine exponent must be finite and > 0 (M&G: 2..6)");
}

void harris_priester_atmosphere::limits_at(double height, double& rho_min, double& rho_max) const {
  if (!(height >= m_table.front().height)) {
    throw domain_error("Harris-Priester: height " + std::to_string(height / 1000.0) +
                       " km is below the table's lowest " + std::to_string(m_table.front().height / 1000.0) + " km");
  }
  if (height > m_table.back().height) {
    rho_min = rho_max = 0.0;
    return;
  }
  // the row i with h_i <= h < h_(i+1); the last interval includes its top
  std::size_t i = 0;
  while (i + 2 < m_table.size() && height >= m_table[i + 1].height) ++i;
  const harris_priester_row& a = m_table[i];
  const harris_priester_row& b = m_table[i + 1];
  // rho(h) = rho(h_i) exp((h_i - h) / H), H = (h_i - h_(i+1)) / ln(rho(h_(i+1)) / rho(h_i))
  // written as rho(h_i) (rho(h_(i+1)) / rho(h_i))^((h - h_i) / (h_(i+1) - h_i)), which also
  // holds for equal densities (the 100-120 km rows have rho_min = rho_max).
  const double fraction = (height - a.height) / (b.height - a.height);
  rho_min = a.rho_min * std::pow(b.rho_min / a.rho_min, fraction);
  rho_max = a.rho_max * std::pow(b.rho_max / a.rho_max, fraction);
}

double harris_priester_atmosphere::density_at(double height, double cos_psi) const {
  double rho_min = 0.0, rho_max = 0.0;
  limits_at(height, rho_min, rho_max);
  // cos^n(psi/2) = ((1 + cos psi) / 2)^(n/2)
  const double cos2_half = std::clamp(0.5 + 0.5 * cos_psi, 0.0, 1.0);
  return rho_min + (rho_max - rho_min) * std::pow(cos2_half, 0.5 * m_exponent);
}

vec3 harris_priester_atmosphere::bulge_apex_direction(const vec3& sun) {
  const vec3 s = sun.normalized();
  const double c = std::cos(bulge_lag), sn = std::sin(bulge_lag);
  return vec3(c * s.x() - sn * s.y(), sn * s.x() + c * s.y(), s.z()).normalized();
}

double harris_priester_atmosphere::density_with_sun(const vec3& r_itrf, const vec3& sun_itrf) const {
  const double height = itrf_to_geodetic(r_itrf).height;
  const double cos_psi = bulge_apex_direction(sun_itrf).dot(r_itrf.normalized());
  return density_at(height, cos_psi);
}

double harris_priester_atmosphere::density(const epoch& t, const vec3& r_itrf) const {
  const vec3 sun_itrf = m_orientation.gcrf_to_itrf(t) * sun_position_low_precision(t);
  return density_with_sun(r_itrf, sun_itrf);
}

std::string harris_priester_atmosphere::name() const {
  std::ostringstream s;
  s << "Harris-Priester (Montenbruck & Gill Table 3.8, n = " << m_exponent << ")";
  return s.str();
}

}  // namespace satforge
