#pragma once
/// @file report_ids.hpp  The machine ids of a report's scalars, columns and sections (report.hpp):
/// the one rule that derives an id from a display name, and the check that a report's ids are
/// usable (docs/report-ids.md lists the ids of every analysis).
#include <string>
#include <string_view>

#include "satforge/analyses/report.hpp"

namespace satforge {

/// The id derived from a display name: ASCII letters lowercased and digits kept, every run of
/// other characters (spaces, punctuation, symbols, non-ASCII bytes) made one '_', leading and
/// trailing '_' removed. "semi-major axis" -> "semi_major_axis", "RAAN" -> "raan",
/// "mean F10.7 (81-day)" -> "mean_f10_7_81_day"; "B*" -> "b" is why a name with symbols or units
/// gets an explicit id instead.
std::string derive_report_id(std::string_view display_name);

/// The scalar's id: `id` if set, else derive_report_id(name).
std::string report_id(const report_scalar& scalar);
/// The column's id: `id` if set, else derive_report_id(name).
std::string report_id(const report_column& column);
/// The section's id: `id` if set (the analysis name, run_case), else derive_report_id(title).
std::string report_id(const report_section& section);

/// True for snake_case: a lowercase ASCII letter, then lowercase letters, digits and single '_'
/// between them ("semi_major_axis", "erosion_depth_2005"; not "", "2x", "a__b", "a_", "Ab").
bool is_valid_report_id(std::string_view id);

/// Checks the ids of a section: every scalar id, column id and the section id valid
/// (is_valid_report_id), the scalar ids unique in the section and the column ids unique in their
/// table. Throws std::logic_error (a programming error of the analysis, not of the input) naming
/// the section, each bad or repeated id and the display names that carry it, e.g.
/// "report ids: section 'Actuator sizing' (actuator_sizing): scalar id 'unloading_torque' is
/// used by 'unloading torque' [N m] (scalar 11) and 'unloading torque' [N m] (scalar 14):
/// expected ids unique in a section (give one an explicit id, report.hpp)".
void check_report_ids(const report_section& section);

/// check_report_ids for every section of the report (run_case and render_json call it).
void check_report_ids(const report& r);

}  // namespace satforge
