#pragma once
// Test helpers: a report's tables, scalars and cells by display name (a failed lookup fails the test).
#include <catch2/catch.hpp>

#include <string>

#include "satforge/analyses/report.hpp"

namespace satforge::test {

inline const report_table& table(const report_section& s, const std::string& name) {
  for (const report_table& t : s.tables)
    if (t.name == name) return t;
  FAIL("no table " << name);
  throw;
}

inline const report_value& scalar(const report_section& s, const std::string& name) {
  for (const report_scalar& v : s.scalars)
    if (v.name == name) return v.value;
  FAIL("no scalar " << name);
  throw;
}

inline double number(const report_section& s, const std::string& name) { return std::get<double>(scalar(s, name)); }
inline std::string text(const report_section& s, const std::string& name) { return std::get<std::string>(scalar(s, name)); }

/// Column `name` of `t`'s row `row` as a number.
inline double cell(const report_table& t, std::size_t row, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i].name == name) return std::get<double>(t.rows[row][i]);
  FAIL("no column " << name);
  throw;
}

}  // namespace satforge::test
