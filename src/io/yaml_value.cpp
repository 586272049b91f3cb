/// @file yaml_value.cpp  Checked reading of YAML nodes with positions for messages.
#include "yaml_value.hpp"

#include <utility>

#include "did_you_mean.hpp"
#include "satforge/core/errors.hpp"

namespace satforge::io_detail {
namespace {

/// Longest value shown in a message as written.
constexpr std::size_t max_written = 60;

YAML::Mark mark_of(const YAML::Node& node, const YAML::Mark& fallback) {
  const YAML::Mark m = node.Mark();
  return m.is_null() ? fallback : m;
}

/// A deep copy of `node` with every map and list in flow style (for one-line messages).
YAML::Node flow_copy(const YAML::Node& node) {
  YAML::Node copy = YAML::Clone(node);
  const auto set_flow = [](auto& self, YAML::Node n) -> void {
    if (n.IsMap() || n.IsSequence()) n.SetStyle(YAML::EmitterStyle::Flow);
    if (n.IsMap()) {
      for (auto it = n.begin(); it != n.end(); ++it) self(self, it->second);
    } else if (n.IsSequence()) {
      for (auto item : n) self(self, item);
    }
  };
  set_flow(set_flow, copy);
  return copy;
}

const char* kind_of(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "a text";
}

}  // namespace

yaml_value::yaml_value(YAML::Node node, std::string key, std::shared_ptr<const std::string> file, YAML::Mark mark)
    : m_node(std::move(node)), m_key(std::move(key)), m_file(std::move(file)), m_mark(mark) {}

yaml_value yaml_value::child(YAML::Node node, std::string key, YAML::Mark mark) const {
  yaml_value out(std::move(node), std::move(key), m_file, mark);
  out.m_locations = m_locations;
  if (m_locations) m_locations->record(out.location(), out.written());
  return out;
}

std::string yaml_value::child_key(std::string_view name) const {
  return m_key.empty() ? std::string(name) : m_key + "." + std::string(name);
}

input_location yaml_value::location() const {
  input_location loc;
  loc.file = *m_file;
  if (!m_mark.is_null()) {
    loc.line = m_mark.line + 1;
    loc.column = m_mark.column + 1;
  }
  loc.key = m_key;
  return loc;
}

std::string yaml_value::written() const {
  if (m_node.IsNull()) return {};
  std::string s;
  if (m_node.IsScalar()) {
    s = m_node.Scalar();
  } else {
    YAML::Emitter out;
    out << flow_copy(m_node);
    s = out.c_str();
  }
  if (s.size() > max_written) {
    std::size_t cut = max_written - 3;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    s = s.substr(0, cut) + "...";
  }
  return s;
}

double yaml_value::read_as(double si) const {
  if (m_locations) m_locations->read_as(m_key, si);
  return si;
}

void yaml_value::fail_with(const std::string& message) const {
  throw invalid_input(position() + ": " + (m_key.empty() ? std::string() : m_key + ": ") + message);
}

void yaml_value::fail(const std::string& problem, std::string_view expected) const {
  fail_with(problem + ": expected " + std::string(expected));
}

void yaml_value::fail_type(std::string_view expected) const {
  if (m_node.IsNull()) fail("value is empty", expected);
  fail("value '" + written() + "' is " + kind_of(m_node), expected);
}

std::string yaml_value::as_text(std::string_view expected) const {
  if (!m_node.IsScalar()) fail_type(expected);
  return m_node.Scalar();
}

std::string yaml_value::as_nonempty_text(std::string_view expected) const {
  std::string s = as_text(expected);
  if (s.find_first_not_of(" \t") == std::string::npos) fail("value '" + s + "' is empty", expected);
  return s;
}

bool yaml_value::as_bool(std::string_view expected) const {
  const std::string s = as_text(expected);
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  fail("value '" + s + "' is not a boolean", expected);
}

double yaml_value::as_quantity(dimension dim, std::string_view default_unit) const {
  const std::string example_text = std::string(describe(dim)) + ", e.g. " + std::string(example(dim));
  const std::string text = as_text(example_text);
  double value = 0.0;
  try {
    value = parse_quantity(text, dim, default_unit);
  } catch (const invalid_input& e) {
    fail_with(e.what());
  }
  return read_as(value);
}

vec3 yaml_value::as_vec3(dimension dim, std::string_view default_unit) const {
  const std::string expected = "a list of 3 values, each " + std::string(describe(dim)) + ", e.g. [" +
                               std::string(example(dim)) + ", 0, 0]";
  const std::vector<yaml_value> items = as_list(expected);
  if (items.size() != 3) fail("value '" + written() + "' has " + std::to_string(items.size()) + " items", expected);
  vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = items[static_cast<std::size_t>(i)].as_quantity(dim, default_unit);
  return v;
}

std::vector<yaml_value> yaml_value::as_list(std::string_view expected) const {
  if (!m_node.IsSequence()) fail_type(expected);
  std::vector<yaml_value> items;
  std::size_t i = 0;
  for (const YAML::Node& item : m_node) {
    // An empty item ("-" alone) has no useful position of its own: report it at the list.
    items.push_back(child(item, m_key + "[" + std::to_string(i) + "]", item.IsNull() ? m_mark : mark_of(item, m_mark)));
    ++i;
  }
  return items;
}

yaml_map yaml_value::as_any_map(std::string_view expected) const {
  if (!m_node.IsMap()) fail_type(expected);
  yaml_map map(*this);
  for (auto it = m_node.begin(); it != m_node.end(); ++it) {
    const yaml_value key_node(it->first, m_key, m_file, mark_of(it->first, m_mark));
    if (!it->first.IsScalar()) key_node.fail("key '" + key_node.written() + "' is " + kind_of(it->first), "a name as key");
    const std::string name = it->first.Scalar();
    const yaml_value key_at(it->first, child_key(name), m_file, mark_of(it->first, m_mark));
    for (std::size_t j = 0; j < map.m_names.size(); ++j) {
      if (map.m_names[j] == name) {
        key_at.fail("key '" + name + "' is given twice (first at " + map.m_entries[j].position() + ")",
                    "each key at most once");
      }
    }
    map.m_names.push_back(name);
    map.m_key_marks.push_back(key_at.m_mark);
    // A value left empty ("epoch:") or a block map or list (which yaml-cpp places at its first
    // item) is reported at its key; scalars and flow collections where they start.
    const bool at_key = it->second.IsNull() ||
                        ((it->second.IsMap() || it->second.IsSequence()) && it->second.Style() != YAML::EmitterStyle::Flow);
    const YAML::Mark value_mark = at_key ? key_at.m_mark : mark_of(it->second, key_at.m_mark);
    map.m_entries.push_back(child(it->second, child_key(name), value_mark));
  }
  return map;
}

yaml_map yaml_value::as_map(const std::vector<std::string_view>& allowed, std::string_view expected) const {
  yaml_map map = as_any_map(expected);
  for (std::size_t i = 0; i < map.m_names.size(); ++i) {
    const std::string& name = map.m_names[i];
    bool known = false;
    for (std::string_view a : allowed) known = known || a == name;
    if (!known) {
      yaml_value(YAML::Node(), child_key(name), m_file, map.m_key_marks[i])
          .fail("unknown key '" + name + "'" + did_you_mean(name, allowed), "one of " + join_names(allowed));
    }
  }
  return map;
}

std::optional<yaml_value> yaml_map::find(std::string_view name) const {
  for (std::size_t i = 0; i < m_names.size(); ++i) {
    if (m_names[i] == name) return m_entries[i];
  }
  return std::nullopt;
}

yaml_value yaml_map::require(std::string_view name, std::string_view expected) const {
  if (auto v = find(name)) return *v;
  m_self.fail("missing required key '" + std::string(name) + "'", expected);
}

yaml_value parse_document(const std::string& text, const std::string& display_name, input_locations* locations) {
  auto file = std::make_shared<const std::string>(display_name);
  const auto at = [&](const YAML::Mark& m) {
    return display_name + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  };
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw invalid_input(at(e.mark) + ": YAML syntax error: " + e.msg + ": expected valid YAML (cases/README.md)");
  }
  if (documents.size() > 1) {
    throw invalid_input(at(documents[1].Mark()) + ": a second YAML document starts here: expected one case per file");
  }
  const YAML::Node root = documents.empty() ? YAML::Node() : documents.front();
  yaml_value out(root, "", std::move(file), root.IsNull() ? YAML::Mark() : mark_of(root, YAML::Mark()));
  out.m_locations = locations;
  return out;
}

}  // namespace satforge::io_detail
