#pragma once
/// @file atomic_oxygen.hpp  Atomic-oxygen flux on a spacecraft surface and its fluence and
/// erosion along an orbit, from the NRLMSISE-00 atomic-oxygen number density.
///
/// Flux on a surface of outward unit normal n moving at v_rel relative to the co-rotating
/// atmosphere (the ITRF velocity), for O number density n_O and temperature T:
/// - cold (hyperthermal beam) limit: Phi = n_O max(0, v_rel . n) (the ram flux n_O |v_rel| on a
///   ram-facing surface; Banks et al. 2004, NASA/TM-2004-213223);
/// - with the thermal-speed correction: the one-sided flux of a drifting Maxwellian gas,
///   Phi = n_O c / (2 sqrt(pi)) [exp(-s^2) + sqrt(pi) s (1 + erf s)], c = sqrt(2 k T / m_O),
///   s = v_rel . n / c (kinetic theory: Bird 1994, "Molecular Gas Dynamics and the Direct
///   Simulation of Gas Flows", the one-sided number flux of a drifting Maxwellian); it tends to
///   the cold flux for s >> 1 and gives n_O c / (2 sqrt(pi)) = n_O <c>/4 on a surface parallel to the flow.
/// Fluence = integral of the flux over time [atoms/m^2]; erosion depth = fluence x yield
/// (erosion_materials.hpp).
///
/// Orientation of the surface: ram-facing (n along v_rel at every instant), a fixed normal in a
/// local orbital frame (frames/local_orbital.hpp: e.g. LVLH/RSW +S for the along-track face of
/// a circular orbit), or a caller-supplied function of the instant and the GCRF state giving the
/// normal in GCRF (the hook for an attitude profile).
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "satforge/atmosphere/nrlmsise00.hpp"
#include "satforge/atmosphere/space_weather.hpp"
#include "satforge/core/types.hpp"
#include "satforge/environment/surface_facing.hpp"
#include "satforge/frames/local_orbital.hpp"
#include "satforge/time/eop.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// Mass of an oxygen atom [kg] (15.999 u x 1.66053906660e-27 kg/u; CODATA 2018 u, IUPAC 2013
/// standard atomic weight).
inline constexpr double oxygen_atom_mass = 15.999 * 1.66053906660e-27;

/// Atomic-oxygen flux [m^-2 s^-1] on a surface of outward unit normal `normal` moving at
/// `v_rel` [m/s] relative to the atmosphere, for O number density `n_o` [m^-3] and temperature
/// `temperature` [K] (used only with `thermal`). `normal` need not be normalised (it is).
/// Throws invalid_input for a negative density, a zero normal, or (thermal) T <= 0.
double atomic_oxygen_flux(double n_o, const vec3& v_rel, const vec3& normal, double temperature, bool thermal);

/// How a surface is oriented along the orbit.
struct surface_orientation {
  enum class kind { ram, local_frame, custom };
  kind type = kind::ram;
  /// kind::local_frame: the frame and the normal in it (unit vector or not).
  local_frame frame = local_frame::rsw;
  vec3 normal_local = vec3(0.0, 1.0, 0.0);
  /// kind::custom: normal in GCRF at an instant and the GCRF state (an attitude profile).
  std::function<vec3(const epoch&, const cartesian_state&)> normal_gcrf;

  static surface_orientation ram_facing() { return {}; }
  static surface_orientation fixed_in(local_frame frame, const vec3& normal);
  static surface_orientation custom_normal(std::function<vec3(const epoch&, const cartesian_state&)> f);
  /// "ram-facing", "fixed +[0, 1, 0] in rsw" or "custom (attitude profile)".
  std::string describe() const;
};

/// The orientation `facing` names: ram-facing, or `normal` fixed in the local frame (throws
/// invalid_input for a zero normal of a local frame; the normal is not used for ram).
surface_orientation surface_orientation_of(surface_facing facing, const vec3& normal);

/// Settings of an exposure computation along an orbit.
struct atomic_oxygen_exposure_settings {
  epoch start;               ///< first instant
  double duration = 86400.0; ///< [s], > 0
  double step = 60.0;        ///< sampling step [s], > 0 (midpoint rule on each step)
  surface_orientation surface;
  bool thermal = false;      ///< the thermal-speed correction
  /// Keep every sample (time, altitude, density, flux) in the result (memory: 5 doubles each).
  bool keep_samples = false;
};

/// The k-th sampling interval [t0, t1] [s from settings.start] of integrate_atomic_oxygen (the
/// sample is at the midpoint), and how many there are: ceil(duration / step).
struct atomic_oxygen_interval {
  double t0 = 0.0, t1 = 0.0;
  double midpoint() const { return 0.5 * (t0 + t1); }
};
inline std::size_t atomic_oxygen_sample_count(const atomic_oxygen_exposure_settings& s) {
  return static_cast<std::size_t>(std::ceil(s.duration / s.step - 1e-9));
}
inline atomic_oxygen_interval atomic_oxygen_sample_interval(const atomic_oxygen_exposure_settings& s, std::size_t k) {
  const double t0 = static_cast<double>(k) * s.step;
  return {t0, std::min(s.duration, t0 + s.step)};
}

/// The fluence of one calendar period (UTC day or year).
struct atomic_oxygen_period {
  int year = 0, month = 0, day = 0;  ///< day: all three; year: month = day = 0
  double duration = 0.0;             ///< seconds of exposure in the period [s]
  double fluence = 0.0;              ///< [atoms/m^2]
  double mean_flux = 0.0;            ///< fluence / duration [m^-2 s^-1]
  double mean_o_density = 0.0;       ///< time mean of n_O [m^-3]
  double mean_f107 = 0.0;            ///< time mean of the model's daily F10.7 input [sfu]
  double mean_f107a = 0.0;           ///< time mean of the model's 81-day F10.7 input [sfu]
};

/// One sample of the exposure.
struct atomic_oxygen_sample {
  double time = 0.0;        ///< seconds from start (midpoint of the step)
  double altitude = 0.0;    ///< geodetic height [m]
  double o_density = 0.0;   ///< [m^-3]
  double temperature = 0.0; ///< [K]
  double flux = 0.0;        ///< [m^-2 s^-1]
};

/// Result of an exposure along an orbit.
struct atomic_oxygen_exposure {
  std::vector<atomic_oxygen_period> days;   ///< UTC calendar days, in order
  std::vector<atomic_oxygen_period> years;  ///< UTC calendar years, in order
  double fluence = 0.0;                     ///< total [atoms/m^2]
  double duration = 0.0;                    ///< [s]
  std::size_t samples = 0;                  ///< number of flux evaluations
  std::vector<atomic_oxygen_sample> kept;   ///< every sample when keep_samples
};

/// The GCRF state at a time [s from settings.start].
using orbit_function = std::function<cartesian_state(double)>;

/// Integrates the atomic-oxygen flux along `orbit` over [0, duration]: at the midpoint of each
/// step (the last step shortened to end at `duration`) the GCRF state is rotated to ITRF (an
/// earth_orientation_cache over `eop`; the ITRF velocity is the velocity relative to the
/// co-rotating atmosphere), NRLMSISE-00 gives n_O and T at the geodetic point with the
/// provider's indices of the UTC day (prepared once per day; daily Ap), and the flux (above)
/// times the step is added to the sample's UTC day and year. Throws invalid_input for bad
/// settings and what the provider throws for days it does not cover.
atomic_oxygen_exposure integrate_atomic_oxygen(const nrlmsise00& model, const space_weather_provider& weather,
                                               const orbit_function& orbit,
                                               const atomic_oxygen_exposure_settings& settings,
                                               const eop_table& eop = {});

}  // namespace satforge
