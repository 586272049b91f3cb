// The 55 kg microsatellite of the IAC 2004 paper ("Microsatellite in LEO to MEO orbits: mission analysis and control stability", IAC-04-IAF-W.P.03):
// case 46.8 x 46.8 x 68.0 cm (sec. A.1), component masses and a 28.32 kg structure (sec. A.2), the
// centre of mass (22.04, 24.66, 33.14) cm from a corner of the case (sec. A.4, frame of Fig. 2).
// The component layout is tests/data/spacecraft/microsat_components.yaml: ILLUSTRATIVE sizes and
// positions (the paper does not give them all) chosen so that the paper's centre of mass is met.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "satforge/spacecraft/box_panels.hpp"
#include "satforge/spacecraft/mass_component.hpp"
#include "satforge/spacecraft/mass_model.hpp"
#include "satforge/spacecraft/projected_area.hpp"

using namespace satforge;

namespace {

// Reads the flow-style component lines of microsat_components.yaml (values in cm and kg).
std::vector<mass_component> read_microsat_components() {
  const std::string path = std::string(SATFORGE_TEST_DATA_DIR) + "/spacecraft/microsat_components.yaml";
  std::ifstream in(path);
  REQUIRE(in.good());
  const std::string num = R"(([-0-9.]+))";
  const std::regex line_re(R"(^\s*- \{name: ([^,]+), kind: (\w+), mass: )" + num + R"( kg, box: \[)" + num + " cm, " + num +
                           " cm, " + num + R"( cm\], centre: \[)" + num + " cm, " + num + " cm, " + num + R"( cm\]\}\s*$)");
  std::vector<mass_component> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("- {name:") == std::string::npos) continue;
    std::smatch m;
    INFO(line);
    REQUIRE(std::regex_match(line, m, line_re));
    const double cm = 0.01;
    const vec3 size(std::stod(m[4]) * cm, std::stod(m[5]) * cm, std::stod(m[6]) * cm);
    const vec3 centre(std::stod(m[7]) * cm, std::stod(m[8]) * cm, std::stod(m[9]) * cm);
    const std::string kind = m[2];
    REQUIRE((kind == "solid_box" || kind == "box_shell"));
    out.push_back(kind == "solid_box" ? solid_box(m[1], std::stod(m[3]), size, centre)
                                      : box_shell(m[1], std::stod(m[3]), size, centre));
  }
  return out;
}

}  // namespace

TEST_CASE("microsatellite: the illustrative layout gives the paper's 55 kg and centre of mass", "[spacecraft][mass][microsat]") {
  const std::vector<mass_component> parts = read_microsat_components();
  REQUIRE(parts.size() == 10);  // structure + the 9 elements of sec. A.2 (three torquers)
  double non_structural = 0.0;
  for (const mass_component& c : parts)
    if (c.name != "structure") non_structural += c.mass;
  CHECK(non_structural == Approx(26.68).epsilon(1e-12));  // sec. A.2: "26.68 kilograms"

  mass_model_options options;
  options.check_envelope = true;  // every box inside the case
  options.envelope = body_envelope::from_corner_box(0.468, 0.468, 0.680);
  const mass_properties p = mass_properties_of(parts, options);
  CHECK(p.mass == Approx(55.0).epsilon(1e-12));
  // Sec. A.4: x_CM = (22.04, 24.66, 33.14) cm; required within 0.1 mm.
  CHECK(std::abs(p.centre_of_mass.x() - 0.2204) < 1e-4);
  CHECK(std::abs(p.centre_of_mass.y() - 0.2466) < 1e-4);
  CHECK(std::abs(p.centre_of_mass.z() - 0.3314) < 1e-4);

  // A physical tensor: symmetric, principal moments positive and obeying the triangle
  // inequality J1 + J2 >= J3, axes right-handed.
  CHECK((p.inertia_about_com - p.inertia_about_com.transpose()).cwiseAbs().maxCoeff() == 0.0);
  CHECK(p.principal_moments(0) > 0.0);
  CHECK(p.principal_moments(0) + p.principal_moments(1) >= p.principal_moments(2));
  CHECK(p.principal_axes.determinant() == Approx(1.0).epsilon(1e-12));
  // The case is taller than wide: the minimum-inertia axis is close to body z (the gravity-gradient
  // stable attitude of sec. D.3 keeps it along the local vertical).
  CHECK(std::abs(p.principal_axes.col(0).z()) > 0.9);

  // With the paper's centre of pressure for SRP (sec. D.2, CP = (23.4, 0, 34) cm), the torque arm
  // from this layout's centre of mass is the paper's "about 24.71 cm".
  const auto body = box_panels(0.468, 0.468, 0.680, vec3::Zero(), surface_properties{});
  const projected_geometry srp = project_panels(body, vec3::UnitY());
  CHECK((srp.centre_of_pressure - p.centre_of_mass).norm() == Approx(0.2471).margin(5e-5));
}
