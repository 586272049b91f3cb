/// @file atomic_oxygen.cpp  Atomic-oxygen flux, fluence and erosion along an orbit (atomic_oxygen.hpp).
#include "satforge/environment/atomic_oxygen.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "satforge/atmosphere/nrlmsise00_indices.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/frames/earth_orientation_cache.hpp"
#include "satforge/frames/geodetic.hpp"
#include "../core/number_text.hpp"

namespace satforge {
namespace {

const auto text = text_detail::significant_digits<6>;

/// Running sums of one period.
struct period_sums {
  atomic_oxygen_period period;
  double o_density_time = 0.0, f107_time = 0.0, f107a_time = 0.0;
  void add(double dt, double flux, double n_o, double f107, double f107a) {
    period.duration += dt;
    period.fluence += flux * dt;
    o_density_time += n_o * dt;
    f107_time += f107 * dt;
    f107a_time += f107a * dt;
  }
  atomic_oxygen_period finish() const {
    atomic_oxygen_period p = period;
    if (p.duration > 0.0) {
      p.mean_flux = p.fluence / p.duration;
      p.mean_o_density = o_density_time / p.duration;
      p.mean_f107 = f107_time / p.duration;
      p.mean_f107a = f107a_time / p.duration;
    }
    return p;
  }
};

}  // namespace

double atomic_oxygen_flux(double n_o, const vec3& v_rel, const vec3& normal, double temperature, bool thermal) {
  if (!(n_o >= 0.0 && std::isfinite(n_o))) {
    throw invalid_input("atomic-oxygen flux: O number density " + text(n_o) + " m^-3: expected a finite value >= 0");
  }
  const double norm = normal.norm();
  if (!(norm > 0.0 && std::isfinite(norm))) {
    throw invalid_input("atomic-oxygen flux: the surface normal is zero or not finite: expected a non-zero vector");
  }
  const double vn = v_rel.dot(normal) / norm;
  if (!thermal) return n_o * std::max(0.0, vn);
  if (!(temperature > 0.0 && std::isfinite(temperature))) {
    throw invalid_input("atomic-oxygen flux: temperature " + text(temperature) +
                        " K: expected a finite value > 0 for the thermal-speed correction");
  }
  const double c = std::sqrt(2.0 * constants::boltzmann * temperature / oxygen_atom_mass);  // most probable speed
  const double s = vn / c;
  return n_o * c / (2.0 * std::sqrt(pi)) * (std::exp(-s * s) + std::sqrt(pi) * s * (1.0 + std::erf(s)));
}

surface_orientation surface_orientation::fixed_in(local_frame frame, const vec3& normal) {
  if (!(normal.norm() > 0.0 && normal.allFinite())) {
    throw invalid_input("surface orientation: the normal in " + std::string(to_string(frame)) +
                        " is zero or not finite: expected a non-zero vector");
  }
  surface_orientation s;
  s.type = kind::local_frame;
  s.frame = frame;
  s.normal_local = normal.normalized();
  return s;
}

surface_orientation surface_orientation_of(surface_facing facing, const vec3& normal) {
  switch (facing) {
    case surface_facing::ram: return surface_orientation::ram_facing();
    case surface_facing::rsw: return surface_orientation::fixed_in(local_frame::rsw, normal);
    case surface_facing::lvlh: return surface_orientation::fixed_in(local_frame::lvlh, normal);
    case surface_facing::lvlh_ccsds: return surface_orientation::fixed_in(local_frame::lvlh_ccsds, normal);
    case surface_facing::vnc: return surface_orientation::fixed_in(local_frame::vnc, normal);
  }
  throw invalid_input("surface orientation: value " + std::to_string(static_cast<int>(facing)) +
                      " is not a surface orientation: expected " + surface_facing_names.one_of());
}

surface_orientation surface_orientation::custom_normal(std::function<vec3(const epoch&, const cartesian_state&)> f) {
  if (!f) throw invalid_input("surface orientation: the custom normal function is empty: expected a callable");
  surface_orientation s;
  s.type = kind::custom;
  s.normal_gcrf = std::move(f);
  return s;
}

std::string surface_orientation::describe() const {
  switch (type) {
    case kind::ram:
      return "ram-facing (normal along the velocity relative to the atmosphere)";
    case kind::local_frame: {
      char buf[96];
      std::snprintf(buf, sizeof buf, "fixed normal [%.6g, %.6g, %.6g] in %s", normal_local.x(), normal_local.y(),
                    normal_local.z(), std::string(to_string(frame)).c_str());
      return buf;
    }
    case kind::custom:
      return "custom normal (attitude profile)";
  }
  return "";
}

atomic_oxygen_exposure integrate_atomic_oxygen(const nrlmsise00& model, const space_weather_provider& weather,
                                               const orbit_function& orbit,
                                               const atomic_oxygen_exposure_settings& settings, const eop_table& eop) {
  if (!(settings.duration > 0.0 && std::isfinite(settings.duration))) {
    throw invalid_input("atomic-oxygen exposure: duration " + text(settings.duration) + " s: expected a time > 0");
  }
  if (!(settings.step > 0.0 && settings.step <= settings.duration)) {
    throw invalid_input("atomic-oxygen exposure: step " + text(settings.step) + " s: expected a time > 0 and <= the duration (" +
                        text(settings.duration) + " s)");
  }
  if (!orbit) throw invalid_input("atomic-oxygen exposure: the orbit function is empty: expected a callable");
  if (settings.surface.type == surface_orientation::kind::custom && !settings.surface.normal_gcrf) {
    throw invalid_input("atomic-oxygen exposure: custom surface without a normal function");
  }

  earth_orientation_cache orientation(eop);
  atomic_oxygen_exposure out;
  std::map<int, period_sums> years;
  std::vector<period_sums> days;
  int prepared_mjd = -1;
  nrlmsise00_prepared prepared;
  const std::size_t steps = atomic_oxygen_sample_count(settings);
  for (std::size_t k = 0; k < steps; ++k) {
    const atomic_oxygen_interval interval = atomic_oxygen_sample_interval(settings, k);
    const double dt = interval.t1 - interval.t0, tm = interval.midpoint();
    const epoch t = settings.start + tm;
    const cartesian_state s_gcrf = orbit(tm);
    mat3 m;
    const double omega = orientation.orientation(t, m);
    const vec3 r_itrf = m * s_gcrf.r;
    const vec3 v_itrf = m * s_gcrf.v - vec3(0.0, 0.0, omega).cross(r_itrf);

    const int mjd = utc_day_mjd(t);
    if (mjd != prepared_mjd) {
      nrlmsise00_conditions c = nrlmsise00_conditions_at(weather, t);
      c.use_ap_history = false;  // daily Ap (switch 9 = 1)
      prepared = model.prepare(c);
      prepared_mjd = mjd;
      const calendar_time cal = t.to_calendar(time_scale::utc);
      period_sums day;
      day.period.year = cal.year;
      day.period.month = cal.month;
      day.period.day = cal.day;
      days.push_back(day);
      years[cal.year].period.year = cal.year;
    }
    const geodetic_coordinates g = itrf_to_geodetic(r_itrf);
    nrlmsise00_point p;
    p.seconds_of_day = (t.to_mjd(time_scale::utc) - static_cast<double>(mjd)) * 86400.0;
    p.seconds_of_day = std::min(std::max(p.seconds_of_day, 0.0), 86400.0);
    p.altitude = g.height;
    p.latitude = g.latitude;
    p.longitude = g.longitude;
    const nrlmsise00_output o = model.evaluate(prepared, p);

    vec3 normal_itrf;
    switch (settings.surface.type) {
      case surface_orientation::kind::ram:
        normal_itrf = v_itrf;
        break;
      case surface_orientation::kind::local_frame:
        normal_itrf = m * (inertial_to_local_matrix(settings.surface.frame, s_gcrf).transpose() * settings.surface.normal_local);
        break;
      case surface_orientation::kind::custom:
        normal_itrf = m * settings.surface.normal_gcrf(t, s_gcrf);
        break;
    }
    const double flux = atomic_oxygen_flux(o.o, v_itrf, normal_itrf, o.temperature, settings.thermal);
    const nrlmsise00_conditions& c = prepared.conditions();
    days.back().add(dt, flux, o.o, c.f107, c.f107a);
    years[days.back().period.year].add(dt, flux, o.o, c.f107, c.f107a);
    out.fluence += flux * dt;
    out.duration += dt;
    if (settings.keep_samples) out.kept.push_back({tm, g.height, o.o, o.temperature, flux});
  }
  out.samples = steps;
  out.days.reserve(days.size());
  for (const period_sums& d : days) out.days.push_back(d.finish());
  for (const auto& y : years) out.years.push_back(y.second.finish());
  return out;
}

}  // namespace satforge
