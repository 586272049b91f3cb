/// @file numerical_propagator.cpp  The runtime instantiation of the numerical propagator
/// (force_model_set), the environment provider and batch propagation.
#include "satforge/propagation/numerical_propagator_impl.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "satforge/bodies/analytic_ephemeris.hpp"
#include "satforge/bodies/jpl_ephemeris.hpp"

namespace satforge {

template class numerical_propagator<force_model_set>;

environment_provider::environment_provider(earth_orientation_cache orientation)
    : m_orientation(std::move(orientation)) {}

void environment_provider::fill(eval_context& c, unsigned requirements) {
  if (requirements & needs_earth_orientation) {
    c.earth_rotation_rate = m_orientation.orientation(c.at, c.gcrf_to_itrf);
  }
  if (requirements & needs_sun) {
    if (!m_sun) throw invalid_input("the force model needs the Sun's position but no Sun ephemeris is set");
    c.sun_gcrf = m_sun(c.at);
  }
  if (requirements & needs_moon) {
    if (!m_moon) throw invalid_input("the force model needs the Moon's position but no Moon ephemeris is set");
    c.moon_gcrf = m_moon(c.at);
  }
}

namespace {

/// "x.yaml:7:14: forces.ephemeris: " for a case's setting, "ephemeris: " for one built in code.
std::string ephemeris_prefix(const ephemeris_settings& s) {
  return s.where.file.empty() && s.where.line == 0 ? std::string("ephemeris: ") : s.where.describe() + ": forces.ephemeris: ";
}

const char* const ephemeris_expected =
    "expected de421 (the shipped DE421 extract, 2000-2050), analytic, or a readable JPL SPK file with type 2 "
    "segments of the Sun, the Earth-Moon barycentre, the Earth and the Moon (as data/ephemeris/README.md)";

/// The JPL file of `s` (the shipped extract for de421), with the geocentric Sun and Moon.
jpl_ephemeris load_jpl(const ephemeris_settings& s) {
  jpl_ephemeris de;
  try {
    de = s.source == ephemeris_source::file ? jpl_ephemeris::load(s.file) : jpl_ephemeris::load_default();
  } catch (const invalid_input& e) {
    throw invalid_input(ephemeris_prefix(s) + e.what() + ": " + ephemeris_expected);
  }
  if (!(de.sun_moon_begin_tdb() <= de.sun_moon_end_tdb())) {
    throw invalid_input(ephemeris_prefix(s) + "SPK file '" + de.path() + "' does not give the geocentric Sun and Moon: " +
                        ephemeris_expected);
  }
  return de;
}

/// The environment with the Sun and Moon of `de`, or of the analytic series when null.
environment_provider environment_of(const eop_table& eop, const jpl_ephemeris* de) {
  environment_provider env{earth_orientation_cache(eop)};
  if (de == nullptr) {
    env.set_sun(sun_position_low_precision);
    env.set_moon(moon_position_low_precision);
    return env;
  }
  // TDB from the fast series (within 1e-5 s of ERFA's eraDtdb; ~0.07 us).
  env.set_sun([de = *de](const epoch& t) { return de.position_tdb(naif_id::sun, naif_id::earth, tdb_seconds_past_j2000_fast(t)); });
  env.set_moon([de = *de](const epoch& t) { return de.position_tdb(naif_id::moon, naif_id::earth, tdb_seconds_past_j2000_fast(t)); });
  return env;
}

}  // namespace

environment_provider make_environment(const eop_table& eop, ephemeris_source ephemeris) {
  if (ephemeris == ephemeris_source::file) {
    throw invalid_input("ephemeris: source file without a path: expected make_environment(eop, ephemeris_settings) with "
                        "the file");
  }
  ephemeris_settings settings;
  settings.source = ephemeris;
  return make_environment(eop, settings);
}

environment_provider make_environment(const eop_table& eop, const ephemeris_settings& ephemeris) {
  if (ephemeris.source == ephemeris_source::analytic) return environment_of(eop, nullptr);
  const jpl_ephemeris de = load_jpl(ephemeris);
  return environment_of(eop, &de);
}

environment_provider make_environment(const eop_table& eop, const ephemeris_settings& ephemeris, unsigned requirements,
                                      const epoch& from, const epoch& to) {
  if (ephemeris.source == ephemeris_source::analytic) return environment_of(eop, nullptr);
  const jpl_ephemeris de = load_jpl(ephemeris);
  if ((requirements & (needs_sun | needs_moon)) && !(de.covers(from) && de.covers(to))) {
    const auto tdb = [](double s) {
      return epoch::from_julian_date(constants::jd_j2000, s / constants::seconds_per_day, time_scale::tdb)
          .to_iso8601(time_scale::tdb, 0);
    };
    throw invalid_input(ephemeris_prefix(ephemeris) + "SPK file '" + de.path() + "' gives the Sun and Moon from " +
                        tdb(de.sun_moon_begin_tdb()) + " to " + tdb(de.sun_moon_end_tdb()) + ", not over the " +
                        "propagation (" + from.to_iso8601(time_scale::utc, 0) + " to " + to.to_iso8601(time_scale::utc, 0) +
                        "): expected an ephemeris covering the propagation (another file, de421 for 2000-2050, or "
                        "analytic)");
  }
  return environment_of(eop, &de);
}

std::vector<numerical_propagation_result> propagate_batch(
    const force_model_set& forces, const numerical_propagator_settings& settings, const epoch& start,
    const std::vector<cartesian_state>& initial_states, const std::vector<double>& masses,
    const std::vector<double>& output_times, unsigned threads, const eop_table& eop, ephemeris_source ephemeris) {
  if (masses.size() != initial_states.size())
    throw invalid_input("propagate_batch: " + std::to_string(initial_states.size()) + " states but " +
                        std::to_string(masses.size()) + " masses");
  std::vector<numerical_propagation_result> results(initial_states.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_lock;
  auto worker = [&] {
    numerical_propagator<force_model_set> propagator(forces, settings, make_environment(eop, ephemeris));
    for (std::size_t i = next++; i < initial_states.size(); i = next++) {
      try {
        results[i] = propagator.propagate(start, initial_states[i], masses[i], output_times);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_lock);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  const unsigned count = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(initial_states.size())));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < count; ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace satforge
