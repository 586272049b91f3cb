/// @file erosion_materials.cpp  The erosion-yield table (erosion_materials.hpp).
#include "satforge/environment/erosion_materials.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"

namespace satforge {
namespace {

/// Splits a CSV line on commas, honouring double quotes.
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  return cells;
}

double number(const std::string& cell, const std::string& where, const char* column) {
  try {
    std::size_t used = 0;
    const double x = std::stod(cell, &used);
    if (used == cell.size() && std::isfinite(x) && x >= 0.0) return x;
  } catch (const std::exception&) {
  }
  throw invalid_input(where + ": " + column + " '" + cell + "' is not a number >= 0");
}

}  // namespace

erosion_material_table erosion_material_table::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw invalid_input(path + ": cannot open the erosion-yield table: expected a readable CSV file");
  erosion_material_table table;
  table.m_source = path;
  std::string line;
  int line_number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_number);
    const std::vector<std::string> cells = split_csv(line);
    if (!header) {
      if (line.rfind("key,name,yield_cm3_per_atom,density_g_cm3,source", 0) != 0) {
        throw invalid_input(where + ": header '" + line +
                            "': expected key,name,yield_cm3_per_atom,density_g_cm3,source");
      }
      header = true;
      continue;
    }
    if (cells.size() != 5) {
      throw invalid_input(where + ": " + std::to_string(cells.size()) + " columns: expected 5 (key, name, yield, density, source)");
    }
    erosion_material m;
    m.key = cells[0];
    m.name = cells[1];
    m.yield = number(cells[2], where, "yield") * 1e-6;
    m.density = number(cells[3], where, "density") * 1e3;
    m.source = cells[4];
    if (m.key.empty() || table.contains(m.key)) throw invalid_input(where + ": key '" + m.key + "' is empty or repeated");
    table.m_materials.push_back(std::move(m));
  }
  if (table.m_materials.empty()) throw invalid_input(path + ": no materials: expected a header and at least one row");
  return table;
}

erosion_material_table erosion_material_table::load_default() {
  return load(data_path("environment/erosion_yields.csv"));
}

bool erosion_material_table::contains(const std::string& key) const {
  for (const auto& m : m_materials) {
    if (m.key == key) return true;
  }
  return false;
}

const erosion_material& erosion_material_table::find(const std::string& key) const {
  for (const auto& m : m_materials) {
    if (m.key == key) return m;
  }
  std::string names;
  for (const auto& m : m_materials) names += (names.empty() ? "" : ", ") + m.key;
  throw invalid_input("erosion material '" + key + "' is not in " + m_source + ": expected one of " + names);
}

}  // namespace satforge
