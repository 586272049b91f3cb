/// @file report_writers.cpp  Text, Markdown, JSON and CSV renderings of a report.
#include "satforge/io/report_writers.hpp"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "satforge/analyses/report_ids.hpp"
#include "satforge/core/errors.hpp"

namespace satforge {
namespace {

/// JSON objects keep their keys in the order written (title first, as a reader expects).
using json_object = nlohmann::ordered_json;

/// Tables with more rows than this are shortened in text and Markdown.
constexpr std::size_t max_shown_rows = 20;
/// Rows shown at each end of a shortened table.
constexpr std::size_t edge_rows = 3;

/// About 7 significant digits, without trailing zeros or a padded exponent ("1.2e-5", "3.986004e14").
std::string format_readable(double x) {
  if (x == 0.0) return "0";  // also -0
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.7g", x);
  std::string s = buf;
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exponent = s.substr(e + 1);
  const bool negative = exponent.front() == '-';
  exponent.erase(0, 1);  // the sign
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return s.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

/// The shortest text that reads back as the same double.
std::string format_exact(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string readable(const report_value& v) {
  if (const double* d = std::get_if<double>(&v)) return format_readable(*d);
  return std::get<std::string>(v);
}

std::string column_header(const report_column& c) { return c.unit.empty() ? c.name : c.name + " [" + c.unit + "]"; }

/// Display width of UTF-8 text (code points).
std::size_t width(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

std::string pad_right(const std::string& s, std::size_t w) { return s + std::string(w - std::min(w, width(s)), ' '); }
std::string pad_left(const std::string& s, std::size_t w) { return std::string(w - std::min(w, width(s)), ' ') + s; }

void check_table(const report_table& t) {
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.rows[i].size() != t.columns.size()) {
      throw invalid_input("report table '" + t.name + "': row " + std::to_string(i) + " has " +
                          std::to_string(t.rows[i].size()) + " cells: expected " + std::to_string(t.columns.size()) +
                          " (one per column)");
    }
  }
}

/// The rows a text or Markdown rendering shows: all, or the first and last edge_rows; `gap` is
/// the index in the result after which rows were left out (npos if none).
std::vector<const std::vector<report_value>*> shown_rows(const report_table& t, std::size_t& gap) {
  std::vector<const std::vector<report_value>*> rows;
  gap = std::string::npos;
  const std::size_t n = t.rows.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (n > max_shown_rows && i == edge_rows) {
      gap = rows.size();
      i = n - edge_rows;
    }
    rows.push_back(&t.rows[i]);
  }
  return rows;
}

std::string rows_written_line(const report_table& t) {
  return std::to_string(t.rows.size()) + " rows, written to " + t.name + ".csv";
}

/// Aligned columns, two-space indent; `right[i]` right-aligns column i.
std::string text_grid(const std::vector<std::vector<std::string>>& cells, const std::vector<bool>& right,
                      std::size_t gap_after) {
  if (cells.empty()) return {};
  std::vector<std::size_t> w(cells.front().size(), 0);
  for (const auto& row : cells) {
    for (std::size_t c = 0; c < row.size(); ++c) w[c] = std::max(w[c], width(row[c]));
  }
  std::string out;
  for (std::size_t r = 0; r < cells.size(); ++r) {
    std::string line = " ";
    for (std::size_t c = 0; c < cells[r].size(); ++c) {
      line += (c > 0 ? "  " : " ") + (right[c] ? pad_left(cells[r][c], w[c]) : pad_right(cells[r][c], w[c]));
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
    if (r == gap_after) {
      std::string dots = " ";
      for (std::size_t c = 0; c < w.size(); ++c) dots += (c > 0 ? "  " : " ") + pad_left("...", w[c]);
      out += dots + "\n";
    }
  }
  return out;
}

std::string text_table(const report_table& t) {
  check_table(t);
  std::string out = "  " + (t.title.empty() ? t.name : t.title + " (" + t.name + ")");
  if (t.rows.size() > max_shown_rows) out += ": " + rows_written_line(t);
  out += "\n";
  std::size_t gap = 0;
  const auto rows = shown_rows(t, gap);
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> header;
  for (const auto& c : t.columns) header.push_back(column_header(c));
  cells.push_back(header);
  for (const auto* row : rows) {
    std::vector<std::string> line;
    for (const auto& v : *row) line.push_back(readable(v));
    cells.push_back(line);
  }
  // The header is cells[0], so a gap after shown row i is after cells row i + 1.
  return out + text_grid(cells, std::vector<bool>(t.columns.size(), true),
                         gap == std::string::npos ? std::string::npos : gap);
}

std::string underline(const std::string& title, char c) { return title + "\n" + std::string(width(title), c) + "\n"; }

std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string md_row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + md_escape(c) + " |";
  return s + "\n";
}

std::string md_table(const report_table& t) {
  check_table(t);
  std::string out = "### " + md_escape(t.title.empty() ? t.name : t.title) + " (`" + t.name + "`)\n\n";
  std::vector<std::string> header, rule;
  for (const auto& c : t.columns) {
    header.push_back(column_header(c));
    rule.push_back("---:");
  }
  out += md_row(header);
  std::string rule_line = "|";
  for (const auto& r : rule) rule_line += r + "|";
  out += rule_line + "\n";
  std::size_t gap = 0;
  const auto rows = shown_rows(t, gap);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i == gap) out += md_row(std::vector<std::string>(t.columns.size(), "..."));
    std::vector<std::string> line;
    for (const auto& v : *rows[i]) line.push_back(readable(v));
    out += md_row(line);
  }
  if (t.rows.size() > max_shown_rows) out += "\n*" + rows_written_line(t) + "*\n";
  return out + "\n";
}

json_object json_value(const report_value& v) {
  if (const double* d = std::get_if<double>(&v)) return std::isfinite(*d) ? json_object(*d) : json_object(nullptr);
  return std::get<std::string>(v);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

bool is_safe_file_name(const std::string& name) {
  if (name.empty() || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
  });
}

void write_file(const std::filesystem::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
}

}  // namespace

std::string render_text(const report& r) {
  std::string out = underline(r.title, '=');
  if (!r.case_file.empty()) out += "Case file: " + r.case_file + "\n";
  for (const report_section& s : r.sections) {
    out += "\n" + underline(s.title, '-');
    if (!s.scalars.empty()) {
      std::vector<std::vector<std::string>> cells;
      for (const auto& sc : s.scalars) cells.push_back({sc.name, readable(sc.value), sc.unit, sc.note});
      out += text_grid(cells, {false, true, false, false}, std::string::npos);
    }
    for (const report_table& t : s.tables) out += "\n" + text_table(t);
    if (!s.notes.empty()) {
      out += "\n";
      for (const auto& n : s.notes) out += "  - " + n + "\n";
    }
  }
  if (!r.notes.empty()) {
    out += "\n" + underline("Notes", '-');
    for (const auto& n : r.notes) out += "  - " + n + "\n";
  }
  return out;
}

std::string render_markdown(const report& r) {
  std::string out = "# " + md_escape(r.title) + "\n\n";
  if (!r.case_file.empty()) out += "Case file: `" + r.case_file + "`\n\n";
  for (const report_section& s : r.sections) {
    out += "## " + md_escape(s.title) + "\n\n";
    if (!s.scalars.empty()) {
      out += "| Quantity | Value | Unit | Note |\n|---|---:|---|---|\n";
      for (const auto& sc : s.scalars) out += md_row({sc.name, readable(sc.value), sc.unit, sc.note});
      out += "\n";
    }
    for (const report_table& t : s.tables) out += md_table(t);
    for (const auto& n : s.notes) out += "- " + md_escape(n) + "\n";
    if (!s.notes.empty()) out += "\n";
  }
  if (!r.notes.empty()) {
    out += "## Notes\n\n";
    for (const auto& n : r.notes) out += "- " + md_escape(n) + "\n";
  }
  return out;
}

std::string render_json(const report& r) {
  check_report_ids(r);
  json_object j;
  j["title"] = r.title;
  j["case_file"] = r.case_file;
  j["sections"] = json_object::array();
  for (const report_section& s : r.sections) {
    json_object js;
    js["id"] = report_id(s);
    js["title"] = s.title;
    js["scalars"] = json_object::array();
    for (const auto& sc : s.scalars) {
      js["scalars"].push_back(
          {{"id", report_id(sc)}, {"name", sc.name}, {"value", json_value(sc.value)}, {"unit", sc.unit}, {"note", sc.note}});
    }
    js["tables"] = json_object::array();
    for (const report_table& t : s.tables) {
      check_table(t);
      json_object columns = json_object::array();
      for (const auto& c : t.columns) columns.push_back({{"id", report_id(c)}, {"name", c.name}, {"unit", c.unit}});
      js["tables"].push_back({{"name", t.name}, {"title", t.title}, {"file", t.name + ".csv"}, {"rows", t.rows.size()},
                              {"columns", columns}});
    }
    js["notes"] = s.notes;
    j["sections"].push_back(js);
  }
  j["notes"] = r.notes;
  return j.dump(2) + "\n";
}

std::string render_csv(const report_table& table) {
  check_table(table);
  std::string out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    out += (c > 0 ? "," : "") + csv_field(column_header(table.columns[c]));
  }
  out += "\n";
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      const report_value& v = row[c];
      const double* d = std::get_if<double>(&v);
      out += (c > 0 ? "," : "") + (d ? format_exact(*d) : csv_field(std::get<std::string>(v)));
    }
    out += "\n";
  }
  return out;
}

void write_report_files(const report& r, const std::vector<report_format>& formats, const std::string& directory) {
  namespace fs = std::filesystem;
  // Every check first, so that nothing is written for a bad request.
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) {
    throw invalid_input("report output folder '" + directory + "' does not exist: expected an existing folder");
  }
  const auto chosen = [&](report_format f) { return std::find(formats.begin(), formats.end(), f) != formats.end(); };
  std::vector<const report_table*> tables;
  for (const auto& s : r.sections) {
    for (const auto& t : s.tables) {
      check_table(t);
      if (!is_safe_file_name(t.name)) {
        throw invalid_input("report table name '" + t.name + "' is not a safe file name: expected letters, digits, '_', '-' or '.'");
      }
      for (const auto* other : tables) {
        if (other->name == t.name) throw invalid_input("report table name '" + t.name + "' is used twice: expected unique table names");
      }
      tables.push_back(&t);
    }
  }
  const fs::path dir(directory);
  if (chosen(report_format::text)) write_file(dir / "report.txt", render_text(r));
  if (chosen(report_format::markdown)) write_file(dir / "report.md", render_markdown(r));
  if (chosen(report_format::json)) write_file(dir / "summary.json", render_json(r));
  if (chosen(report_format::csv)) {
    for (const auto* t : tables) write_file(dir / (t->name + ".csv"), render_csv(*t));
  }
}

}  // namespace satforge
