// Machine ids of report entries (analyses/report_ids.hpp): the derivation rule, the snake_case
// check, and check_report_ids, which throws std::logic_error naming bad or repeated ids. The
// expected ids follow from the rule as report_ids.hpp and docs/report-ids.md state it. Every
// shipped case goes through check_report_ids in run_case (ctest case-run:<case>), and
// case-golden:<case> checks the ids of its summary.json again.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "satforge/analyses/report_ids.hpp"

using namespace satforge;
using Catch::Matchers::Contains;

namespace {

report_section section_with(std::vector<report_scalar> scalars) {
  report_section s;
  s.title = "Actuator sizing";
  s.id = "actuator_sizing";
  s.scalars = std::move(scalars);
  return s;
}

}  // namespace

TEST_CASE("derive_report_id: lowercase, every run of other characters one '_', trimmed", "[analyses][report_ids]") {
  CHECK(derive_report_id("semi-major axis") == "semi_major_axis");
  CHECK(derive_report_id("RAAN") == "raan");
  CHECK(derive_report_id("mean F10.7 (81-day)") == "mean_f10_7_81_day");
  CHECK(derive_report_id("  right-hand-side  evaluations ") == "right_hand_side_evaluations");
  CHECK(derive_report_id("epoch (UTC)") == "epoch_utc");
  CHECK(derive_report_id("erosion depth 2005") == "erosion_depth_2005");
  CHECK(derive_report_id("Grün flux") == "gr_n_flux");  // non-ASCII bytes are separators
  CHECK(derive_report_id("B*") == "b");                 // why "B*" carries the explicit id "bstar"
  CHECK(derive_report_id("|B|") == "b");
  CHECK(derive_report_id("--") == "");
}

TEST_CASE("report_id: the explicit id, else the derived one", "[analyses][report_ids]") {
  CHECK(report_id(report_scalar{"B*", 1e-4, "1/Earth radii", "TLE", "bstar"}) == "bstar");
  CHECK(report_id(report_scalar{"semi-major axis", 7000.0, "km", ""}) == "semi_major_axis");
  CHECK(report_id(report_column{"|B|", "T", "field_magnitude"}) == "field_magnitude");
  CHECK(report_id(report_column{"epoch (UTC)", ""}) == "epoch_utc");
  report_section s;
  s.title = "Sun-synchronous orbit";
  CHECK(report_id(s) == "sun_synchronous_orbit");
  s.id = "design_sso";
  CHECK(report_id(s) == "design_sso");
}

TEST_CASE("is_valid_report_id: snake_case only", "[analyses][report_ids]") {
  for (const char* good : {"a", "semi_major_axis", "erosion_depth_2005", "f10_7", "x1"}) CHECK(is_valid_report_id(good));
  for (const char* bad : {"", "2x", "_a", "a_", "a__b", "Semi", "a-b", "a b", "a.b"}) CHECK_FALSE(is_valid_report_id(bad));
}

TEST_CASE("check_report_ids: repeated scalar ids are a logic error naming both entries", "[analyses][report_ids]") {
  const report_section twice = section_with({{"unloading torque", 1e-3, "N m", ""},
                                             {"unloading dipole", 2.0, "A m^2", ""},
                                             {"unloading torque", 1e-3, "N m", "given B_min"}});
  CHECK_THROWS_AS(check_report_ids(twice), std::logic_error);
  CHECK_THROWS_WITH(check_report_ids(twice),
                    "report ids: section 'Actuator sizing' (actuator_sizing): scalar id 'unloading_torque' is used by "
                    "'unloading torque' [N m] (scalar 0) and 'unloading torque' [N m] (scalar 2): expected valid ids "
                    "unique in a section and in a table (give an entry an explicit id, report.hpp; docs/report-ids.md)");
  // Two display names that derive the same id collide as well; an explicit id resolves it.
  CHECK_THROWS_WITH(check_report_ids(section_with({{"RAAN", 1.0, "deg", ""}, {"raan", 2.0, "deg", ""}})),
                    Contains("scalar id 'raan' is used by 'RAAN' [deg] (scalar 0) and 'raan' [deg] (scalar 1)"));
  CHECK_NOTHROW(check_report_ids(section_with({{"unloading torque", 1e-3, "N m", "", "unloading_torque_model"},
                                               {"unloading torque", 1e-3, "N m", "", "unloading_torque_given"}})));
}

TEST_CASE("check_report_ids: ids that are not snake_case are a logic error", "[analyses][report_ids]") {
  CHECK_THROWS_WITH(check_report_ids(section_with({{"|B|", 1.0, "T", "", "B"}})),
                    Contains("scalar id 'B' of '|B|' [T] (scalar 0) is not snake_case"));
  CHECK_THROWS_WITH(check_report_ids(section_with({{"--", 1.0, "", ""}})), Contains("scalar id '' of '--' (scalar 0)"));
  report_section s = section_with({});
  s.id = "Actuator sizing";
  CHECK_THROWS_WITH(check_report_ids(s), Contains("section id 'Actuator sizing' is not snake_case"));
}

TEST_CASE("check_report_ids: column ids unique within a table, free across tables", "[analyses][report_ids]") {
  report_section s = section_with({});
  report_table a;
  a.name = "worst_case_torques";
  a.columns = {{"torque", ""}, {"force", "N"}, {"torque", "N m"}};
  report_table b;
  b.name = "torque_statistics";
  b.columns = {{"torque", "", "source"}, {"max |T|", "N m", "max_abs"}};
  s.tables = {a, b};
  CHECK_THROWS_WITH(check_report_ids(s), Contains("table 'worst_case_torques' column id 'torque' is used by 'torque' "
                                                  "(column 0) and 'torque' [N m] (column 2)"));
  s.tables[0].columns[0].id = "source";  // the same id as a column of the other table: allowed
  CHECK_NOTHROW(check_report_ids(s));
  report r;
  r.sections = {s, s};  // two sections of one analysis share their ids
  CHECK_NOTHROW(check_report_ids(r));
  r.sections[1].scalars = {{"a", 1.0, "", ""}, {"A", 2.0, "", ""}};
  CHECK_THROWS_AS(check_report_ids(r), std::logic_error);
}
