// Unit tests of spacecraft/surface_properties.hpp, panel.hpp, box_panels.hpp and
// projected_area.hpp. Expected values are geometry (face areas, normals and centres of a box;
// projections A |cos|), and the centres of pressure printed in the IAC 2004 microsatellite paper
// ("Microsatellite in LEO to MEO orbits: mission analysis and control stability", IAC-04-IAF-W.P.03, footnotes to sec. D.1 and D.2).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "satforge/core/errors.hpp"
#include "satforge/spacecraft/box_panels.hpp"
#include "satforge/spacecraft/panel.hpp"
#include "satforge/spacecraft/projected_area.hpp"
#include "satforge/spacecraft/surface_properties.hpp"

using namespace satforge;

namespace {

surface_properties black() { return {2.0, 1.0, 0.0, 0.0}; }

bool message_contains(const std::exception& e, const std::string& text) {
  return std::string(e.what()).find(text) != std::string::npos;
}

}  // namespace

TEST_CASE("surface properties: the optical coefficients must be fractions that sum to 1", "[spacecraft][panel]") {
  CHECK_NOTHROW(surface_properties{2.2, 0.6, 0.3, 0.1}.validate());
  CHECK_NOTHROW(surface_properties{2.2, 0.6, 0.3, 0.1 + 5e-10}.validate());  // within 1e-9
  CHECK_THROWS_AS((surface_properties{2.2, 0.6, 0.3, 0.1 + 2e-9}.validate()), invalid_input);
  CHECK_THROWS_AS((surface_properties{2.2, 1.2, -0.2, 0.0}.validate()), invalid_input);
  CHECK_THROWS_AS((surface_properties{-0.1, 1.0, 0.0, 0.0}.validate()), invalid_input);
  CHECK_THROWS_AS((surface_properties{2.0, 0.5, 0.5, std::nan("")}.validate()), invalid_input);
  try {
    surface_properties{2.0, 0.5, 0.25, 0.125}.validate();
    FAIL("expected invalid_input");
  } catch (const invalid_input& e) {
    CHECK(message_contains(e, "must be 1, got 0.875"));
  }
}

TEST_CASE("make_panel normalises the normal and validates", "[spacecraft][panel]") {
  const panel p = make_panel(0.5, vec3(0.0, 3.0, 4.0), vec3(1.0, 2.0, 3.0), {2.1, 0.3, 0.5, 0.2});
  CHECK(p.normal.x() == 0.0);
  CHECK(p.normal.y() == Approx(0.6).epsilon(1e-15));
  CHECK(p.normal.z() == Approx(0.8).epsilon(1e-15));
  CHECK(p.area == 0.5);
  CHECK(p.drag_coefficient == 2.1);
  CHECK(p.specular_reflectivity == 0.5);
  CHECK_NOTHROW(p.validate());
  CHECK_NOTHROW(make_panel(0.0, vec3::UnitZ(), vec3::Zero(), black()));  // a zero area is allowed
  CHECK_THROWS_AS(make_panel(-1e-3, vec3::UnitZ(), vec3::Zero(), black()), invalid_input);
  CHECK_THROWS_AS(make_panel(1.0, vec3::Zero(), vec3::Zero(), black()), invalid_input);
  CHECK_THROWS_AS(make_panel(1.0, vec3::UnitX(), vec3::Zero(), {2.0, 0.5, 0.0, 0.0}), invalid_input);
  panel q = p;
  q.normal = vec3(1.0, 1.0, 0.0);  // not unit: a hand-built panel is caught by validate()
  CHECK_THROWS_AS(q.validate(), invalid_input);
}

TEST_CASE("box_panels: six outward faces of the 46.8 x 46.8 x 68.0 cm case from its corner", "[spacecraft][panel][box]") {
  // Geometry of a box [0, a] x [0, b] x [0, c]: face +x has area b c, normal +x, centre (a, b/2, c/2).
  const double a = 0.468, b = 0.468, c = 0.680;
  const auto faces = box_panels(a, b, c, vec3::Zero(), black());
  REQUIRE(faces.size() == 6);
  const vec3 normals[6] = {vec3::UnitX(), -vec3::UnitX(), vec3::UnitY(), -vec3::UnitY(), vec3::UnitZ(), -vec3::UnitZ()};
  const double areas[6] = {b * c, b * c, a * c, a * c, a * b, a * b};
  const vec3 centres[6] = {{a, b / 2, c / 2}, {0, b / 2, c / 2}, {a / 2, b, c / 2},
                           {a / 2, 0, c / 2}, {a / 2, b / 2, c}, {a / 2, b / 2, 0}};
  for (int k = 0; k < 6; ++k) {
    INFO("face " << k);
    CHECK((faces[k].normal - normals[k]).norm() == 0.0);
    CHECK(faces[k].area == Approx(areas[k]).epsilon(1e-15));
    CHECK((faces[k].centre - centres[k]).norm() < 1e-15);
    CHECK(faces[k].drag_coefficient == 2.0);
    CHECK(faces[k].absorptivity == 1.0);
  }
  double total = 0.0;
  for (const panel& p : faces) total += p.area;
  CHECK(total == Approx(2.0 * (a * b + b * c + c * a)).epsilon(1e-15));  // 1.7111 m^2
}

TEST_CASE("box_panels: centre placement shifts every face by -size/2", "[spacecraft][panel][box]") {
  const vec3 size(1.0, 2.0, 3.0);
  const vec3 centre(0.1, -0.2, 0.3);
  const auto from_corner = box_panels(1.0, 2.0, 3.0, centre - 0.5 * size, black(), box_placement::min_corner);
  const auto from_centre = box_panels(1.0, 2.0, 3.0, centre, black(), box_placement::centre);
  REQUIRE(from_centre.size() == 6);
  for (int k = 0; k < 6; ++k) CHECK((from_corner[k].centre - from_centre[k].centre).norm() < 1e-15);
  // Face +z of the centred box: centre (0.1, -0.2, 0.3 + 1.5), area 1 x 2.
  CHECK((from_centre[4].centre - vec3(0.1, -0.2, 1.8)).norm() < 1e-15);
  CHECK(from_centre[4].area == 2.0);
  CHECK_THROWS_AS(box_panels(1.0, -2.0, 3.0, vec3::Zero(), black()), invalid_input);
  try {
    box_panels(1.0, 2.0, -3.0, vec3::Zero(), black());
    FAIL("expected invalid_input");
  } catch (const invalid_input& e) {
    CHECK(message_contains(e, "height_z"));
    CHECK(message_contains(e, "-3"));
  }
}

TEST_CASE("projected area of a cube along its diagonal is sqrt(3) a^2", "[spacecraft][panel][projection]") {
  // Three faces are seen, each at cos = 1/sqrt(3): 3 a^2 / sqrt(3) = sqrt(3) a^2 (the hexagonal
  // silhouette of a cube seen along a body diagonal).
  const double a = 0.3;
  const auto cube = box_panels(a, a, a, vec3::Zero(), black());
  const projected_geometry g = project_panels(cube, vec3(-1.0, -1.0, -1.0));  // flow towards -(1,1,1)
  CHECK(g.exposed);
  CHECK(g.area == Approx(std::sqrt(3.0) * a * a).epsilon(1e-14));
  // The exposed faces are +x, +y, +z with equal weights: the mean of their centres.
  const vec3 expected = (vec3(a, a / 2, a / 2) + vec3(a / 2, a, a / 2) + vec3(a / 2, a / 2, a)) / 3.0;
  CHECK((g.centre_of_pressure - expected).norm() < 1e-15);
  CHECK((g.centre_of_pressure - vec3(2 * a / 3, 2 * a / 3, 2 * a / 3)).norm() < 1e-15);
}

TEST_CASE("projected area of a box is |d_x| A_x + |d_y| A_y + |d_z| A_z for any direction", "[spacecraft][panel][projection]") {
  const double a = 0.2, b = 0.5, c = 1.1;
  const auto box = box_panels(a, b, c, vec3(-0.3, 0.4, 2.0), black());
  for (const vec3& d : {vec3(0.3, -0.7, 0.2), vec3(-1.0, 0.0, 0.0), vec3(0.0, 2.0, -5.0), vec3(1e-3, 1e-3, -1.0)}) {
    const vec3 u = d.normalized();
    const double expected = std::abs(u.x()) * b * c + std::abs(u.y()) * a * c + std::abs(u.z()) * a * b;
    CHECK(project_panels(box, d).area == Approx(expected).epsilon(1e-14));
  }
  CHECK_THROWS_AS(project_panels(box, vec3::Zero()), invalid_input);
}

TEST_CASE("centre of pressure face-on: the paper's drag and SRP centres of pressure", "[spacecraft][panel][projection]") {
  // IAC 2004 microsatellite paper, footnotes to sec. D.1 and D.2 (frame of Fig. 2, origin at a
  // corner): drag on the face x = 46.8 cm gives CP = (46.8, 23.4, 34) cm and area 0.468 x 0.68 m^2;
  // sunlight along +y hits the face y = 0: CP = (23.4, 0, 34) cm.
  const auto body = box_panels(0.468, 0.468, 0.680, vec3::Zero(), black());
  const projected_geometry drag = project_panels(body, vec3(-7.67e3, 0.0, 0.0));  // air moving along -x
  CHECK(drag.area == Approx(0.468 * 0.680).epsilon(1e-14));
  CHECK((drag.centre_of_pressure - vec3(0.468, 0.234, 0.340)).norm() < 1e-15);
  const projected_geometry srp = project_panels(body, vec3(0.0, 1.0, 0.0));  // photons travelling along +y
  CHECK(srp.area == Approx(0.468 * 0.680).epsilon(1e-14));
  CHECK((srp.centre_of_pressure - vec3(0.234, 0.0, 0.340)).norm() < 1e-15);
  // The SRP torque arm to the paper's centre of mass, "about 24.71 cm" (sec. D.2).
  const vec3 com(0.2204, 0.2466, 0.3314);
  CHECK((srp.centre_of_pressure - com).norm() == Approx(0.2471).margin(5e-5));
  // Panels seen from behind are not exposed: a single panel facing +x, light travelling along +x.
  const std::vector<panel> one{make_panel(1.0, vec3::UnitX(), vec3::Zero(), black())};
  const projected_geometry behind = project_panels(one, vec3::UnitX());
  CHECK_FALSE(behind.exposed);
  CHECK(behind.area == 0.0);
  CHECK(project_panels(one, -vec3::UnitX()).area == 1.0);
  CHECK(project_panels(one, vec3(-1.0, 1.0, 0.0)).area == Approx(1.0 / std::sqrt(2.0)).epsilon(1e-15));
}
