#include "satforge/magnetic/igrf.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "satforge/core/constants.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/frames/transforms.hpp"

namespace satforge {
namespace {

constexpr double nanotesla = 1e-9;
// Lowest accepted height below the WGS-84 ellipsoid [m] (igrf.hpp, file comment).
constexpr double lowest_height = -1000.0;
// WGS-84 semi-minor axis [m]: inside this sphere every point is below the ellipsoid.
const double wgs84_b = constants::wgs84_a * (1.0 - constants::wgs84_f);

std::string year_text(double year) {
  std::ostringstream s;
  s.precision(10);
  s << year;
  return s.str();
}

}  // namespace

double igrf_decimal_year(const epoch& t) {
  // UTC (quasi-)Julian dates count every civil day as one day, leap-second days included.
  const calendar_time c = t.to_calendar(time_scale::utc);
  const double start =
      epoch::from_calendar(c.year, 1, 1, 0, 0, 0.0, time_scale::utc).to_mjd(time_scale::utc);
  const double next =
      epoch::from_calendar(c.year + 1, 1, 1, 0, 0, 0.0, time_scale::utc).to_mjd(time_scale::utc);
  return static_cast<double>(c.year) + (t.to_mjd(time_scale::utc) - start) / (next - start);
}

// --- geomagnetic_field ------------------------------------------------------------------------

geomagnetic_field::geomagnetic_field(int degree, double reference_radius)
    : m_synthesis(degree < 1 ? 1 : degree, degree < 1 ? 1 : degree,
                  legendre_normalisation::schmidt),
      m_radius(reference_radius) {
  if (degree < 1) {
    throw invalid_input("geomagnetic_field: degree " + std::to_string(degree) +
                        ", expected >= 1");
  }
  if (!(reference_radius > 0.0) || !std::isfinite(reference_radius)) {
    throw invalid_input("geomagnetic_field: reference radius " + std::to_string(reference_radius) +
                        " m, expected a finite value > 0");
  }
}

void geomagnetic_field::set_coefficient(int n, int m, double g, double h) {
  if (n < 1 || n > degree() || m < 0 || m > n) {
    throw invalid_input("geomagnetic_field::set_coefficient: (n, m) = (" + std::to_string(n) +
                        ", " + std::to_string(m) + "), expected 1 <= n <= " +
                        std::to_string(degree()) + ", 0 <= m <= n");
  }
  m_synthesis.set_coefficient(n, m, g, m == 0 ? 0.0 : h);
}

double geomagnetic_field::g(int n, int m) const {
  if (n < 1 || n > degree() || m < 0 || m > n) {
    throw invalid_input("geomagnetic_field::g: (n, m) out of range");
  }
  return m_synthesis.c(n, m);
}

double geomagnetic_field::h(int n, int m) const {
  if (n < 1 || n > degree() || m < 0 || m > n) {
    throw invalid_input("geomagnetic_field::h: (n, m) out of range");
  }
  return m == 0 ? 0.0 : m_synthesis.s(n, m);
}

void geomagnetic_field::check_position(const vec3& r_itrf) const {
  const double r = r_itrf.norm();
  if (!std::isfinite(r)) throw domain_error("geomagnetic field: non-finite position");
  // Only points inside the equatorial radius can be below the ellipsoid; there the geodetic
  // height decides (one closed-form inversion, Vermeille 2011).
  if (r < constants::wgs84_a + lowest_height + 1.0) {
    const double height = r < wgs84_b + lowest_height ? r - wgs84_b : itrf_to_geodetic(r_itrf).height;
    if (height < lowest_height) {
      throw domain_error("geomagnetic field: position " + std::to_string(height / 1000.0) +
                         " km from the WGS-84 ellipsoid, below the Earth's surface (the model "
                         "describes the field above it; lowest accepted height -1 km)");
    }
  }
}

vec3 geomagnetic_field::field_itrf(const vec3& r_itrf) const {
  check_position(r_itrf);
  return -m_synthesis.gradient(r_itrf, m_radius * m_radius, m_radius);
}

vec3 geomagnetic_field::field_ned(const vec3& r_itrf) const {
  check_position(r_itrf);
  const vec3 b = -m_synthesis.gradient(r_itrf, m_radius * m_radius, m_radius);
  return itrf_to_ned_matrix(r_itrf) * b;
}

vec3 geomagnetic_field::field_ned(const geodetic_coordinates& geodetic) const {
  if (geodetic.height < lowest_height) {
    throw domain_error("geomagnetic field: height " + std::to_string(geodetic.height / 1000.0) +
                       " km, below the Earth's surface (lowest accepted height -1 km)");
  }
  const vec3 r_itrf = geodetic_to_itrf(geodetic);
  const vec3 b = -m_synthesis.gradient(r_itrf, m_radius * m_radius, m_radius);
  return itrf_to_ned_matrix(geodetic) * b;
}

double geomagnetic_field::potential(const vec3& r_itrf) const {
  check_position(r_itrf);
  return m_synthesis.value(r_itrf, m_radius * m_radius, m_radius);
}

magnetic_dipole geomagnetic_field::centred_dipole() const {
  return satforge::centred_dipole(g(1, 0), g(1, 1), h(1, 1), m_radius);
}

magnetic_dipole geomagnetic_field::eccentric_dipole() const {
  if (degree() < 2) throw invalid_input("geomagnetic_field::eccentric_dipole: needs degree >= 2");
  return satforge::eccentric_dipole(g(1, 0), g(1, 1), h(1, 1), g(2, 0), g(2, 1), h(2, 1),
                                    g(2, 2), h(2, 2), m_radius);
}

// --- igrf_model -------------------------------------------------------------------------------

std::size_t igrf_model::slot(int n, int m) const {
  if (n < 1 || n > m_degree || m < 0 || m > n) {
    throw invalid_input("igrf_model: (n, m) = (" + std::to_string(n) + ", " + std::to_string(m) +
                        "), expected 1 <= n <= " + std::to_string(m_degree) + ", 0 <= m <= n");
  }
  return static_cast<std::size_t>(n) * static_cast<std::size_t>(n + 1) / 2 +
         static_cast<std::size_t>(m);
}

igrf_model igrf_model::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw invalid_input(path + ": cannot open the IGRF coefficient file (.shc)");
  igrf_model model;
  int line_number = 0;
  int n_min = 0, n_max = 0, n_times = 0, spline_order = 0, n_steps = 0;
  bool have_header = false, have_times = false;
  std::vector<char> seen;
  auto fail = [&](const std::string& what) {
    throw invalid_input(path + ":" + std::to_string(line_number) + ": " + what);
  };
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream s(line);
    if (!have_header) {
      if (!(s >> n_min >> n_max >> n_times >> spline_order >> n_steps)) {
        fail("expected the header 'N_min N_max N_times spline_order N_steps'");
      }
      if (n_min < 1 || n_max < n_min || n_max > 100 || n_times < 2) {
        fail("header: degrees " + std::to_string(n_min) + ".." + std::to_string(n_max) + ", " +
             std::to_string(n_times) + " epochs; expected 1 <= N_min <= N_max <= 100, >= 2 epochs");
      }
      if (spline_order != 2) {
        fail("spline order " + std::to_string(spline_order) +
             ", only piecewise-linear files (order 2) are supported");
      }
      model.m_degree = n_max;
      const std::size_t slots = static_cast<std::size_t>(n_max + 1) * (n_max + 2) / 2;
      model.m_g.assign(slots, std::vector<double>(static_cast<std::size_t>(n_times), 0.0));
      model.m_h = model.m_g;
      seen.assign(2 * slots, 0);
      have_header = true;
      continue;
    }
    if (!have_times) {
      double year = 0.0;
      while (s >> year) model.m_years.push_back(year);
      if (static_cast<int>(model.m_years.size()) != n_times) {
        fail("expected " + std::to_string(n_times) + " epochs (decimal years), read " +
             std::to_string(model.m_years.size()));
      }
      if (!std::is_sorted(model.m_years.begin(), model.m_years.end()) ||
          std::adjacent_find(model.m_years.begin(), model.m_years.end()) != model.m_years.end()) {
        fail("the epochs must increase strictly");
      }
      have_times = true;
      continue;
    }
    int n = 0, m = 0;
    if (!(s >> n >> m)) fail("expected 'n m' and " + std::to_string(n_times) + " values");
    if (n < n_min || n > n_max || std::abs(m) > n) {
      fail("coefficient (n, m) = (" + std::to_string(n) + ", " + std::to_string(m) +
           ") outside the header's degrees");
    }
    const std::size_t k = model.slot(n, std::abs(m));
    std::vector<double>& target = m >= 0 ? model.m_g[k] : model.m_h[k];
    for (int i = 0; i < n_times; ++i) {
      double value = 0.0;
      if (!(s >> value) || !std::isfinite(value)) {
        fail("coefficient (" + std::to_string(n) + ", " + std::to_string(m) + "): value " +
             std::to_string(i + 1) + " of " + std::to_string(n_times) + " missing or not a number");
      }
      target[static_cast<std::size_t>(i)] = value * nanotesla;
    }
    char& flag = seen[2 * k + (m >= 0 ? 0 : 1)];
    if (flag) fail("coefficient (" + std::to_string(n) + ", " + std::to_string(m) + ") repeated");
    flag = 1;
  }
  if (!have_times) {
    ++line_number;
    fail("file ends before the header and the epoch line");
  }
  for (int n = n_min; n <= n_max; ++n) {
    for (int m = -n; m <= n; ++m) {
      if (!seen[2 * model.slot(n, std::abs(m)) + (m >= 0 ? 0 : 1)]) {
        throw invalid_input(path + ": coefficient (n, m) = (" + std::to_string(n) + ", " +
                            std::to_string(m) + ") missing");
      }
    }
  }
  return model;
}

igrf_model igrf_model::load_default() { return load(data_path("magnetic/IGRF14.shc")); }

double igrf_model::g(int n, int m, double year) const {
  return at_year(year).g(n, m);
}

double igrf_model::h(int n, int m, double year) const {
  return at_year(year).h(n, m);
}

geomagnetic_field igrf_model::at_year(double year) const {
  if (!std::isfinite(year) || year < first_year() || year > last_year()) {
    throw domain_error("IGRF: decimal year " + year_text(year) + " outside the model's validity " +
                       year_text(first_year()) + " to " + year_text(last_year()));
  }
  // Interval [years[i], years[i+1]] holding the year; the last one includes its end.
  const auto upper = std::upper_bound(m_years.begin(), m_years.end(), year);
  std::size_t i = static_cast<std::size_t>(upper - m_years.begin());
  i = i == 0 ? 0 : i - 1;
  if (i + 1 >= m_years.size()) i = m_years.size() - 2;
  const double w = (year - m_years[i]) / (m_years[i + 1] - m_years[i]);
  geomagnetic_field field(m_degree);
  for (int n = 1; n <= m_degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      const std::size_t k = slot(n, m);
      const double g = m_g[k][i] + w * (m_g[k][i + 1] - m_g[k][i]);
      const double h = m_h[k][i] + w * (m_h[k][i + 1] - m_h[k][i]);
      field.set_coefficient(n, m, g, h);
    }
  }
  return field;
}

vec3 igrf_model::field_itrf(const vec3& r_itrf, const epoch& t) const {
  return at(t).field_itrf(r_itrf);
}

vec3 igrf_model::field_ned(const vec3& r_itrf, const epoch& t) const {
  return at(t).field_ned(r_itrf);
}

vec3 igrf_model::field_ned(const geodetic_coordinates& geodetic, const epoch& t) const {
  return at(t).field_ned(geodetic);
}

vec3 igrf_model::field_gcrf(const vec3& r_gcrf, const epoch& t, const eop_values& eop) const {
  const mat3 m = gcrf_to_itrf_matrix(t, eop);
  return m.transpose() * at(t).field_itrf(m * r_gcrf);
}

}  // namespace satforge
