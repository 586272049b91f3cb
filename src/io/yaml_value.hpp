#pragma once
/// @file yaml_value.hpp  (internal to src/io) A YAML node of an input file together with its
/// dotted key and its position, with readers that check types and units and throw
/// invalid_input messages "<file>:<line>:<column>: <key>: <problem>: expected <what>".
/// The only place besides the loader that sees yaml-cpp.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "satforge/core/input_location.hpp"
#include "satforge/core/name_table.hpp"
#include "satforge/core/types.hpp"
#include "satforge/io/quantity.hpp"

namespace satforge::io_detail {

class yaml_map;

/// A YAML node, the dotted key that leads to it (e.g. `orbit.keplerian.eccentricity`, `analyses[0]`)
/// and the file it came from.
class yaml_value {
 public:
  /// `mark` is where the node starts (used when yaml-cpp gives a null node no position).
  yaml_value(YAML::Node node, std::string key, std::shared_ptr<const std::string> file, YAML::Mark mark);

  const YAML::Node& node() const { return m_node; }
  /// The dotted key ("" for the document root).
  const std::string& key() const { return m_key; }
  /// The key of a child: "<key>.<name>".
  std::string child_key(std::string_view name) const;
  /// File, 1-based line and column, and the key.
  input_location location() const;
  /// "<file>:<line>:<column>".
  std::string position() const { return location().describe(); }
  /// The value as written: a scalar's text, or the node in YAML flow style (shortened).
  std::string written() const;
  /// Records that this value was read as the number `si` (validate() then names its position
  /// while the settings still hold it); returns `si`.
  double read_as(double si) const;

  /// Throws invalid_input "<file>:<line>:<column>: <key>: <problem>: expected <expected>".
  [[noreturn]] void fail(const std::string& problem, std::string_view expected) const;
  /// Throws invalid_input "<file>:<line>:<column>: <key>: <message>" (message from a parser).
  [[noreturn]] void fail_with(const std::string& message) const;
  /// Throws the error for a node of the wrong kind ("value '...' is a map", "value is empty", ...).
  [[noreturn]] void fail_type(std::string_view expected) const;

  bool is_null() const { return m_node.IsNull(); }
  /// A scalar as text; a map, a list or nothing is an error.
  std::string as_text(std::string_view expected) const;
  /// A non-empty scalar as text.
  std::string as_nonempty_text(std::string_view expected) const;
  /// true or false (also True, TRUE, False, FALSE; the YAML 1.2 core schema); `expected` for
  /// the message of anything else.
  bool as_bool(std::string_view expected = "true or false") const;
  /// A quantity of dimension `dim` in SI units (plain numbers in `default_unit`); its range is
  /// validate()'s.
  double as_quantity(dimension dim, std::string_view default_unit) const;
  /// A list of three quantities (each as in as_quantity), e.g. `[6878.137 km, 0 km, 0 km]` or
  /// `[6878.137, 0, 0]` in `default_unit`.
  vec3 as_vec3(dimension dim, std::string_view default_unit) const;
  /// The items of a list, keyed "<key>[i]".
  std::vector<yaml_value> as_list(std::string_view expected) const;
  /// A map whose keys are all in `allowed` (an unknown key is an error with a "did you mean"),
  /// each at most once.
  yaml_map as_map(const std::vector<std::string_view>& allowed, std::string_view expected) const;
  /// A map with any scalar keys, each at most once.
  yaml_map as_any_map(std::string_view expected) const;

 private:
  YAML::Node m_node;
  std::string m_key;
  std::shared_ptr<const std::string> m_file;
  YAML::Mark m_mark;
  /// Where the values read from this node's maps and lists are recorded (none: not recorded).
  input_locations* m_locations = nullptr;

  /// `child` of this node, with this node's file and record, recorded there.
  yaml_value child(YAML::Node node, std::string key, YAML::Mark mark) const;
  friend yaml_value parse_document(const std::string&, const std::string&, input_locations*);
};

/// A map read by yaml_value::as_map: its entries in the order written.
class yaml_map {
 public:
  explicit yaml_map(yaml_value self) : m_self(std::move(self)) {}
  /// The map itself (for errors about the whole map, e.g. a missing key).
  const yaml_value& self() const { return m_self; }
  /// The entries in the order written.
  const std::vector<yaml_value>& entries() const { return m_entries; }
  /// The key name of entries()[i] as written.
  const std::string& name(std::size_t i) const { return m_names[i]; }
  /// The value of `name`, if present.
  std::optional<yaml_value> find(std::string_view name) const;
  /// The value of `name`; its absence is an error "missing required key '<name>'".
  yaml_value require(std::string_view name, std::string_view expected) const;

 private:
  friend class yaml_value;
  yaml_value m_self;
  std::vector<std::string> m_names;
  std::vector<YAML::Mark> m_key_marks;
  std::vector<yaml_value> m_entries;
};

/// A name of `table` (with a "did you mean" for anything else), e.g. read_choice(v,
/// shadow_model_names); the one reader of a choice for the case file's sections and events.
template <class Enum, std::size_t N, std::size_t A>
Enum read_choice(const yaml_value& v, const name_table<Enum, N, A>& table) {
  const std::string text = v.as_text(table.one_of());
  if (const auto value = table.find(text)) return *value;
  v.fail(table.unknown(text), table.one_of());
}

/// Parses one YAML document; a syntax error, or more than one document, is an invalid_input
/// naming the file, line and column. Every map entry and list item read from it is recorded in
/// `locations` (when given) under its dotted key, with its position and its text as written.
yaml_value parse_document(const std::string& text, const std::string& display_name,
                          input_locations* locations = nullptr);

}  // namespace satforge::io_detail
