// Report writers: CSV headers with units and full-precision numbers, JSON that parses back with
// the same values, text and Markdown that show the scalars and shorten long tables, and files.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "satforge/analyses/report_ids.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/io/report_writers.hpp"

using namespace satforge;
using Catch::Matchers::Contains;

namespace {

/// A time series of `n` rows: t [s], x [km] (with a value that needs 17 digits), a text column.
report_table series(const std::string& name, std::size_t n) {
  report_table t;
  t.name = name;
  t.title = "State " + name;
  t.columns = {{"t", "s"}, {"x", "km"}, {"label", ""}};
  for (std::size_t i = 0; i < n; ++i) {
    t.rows.push_back({600.0 * static_cast<double>(i), 0.1 + 0.2 + static_cast<double>(i), std::string("row") + std::to_string(i)});
  }
  return t;
}

report sample_report() {
  report r;
  r.title = "Two-body demonstration";
  r.case_file = "cases/two_body.yaml";
  report_section s;
  s.title = "Orbit";
  s.scalars = {{"semi-major axis", 6878.137, "km", "from the case"},
               {"period", 5676.977164, "s", ""},
               {"GM", 3.986004415e14, "m^3/s^2", "EGM96"},
               {"small", 1.2e-5, "N m", ""},
               {"epoch", std::string("2005-01-01T00:00:00.000Z"), "", "UTC"}};
  s.tables = {series("elements", 3), series("state_gcrf", 50)};
  s.notes = {"two-body motion only"};
  r.sections.push_back(s);
  r.notes = {"propagation.step = 600 s (default)"};
  return r;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh empty folder under the system temporary folder, removed at the end of the test.
struct temp_folder {
  std::filesystem::path path;
  temp_folder() {
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path = std::filesystem::temp_directory_path() / ("satforge-io-test-" + std::to_string(stamp));
    std::filesystem::create_directories(path);
  }
  ~temp_folder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::size_t count() const {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(path), std::filesystem::directory_iterator()));
  }
};

}  // namespace

TEST_CASE("csv: header with units and full-precision rows", "[io][writers]") {
  const auto lines = lines_of(render_csv(series("s", 2)));
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == "t [s],x [km],label");
  CHECK(lines[1] == "0,0.30000000000000004,row0");  // 0.1 + 0.2 needs 17 digits to read back
  CHECK(lines[2] == "600,1.3,row1");
  // Every number reads back as the same double.
  CHECK(std::stod("0.30000000000000004") == 0.1 + 0.2);
}

TEST_CASE("csv: quoting and malformed tables", "[io][writers]") {
  report_table t;
  t.name = "q";
  t.columns = {{"name, with comma", ""}, {"v", "m"}};
  t.rows = {{std::string("say \"hi\""), 1e-300}, {std::string("a,b"), -2.5}};
  const auto lines = lines_of(render_csv(t));
  CHECK(lines[0] == "\"name, with comma\",v [m]");
  CHECK(lines[1] == "\"say \"\"hi\"\"\",1e-300");
  CHECK(lines[2] == "\"a,b\",-2.5");
  t.rows.push_back({1.0});
  CHECK_THROWS_WITH(render_csv(t), "report table 'q': row 2 has 1 cells: expected 2 (one per column)");
}

TEST_CASE("json: parses back with the values at full precision", "[io][writers]") {
  const report r = sample_report();
  const auto j = nlohmann::json::parse(render_json(r));
  CHECK(j.at("title") == "Two-body demonstration");
  CHECK(j.at("case_file") == "cases/two_body.yaml");
  const auto& sec = j.at("sections").at(0);
  CHECK(sec.at("title") == "Orbit");
  CHECK(sec.at("scalars").at(0).at("name") == "semi-major axis");
  CHECK(sec.at("scalars").at(0).at("value").get<double>() == 6878.137);
  CHECK(sec.at("scalars").at(0).at("unit") == "km");
  CHECK(sec.at("scalars").at(0).at("note") == "from the case");
  CHECK(sec.at("scalars").at(1).at("value").get<double>() == 5676.977164);
  CHECK(sec.at("scalars").at(2).at("value").get<double>() == 3.986004415e14);
  CHECK(sec.at("scalars").at(4).at("value") == "2005-01-01T00:00:00.000Z");
  const auto& table = sec.at("tables").at(1);
  CHECK(table.at("name") == "state_gcrf");
  CHECK(table.at("title") == "State state_gcrf");
  CHECK(table.at("file") == "state_gcrf.csv");
  CHECK(table.at("rows") == 50);
  CHECK(table.at("columns").at(1).at("name") == "x");
  CHECK(table.at("columns").at(1).at("unit") == "km");
  CHECK(sec.at("notes").at(0) == "two-body motion only");
  CHECK(j.at("notes").at(0) == "propagation.step = 600 s (default)");
}

TEST_CASE("json: values that are not finite become null", "[io][writers]") {
  report r;
  r.title = "t";
  r.sections.push_back({"s", {{"bad", std::numeric_limits<double>::quiet_NaN(), "", ""}}, {}, {}});
  CHECK(nlohmann::json::parse(render_json(r)).at("sections").at(0).at("scalars").at(0).at("value").is_null());
}

TEST_CASE("json: machine ids of sections, scalars and columns, explicit or derived", "[io][writers]") {
  report r = sample_report();
  r.sections[0].scalars[2].id = "gm";  // "GM" would derive "gm" too: the explicit id is written as given
  r.sections[0].scalars[3].id = "small_torque";
  r.sections[0].tables[1].columns[1].id = "position_x";
  const auto j = nlohmann::json::parse(render_json(r));
  const auto& sec = j.at("sections").at(0);
  CHECK(sec.at("id") == "orbit");  // no id set: derived from the title
  CHECK(sec.at("scalars").at(0).at("id") == "semi_major_axis");
  CHECK(sec.at("scalars").at(2).at("id") == "gm");
  CHECK(sec.at("scalars").at(3).at("id") == "small_torque");
  CHECK(sec.at("scalars").at(3).at("name") == "small");  // the display name is kept
  CHECK(sec.at("tables").at(1).at("columns").at(0).at("id") == "t");
  CHECK(sec.at("tables").at(1).at("columns").at(1).at("id") == "position_x");
  CHECK(sec.at("tables").at(1).at("columns").at(1).at("name") == "x");
  r.sections[0].id = "propagate";
  CHECK(nlohmann::json::parse(render_json(r)).at("sections").at(0).at("id") == "propagate");
  r.sections[0].scalars[1].id = "semi_major_axis";
  CHECK_THROWS_WITH(render_json(r), Contains("scalar id 'semi_major_axis' is used by 'semi-major axis' [km] (scalar 0) "
                                             "and 'period' [s] (scalar 1)"));
}

TEST_CASE("ids change nothing in text, Markdown and CSV", "[io][writers]") {
  const report plain = sample_report();
  report with_ids = plain;
  with_ids.sections[0].id = "propagate";
  for (auto& sc : with_ids.sections[0].scalars) sc.id = "id_of_" + derive_report_id(sc.name);
  for (auto& t : with_ids.sections[0].tables) {
    for (auto& c : t.columns) c.id = "column_" + derive_report_id(c.name);
  }
  CHECK(render_text(with_ids) == render_text(plain));
  CHECK(render_markdown(with_ids) == render_markdown(plain));
  CHECK(render_csv(with_ids.sections[0].tables[1]) == render_csv(plain.sections[0].tables[1]));
  CHECK(render_json(with_ids) != render_json(plain));
}

TEST_CASE("text: scalars, tables and notes", "[io][writers]") {
  const std::string text = render_text(sample_report());
  const auto lines = lines_of(text);
  CHECK(lines.at(0) == "Two-body demonstration");
  CHECK(lines.at(1) == "======================");
  CHECK_THAT(text, Contains("Case file: cases/two_body.yaml"));
  // Scalars: ~7 significant digits, aligned columns (values right-aligned to one edge).
  CHECK_THAT(text, Contains("semi-major axis"));
  CHECK_THAT(text, Contains("6878.137  km       from the case"));
  CHECK_THAT(text, Contains("5676.977  s"));
  CHECK_THAT(text, Contains("3.986004e14  m^3/s^2  EGM96"));
  CHECK_THAT(text, Contains("1.2e-5  N m"));
  std::size_t value_end = std::string::npos;
  for (const std::string& line : lines) {
    for (const char* v : {"6878.137", "5676.977", "3.986004e14", "1.2e-5", "2005-01-01T00:00:00.000Z"}) {
      const auto at = line.find(v);
      if (at == std::string::npos) continue;
      const std::size_t end = at + std::string(v).size();
      if (value_end == std::string::npos) value_end = end;
      CHECK(end == value_end);
    }
  }
  // The small table is printed whole; the long one as first and last rows.
  CHECK_THAT(text, Contains("State elements (elements)"));
  CHECK_THAT(text, Contains("row2"));
  CHECK_THAT(text, Contains("State state_gcrf (state_gcrf): 50 rows, written to state_gcrf.csv"));
  CHECK_THAT(text, Contains("t [s]"));
  CHECK_THAT(text, Contains("x [km]"));
  CHECK_THAT(text, Contains("29400"));   // last row, t = 49 * 600 s
  CHECK_THAT(text, Contains("row49"));
  CHECK_THAT(text, !Contains("row25"));
  CHECK_THAT(text, Contains("..."));
  CHECK_THAT(text, Contains("  - two-body motion only"));
  CHECK_THAT(text, Contains("  - propagation.step = 600 s (default)"));
}

TEST_CASE("text: a table of exactly 20 rows is printed whole", "[io][writers]") {
  report r;
  r.title = "t";
  r.sections.push_back({"s", {}, {series("twenty", 20)}, {}});
  const std::string text = render_text(r);
  CHECK_THAT(text, Contains("row10"));
  CHECK_THAT(text, !Contains("written to"));
}

TEST_CASE("markdown: headings, tables and shortened series", "[io][writers]") {
  const std::string md = render_markdown(sample_report());
  CHECK_THAT(md, Contains("# Two-body demonstration\n"));
  CHECK_THAT(md, Contains("## Orbit\n"));
  CHECK_THAT(md, Contains("| Quantity | Value | Unit | Note |"));
  CHECK_THAT(md, Contains("| semi-major axis | 6878.137 | km | from the case |"));
  CHECK_THAT(md, Contains("| t [s] | x [km] | label |"));
  CHECK_THAT(md, Contains("*50 rows, written to state_gcrf.csv*"));
  CHECK_THAT(md, !Contains("row25"));
  CHECK_THAT(md, Contains("- propagation.step = 600 s (default)"));
}

TEST_CASE("write_report_files: writes the chosen formats", "[io][writers]") {
  const temp_folder dir;
  const report r = sample_report();
  write_report_files(r, {report_format::text, report_format::markdown, report_format::json, report_format::csv},
                     dir.path.string());
  CHECK(read_file(dir.path / "report.txt") == render_text(r));
  CHECK(read_file(dir.path / "report.md") == render_markdown(r));
  CHECK(read_file(dir.path / "summary.json") == render_json(r));
  CHECK(read_file(dir.path / "elements.csv") == render_csv(r.sections[0].tables[0]));
  CHECK(read_file(dir.path / "state_gcrf.csv") == render_csv(r.sections[0].tables[1]));
  CHECK(dir.count() == 5);

  const temp_folder only_json;
  write_report_files(r, {report_format::json}, only_json.path.string());
  CHECK(only_json.count() == 1);
}

TEST_CASE("write_report_files: bad requests write nothing", "[io][writers]") {
  const temp_folder dir;
  report r = sample_report();
  CHECK_THROWS_WITH(write_report_files(r, {report_format::text}, (dir.path / "missing").string()),
                    Contains("does not exist"));
  r.sections[0].tables[0].name = "../escape";
  CHECK_THROWS_WITH(write_report_files(r, {report_format::text, report_format::csv}, dir.path.string()),
                    Contains("is not a safe file name"));
  r.sections[0].tables[0].name = "state_gcrf";
  CHECK_THROWS_WITH(write_report_files(r, {report_format::text, report_format::csv}, dir.path.string()),
                    Contains("is used twice"));
  CHECK(dir.count() == 0);
}
