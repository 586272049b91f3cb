/// @file solar_activity_scenario.cpp  Solar cycles of a space-weather record and the scenarios
/// built from them (solar_activity_scenario.hpp).
#include "satforge/atmosphere/solar_activity_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/core/quantile.hpp"

namespace satforge {
namespace {

constexpr int phase_bins = 120;        ///< bins per cycle of the percentile curves
constexpr int minimum_half_window = 60;  ///< months either side a minimum must be lowest over
constexpr int min_days_per_month = 20;   ///< a month's mean needs this many valid days

/// The UTC calendar date of an MJD, YYYY-MM-DD.
std::string date_of(int mjd) {
  return epoch::from_mjd(static_cast<double>(mjd), time_scale::utc).to_iso8601(time_scale::utc, 0).substr(0, 10);
}

struct month_mean {
  int first_mjd = 0;  ///< of the 1st (the month's first row)
  double f107_adjusted = std::numeric_limits<double>::quiet_NaN();
  double ap = std::numeric_limits<double>::quiet_NaN();
};

/// Monthly means of the observed daily rows (months with too few valid days are NaN).
std::vector<month_mean> monthly_means(const space_weather_table& table) {
  std::vector<month_mean> out;
  int year = -1, month = -1, count_f = 0, count_ap = 0;
  double sum_f = 0.0, sum_ap = 0.0;
  const auto close = [&] {
    if (out.empty()) return;
    if (count_f >= min_days_per_month) out.back().f107_adjusted = sum_f / count_f;
    if (count_ap >= min_days_per_month) out.back().ap = sum_ap / count_ap;
  };
  for (const space_weather_record& r : table.daily()) {
    if (r.type != space_weather_data_type::observed) break;
    if (r.year != year || r.month != month) {
      close();
      out.push_back({r.mjd});
      year = r.year;
      month = r.month;
      count_f = count_ap = 0;
      sum_f = sum_ap = 0.0;
    }
    if (std::isfinite(r.f107_adj)) {
      sum_f += r.f107_adj;
      ++count_f;
    }
    if (std::isfinite(r.ap_daily)) {
      sum_ap += r.ap_daily;
      ++count_ap;
    }
  }
  close();
  return out;
}

/// 13-month running mean with half weights at both ends; NaN where the window is incomplete.
std::vector<double> smoothed_13_months(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<double> s(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 6; i + 6 < n; ++i) {
    double sum = 0.5 * (x[i - 6] + x[i + 6]);
    for (std::size_t j = i - 5; j <= i + 5; ++j) sum += x[j];
    s[i] = sum / 12.0;
  }
  return s;
}

/// The values of `smoothed` over months [start, end) resampled on `phase_bins` bins of phase.
std::vector<double> resample_cycle(const std::vector<double>& smoothed, std::size_t start, std::size_t end) {
  const double length = static_cast<double>(end - start);
  std::vector<double> bins(phase_bins);
  for (int k = 0; k < phase_bins; ++k) {
    const double x = (k + 0.5) / phase_bins * length - 0.5;  // month index (centres at m + 0.5)
    const double clamped = std::clamp(x, 0.0, length - 1.0);
    const std::size_t m = static_cast<std::size_t>(std::floor(clamped));
    const std::size_t m1 = std::min(m + 1, end - start - 1);
    const double w = clamped - static_cast<double>(m);
    bins[static_cast<std::size_t>(k)] = (1.0 - w) * smoothed[start + m] + w * smoothed[start + m1];
  }
  return bins;
}

}  // namespace

double earth_sun_flux_factor(int mjd) {
  const double r = 1.0 - 0.01671 * std::cos(two_pi * (mjd - 51546.0) / 365.2596);
  return 1.0 / (r * r);
}

solar_cycle_record::solar_cycle_record(const space_weather_table& table) {
  const std::vector<month_mean> months = monthly_means(table);
  std::vector<double> f107, ap;
  for (const month_mean& m : months) {
    f107.push_back(m.f107_adjusted);
    ap.push_back(m.ap);
  }
  const std::vector<double> smooth_f107 = smoothed_13_months(f107);
  const std::vector<double> smooth_ap = smoothed_13_months(ap);
  std::vector<std::size_t> minima;
  const int n = static_cast<int>(months.size());
  for (int i = minimum_half_window; i + minimum_half_window < n; ++i) {
    bool lowest = std::isfinite(smooth_f107[static_cast<std::size_t>(i)]);
    for (int j = i - minimum_half_window; lowest && j <= i + minimum_half_window; ++j) {
      const double v = smooth_f107[static_cast<std::size_t>(j)];
      if (!std::isfinite(v) || v < smooth_f107[static_cast<std::size_t>(i)]) lowest = false;
    }
    if (lowest) minima.push_back(static_cast<std::size_t>(i));
  }
  if (minima.size() < 3) {
    throw invalid_input("solar cycles: " + table.source() + " holds " + std::to_string(minima.size() < 2 ? 0 : minima.size() - 1) +
                        " complete solar cycles between minima of the 13-month smoothed F10.7: expected at least 2 "
                        "(decades of observed daily rows, e.g. the shipped SW-All.csv)");
  }
  double total = 0.0;
  for (std::size_t c = 0; c + 1 < minima.size(); ++c) {
    const std::size_t start = minima[c], end = minima[c + 1];
    m_cycles.push_back({months[start].first_mjd, months[end].first_mjd});
    total += months[end].first_mjd - months[start].first_mjd;
    m_f107_curves.push_back(resample_cycle(smooth_f107, start, end));
    m_ap_curves.push_back(resample_cycle(smooth_ap, start, end));
  }
  m_last_minimum = months[minima.back()].first_mjd;
  m_mean_length = total / static_cast<double>(m_cycles.size());
}

double solar_cycle_record::phase_of(int mjd) const {
  const double phase = (mjd - m_last_minimum) / m_mean_length;
  return phase - std::floor(phase);
}

namespace {
/// `bins` (one value per phase bin) at `phase`, linear between bin centres, periodic.
double at_phase(const std::vector<double>& bins, double phase) {
  const double y = (phase - std::floor(phase)) * phase_bins - 0.5;
  const int k0 = static_cast<int>(std::floor(y));
  const double w = y - k0;
  const auto bin = [](int k) { return static_cast<std::size_t>((k % phase_bins + phase_bins) % phase_bins); };
  return (1.0 - w) * bins[bin(k0)] + w * bins[bin(k0 + 1)];
}
}  // namespace

double solar_cycle_record::curve::f107_at(double phase) const { return at_phase(f107_adjusted, phase); }
double solar_cycle_record::curve::ap_at(double phase) const { return at_phase(ap, phase); }

solar_cycle_record::curve solar_cycle_record::percentile_curve(double percentile) const {
  curve out;
  for (std::size_t k = 0; k < static_cast<std::size_t>(phase_bins); ++k) {
    std::vector<double> f, a;
    for (std::size_t c = 0; c < m_f107_curves.size(); ++c) {
      f.push_back(m_f107_curves[c][k]);
      a.push_back(m_ap_curves[c][k]);
    }
    out.f107_adjusted.push_back(quantile(std::move(f), percentile / 100.0));
    out.ap.push_back(quantile(std::move(a), percentile / 100.0));
  }
  return out;
}

double solar_cycle_record::f107_adjusted_percentile(double phase, double percentile) const {
  return percentile_curve(percentile).f107_at(phase);
}

double solar_cycle_record::ap_percentile(double phase, double percentile) const {
  return percentile_curve(percentile).ap_at(phase);
}

solar_activity_scenario::solar_activity_scenario(space_weather_table records, solar_activity_scenario_settings settings)
    : m_file(std::move(records)), m_settings(settings), m_record(m_file.table()) {
  if (!(m_settings.percentile >= 0.0 && m_settings.percentile <= 100.0)) {
    throw invalid_input("solar-activity scenario: percentile " + std::to_string(m_settings.percentile) +
                        ": expected a value in [0, 100], e.g. 5, 50 or 95");
  }
  m_percentile = m_record.percentile_curve(m_settings.percentile);
  m_median = m_record.percentile_curve(50.0);
  if (!std::isfinite(m_settings.phase_shift_years)) {
    throw invalid_input("solar-activity scenario: phase_shift_years is not finite: expected a number of years");
  }
  m_extension_start = table().daily().back().mjd + 1;
  if (m_settings.use_monthly_predictions && !table().monthly().empty()) {
    const space_weather_record& last = table().monthly().back();
    const int next_year = last.month == 12 ? last.year + 1 : last.year;
    const int next_month = last.month == 12 ? 1 : last.month + 1;
    m_extension_start = static_cast<int>(std::lround(epoch::from_calendar(next_year, next_month, 1, 0, 0, 0.0).to_mjd(time_scale::utc)));
  }
}

space_weather_day solar_activity_scenario::day(int mjd) const {
  if (mjd >= m_extension_start) {
    return m_settings.extension == solar_activity_extension::percentile ? percentile_day(mjd) : repeated_day(mjd);
  }
  if (mjd > table().daily().back().mjd) {
    // Between the daily rows and the extension: the file's monthly prediction of F10.7, with the
    // median cycle's Ap (the file's monthly rows carry none).
    const space_weather_record* r = table().find_monthly(mjd);
    if (r == nullptr) return percentile_day(mjd);  // a gap between the daily rows and the first month
    space_weather_day d;
    d.type = space_weather_data_type::monthly_predicted;
    d.f107_obs = r->f107_obs;
    d.f107_obs_center81 = std::isfinite(r->f107_obs_center81) ? r->f107_obs_center81 : r->f107_obs;
    d.ap_daily = m_median.ap_at(m_record.phase_of(mjd));
    d.ap.fill(d.ap_daily);
    return d;
  }
  return m_file.day(mjd);  // the file's own rows; days before it throw
}

space_weather_day solar_activity_scenario::percentile_day(int mjd) const {
  const auto f107 = [&](int day) { return m_percentile.f107_at(m_record.phase_of(day)) * earth_sun_flux_factor(day); };
  space_weather_day d;
  d.type = space_weather_data_type::monthly_predicted;
  d.f107_obs = f107(mjd);
  double sum = 0.0;
  for (int k = -40; k <= 40; ++k) sum += f107(mjd + k);
  d.f107_obs_center81 = sum / 81.0;
  d.ap_daily = m_percentile.ap_at(m_record.phase_of(mjd));
  d.ap.fill(d.ap_daily);
  return d;
}

space_weather_day solar_activity_scenario::repeated_day(int mjd) const {
  const int first = m_record.cycles().front().start_mjd;
  const int span = m_record.last_minimum_mjd() - first;
  const long shift = std::lround(m_settings.phase_shift_years * 365.25);
  const long offset = ((static_cast<long>(mjd) - m_record.last_minimum_mjd() + shift) % span + span) % span;
  const int source_day = first + static_cast<int>(offset);
  const space_weather_record* r = table().find_daily(source_day);
  if (r == nullptr || !std::isfinite(r->f107_adj) || !std::isfinite(r->f107_adj_center81) || !std::isfinite(r->ap_daily)) {
    throw invalid_input("solar-activity scenario: the replayed day " + date_of(source_day) + " of " + table().source() +
                        " (for " + date_of(mjd) + ") has no complete observed indices");
  }
  space_weather_day d;
  d.type = space_weather_data_type::monthly_predicted;
  d.f107_obs = r->f107_adj * earth_sun_flux_factor(mjd);
  d.f107_obs_center81 = r->f107_adj_center81 * earth_sun_flux_factor(mjd);
  d.ap_daily = r->ap_daily;
  d.ap = r->ap;
  return d;
}

std::string solar_activity_scenario::describe() const {
  const int complete = static_cast<int>(m_record.cycles().size());
  std::string s = "observed and daily-predicted indices of " + table().source() + " to " +
                  date_of(table().daily().back().mjd);
  if (m_settings.use_monthly_predictions && !table().monthly().empty()) {
    s += ", its monthly F10.7 predictions (Ap of the 50 % cycle) to " + date_of(m_extension_start - 1);
  }
  char length[32];
  std::snprintf(length, sizeof length, "%.2f", m_record.mean_length_days() / 365.25);
  const std::string cycles = std::to_string(complete) + " complete cycles (" + date_of(m_record.cycles().front().start_mjd) +
                             " to " + date_of(m_record.last_minimum_mjd()) + ", mean length " + length + " years)";
  if (m_settings.extension == solar_activity_extension::percentile) {
    char p[32];
    std::snprintf(p, sizeof p, "%g", m_settings.percentile);
    s += ", then the " + std::string(p) + " % cycle of its " + cycles + " in phase from the minimum of " +
         date_of(m_record.last_minimum_mjd());
  } else {
    char y[32];
    std::snprintf(y, sizeof y, "%g", m_settings.phase_shift_years);
    s += ", then its " + cycles + " replayed in phase (shifted " + std::string(y) + " years)";
  }
  return s;
}

}  // namespace satforge
