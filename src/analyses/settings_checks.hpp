#pragma once
/// @file settings_checks.hpp  (internal to src/) The checks validate() makes of settings against
/// the value rules of case_rules.hpp, with the one message form
/// "<where>: <key>: value <value> <problem>: expected <expected>".
#include <string>
#include <string_view>

#include "case_rules.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/input_location.hpp"
#include "satforge/core/types.hpp"

namespace satforge::settings_checks {

/// Throws "<where>: <key>: value <value> <problem>: expected <expected>".
[[noreturn]] inline void fail(const input_location& where, const std::string& key, const std::string& value,
                              const std::string& problem, std::string_view expected) {
  throw invalid_input(where.describe() + ": " + key + ": value " + value + " " + problem + ": expected " +
                      std::string(expected));
}

/// Where validate() reports a key: the position the case reader recorded for it (the value in the
/// case file, e.g. x.yaml:7:35) with the value as written there, while the settings still hold
/// what the file said; else `fallback` and the value as validate() shows it (settings built in
/// C++ or Python, changed after loading, or a key the file left out).
struct report_site {
  const input_locations& locations;
  input_location fallback;

  /// The recorded entry of `key` if the settings still hold the number `si` read from it.
  const input_locations::entry* number(const std::string& key, double si) const {
    const input_locations::entry* e = locations.find(key);
    return e && e->holds(si) ? e : nullptr;
  }
  /// The recorded entry of `key` if its text is `shown` (as it is or in quotes: a name, a pattern).
  const input_locations::entry* text(const std::string& key, const std::string& shown) const {
    const input_locations::entry* e = locations.find(key);
    return e && (shown == e->written || shown == "'" + e->written + "'") ? e : nullptr;
  }
  /// Whether the case file gave `key`.
  bool given(const std::string& key) const { return locations.has(key); }
  /// The position of `key` (a map or a list of the case file), else `fallback`.
  input_location at(const std::string& key) const { return locations.at(key, fallback); }
};

/// Throws "<where>: <key>: value '<as written>' <problem>: expected <expected>" at the position of
/// `entry` when there is one, else "<fallback>: <key>: value <shown> ...".
[[noreturn]] inline void fail(const report_site& site, const input_locations::entry* entry, const std::string& key,
                              const std::string& shown, const std::string& problem, std::string_view expected) {
  if (entry) fail(entry->where, key, "'" + entry->written + "'", problem, expected);
  fail(site.fallback, key, shown, problem, expected);
}

/// A name or text `shown` of `key`: at its position in the case file when the file wrote it so.
[[noreturn]] inline void fail(const report_site& site, const std::string& key, const std::string& shown,
                              const std::string& problem, std::string_view expected) {
  fail(site, site.text(key, shown), key, shown, problem, expected);
}

/// The number `si` of `key` (`shown` in its display unit): at its position in the case file while
/// the settings hold the number read there.
[[noreturn]] inline void fail(const report_site& site, const std::string& key, double si, const std::string& shown,
                              const std::string& problem, std::string_view expected) {
  fail(site, site.number(key, si), key, shown, problem, expected);
}

/// A key the case file should not have given (`site.given(key)`): at its position, as written.
[[noreturn]] inline void fail_given(const report_site& site, const std::string& key, const std::string& problem,
                                    std::string_view expected) {
  fail(site, site.locations.find(key), key, "", problem, expected);
}

/// Throws unless `value` is inside `range`: "value '<as written>' is out of range: expected ..."
/// at the value's position in the case file, or the value in the range's display unit.
inline void check(const report_site& site, const std::string& key, double value, const case_rules::value_range& range) {
  if (!range.contains(value)) fail(site, key, value, case_rules::shown(value, range), "is out of range", range.expected);
}

/// Each component of `value` inside `range` (key[0], key[1], key[2]).
inline void check(const report_site& site, const std::string& key, const vec3& value, const case_rules::value_range& range) {
  for (int i = 0; i < 3; ++i) check(site, key + "[" + std::to_string(i) + "]", value[i], range);
}

/// Throws unless `value` is inside `range`.
inline void check(const input_location& where, const std::string& key, double value, const case_rules::value_range& range) {
  if (!range.contains(value)) fail(where, key, case_rules::shown(value, range), "is out of range", range.expected);
}

/// Each component of `value` inside `range` (key[0], key[1], key[2]).
inline void check(const input_location& where, const std::string& key, const vec3& value, const case_rules::value_range& range) {
  for (int i = 0; i < 3; ++i) check(where, key + "[" + std::to_string(i) + "]", value[i], range);
}

/// Throws unless `value` is in [lower, upper] ("value '8' is out of range: expected <expected>").
inline void check_integer(const report_site& site, const std::string& key, int value, int lower, int upper,
                          std::string_view expected) {
  if (value < lower || value > upper) fail(site, key, double(value), std::to_string(value), "is out of range", expected);
}

/// 'name' (a name in a message).
inline std::string quoted(std::string_view name) { return "'" + std::string(name) + "'"; }

/// Throws unless x is finite and > 0.
inline void require_positive(const input_location& at, const std::string& key, double x, std::string_view expected) {
  if (!(x > 0.0 && std::isfinite(x))) fail(at, key, case_rules::number_text(x), "is not > 0", expected);
}

}  // namespace satforge::settings_checks
