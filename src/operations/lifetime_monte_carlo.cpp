/// @file lifetime_monte_carlo.cpp  The lifetime Monte Carlo (lifetime_monte_carlo.hpp).
#include "satforge/operations/lifetime_monte_carlo.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/forces/force_factory.hpp"

namespace satforge {
namespace {

/// A standard normal draw truncated at 3 sigma (redrawn beyond).
double truncated_normal(std::mt19937_64& generator) {
  std::normal_distribution<double> normal(0.0, 1.0);
  for (;;) {
    const double x = normal(generator);
    if (std::abs(x) <= 3.0) return x;
  }
}

/// The factors of sample `index` (its own generator: independent of threads and order).
lifetime_sample draw(const lifetime_case& c, const lifetime_dispersions& d, std::uint64_t seed, int index) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(index)};
  std::mt19937_64 generator(sequence);
  lifetime_sample s;
  s.drag_coefficient = c.spacecraft.drag_coefficient * (1.0 + d.drag_coefficient * truncated_normal(generator));
  s.drag_area = c.spacecraft.drag_area * (1.0 + d.drag_area * truncated_normal(generator));
  s.mass = c.spacecraft.mass * (1.0 + d.mass * truncated_normal(generator));
  s.semi_major_axis = c.mean.semi_major_axis + d.semi_major_axis * truncated_normal(generator);
  s.eccentricity = std::abs(c.mean.eccentricity() + d.eccentricity * truncated_normal(generator));
  s.percentile = d.percentile_low + (d.percentile_high - d.percentile_low) *
                                        std::uniform_real_distribution<double>(0.0, 1.0)(generator);
  return s;
}

/// Propagates one sample (sets its outcome).
void propagate(const lifetime_case& c, const lifetime_monte_carlo_settings& settings,
               const std::shared_ptr<const space_weather_provider>& shared, const environment_provider& environment,
               lifetime_sample& s) {
  spacecraft_settings spacecraft = c.spacecraft;
  spacecraft.drag_coefficient = s.drag_coefficient;
  spacecraft.drag_area = s.drag_area;
  spacecraft.mass = s.mass;
  std::shared_ptr<const space_weather_provider> provider = shared;
  if (c.scenario_table) {
    solar_activity_scenario_settings scenario = c.scenario;
    scenario.extension = solar_activity_extension::percentile;
    scenario.percentile = s.percentile;
    provider = std::make_shared<const solar_activity_scenario>(*c.scenario_table, scenario);
  }
  const built_force_model model = make_force_model(c.forces, spacecraft, c.atmosphere, c.space_weather, provider);
  averaged_propagator propagator(model.forces, model.central_gm, settings.propagator, environment);
  // The nominal mean elements with the drawn a and e (the perigee direction kept).
  averaged_elements mean = c.mean;
  const double e0 = c.mean.eccentricity();
  const double ratio = e0 > 0.0 ? s.eccentricity / e0 : 0.0;
  mean.semi_major_axis = s.semi_major_axis;
  mean.h = e0 > 0.0 ? c.mean.h * ratio : 0.0;
  mean.k = e0 > 0.0 ? c.mean.k * ratio : s.eccentricity;
  const averaged_propagation_result r = propagator.propagate(c.start, mean, s.mass, {0.0, settings.cap});
  s.reentered = r.reentered;
  s.lifetime = r.reentered ? r.final_time : settings.cap;
}

std::string sample_text(int index, const lifetime_sample& s) {
  char text[256];
  std::snprintf(text, sizeof text, "sample %d (Cd %.6g, area %.6g m^2, mass %.6g kg, a %.10g m, e %.6g, percentile %.4g)",
                index, s.drag_coefficient, s.drag_area, s.mass, s.semi_major_axis, s.eccentricity, s.percentile);
  return text;
}

}  // namespace

lifetime_distribution run_lifetime_monte_carlo(const lifetime_case& nominal, const lifetime_dispersions& dispersions,
                                               const lifetime_monte_carlo_settings& settings) {
  const auto fail = [](const std::string& what) { throw invalid_input("lifetime Monte Carlo: " + what); };
  if (settings.samples < 1) fail("samples " + std::to_string(settings.samples) + ": expected at least 1");
  for (const double sigma : {dispersions.drag_coefficient, dispersions.drag_area, dispersions.mass,
                             dispersions.semi_major_axis, dispersions.eccentricity}) {
    if (!(sigma >= 0.0) || !std::isfinite(sigma)) fail("a dispersion is negative or not finite: expected 1-sigma >= 0");
  }
  for (const double sigma : {dispersions.drag_coefficient, dispersions.drag_area, dispersions.mass}) {
    if (sigma >= 1.0 / 3.0) fail("a relative dispersion is >= 1/3: expected < 1/3 (3 sigma must stay positive)");
  }
  if (!(dispersions.percentile_low >= 0.0 && dispersions.percentile_low <= dispersions.percentile_high &&
        dispersions.percentile_high <= 100.0)) {
    fail("percentile range [" + std::to_string(dispersions.percentile_low) + ", " +
         std::to_string(dispersions.percentile_high) + "]: expected 0 <= low <= high <= 100");
  }
  settings.propagator.validate();
  // Shared by every sample: the space weather (unless each sample has its own scenario) and the
  // environment (its ephemeris read once; copied per sample for its Earth-orientation cache).
  std::shared_ptr<const space_weather_provider> shared;
  if (!nominal.scenario_table && atmosphere_uses_space_weather(nominal.atmosphere.model)) {
    shared = make_space_weather(nominal.space_weather);
  }
  const environment_provider environment = make_environment(nominal.eop, nominal.forces.ephemeris);

  lifetime_distribution out;
  out.samples.resize(static_cast<std::size_t>(settings.samples));
  for (int k = 0; k < settings.samples; ++k) {
    out.samples[static_cast<std::size_t>(k)] = draw(nominal, dispersions, settings.seed, k);
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto worker = [&] {
    for (int k = next++; k < settings.samples; k = next++) {
      lifetime_sample& s = out.samples[static_cast<std::size_t>(k)];
      try {
        propagate(nominal, settings, shared, environment, s);
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) {
          error = std::make_exception_ptr(propagation_error("lifetime Monte Carlo, " + sample_text(k, s) + ": " + e.what()));
        }
        next = settings.samples;  // stop the others early
      }
    }
  };
  unsigned threads = settings.threads > 0 ? settings.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(settings.samples));
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  std::vector<double> lifetimes;
  for (const lifetime_sample& s : out.samples) {
    lifetimes.push_back(s.lifetime);
    out.reentered += s.reentered ? 1 : 0;
  }
  out.median = quantile(lifetimes, 0.5);
  out.p5 = quantile(lifetimes, 0.05);
  out.p95 = quantile(lifetimes, 0.95);
  return out;
}

}  // namespace satforge
