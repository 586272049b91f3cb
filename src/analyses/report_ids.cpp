/// @file report_ids.cpp  Machine ids of report entries (report_ids.hpp).
#include "satforge/analyses/report_ids.hpp"

#include <map>
#include <stdexcept>
#include <vector>

namespace satforge {
namespace {

bool is_lower_or_digit(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'); }

std::string quoted_with_unit(const std::string& name, const std::string& unit) {
  return "'" + name + "'" + (unit.empty() ? "" : " [" + unit + "]");
}

/// Collects the problems of a group of ids (the scalars of a section, the columns of a table):
/// invalid ones and repeated ones, each with the display names that carry it.
/// `what` names the group ("scalar", "table 'geodetic' column"), `kind` an entry ("scalar", "column").
void check_group(const std::string& what, const std::string& kind,
                 const std::vector<std::pair<std::string, std::string>>& entries, std::vector<std::string>& problems) {
  std::map<std::string, std::vector<std::size_t>> users;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string& id = entries[i].first;
    if (!is_valid_report_id(id)) {
      problems.push_back(what + " id '" + id + "' of " + entries[i].second + " (" + kind + " " + std::to_string(i) +
                         ") is not snake_case (a letter, then lowercase letters, digits and single '_')");
    }
    users[id].push_back(i);
  }
  for (const auto& [id, indices] : users) {
    if (indices.size() < 2) continue;
    std::string text = what + " id '" + id + "' is used by ";
    for (std::size_t k = 0; k < indices.size(); ++k) {
      text += (k == 0 ? "" : k + 1 == indices.size() ? " and " : ", ") + entries[indices[k]].second + " (" + kind +
              " " + std::to_string(indices[k]) + ")";
    }
    problems.push_back(text);
  }
}

}  // namespace

std::string derive_report_id(std::string_view display_name) {
  std::string id;
  bool gap = false;
  for (const char c : display_name) {
    const char lower = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    if (is_lower_or_digit(lower)) {
      if (gap && !id.empty()) id += '_';
      id += lower;
      gap = false;
    } else {
      gap = true;
    }
  }
  return id;
}

std::string report_id(const report_scalar& scalar) { return scalar.id.empty() ? derive_report_id(scalar.name) : scalar.id; }
std::string report_id(const report_column& column) { return column.id.empty() ? derive_report_id(column.name) : column.id; }
std::string report_id(const report_section& section) {
  return section.id.empty() ? derive_report_id(section.title) : section.id;
}

bool is_valid_report_id(std::string_view id) {
  if (id.empty() || id.front() < 'a' || id.front() > 'z' || id.back() == '_') return false;
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (id[i] == '_' ? id[i - 1] == '_' : !is_lower_or_digit(id[i])) return false;
  }
  return true;
}

void check_report_ids(const report_section& section) {
  std::vector<std::string> problems;
  const std::string section_id = report_id(section);
  if (!is_valid_report_id(section_id)) {
    problems.push_back("section id '" + section_id + "' is not snake_case (a letter, then lowercase letters, digits and single '_')");
  }
  std::vector<std::pair<std::string, std::string>> scalars;
  for (const report_scalar& s : section.scalars) scalars.emplace_back(report_id(s), quoted_with_unit(s.name, s.unit));
  check_group("scalar", "scalar", scalars, problems);
  for (const report_table& t : section.tables) {
    std::vector<std::pair<std::string, std::string>> columns;
    for (const report_column& c : t.columns) columns.emplace_back(report_id(c), quoted_with_unit(c.name, c.unit));
    check_group("table '" + t.name + "' column", "column", columns, problems);
  }
  if (problems.empty()) return;
  std::string message = "report ids: section '" + section.title + "' (" + section_id + "): ";
  for (std::size_t i = 0; i < problems.size(); ++i) message += (i == 0 ? "" : "; ") + problems[i];
  throw std::logic_error(message + ": expected valid ids unique in a section and in a table (give an entry an "
                                   "explicit id, report.hpp; docs/report-ids.md)");
}

void check_report_ids(const report& r) {
  for (const report_section& s : r.sections) check_report_ids(s);
}

}  // namespace satforge
