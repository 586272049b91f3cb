/// @file earth_orientation_cache.cpp  Interpolated Earth orientation (earth_orientation_cache.hpp).
#include "satforge/frames/earth_orientation_cache.hpp"

#include <erfa.h>

#include <cmath>

#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/frames/transforms.hpp"

namespace satforge {

earth_orientation_cache::earth_orientation_cache(eop_table eop, double node_spacing)
    : m_eop(std::move(eop)), m_spacing(node_spacing) {
  if (!(node_spacing > 0.0) || node_spacing > 86400.0)
    throw invalid_input("earth_orientation_cache: node spacing must be in (0, 86400] s");
}

const earth_orientation_cache::node& earth_orientation_cache::node_at(std::int64_t index) {
  if (m_nodes.empty()) {
    m_first_index = index;
    m_nodes.resize(1);
    m_filled.assign(1, false);
  }
  if (index < m_first_index) {
    const auto grow = static_cast<std::size_t>(m_first_index - index);
    m_nodes.insert(m_nodes.begin(), grow, node{});
    m_filled.insert(m_filled.begin(), grow, false);
    m_first_index = index;
  }
  const auto k = static_cast<std::size_t>(index - m_first_index);
  if (k >= m_nodes.size()) {
    m_nodes.resize(k + 1);
    m_filled.resize(k + 1, false);
  }
  if (!m_filled[k]) {
    const epoch t = epoch() + static_cast<double>(index) * m_spacing;
    const eop_values e = m_eop.at_or_zero(t);
    const julian_date tt = t.to_julian_date(time_scale::tt);
    double x = 0.0, y = 0.0;
    eraXy06(tt.jd1, tt.jd2, &x, &y);
    x += e.dx;
    y += e.dy;
    double rc2i[3][3], rpom[3][3];
    eraC2ixys(x, y, eraS06(tt.jd1, tt.jd2, x, y), rc2i);
    eraPom00(e.x_pole, e.y_pole, eraSp00(tt.jd1, tt.jd2), rpom);
    node n;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        n.q(r, c) = rc2i[r][c];
        n.w(r, c) = rpom[r][c];
      }
    n.ut1_minus_tai = e.ut1_minus_utc - t.tai_minus_utc();
    n.lod = e.lod;
    m_nodes[k] = n;
    m_filled[k] = true;
  }
  return m_nodes[k];
}

earth_orientation_cache::interpolated earth_orientation_cache::interpolate(const epoch& t) {
  const double u = t.tai_seconds() / m_spacing;  // node coordinate
  const auto i0 = static_cast<std::int64_t>(std::floor(u));
  const double x = u - static_cast<double>(i0);  // in [0, 1): nodes at -1, 0, 1, 2
  // 4-point Lagrange weights for nodes -1, 0, 1, 2
  const double w[4] = {-x * (x - 1.0) * (x - 2.0) / 6.0, (x + 1.0) * (x - 1.0) * (x - 2.0) / 2.0,
                       -(x + 1.0) * x * (x - 2.0) / 2.0, (x + 1.0) * x * (x - 1.0) / 6.0};
  // The celestial-to-intermediate matrix (smooth precession-nutation): cubic. EOP-driven values:
  // linear, as the daily table itself is (exact between nodes except within a minute of a UTC
  // midnight, the table's kinks).
  interpolated v;
  v.q.setZero();
  for (int j = 0; j < 4; ++j) v.q += w[j] * node_at(i0 - 1 + j).q;
  const node a = node_at(i0), b = node_at(i0 + 1);  // copies: node_at may grow the storage
  v.w = a.w + x * (b.w - a.w);
  v.ut1_minus_tai = a.ut1_minus_tai + x * (b.ut1_minus_tai - a.ut1_minus_tai);
  v.lod = a.lod + x * (b.lod - a.lod);
  return v;
}

double earth_orientation_cache::orientation(const epoch& t, mat3& gcrf_to_itrf) {
  const interpolated i = interpolate(t);
  // With zero EOP UT1 = UTC, whose offset from TAI jumps at leap seconds: take it exactly.
  const double ut1_minus_tai = m_eop.empty() ? -t.tai_minus_utc() : i.ut1_minus_tai;
  const julian_date tai = t.to_julian_date(time_scale::tai);
  const double era = eraEra00(tai.jd1, tai.jd2 + ut1_minus_tai / constants::seconds_per_day);
  const double c = std::cos(era), s = std::sin(era);
  mat3 rotation;  // R3(ERA)
  rotation << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  gcrf_to_itrf = i.w * (rotation * i.q);
  return earth_angular_velocity(i.lod);
}

mat3 earth_orientation_cache::gcrf_to_itrf(const epoch& t) {
  mat3 m;
  orientation(t, m);
  return m;
}

double earth_orientation_cache::angular_velocity(const epoch& t) {
  return earth_angular_velocity(interpolate(t).lod);
}

}  // namespace satforge
