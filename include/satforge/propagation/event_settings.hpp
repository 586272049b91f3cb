#pragma once
/// @file event_settings.hpp  Plain settings of orbit events (what a case file's
/// `propagation.events:` or Python asks for), one struct per event, checked by validate_event
/// and turned into orbit_event detectors by make_orbit_events (event_factory.hpp). SI units.
///
/// The events are those of orbit_events.hpp (Orekit's NodeDetector, ApsideDetector,
/// AltitudeDetector, EclipseDetector, DateDetector, ImpulseManeuver); every event may stop the
/// propagation, and those that cross a surface may be restricted to one direction.
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "satforge/core/input_location.hpp"
#include "satforge/core/name_table.hpp"
#include "satforge/core/types.hpp"
#include "satforge/integrate/ode_integrator.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// What an event detects.
enum class event_kind {
  ascending_node,   ///< GCRF equator crossed northwards (z increasing)
  descending_node,  ///< southwards
  node,             ///< either (or one, with a direction)
  periapsis,        ///< r . v increasing through 0
  apoapsis,         ///< r . v decreasing through 0
  apsis,            ///< either
  umbra,            ///< Earth's umbra (conical, sphere of constants::earth_radius): decreasing = entry
  penumbra,         ///< Earth's penumbra: decreasing = entry, increasing = exit
  altitude,         ///< a geodetic height (WGS-84) crossed
  date,             ///< an instant
  manoeuvre,        ///< an impulsive manoeuvre at an instant
};

/// The one name table of event_kind (case files, Python, messages).
inline constexpr name_table<event_kind, 11> event_kind_names{
    {{{event_kind::ascending_node, "ascending_node"},
      {event_kind::descending_node, "descending_node"},
      {event_kind::node, "node"},
      {event_kind::periapsis, "periapsis"},
      {event_kind::apoapsis, "apoapsis"},
      {event_kind::apsis, "apsis"},
      {event_kind::umbra, "umbra"},
      {event_kind::penumbra, "penumbra"},
      {event_kind::altitude, "altitude"},
      {event_kind::date, "date"},
      {event_kind::manoeuvre, "manoeuvre"}}},
    "an event"};

/// "ascending_node", ..., "manoeuvre".
inline std::string_view to_string(event_kind kind) { return event_kind_names.to_string(kind); }

/// Whether `kind` takes no parameter (nodes, apsides, umbra, penumbra): a name alone says it.
constexpr bool is_crossing(event_kind kind) {
  return kind != event_kind::altitude && kind != event_kind::date && kind != event_kind::manoeuvre;
}

/// The names of the crossing kinds (those a name alone gives), in table order.
std::vector<std::string_view> crossing_names();

/// The one name table of event_direction ("increasing", "decreasing", "both").
inline constexpr name_table<event_direction, 3> event_direction_names{
    {{{event_direction::increasing, "increasing"},
      {event_direction::decreasing, "decreasing"},
      {event_direction::both, "both"}}},
    "an event direction"};

/// "increasing", "decreasing" or "both".
inline std::string_view to_string(event_direction direction) { return event_direction_names.to_string(direction); }

/// The frame a manoeuvre's delta-v is given in: a local orbital frame of the state at the burn
/// (frames/local_orbital.hpp) or GCRF.
enum class manoeuvre_frame { rsw, vnc, lvlh, lvlh_ccsds, gcrf };

/// The one name table of manoeuvre_frame.
inline constexpr name_table<manoeuvre_frame, 5> manoeuvre_frame_names{
    {{{manoeuvre_frame::rsw, "rsw"},
      {manoeuvre_frame::vnc, "vnc"},
      {manoeuvre_frame::lvlh, "lvlh"},
      {manoeuvre_frame::lvlh_ccsds, "lvlh_ccsds"},
      {manoeuvre_frame::gcrf, "gcrf"}}},
    "a manoeuvre frame"};

/// "rsw", "vnc", "lvlh", "lvlh_ccsds" or "gcrf".
inline std::string_view to_string(manoeuvre_frame frame) { return manoeuvre_frame_names.to_string(frame); }

/// An instant: an epoch, or a time after the propagation's start.
struct event_time {
  std::optional<epoch> date;  ///< the instant itself; empty: after_start
  double after_start = 0.0;   ///< [s] after the start (when `date` is empty)
  /// The instant for a propagation starting at `start`.
  epoch resolve(const epoch& start) const { return date ? *date : start + after_start; }
};

/// A crossing without parameters: a node, an apsis, the umbra or the penumbra.
struct crossing_event_settings {
  event_kind kind = event_kind::node;  ///< a kind with is_crossing(kind)
};

/// A geodetic height (WGS-84, with the case's Earth orientation) crossed.
struct altitude_event_settings {
  double altitude = 0.0;  ///< [m], >= 0
};

/// An instant.
struct date_event_settings {
  event_time at;
};

/// An impulsive manoeuvre: delta_v added to the velocity at an instant, the mass reduced by the
/// rocket equation m1 = m0 exp(-|dv| / (g0 Isp)) (g0 = constants::standard_gravity).
struct manoeuvre_event_settings {
  event_time at;
  vec3 delta_v = vec3::Zero();                   ///< [m/s] in `frame` (rsw: radial, along, cross)
  manoeuvre_frame frame = manoeuvre_frame::rsw;
  double specific_impulse = 0.0;                 ///< [s], >= 0; 0: the mass does not change
};

/// One event a propagation detects.
struct event_settings {
  std::variant<crossing_event_settings, altitude_event_settings, date_event_settings, manoeuvre_event_settings> event;
  /// The crossing direction detected (node, apsis, umbra, penumbra, altitude only; the named
  /// nodes and apsides have their own); empty: both.
  std::optional<event_direction> direction;
  bool stop = false;   ///< the propagation ends at the event (a manoeuvre: just after the burn)
  std::string name;    ///< the name in reports; empty: default_event_name
  input_location where;  ///< where it was given (for messages)

  /// The kind of `event`.
  event_kind kind() const;

  /// A crossing by kind (throws invalid_input for altitude, date, manoeuvre: they need parameters).
  static event_settings crossing(event_kind kind, std::optional<event_direction> direction = std::nullopt,
                                 bool stop = false);
  /// A height [m] crossed.
  static event_settings altitude_crossing(double altitude, std::optional<event_direction> direction = std::nullopt,
                                          bool stop = false);
  /// An instant.
  static event_settings at(const event_time& when, bool stop = false);
  /// An impulsive manoeuvre.
  static event_settings impulse(const event_time& when, const vec3& delta_v,
                                manoeuvre_frame frame = manoeuvre_frame::rsw, double specific_impulse = 0.0,
                                bool stop = false);
};

/// The name an event has in reports when event_settings::name is empty, e.g. "ascending node",
/// "umbra entry", "altitude 150 km (decreasing)", "date 2005-01-01T12:00:00.000Z",
/// "manoeuvre 2005-01-01T02:00:00.000Z"; dates resolved against `start`.
std::string default_event_name(const event_settings& e, const epoch& start);

/// Checks one event of a propagation from `start` over `duration` [s] (negative: backwards):
/// a crossing kind for a crossing, a direction only where it makes sense, a height >= 0, an
/// instant strictly inside the propagation, a finite delta-v, Isp >= 0. Throws invalid_input
/// "<where>: <key>.<field>: value <v> <problem>: expected <what>" (where omitted when unknown).
void validate_event(const event_settings& e, const std::string& key, const epoch& start, double duration);

}  // namespace satforge
