#pragma once
/// @file name_table.hpp  One name table per enum (DESIGN.md, "Every choice is an enum with one
/// name table"): to_string, parse with a "did you mean" suggestion and the "expected one of ..."
/// text, shared by the case loader, validate(), the factories and the bindings. Also the
/// suggestion helpers themselves (edit distance, closest name).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "satforge/core/errors.hpp"

namespace satforge {

/// Optimal-string-alignment (Damerau-Levenshtein with adjacent transpositions) distance between
/// two names, compared case-insensitively.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is close enough to be a plausible misspelling
/// (distance <= 2 and less than half the word's length, at least 1), else "".
std::string closest_name(std::string_view word, const std::vector<std::string_view>& candidates);

/// " (did you mean 'x'?)" for the closest candidate, or "" when none is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& candidates);

/// "a, b, c" (the candidates joined by ", ").
std::string join_names(const std::vector<std::string_view>& names);

/// The names of an enum's values, in the order messages list them. Names are exact
/// (case-sensitive), as case files write them.
template <class Enum, std::size_t N>
struct name_table {
  std::array<std::pair<Enum, std::string_view>, N> entries;
  std::string_view what;  ///< what a value is, for messages, e.g. "an event"

  /// The name of `value` ("?" for a value not in the table).
  constexpr std::string_view to_string(Enum value) const {
    for (const auto& e : entries)
      if (e.first == value) return e.second;
    return "?";
  }
  /// The value named `name`, or nullopt.
  constexpr std::optional<Enum> find(std::string_view name) const {
    for (const auto& e : entries)
      if (e.second == name) return e.first;
    return std::nullopt;
  }
  /// Every name, in table order.
  std::vector<std::string_view> names() const {
    std::vector<std::string_view> out;
    for (const auto& e : entries) out.push_back(e.second);
    return out;
  }
  /// "one of a, b, c".
  std::string one_of() const { return "one of " + join_names(names()); }
  /// "value 'x' is not <what> (did you mean 'y'?)": the problem part of a message.
  std::string unknown(std::string_view name) const {
    return "value '" + std::string(name) + "' is not " + std::string(what) + did_you_mean(name, names());
  }
  /// The value named `name`; throws invalid_input "<context>: value 'x' is not <what> (did you
  /// mean 'y'?): expected one of ..." (context: e.g. a key, may be empty).
  Enum parse(std::string_view name, std::string_view context = {}) const {
    if (const auto v = find(name)) return *v;
    throw invalid_input((context.empty() ? std::string() : std::string(context) + ": ") + unknown(name) +
                        ": expected " + one_of());
  }
};

}  // namespace satforge
