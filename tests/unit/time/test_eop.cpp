// Unit tests of time/eop.hpp and core/data_directory.hpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>

#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/time/eop.hpp"

using namespace satforge;
using Catch::Matchers::Contains;

namespace {
const std::string finals_excerpt = std::string(SATFORGE_TEST_DATA_DIR) + "/eop/finals2000A_2016-12.all";
const std::string shipped_csv = std::string(SATFORGE_SOURCE_DIR) + "/data/eop/EOP-All.csv";
}  // namespace

TEST_CASE("An empty EOP table gives zeros", "[time][eop]") {
  const eop_table t;
  CHECK(t.empty());
  const eop_values v = t.at(epoch::from_calendar(2030, 1, 1, 0, 0, 0.0));
  CHECK(v.ut1_minus_utc == 0.0);
  CHECK(v.x_pole == 0.0);
  CHECK(v.dx == 0.0);
  CHECK_THROWS_AS(t.first_mjd(), invalid_input);
}

TEST_CASE("CelesTrak EOP-All.csv: rows at 0h UTC and interpolation", "[time][eop]") {
  const eop_table t = eop_table::load(shipped_csv);
  REQUIRE(t.size() > 20000);
  CHECK(t.first_mjd() == 37665.0);  // 1962-01-01, the file's first row
  // Rows of data/eop/EOP-All.csv:
  // 2004-04-06,53101,-0.140857,0.333539,-0.4399552,0.0015095,-0.052181,-0.003943,-0.000097,-0.000098,32,O
  // 2004-04-07,53102,-0.140217,0.336400,-0.4413902,0.0013436,-0.052687,-0.003937,-0.000093,-0.000086,32,O
  const eop_values a = t.at(epoch::from_calendar(2004, 4, 6, 0, 0, 0.0));
  CHECK(a.x_pole == Approx(-0.140857 * arcsec).epsilon(1e-12));
  CHECK(a.y_pole == Approx(0.333539 * arcsec).epsilon(1e-12));
  CHECK(a.ut1_minus_utc == Approx(-0.4399552).epsilon(1e-12));
  CHECK(a.lod == Approx(0.0015095).epsilon(1e-12));
  CHECK(a.dx == Approx(-0.000097 * arcsec).epsilon(1e-12));
  CHECK(a.dy == Approx(-0.000098 * arcsec).epsilon(1e-12));
  const eop_values m = t.at(epoch::from_calendar(2004, 4, 6, 18, 0, 0.0));  // 3/4 of the way
  CHECK(m.ut1_minus_utc == Approx(-0.4399552 + 0.75 * (-0.4413902 + 0.4399552)).epsilon(1e-12));
  CHECK(m.x_pole == Approx((-0.140857 + 0.75 * (-0.140217 + 0.140857)) * arcsec).epsilon(1e-12));
  CHECK(m.lod == Approx(0.0015095 + 0.75 * (0.0013436 - 0.0015095)).epsilon(1e-12));
}

TEST_CASE("UT1-UTC is not interpolated across the 2016-12-31 leap second", "[time][eop][leap]") {
  // EOP-All.csv rows: 2016-12-31 UT1-UTC = -0.4077697 s (TAI-UTC 36 s), 2017-01-01 UT1-UTC =
  // 0.5912870 s (37 s). UT1-TAI goes -36.4077697 -> -36.4087130, so at noon on 2016-12-31
  // (day fraction 43200/86401 of that 86401-s day in ERFA's UTC quasi-JD) UT1-UTC =
  // -36.4077697 + (43200/86401)(-0.0009433) + 36 = -0.4082413445 s (naive interpolation of
  // UT1-UTC would give +0.0918 s).
  const eop_table t = eop_table::load(shipped_csv);
  CHECK(t.at(epoch::from_calendar(2016, 12, 31, 12, 0, 0.0)).ut1_minus_utc ==
        Approx(-0.4077697 + 43200.0 / 86401.0 * (-36.4087130 + 36.4077697)).margin(1e-12).epsilon(0));
  CHECK(t.at(epoch::from_calendar(2017, 1, 1, 0, 0, 0.0)).ut1_minus_utc == Approx(0.5912870).margin(1e-9).epsilon(0));
  // UT1 runs on smoothly: two SI seconds from 23:59:59.5 to 00:00:00.5 are ~2 s of UT1.
  const epoch a = epoch::from_calendar(2016, 12, 31, 23, 59, 59.5);
  const epoch b = a + 2.0;
  const double ut1_a = a.to_mjd(time_scale::ut1, t.at(a).ut1_minus_utc);
  const double ut1_b = b.to_mjd(time_scale::ut1, t.at(b).ut1_minus_utc);
  CHECK((ut1_b - ut1_a) * 86400.0 == Approx(2.0).margin(1e-5).epsilon(0));
  // Inside the leap second itself UT1-UTC is still the old day's (about -0.4087 s).
  CHECK(t.at(epoch::from_calendar(2016, 12, 31, 23, 59, 60.5)).ut1_minus_utc == Approx(-0.40871).margin(1e-4).epsilon(0));
}

TEST_CASE("IERS finals2000A reader", "[time][eop]") {
  // tests/data/eop/finals2000A_2016-12.all: lines of astropy-iers-data's finals2000A.all; for
  // 2016-12-31 (MJD 57753): PM-x 0.081400", PM-y 0.263094", UT1-UTC -0.4077601 s, LOD 0.8842 ms,
  // dX 0.025 mas, dY -0.169 mas.
  const eop_table t = eop_table::load(finals_excerpt);
  CHECK(t.first_mjd() == 57750.0);
  CHECK(t.last_mjd() == 57757.0);  // the next lines have no UT1-UTC (past the predictions)
  const eop_values v = t.at(epoch::from_calendar(2016, 12, 31, 0, 0, 0.0));
  CHECK(v.x_pole == Approx(0.081400 * arcsec).epsilon(1e-12));
  CHECK(v.y_pole == Approx(0.263094 * arcsec).epsilon(1e-12));
  CHECK(v.ut1_minus_utc == Approx(-0.4077601).epsilon(1e-12));
  CHECK(v.lod == Approx(0.8842e-3).epsilon(1e-12));
  CHECK(v.dx == Approx(0.025e-3 * arcsec).epsilon(1e-12));
  CHECK(v.dy == Approx(-0.169e-3 * arcsec).epsilon(1e-12));
  // The two sources agree to the noise of the two series (USNO vs IERS C04): < 1 ms, 1 mas.
  const eop_table c = eop_table::load(shipped_csv);
  const epoch noon = epoch::from_calendar(2017, 1, 2, 12, 0, 0.0);
  CHECK(std::abs(c.at(noon).ut1_minus_utc - t.at(noon).ut1_minus_utc) < 1e-3);
  CHECK(std::abs(c.at(noon).x_pole - t.at(noon).x_pole) < 1e-3 * arcsec);
}

TEST_CASE("EOP errors name the file and the date", "[time][eop][errors]") {
  const eop_table t = eop_table::load(finals_excerpt);
  CHECK_THROWS_WITH(t.at(epoch::from_calendar(2030, 1, 1, 0, 0, 0.0)),
                    Contains("finals2000A_2016-12.all") && Contains("2030-01-01T00:00:00.000Z") &&
                        Contains("2016-12-28T00:00:00Z to 2017-01-04T00:00:00Z"));
  CHECK_THROWS_AS(t.at(epoch::from_calendar(2016, 12, 27, 23, 59, 59.0)), invalid_input);
  CHECK_THROWS_WITH(eop_table::load("/nonexistent/eop.csv"), Contains("/nonexistent/eop.csv") && Contains("cannot be opened"));
  CHECK_THROWS_WITH(eop_table::load(std::string(SATFORGE_SOURCE_DIR) + "/CMakeLists.txt"), Contains("unknown format"));
  CHECK_THROWS_WITH(eop_table::load(std::string(SATFORGE_TEST_DATA_DIR) + "/eop/bad_value.csv"),
                    Contains("bad_value.csv:3") && Contains("UT1-UTC") && Contains("'x.5'"));
  using row = eop_table::row;
  CHECK_THROWS_WITH(eop_table({row{51000.0}, row{51000.0}}, "mem"), Contains("increase strictly"));
}

TEST_CASE("data_directory: override, environment, build tree", "[core][data]") {
  set_data_directory("/some/where/");
  CHECK(data_directory() == "/some/where");
  set_data_directory("");
  const char* env = std::getenv("SATFORGE_DATA_DIR");
  if (env != nullptr && *env != '\0') {
    CHECK(data_directory() == env);
  } else {
    CHECK(data_directory() == std::string(SATFORGE_SOURCE_DIR) + "/data");
  }
  // The default table is the shipped CelesTrak file.
  set_data_directory(std::string(SATFORGE_SOURCE_DIR) + "/data");
  CHECK(eop_table::load_default().source() == std::string(SATFORGE_SOURCE_DIR) + "/data/eop/EOP-All.csv");
  set_data_directory("");
}

TEST_CASE("eop_settings: default, none or a file path", "[time][eop]") {
  CHECK(eop_settings::parse("default") == eop_settings{eop_source::shipped, {}});
  CHECK(eop_settings::parse("none") == eop_settings{eop_source::none, {}});
  CHECK(eop_settings::parse("eop/finals2000A.all") == eop_settings{eop_source::file, "eop/finals2000A.all"});
  CHECK_THROWS_WITH(eop_settings::parse(""), Contains("value '' is empty"));
  for (const char* text : {"default", "none", "eop/finals2000A.all"}) CHECK(eop_settings::parse(text).text() == text);
  CHECK(eop_settings{eop_source::none, {}}.load().empty());
  // The shipped file is the one load_default reads.
  CHECK(eop_settings{}.load().size() == eop_table::load_default().size());
  CHECK_THROWS_WITH(eop_settings::parse("no/such/eop.csv").load(), Contains("no/such/eop.csv"));
}
