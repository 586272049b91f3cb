// Typed choices in case files: every choice is read through its one name table (messages with
// the position, the key, a did-you-mean and the names) and stored as the enum.
#include <catch2/catch.hpp>

#include <string>

#include "case_error_of.hpp"
#include "satforge/io/case_loader.hpp"

using namespace satforge;
using satforge::test::error_of;
using Catch::Matchers::Equals;

namespace {

/// A torque case (the CLI tests' TORQUE_CASE) with `analyses` as its analyses list.
std::string torque_case(const std::string& analyses) {
  return "name: torques\n"
         "epoch: 2005-01-01T00:00:00Z\n"
         "orbit:\n"
         "  circular: {altitude: 400 km, inclination: 0 deg}\n"
         "spacecraft:\n"
         "  mass: 10 kg\n"
         "  body: {box: [20 cm, 20 cm, 30 cm]}\n"
         "  components:\n"
         "    - {name: bus, kind: solid_box, mass: 10 kg, box: [20 cm, 20 cm, 30 cm], corner: [0 cm, 0 cm, 0 cm]}\n"
         "analyses:\n" +
         analyses;
}

template <class T>
const T& parameters(const case_settings& c, std::size_t i) {
  return std::get<T>(c.analyses.at(i).parameters);
}

}  // namespace

TEST_CASE("case choices: torque names, modes and arms are read as enums", "[io][case][choices]") {
  const case_settings c = load_case_text(
      torque_case("  - disturbance_torques: {torque_arm: normal, compare: {magnetic: 1e-6 N m, aerodynamic: 2e-5 N m}}\n"
                  "  - actuator_sizing: {wheel_torques: [gravity_gradient, magnetic], wheel_axis: z}\n"
                  "  - disturbance_torques: {mode: time_history, attitude: lvlh}\n"),
      "x.yaml");
  const auto& worst = parameters<disturbance_torques_settings>(c, 0);
  CHECK(worst.mode == torque_analysis_mode::worst_case);
  CHECK(worst.torque_arm == torque_arm_convention::normal);
  REQUIRE(worst.compare.size() == 2);
  CHECK(worst.compare[0] == std::pair{disturbance_torque::magnetic, 1e-6});  // in the order written
  CHECK(worst.compare[1].first == disturbance_torque::aerodynamic);
  const auto& sizing = parameters<actuator_sizing_settings>(c, 1);
  CHECK(sizing.wheel_torques == std::vector{disturbance_torque::gravity_gradient, disturbance_torque::magnetic});
  CHECK(sizing.magnetorquer_torques.size() == 4);  // the default: all four
  CHECK(sizing.wheel_axis == 2);
  const auto& history = parameters<disturbance_torques_settings>(c, 2);
  CHECK(history.mode == torque_analysis_mode::time_history);
  CHECK(history.attitude.profile == attitude_profile::nadir);  // lvlh is nadir's other name
}

TEST_CASE("case choices: unknown names are reported with a suggestion and the names", "[io][case][choices]") {
  CHECK_THAT(error_of(torque_case("  - disturbance_torques: {mode: time_histroy}\n")),
             Equals("x.yaml:11:33: analyses[0].disturbance_torques.mode: value 'time_histroy' is not a torque analysis "
                    "mode (did you mean 'time_history'?): expected one of worst_case, time_history"));
  CHECK_THAT(error_of(torque_case("  - disturbance_torques: {mode: time_history, attitude: nadri}\n")),
             Equals("x.yaml:11:57: analyses[0].disturbance_torques.attitude: value 'nadri' is not an attitude profile "
                    "(did you mean 'nadir'?): expected one of nadir (or lvlh), inertial, sun_pointing"));
  CHECK_THAT(error_of(torque_case("  - disturbance_torques\n  - actuator_sizing: {wheel_torques: [aerodynamics]}\n")),
             Equals("x.yaml:12:39: analyses[1].actuator_sizing.wheel_torques[0]: value 'aerodynamics' is not a "
                    "disturbance torque (did you mean 'aerodynamic'?): expected one of aerodynamic, solar_radiation, "
                    "gravity_gradient, magnetic"));
  CHECK_THAT(error_of(torque_case("  - disturbance_torques\n  - actuator_sizing: {wheel_torques: [magnetic, magnetic]}\n")),
             Catch::Contains("wheel_torques[1]: value 'magnetic' repeats wheel_torques[0]"));
  CHECK_THAT(error_of(torque_case("  - disturbance_torques\n  - actuator_sizing: {wheel_axis: pitch}\n")),
             Catch::Contains("wheel_axis: value 'pitch' is not a body axis: expected one of x, y, z"));
}

TEST_CASE("case choices: validate() checks what an enum list can still get wrong", "[io][case][choices]") {
  case_settings c = load_case_text(torque_case("  - disturbance_torques\n  - actuator_sizing\n"), "x.yaml");
  std::get<actuator_sizing_settings>(c.analyses[1].parameters).wheel_torques = {disturbance_torque::magnetic,
                                                                                disturbance_torque::magnetic};
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("actuator_sizing.wheel_torques[1]: value 'magnetic' repeats "
                                                  "wheel_torques[0]: expected each torque at most once"));
  c = load_case_text(torque_case("  - disturbance_torques\n"), "x.yaml");
  auto& t = std::get<disturbance_torques_settings>(c.analyses[0].parameters);
  t.compare = {{disturbance_torque::magnetic, 1e-6}, {disturbance_torque::magnetic, 2e-6}};
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("disturbance_torques.compare.magnetic: value 'magnetic' is compared "
                                                  "twice"));
}
