/// @file event_settings.cpp  Event settings: kinds, default names and the one checker
/// (event_settings.hpp).
#include "satforge/propagation/event_settings.hpp"

#include <cmath>
#include <cstdio>

#include "satforge/core/errors.hpp"

namespace satforge {
namespace {

/// "%.15g": 150 for 150 km, 0.5 for 500 m.
std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}

[[noreturn]] void fail(const event_settings& e, const std::string& key, const std::string& value,
                       const std::string& problem, const std::string& expected) {
  const bool known = !e.where.file.empty() || e.where.line > 0;
  throw invalid_input((known ? e.where.describe() + ": " : std::string()) + key + ": value " + value + " " + problem +
                      ": expected " + expected);
}

/// The direction an event kind has of its own (the named nodes and apsides), if any.
std::optional<event_direction> own_direction(event_kind kind) {
  switch (kind) {
    case event_kind::ascending_node:
    case event_kind::periapsis: return event_direction::increasing;
    case event_kind::descending_node:
    case event_kind::apoapsis: return event_direction::decreasing;
    default: return std::nullopt;
  }
}

void check_instant(const event_settings& e, const std::string& key, const event_time& at, const epoch& start,
                   double duration) {
  const double dt = at.resolve(start) - start;
  const bool inside = duration > 0.0 ? dt > 0.0 && dt < duration : dt < 0.0 && dt > duration;
  if (!std::isfinite(dt) || !inside) {
    const std::string value = at.date ? "'" + at.date->to_iso8601(time_scale::utc, 3) + "'" : number(dt) + " s";
    fail(e, key, value,
         "is not inside the propagation (" + number(dt) + " s after the start " +
             start.to_iso8601(time_scale::utc, 3) + ")",
         "an instant strictly between the start and the end (0 s and " + number(duration) + " s after the start)");
  }
}

}  // namespace

std::vector<std::string_view> crossing_names() {
  std::vector<std::string_view> names;
  for (const auto& [kind, name] : event_kind_names.entries)
    if (is_crossing(kind)) names.push_back(name);
  return names;
}

event_kind event_settings::kind() const {
  struct visitor {
    event_kind operator()(const crossing_event_settings& c) const { return c.kind; }
    event_kind operator()(const altitude_event_settings&) const { return event_kind::altitude; }
    event_kind operator()(const date_event_settings&) const { return event_kind::date; }
    event_kind operator()(const manoeuvre_event_settings&) const { return event_kind::manoeuvre; }
  };
  return std::visit(visitor{}, event);
}

event_settings event_settings::crossing(event_kind kind, std::optional<event_direction> direction, bool stop) {
  if (!is_crossing(kind)) {
    throw invalid_input("event '" + std::string(to_string(kind)) + "' needs parameters: expected one of " +
                        join_names(crossing_names()));
  }
  event_settings e;
  e.event = crossing_event_settings{kind};
  e.direction = direction;
  e.stop = stop;
  return e;
}

event_settings event_settings::altitude_crossing(double altitude, std::optional<event_direction> direction, bool stop) {
  event_settings e;
  e.event = altitude_event_settings{altitude};
  e.direction = direction;
  e.stop = stop;
  return e;
}

event_settings event_settings::at(const event_time& when, bool stop) {
  event_settings e;
  e.event = date_event_settings{when};
  e.stop = stop;
  return e;
}

event_settings event_settings::impulse(const event_time& when, const vec3& delta_v, manoeuvre_frame frame,
                                       double specific_impulse, bool stop) {
  event_settings e;
  e.event = manoeuvre_event_settings{when, delta_v, frame, specific_impulse};
  e.stop = stop;
  return e;
}

std::string default_event_name(const event_settings& e, const epoch& start) {
  const event_kind kind = e.kind();
  const event_direction d = e.direction.value_or(own_direction(kind).value_or(event_direction::both));
  switch (kind) {
    case event_kind::ascending_node:
    case event_kind::descending_node:
    case event_kind::node:
      return d == event_direction::increasing ? "ascending node" : d == event_direction::decreasing ? "descending node"
                                                                                                     : "node";
    case event_kind::periapsis:
    case event_kind::apoapsis:
    case event_kind::apsis:
      return d == event_direction::increasing ? "periapsis" : d == event_direction::decreasing ? "apoapsis" : "apsis";
    case event_kind::umbra:
    case event_kind::penumbra: {
      const std::string body(to_string(kind));
      return d == event_direction::decreasing ? body + " entry" : d == event_direction::increasing ? body + " exit" : body;
    }
    case event_kind::altitude: {
      const double h = std::get<altitude_event_settings>(e.event).altitude;
      return "altitude " + number(h / 1e3) + " km" + (e.direction ? " (" + std::string(to_string(d)) + ")" : "");
    }
    case event_kind::date:
      return "date " + std::get<date_event_settings>(e.event).at.resolve(start).to_iso8601(time_scale::utc, 3);
    case event_kind::manoeuvre:
      return "manoeuvre " + std::get<manoeuvre_event_settings>(e.event).at.resolve(start).to_iso8601(time_scale::utc, 3);
  }
  return "event";
}

void validate_event(const event_settings& e, const std::string& key, const epoch& start, double duration) {
  const event_kind kind = e.kind();
  if (const auto* c = std::get_if<crossing_event_settings>(&e.event); c && !is_crossing(c->kind)) {
    fail(e, key, "'" + std::string(to_string(kind)) + "'", "needs parameters",
         "{altitude: <height>}, {date: <epoch>}, {at: <time after the start>} or {manoeuvre: {at, delta_v, ...}}");
  }
  if (e.direction) {
    const std::string value = "'" + std::string(to_string(*e.direction)) + "'";
    if (!is_crossing(kind) && kind != event_kind::altitude) {
      fail(e, key + ".direction", value, "is given for a " + std::string(to_string(kind)) + " event, which happens once",
           "no direction (directions are for node, apsis, umbra, penumbra and altitude)");
    }
    if (own_direction(kind)) {
      fail(e, key + ".direction", value,
           "is given for " + std::string(to_string(kind)) + ", which has its own direction",
           "no direction, or node / apsis with a direction");
    }
  }
  if (const auto* a = std::get_if<altitude_event_settings>(&e.event)) {
    if (!std::isfinite(a->altitude) || a->altitude < 0.0) {
      fail(e, key + ".altitude", number(a->altitude / 1e3) + " km", "is out of range",
           "a geodetic height >= 0, e.g. 150 km");
    }
  }
  if (const auto* d = std::get_if<date_event_settings>(&e.event)) {
    check_instant(e, key + (d->at.date ? ".date" : ".at"), d->at, start, duration);
  }
  if (const auto* m = std::get_if<manoeuvre_event_settings>(&e.event)) {
    check_instant(e, key + ".manoeuvre.at", m->at, start, duration);
    if (!m->delta_v.allFinite()) {
      fail(e, key + ".manoeuvre.delta_v", "[" + number(m->delta_v.x()) + ", " + number(m->delta_v.y()) + ", " +
                                              number(m->delta_v.z()) + "] m/s",
           "is not finite", "three finite velocities, e.g. [0, 10 m/s, 0]");
    }
    if (!std::isfinite(m->specific_impulse) || m->specific_impulse < 0.0) {
      fail(e, key + ".manoeuvre.isp", number(m->specific_impulse) + " s", "is out of range",
           "a specific impulse >= 0 s (0: no mass change), e.g. 220 s");
    }
  }
}

}  // namespace satforge
