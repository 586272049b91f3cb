/// @file event_reader.cpp  `propagation.events:` -> event_settings (event_reader.hpp).
#include "event_reader.hpp"

#include <optional>
#include <string>

#include "satforge/core/errors.hpp"

namespace satforge::io_detail {
namespace {

// The values' ranges are validate_event's (read once, check once).

/// A crossing named `v` (ascending_node, ..., penumbra).
event_settings read_crossing(const yaml_value& v) {
  const std::string expected = "one of " + join_names(crossing_names());
  const std::string text = v.as_nonempty_text(expected);
  const auto kind = event_kind_names.find(text);
  if (!kind) v.fail(event_kind_names.unknown(text), expected);
  if (!is_crossing(*kind)) {
    v.fail("value '" + text + "' needs parameters",
           *kind == event_kind::altitude ? "{altitude: 150 km} (and direction, stop)"
           : *kind == event_kind::date   ? "{date: 2005-01-01T12:00:00Z} or {at: 2 h} (a time after the start)"
                                         : "{manoeuvre: {at: 2 h, delta_v: [0, 10, 0], frame: rsw, isp: 220 s}}");
  }
  return event_settings::crossing(*kind);
}

epoch read_epoch(const yaml_value& v) {
  constexpr std::string_view expected = "an ISO 8601 date and time, e.g. 2005-01-01T12:00:00Z";
  const std::string text = v.as_text(expected);
  try {
    return epoch::parse(text);
  } catch (const invalid_input& e) {
    v.fail("value '" + text + "' is not a valid epoch (" + e.what() + ")", expected);
  }
}

/// An epoch, or a time after the start (plain numbers in s).
event_time read_instant(const yaml_value& v) {
  constexpr std::string_view expected = "a time after the start (e.g. 2 h) or an epoch (e.g. 2005-01-01T12:00:00Z)";
  const std::string text = v.as_text(expected);
  try {
    return event_time{std::nullopt, parse_quantity(text, dimension::time, "s")};
  } catch (const invalid_input&) {
  }
  try {
    return event_time{epoch::parse(text), 0.0};
  } catch (const invalid_input& e) {
    v.fail("value '" + text + "' is neither a time nor an epoch (" + e.what() + ")", expected);
  }
}

manoeuvre_event_settings read_manoeuvre(const yaml_value& v) {
  const yaml_map m = v.as_map({"at", "delta_v", "frame", "isp"},
                              "a map with at and delta_v (and frame, isp), e.g. {at: 2 h, delta_v: [0, 10, 0], "
                              "frame: rsw, isp: 220 s}");
  manoeuvre_event_settings s;
  s.at = read_instant(m.require("at", "the instant of the burn: a time after the start (e.g. 2 h) or an epoch"));
  // Plain numbers are m/s here (not km/s: a manoeuvre's delta-v is small).
  s.delta_v = m.require("delta_v", "a list of 3 velocities in the frame, e.g. [0, 10 m/s, 0] (plain numbers in m/s)")
                  .as_vec3(dimension::velocity, "m/s");
  if (auto f = m.find("frame")) s.frame = read_choice(*f, manoeuvre_frame_names);
  if (auto isp = m.find("isp")) s.specific_impulse = isp->as_quantity(dimension::time, "s");
  return s;
}

/// The forms of a map entry of propagation.events: the key that says what the event is.
enum class event_form { event, altitude, date, at, manoeuvre };
constexpr name_table<event_form, 5> event_form_names{{{{event_form::event, "event"},
                                                      {event_form::altitude, "altitude"},
                                                      {event_form::date, "date"},
                                                      {event_form::at, "at"},
                                                      {event_form::manoeuvre, "manoeuvre"}}},
                                                    "an event form"};

event_settings read_event(const yaml_value& item) {
  const std::string forms = "an event name (" + join_names(crossing_names()) +
                            ") or a map with one of event, altitude, date, at, manoeuvre (and direction, stop, name)";
  if (!item.node().IsMap()) {
    event_settings e = read_crossing(item);
    e.where = item.location();
    return e;
  }
  const yaml_map m = item.as_map({"event", "altitude", "date", "at", "manoeuvre", "direction", "stop", "name"}, forms);
  std::optional<yaml_value> form;
  event_form form_kind = event_form::event;
  for (const auto& [kind, name] : event_form_names.entries) {
    if (auto given = m.find(name)) {
      if (form) given->fail("a second event (" + form->key() + " is given at " + form->position() + ")", forms);
      form = given;
      form_kind = kind;
    }
  }
  if (!form) item.fail("no event is given", "one of event, altitude, date, at or manoeuvre in the map");
  event_settings e;
  switch (form_kind) {
    case event_form::event: e = read_crossing(*form); break;
    case event_form::altitude:
      e.event = altitude_event_settings{form->as_quantity(dimension::length, "km")};
      break;
    case event_form::date: e.event = date_event_settings{event_time{read_epoch(*form), 0.0}}; break;
    case event_form::at: e.event = date_event_settings{read_instant(*form)}; break;
    case event_form::manoeuvre: e.event = read_manoeuvre(*form); break;
  }
  if (auto d = m.find("direction")) e.direction = read_choice(*d, event_direction_names);
  if (auto s = m.find("stop")) e.stop = s->as_bool();
  if (auto n = m.find("name")) e.name = n->as_nonempty_text("a name for the report, e.g. re-entry");
  e.where = item.location();
  return e;
}

}  // namespace

std::vector<event_settings> read_events(const yaml_value& v) {
  std::vector<event_settings> out;
  if (v.is_null()) return out;
  for (const yaml_value& item :
       v.as_list("a list of events, e.g. [ascending_node, {altitude: 150 km, direction: decreasing, stop: true}]")) {
    out.push_back(read_event(item));
  }
  return out;
}

}  // namespace satforge::io_detail
