#pragma once
/// @file report_writers.hpp  Renders a report (analyses/report.hpp) as terminal text, Markdown,
/// summary.json and one CSV file per table, and writes those files into an output folder.
///
/// Numbers: text and Markdown show about 7 significant digits ("6878.137", "1.2e-5");
/// JSON and CSV carry every number at full precision (the shortest text that reads back as the
/// same double). Tables with more than 20 rows are shown in text and Markdown as their first
/// and last rows and a line "N rows, written to <name>.csv".
#include <string>
#include <vector>

#include "satforge/analyses/report.hpp"

namespace satforge {

/// The readable terminal report: title, case file, one block per section with an aligned
/// scalar table (name, value, unit, note), its tables and its notes, then the case notes.
std::string render_text(const report& r);

/// The same content as Markdown (headings, pipe tables, bullet notes).
std::string render_markdown(const report& r);

/// summary.json: {"title", "case_file", "sections": [{"id", "title", "scalars": [{"id", "name",
/// "value", "unit", "note"}], "tables": [{"name", "title", "file", "rows", "columns": [{"id",
/// "name", "unit"}]}], "notes"}], "notes"}. Scalar values are JSON numbers (null if not finite) or
/// strings. Each "id" is the entry's machine id (report_ids.hpp: explicit, or derived from the
/// display name); a table's machine id is its name. Throws std::logic_error if the ids are not
/// valid and unique (check_report_ids).
std::string render_json(const report& r);

/// One table as CSV (RFC 4180 quoting): a header of "name [unit]" per column ("name" alone for
/// an empty unit), then one line per row, numbers at full precision. Throws invalid_input if a
/// row does not have one cell per column.
std::string render_csv(const report_table& table);

/// Writes the report into the existing folder `directory`: text -> report.txt, markdown ->
/// report.md, json -> summary.json, csv -> <table name>.csv for every table. Throws
/// invalid_input for a missing folder, a table name that is not a safe file name
/// ([A-Za-z0-9_.-], not starting with '.') or is used twice, or a malformed table, all before
/// anything is written; std::runtime_error if a file cannot be written.
void write_report_files(const report& r, const std::vector<report_format>& formats, const std::string& directory);

}  // namespace satforge
