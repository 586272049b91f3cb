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

/// Throws unless `value` is inside `range`.
inline void check(const input_location& where, const std::string& key, double value, const case_rules::value_range& range) {
  if (!range.contains(value)) fail(where, key, case_rules::shown(value, range), "is out of range", range.expected);
}

/// Each component of `value` inside `range` (key[0], key[1], key[2]).
inline void check(const input_location& where, const std::string& key, const vec3& value, const case_rules::value_range& range) {
  for (int i = 0; i < 3; ++i) check(where, key + "[" + std::to_string(i) + "]", value[i], range);
}

/// 'name' (a name in a message).
inline std::string quoted(std::string_view name) { return "'" + std::string(name) + "'"; }

/// Throws unless x is finite and > 0.
inline void require_positive(const input_location& at, const std::string& key, double x, std::string_view expected) {
  if (!(x > 0.0 && std::isfinite(x))) fail(at, key, case_rules::number_text(x), "is not > 0", expected);
}

}  // namespace satforge::settings_checks
