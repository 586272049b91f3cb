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

/// `text` with ASCII letters in lower case (for the parsers that accept any case, e.g. frames).
std::string ascii_lower(std::string_view text);

/// The names of an enum's values, in the order messages list them. Names are exact
/// (case-sensitive), as case files write them. `A` further names (aliases) may be accepted for
/// a value, e.g. "j2000" for eme2000: find() and parse() accept them, to_string() and names()
/// give the table's own names, messages show them as "eme2000 (or j2000)".
template <class Enum, std::size_t N, std::size_t A = 0>
struct name_table {
  std::array<std::pair<Enum, std::string_view>, N> entries;
  std::string_view what;  ///< what a value is, for messages, e.g. "an event"
  std::array<std::pair<Enum, std::string_view>, A> aliases{};  ///< further accepted names

  /// The name of `value` ("?" for a value not in the table).
  constexpr std::string_view to_string(Enum value) const {
    for (const auto& e : entries)
      if (e.first == value) return e.second;
    return "?";
  }
  /// The value named `name` (a name or an alias), or nullopt.
  constexpr std::optional<Enum> find(std::string_view name) const {
    for (const auto& e : entries)
      if (e.second == name) return e.first;
    for (const auto& e : aliases)
      if (e.second == name) return e.first;
    return std::nullopt;
  }
  /// Every name, in table order (without the aliases).
  std::vector<std::string_view> names() const {
    std::vector<std::string_view> out;
    for (const auto& e : entries) out.push_back(e.second);
    return out;
  }
  /// "one of a, b, c", aliases after their name: "one of gcrf, eme2000 (or j2000), ...",
  /// "rsw (or qsw, ric)".
  std::string one_of() const {
    std::string s = "one of ";
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) s += ", ";
      s += entries[i].second;
      std::string others;
      for (const auto& a : aliases)
        if (a.first == entries[i].first) others += (others.empty() ? "" : ", ") + std::string(a.second);
      if (!others.empty()) s += " (or " + others + ")";
    }
    return s;
  }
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
