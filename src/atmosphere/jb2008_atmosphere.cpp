/// @file jb2008_atmosphere.cpp  JB2008 as a concrete atmosphere (jb2008_atmosphere.hpp).
#include "satforge/atmosphere/jb2008_atmosphere.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <utility>

#include "satforge/bodies/analytic_ephemeris.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/frames/geodetic.hpp"

namespace satforge {

std::string jb2008_atmosphere::default_solar_path() { return data_path("space_weather/SOLFSMY.TXT"); }
std::string jb2008_atmosphere::default_dtc_path() { return data_path("space_weather/DTCFILE.TXT"); }

jb2008_atmosphere jb2008_atmosphere::load_default(eop_table eop) {
  using tables = std::pair<std::shared_ptr<const jb2008_solar_table>, std::shared_ptr<const jb2008_dtc_table>>;
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::string>, tables> loaded;
  const auto key = std::make_pair(default_solar_path(), default_dtc_path());
  std::lock_guard<std::mutex> lock(mutex);
  auto it = loaded.find(key);
  if (it == loaded.end()) {
    it = loaded
             .emplace(key, tables(std::make_shared<const jb2008_solar_table>(jb2008_solar_table::load(key.first)),
                                  std::make_shared<const jb2008_dtc_table>(jb2008_dtc_table::load(key.second))))
             .first;
  }
  return jb2008_atmosphere(it->second.first, it->second.second, std::move(eop));
}

jb2008_atmosphere jb2008_atmosphere::load(const std::string& solar_path, const std::string& dtc_path, eop_table eop) {
  return jb2008_atmosphere(std::make_shared<const jb2008_solar_table>(jb2008_solar_table::load(solar_path)),
                           std::make_shared<const jb2008_dtc_table>(jb2008_dtc_table::load(dtc_path)), std::move(eop));
}

jb2008_atmosphere::jb2008_atmosphere(std::shared_ptr<const jb2008_solar_table> solar,
                                     std::shared_ptr<const jb2008_dtc_table> dtc, eop_table eop)
    : m_solar(std::move(solar)), m_dtc(std::move(dtc)), m_orientation(std::move(eop)) {
  if (!m_solar || !m_dtc) throw invalid_input("jb2008_atmosphere: the SOLFSMY and DTCFILE tables must not be null");
}

jb2008_atmosphere::jb2008_atmosphere(const jb2008_indices& constant, eop_table eop)
    : m_constant(constant), m_orientation(std::move(eop)) {
  // the model's own checks, at a valid point
  jb2008_point p;
  p.mjd = 51544.0;
  p.altitude = 400e3;
  jb2008_evaluate(p, constant);
}

jb2008_indices jb2008_atmosphere::indices_at(const epoch& t) const {
  if (m_constant) return *m_constant;
  try {
    return jb2008_indices_at(*m_solar, *m_dtc, t);
  } catch (const invalid_input& e) {
    throw invalid_input("JB2008 at " + t.to_iso8601(time_scale::utc, 0) +
                        " (F10, S10 of the day before, M10 2 days, Y10 5 days before, dTc of the hour): " + e.what());
  }
}

jb2008_point jb2008_atmosphere::point_at(const epoch& t, const vec3& r_itrf) const {
  const vec3 sun = m_orientation.gcrf_to_itrf(t) * sun_position_low_precision(t);
  const geodetic_coordinates g = itrf_to_geodetic(r_itrf);
  jb2008_point p;
  p.mjd = t.to_mjd(time_scale::utc);
  p.sun_right_ascension = std::atan2(sun.y(), sun.x());
  p.sun_declination = std::asin(sun.z() / sun.norm());
  p.longitude = g.longitude;
  p.latitude = g.latitude;
  p.altitude = g.height;
  return p;
}

jb2008_output jb2008_atmosphere::evaluate(const epoch& t, const vec3& r_itrf) const {
  return jb2008_evaluate(point_at(t, r_itrf), indices_at(t));
}

double jb2008_atmosphere::density(const epoch& t, const vec3& r_itrf) const { return evaluate(t, r_itrf).density; }

std::string jb2008_atmosphere::name() const {
  std::ostringstream s;
  if (m_constant) {
    const jb2008_indices& c = *m_constant;
    s << "JB2008 (constant F10 = " << c.f10 << ", F10B = " << c.f10b << ", S10 = " << c.s10 << ", S10B = " << c.s10b
      << ", M10 = " << c.m10 << ", M10B = " << c.m10b << ", Y10 = " << c.y10 << ", Y10B = " << c.y10b
      << " sfu, dTc = " << c.dstdtc << " K)";
  } else {
    s << "JB2008 (indices from " << m_solar->source() << " and " << m_dtc->source() << ")";
  }
  return s.str();
}

}  // namespace satforge
