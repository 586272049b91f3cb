#pragma once
/// @file input_location.hpp  Where a value came from in an input file, for error messages.
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>

namespace satforge {

/// A position in an input file: file name, 1-based line and column (0 when unknown), and the
/// dotted key path (e.g. `orbit.keplerian.eccentricity`).
struct input_location {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;
  /// "file:line:column" (or as much of it as is known).
  std::string describe() const {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
    return s;
  }
};

/// Where each key of an input file came from: the case reader records every key it reads (the
/// dotted key, e.g. `forces.gravity.degree`, `analyses[2].disturbance_torques.orbits`,
/// `orbit.cartesian.position[0]`) with its position and its value as written, and validate()
/// looks a key up to name that position and that text in its messages. Settings built in C++ or
/// Python have an empty map: their messages name the fallback position (the case, or nothing).
class input_locations {
 public:
  /// One recorded key: its position (input_location::key is the dotted key), its value as
  /// written in the file (a scalar's text, or a map or list in flow style, shortened) and, for a
  /// number, the SI value read from it.
  struct entry {
    input_location where;
    std::string written;
    double value = std::numeric_limits<double>::quiet_NaN();  ///< SI; NaN: not read as a number

    /// Whether the number read from the file is `si` (within 1e-12, for values converted back,
    /// e.g. an irradiance from a pressure): false once the settings were changed after loading.
    bool holds(double si) const { return std::abs(value - si) <= 1e-12 * std::abs(si); }
  };

  /// Records `where.key` (a key read twice keeps its first position).
  void record(input_location where, std::string written) {
    std::string key = where.key;
    m_entries.emplace(std::move(key), entry{std::move(where), std::move(written)});
  }
  /// Records that `key` was read as the number `si` (SI units).
  void read_as(std::string_view key, double si) {
    const auto it = m_entries.find(key);
    if (it != m_entries.end()) it->second.value = si;
  }
  /// The entry of `key`, or nullptr when the reader did not record it.
  const entry* find(std::string_view key) const {
    const auto it = m_entries.find(key);
    return it == m_entries.end() ? nullptr : &it->second;
  }
  /// Whether `key` was given in the file.
  bool has(std::string_view key) const { return find(key) != nullptr; }
  /// The position of `key`, or `fallback` when it was not recorded.
  input_location at(std::string_view key, const input_location& fallback) const {
    const entry* e = find(key);
    return e ? e->where : fallback;
  }
  /// Number of recorded keys.
  std::size_t size() const { return m_entries.size(); }

 private:
  std::map<std::string, entry, std::less<>> m_entries;
};

}  // namespace satforge
