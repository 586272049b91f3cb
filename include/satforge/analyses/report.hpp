#pragma once
/// @file report.hpp  The uniform report every analysis renders into: named scalars with units
/// and sources, tables (time series and summary tables) and notes. Writers in io/ turn it into
/// terminal text, Markdown, summary.json and CSV.
///
/// Machine ids: every scalar and column carries, beside its display name and unit, an `id`
/// (snake_case, unit-free, stable across releases) that summary.json writes so that a script does
/// not match on display text. An analysis leaves `id` empty where the id derived from the display
/// name is good (report_ids.hpp: "semi-major axis" -> "semi_major_axis") and sets it where the name
/// holds symbols or units ("B*" -> "bstar"). The rule and the ids of every analysis:
/// docs/report-ids.md.
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "satforge/core/name_table.hpp"

namespace satforge {

/// The files a report is written as (output.formats, the CLI's --format; io/report_writers.hpp).
enum class report_format {
  text,      ///< report.txt, the terminal text
  markdown,  ///< report.md
  json,      ///< summary.json
  csv,       ///< one <table name>.csv per table
};

/// The one name table of report_format.
inline constexpr name_table<report_format, 4> report_format_names{
    {{{report_format::text, "text"},
      {report_format::markdown, "markdown"},
      {report_format::json, "json"},
      {report_format::csv, "csv"}}},
    "a report format"};

/// "text", "markdown", "json" or "csv".
inline std::string_view to_string(report_format format) { return report_format_names.to_string(format); }

/// A report value: a number or a text.
using report_value = std::variant<double, std::string>;

/// A named value with its unit and, where it matters, where it came from or how it was made.
struct report_scalar {
  std::string name;     ///< e.g. "semi-major axis"
  report_value value;   ///< a number in `unit`, or a text
  std::string unit;     ///< e.g. "km", "deg", "" for dimensionless
  std::string note;     ///< source, assumption or comparison (may be empty)
  std::string id{};     ///< machine id; empty: derived from `name` (report_ids.hpp)
};

/// A column of a table: its name and unit (CSV headers become "name [unit]").
struct report_column {
  std::string name;
  std::string unit;
  std::string id{};  ///< machine id; empty: derived from `name` (report_ids.hpp)
};

/// A table: a time series (many rows, written to CSV) or a summary table (few rows, printed).
struct report_table {
  std::string name;                             ///< file-name-safe identifier, e.g. "state_gcrf" (its machine id)
  std::string title;                            ///< human title
  std::vector<report_column> columns;
  std::vector<std::vector<report_value>> rows;  ///< each row has columns.size() cells
};

/// A section of the report, one per analysis (or per part of one).
struct report_section {
  std::string title;
  std::vector<report_scalar> scalars;
  std::vector<report_table> tables;
  std::vector<std::string> notes;  ///< assumptions, defaults used, caveats
  /// Machine id: the analysis's case-file name, e.g. "propagate" (set by run_case; two sections of
  /// one analysis listed twice share it); empty: derived from `title` (report_ids.hpp).
  std::string id{};
};

/// The whole report of a case run.
struct report {
  std::string title;                 ///< case name
  std::string case_file;             ///< path of the case file ("" when built in code)
  std::vector<report_section> sections;
  std::vector<std::string> notes;    ///< case-level notes (defaults applied, versions)
};

}  // namespace satforge
