// ICGEM .gfc reader: the shipped EGM96 and JGM-3 files, truncation, normalisation, errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "satforge/atmosphere/jb2008_atmosphere.hpp"
#include "satforge/bodies/jpl_ephemeris.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/gravity/gravity_coefficients.hpp"
#include "satforge/magnetic/igrf.hpp"
#include "satforge/time/eop.hpp"

using namespace satforge;

namespace {
const std::string data_dir = std::string(SATFORGE_SOURCE_DIR) + "/data/gravity/";

/// Writes a small .gfc file under the build's temporary directory and returns its path.
std::string write_gfc(const std::string& name, const std::string& body) {
  const std::string path = std::string(P_tmpdir) + "/satforge_test_" + name + ".gfc";
  std::ofstream(path) << body;
  return path;
}

const std::string header =
    "Free text, a reference line with the word radius in it\n"
    "product_type              gravity_field\n"
    "modelname                 TEST\n"
    "earth_gravity_constant    0.3986004415E+15\n"
    "radius                    0.6378136300E+07\n"
    "max_degree                3\n"
    "errors                    formal\n"
    "tide_system               zero_tide\n"
    "key    L    M         C                   S              sigma C         sigma S\n"
    "end_of_head ==============================================================\n";

std::string message_of(const std::string& path) {
  try {
    read_icgem(path);
  } catch (const invalid_input& e) {
    return e.what();
  }
  return "no exception";
}
}  // namespace

TEST_CASE("EGM96.gfc (shipped, degree 120): header and coefficients", "[gravity][icgem]") {
  const gravity_coefficients k = read_icgem(data_dir + "EGM96.gfc");
  CHECK(k.model_name == "EGM96");
  CHECK(k.gm == 3.986004415e14);   // earth_gravity_constant 0.3986004415E+15
  CHECK(k.radius == 6378136.3);    // radius 0.6378136300E+07
  CHECK(k.max_degree == 120);      // truncated from 360 (data/gravity/README.md)
  CHECK(k.max_order == 120);
  CHECK(k.tide_system == "tide_free");
  CHECK(k.errors == "formal");
  // Values copied from the file's lines "gfc 2 0", "gfc 2 2", "gfc 120 120".
  CHECK(k.c(0, 0) == 1.0);
  CHECK(k.c(1, 0) == 0.0);  // EGM96 has no degree-1 lines
  CHECK(k.c(2, 0) == -0.484165371736e-03);
  CHECK(k.s(2, 0) == 0.0);
  CHECK(k.c(2, 2) == 0.243914352398e-05);
  CHECK(k.s(2, 2) == -0.140016683654e-05);
  CHECK(k.sigma_cnm[gravity_coefficients::index(2, 2)] == 0.53739154e-10);
  CHECK(k.c(120, 120) == -0.456798788660e-09);
  CHECK(k.s(120, 120) == -0.159135018852e-08);
}

TEST_CASE("truncation at load keeps degree and order", "[gravity][icgem]") {
  const gravity_coefficients k = read_icgem(data_dir + "EGM96.gfc", 70, 30);
  CHECK(k.max_degree == 70);
  CHECK(k.max_order == 30);
  CHECK(k.cnm.size() == gravity_coefficients::index(70, 70) + 1);
  CHECK(k.c(70, 30) == 0.697060334644e-09);  // file line "gfc 70 30"
  CHECK(k.c(70, 31) == 0.0);                  // beyond the order: not loaded
  CHECK_THROWS_AS(read_icgem(data_dir + "EGM96.gfc", 121), invalid_input);
  CHECK_THROWS_AS(read_icgem(data_dir + "EGM96.gfc", 20, 21), invalid_input);
}

TEST_CASE("JGM3.gfc (shipped, degree 70): no tide_system key", "[gravity][icgem]") {
  const gravity_coefficients k = read_icgem(data_dir + "JGM3.gfc");
  CHECK(k.model_name == "JGM3");
  CHECK(k.max_degree == 70);
  CHECK(k.tide_system == "unknown");
  CHECK(k.c(2, 0) == -0.484169548456e-03);  // file line "gfc 2 0"
  CHECK(k.c(70, 70) != 0.0);
}

TEST_CASE("small files: sigmas, Fortran exponents, unnormalised input", "[gravity][icgem]") {
  const auto path = write_gfc("ok", header +
                                        "gfc 0 0 1.0 0.0 0 0\n"
                                        "gfc 2 0 -0.484165371736D-03 0.0 1.0e-10 0.0\n"
                                        "gfc   3   3  +0.721072657057e-06  0.141435626958e-05  2e-10  3e-10\n");
  const gravity_coefficients k = read_icgem(path);
  CHECK(k.tide_system == "zero_tide");
  CHECK(k.c(2, 0) == -0.484165371736e-03);
  CHECK(k.s(3, 3) == 0.141435626958e-05);
  CHECK(k.sigma_snm[gravity_coefficients::index(3, 3)] == 3e-10);
  CHECK(k.c(3, 1) == 0.0);
  // Unnormalised J2 = 1.0826266835531513e-3 (EGM96, constants.hpp) -> C20bar = -J2 / sqrt(5);
  // unnormalised C22 -> C22bar = C22 / sqrt(2 * 5 * 0! / 4!) (Heiskanen & Moritz 1967, chapter 1).
  std::string h = header;
  h.insert(h.find("end_of_head"), "norm unnormalized\n");
  const auto upath = write_gfc("unnormalized", h + "gfc 2 0 -1.0826266835531513e-3 0 0 0\n"
                                                   "gfc 2 2 1.5745360427e-6 -9.0386807301e-7 0 0\n");
  const gravity_coefficients u = read_icgem(upath);
  CHECK(u.c(2, 0) == Approx(-0.484165371736e-03).epsilon(1e-11));
  CHECK(u.c(2, 2) == Approx(1.5745360427e-6 / std::sqrt(10.0 / 24.0)).epsilon(1e-14));
  CHECK(u.s(2, 2) == Approx(-9.0386807301e-7 / std::sqrt(10.0 / 24.0)).epsilon(1e-14));
  std::remove(path.c_str());
  std::remove(upath.c_str());
}

TEST_CASE("malformed files: invalid_input naming file and line", "[gravity][icgem]") {
  struct bad_case {
    const char* name;
    std::string body;
    std::string where;  // ":line:"
    std::string what;
  };
  const bad_case cases[] = {
      {"short", header + "gfc 0 0 1.0 0.0 0 0\ngfc 2 0 -0.48e-3\n", ":12:", "malformed gfc line"},
      {"nonnumber", header + "gfc 2 0 -0.48e-3x 0.0\n", ":11:", "malformed gfc line"},
      {"m_gt_l", header + "gfc 2 3 1e-6 1e-6\n", ":11:", "malformed gfc line"},
      {"above_max", header + "gfc 4 0 1e-6 0\n", ":11:", "malformed gfc line"},
      {"duplicate", header + "gfc 2 0 1e-6 0\ngfc 2 0 1e-6 0\n", ":12:", "duplicate coefficient"},
      {"timevar", header + "gfct 2 0 1e-6 0 0 0 19500101\n", ":11:", "not supported"},
      {"unknown_key", header + "xyz 2 0 1e-6 0\n", ":11:", "unknown line key"},
      {"bad_radius", "radius abc\nend_of_head\n", ":1:", "radius must be a positive number"},
      {"no_gm", "radius 6378136.3\nmax_degree 2\nend_of_head\n", ":3:", "earth_gravity_constant"},
      {"no_end", "radius 6378136.3\n", ":1:", "end_of_head"},
      {"product", "product_type topography\nend_of_head\n", ":1:", "product_type"},
  };
  for (const auto& c : cases) {
    const auto path = write_gfc(c.name, c.body);
    const std::string msg = message_of(path);
    INFO(c.name << ": " << msg);
    CHECK(msg.find(path + c.where) != std::string::npos);
    CHECK(msg.find(c.what) != std::string::npos);
    std::remove(path.c_str());
  }
  CHECK(message_of("/nonexistent/model.gfc").find("/nonexistent/model.gfc: cannot open") != std::string::npos);
}

TEST_CASE("shipped models by name", "[gravity][icgem]") {
  const gravity_coefficients k = load_gravity_model("EGM96", 8, 8);
  CHECK(k.model_name == "EGM96");
  CHECK(k.max_degree == 8);
  CHECK(load_gravity_model("jgm-3").max_degree == 70);
  CHECK(gravity_model_path("egm96").find("gravity/EGM96.gfc") != std::string::npos);
  CHECK_THROWS_AS(gravity_model_path("egm2008"), invalid_input);
}

TEST_CASE("read_icgem_header: the header alone, with read_icgem's checks", "[gravity][icgem]") {
  const icgem_header h = read_icgem_header(data_dir + "EGM96.gfc");
  // data/gravity/EGM96.gfc header lines
  CHECK(h.model_name == "EGM96");
  CHECK(h.max_degree == 120);
  CHECK(h.gm == 0.3986004415E+15);
  CHECK(h.radius == 0.6378136300E+07);
  CHECK(h.errors == "formal");
  CHECK_THROWS_WITH(read_icgem_header("/nonexistent/model.gfc"),
                    Catch::Matchers::Contains("/nonexistent/model.gfc: cannot open"));
  CHECK_THROWS_WITH(read_icgem_header(write_gfc("no_degree", "radius 1e6\nearth_gravity_constant 4e14\nend_of_head\n")),
                    Catch::Matchers::Contains("header lacks max_degree"));
}

TEST_CASE("the shipped models are found through data_directory(): set_data_directory() wins", "[gravity][data]") {
  // ctest sets SATFORGE_DATA_DIR; the override must still be what the gravity lookup reads.
  const std::string folder = std::string(P_tmpdir) + "/satforge_test_data_directory";
  std::filesystem::create_directories(folder + "/gravity");
  std::filesystem::copy_file(data_dir + "JGM3.gfc", folder + "/gravity/JGM3.gfc",
                             std::filesystem::copy_options::overwrite_existing);
  set_data_directory(folder);
  CHECK(gravity_model_path("jgm3") == folder + "/gravity/JGM3.gfc");
  CHECK(load_gravity_model("jgm3", 4, 4).model_name == read_icgem(data_dir + "JGM3.gfc", 4, 4).model_name);
  // No EGM96 in that folder: the error names the path looked at, not another folder's file.
  CHECK_THROWS_WITH(gravity_model_path("egm96"), Catch::Matchers::Contains(folder + "/gravity/EGM96.gfc"));
  // Every shipped-data lookup goes through data_path(): the same folder for all of them.
  CHECK(data_path("eop/EOP-All.csv") == folder + "/eop/EOP-All.csv");
  CHECK(jpl_ephemeris::default_path() == folder + "/ephemeris/de421_2000_2050.bsp");
  CHECK(jb2008_atmosphere::default_solar_path() == folder + "/space_weather/SOLFSMY.TXT");
  CHECK(jb2008_atmosphere::default_dtc_path() == folder + "/space_weather/DTCFILE.TXT");
  CHECK_THROWS_WITH(eop_table::load_default(), Catch::Matchers::Contains(folder + "/eop/EOP-All.csv"));
  CHECK_THROWS_WITH(igrf_model::load_default(), Catch::Matchers::Contains(folder + "/magnetic/IGRF14.shc"));
  set_data_directory("");
  CHECK(gravity_model_path("egm96") == data_path("gravity/EGM96.gfc"));
  std::filesystem::remove_all(folder);
}
