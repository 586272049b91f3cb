// Quantity parsing: every unit of every dimension, default units, and the error messages.
// Expected values are the SI definitions of the units (BIPM SI Brochure, 9th ed., tables 2, 4
// and 8; the Julian year of 365.25 d; the gauss 1e-4 T; the astronomical unit, IAU 2012 B2).
#include <catch2/catch.hpp>

#include <string>

#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/io/quantity.hpp"

using namespace satforge;
using Catch::Matchers::Contains;

namespace {

/// `text` as a quantity of `dim`, compared with `si` to a relative 1e-15.
void check_si(const std::string& text, dimension dim, double si) {
  INFO(text);
  CHECK(parse_quantity(text, dim) == Approx(si).epsilon(1e-15));
}

std::string error_of(const std::string& text, dimension dim, std::string_view default_unit = {}) {
  try {
    parse_quantity(text, dim, default_unit);
  } catch (const invalid_input& e) {
    return e.what();
  }
  FAIL("no invalid_input for '" << text << "'");
  return {};
}

}  // namespace

TEST_CASE("quantity: lengths", "[io][quantity]") {
  check_si("400 km", dimension::length, 400e3);
  check_si("1 m", dimension::length, 1.0);
  check_si("46.8 cm", dimension::length, 0.468);
  check_si("2 mm", dimension::length, 2e-3);
  check_si("3 um", dimension::length, 3e-6);
  check_si("3 \xC2\xB5m", dimension::length, 3e-6);
  check_si("1 au", dimension::length, 149597870700.0);
}

TEST_CASE("quantity: masses", "[io][quantity]") {
  check_si("55 kg", dimension::mass, 55.0);
  check_si("250 g", dimension::mass, 0.25);
}

TEST_CASE("quantity: times", "[io][quantity]") {
  check_si("30 s", dimension::time, 30.0);
  check_si("10 min", dimension::time, 600.0);
  check_si("90 min", dimension::time, 5400.0);
  check_si("2 h", dimension::time, 7200.0);
  check_si("1 hour", dimension::time, 3600.0);
  check_si("3 hours", dimension::time, 10800.0);
  check_si("1 day", dimension::time, 86400.0);
  check_si("2 days", dimension::time, 172800.0);
  check_si("1.5 d", dimension::time, 129600.0);
  check_si("1 yr", dimension::time, 365.25 * 86400.0);
  check_si("1 year", dimension::time, 365.25 * 86400.0);
  check_si("2 years", dimension::time, 2 * 365.25 * 86400.0);
}

TEST_CASE("quantity: angles", "[io][quantity]") {
  check_si("98 deg", dimension::angle, 98.0 * pi / 180.0);
  check_si("2.5e-3 rad", dimension::angle, 2.5e-3);
  check_si("4 mrad", dimension::angle, 4e-3);
  check_si("30 arcmin", dimension::angle, 0.5 * pi / 180.0);
  check_si("3600 arcsec", dimension::angle, pi / 180.0);
}

TEST_CASE("quantity: velocities, accelerations and areas", "[io][quantity]") {
  check_si("7.67 km/s", dimension::velocity, 7670.0);
  check_si("12 m/s", dimension::velocity, 12.0);
  check_si("12 m s^-1", dimension::velocity, 12.0);
  check_si("9.81 m/s^2", dimension::acceleration, 9.81);
  check_si("0.25 m^2", dimension::area, 0.25);
  check_si("100 cm^2", dimension::area, 0.01);
}

TEST_CASE("quantity: forces, torques, momenta", "[io][quantity]") {
  check_si("2 N", dimension::force, 2.0);
  check_si("1.5 kN", dimension::force, 1500.0);
  check_si("1.5 mN", dimension::force, 1.5e-3);
  check_si("20 uN", dimension::force, 20e-6);
  check_si("20 \xC2\xB5N", dimension::force, 20e-6);
  check_si("1.2e-5 N m", dimension::torque, 1.2e-5);
  check_si("1.2e-5 N*m", dimension::torque, 1.2e-5);
  check_si("1.2e-5 N\xC2\xB7m", dimension::torque, 1.2e-5);
  check_si("3 mN m", dimension::torque, 3e-3);
  check_si("2 J", dimension::torque, 2.0);  // same SI dimension as N m
  check_si("4 N m s", dimension::momentum, 4.0);
  check_si("4 kg m^2/s", dimension::momentum, 4.0);  // N m s = kg m^2 s^-1
}

TEST_CASE("quantity: magnetic dipoles and fields", "[io][quantity]") {
  check_si("0.017 A m^2", dimension::dipole, 0.017);
  check_si("5 mA m^2", dimension::dipole, 5e-3);
  check_si("2 T", dimension::magnetic_field, 2.0);
  check_si("3 mT", dimension::magnetic_field, 3e-3);
  check_si("50 uT", dimension::magnetic_field, 50e-6);
  check_si("50 \xC2\xB5T", dimension::magnetic_field, 50e-6);
  check_si("30000 nT", dimension::magnetic_field, 3e-5);
  check_si("0.3 G", dimension::magnetic_field, 0.3e-4);
  check_si("300 mG", dimension::magnetic_field, 0.3e-4);
}

TEST_CASE("quantity: GM, power, temperature, numbers", "[io][quantity]") {
  check_si("3.986004415e14 m^3/s^2", dimension::gravitational_parameter, 3.986004415e14);
  check_si("398600.4415 km^3/s^2", dimension::gravitational_parameter, 3.986004415e14);
  check_si("20 W", dimension::power, 20.0);
  check_si("500 mW", dimension::power, 0.5);
  check_si("1.2 kW", dimension::power, 1200.0);
  check_si("1361 W/m^2", dimension::irradiance, 1361.0);
  check_si("0.1367 W/cm^2", dimension::irradiance, 1367.0);  // 1 cm^2 = 1e-4 m^2
  check_si("1.361 kW m^-2", dimension::irradiance, 1361.0);
  check_si("293.15 K", dimension::temperature, 293.15);
  check_si("0.001", dimension::dimensionless, 0.001);
}

TEST_CASE("quantity: number forms and spacing", "[io][quantity]") {
  check_si(".5 m", dimension::length, 0.5);
  check_si("+3 m", dimension::length, 3.0);
  check_si("-2 deg", dimension::angle, -2.0 * pi / 180.0);
  check_si("1.5E3 m", dimension::length, 1500.0);
  check_si("400km", dimension::length, 400e3);
  check_si("  400   km  ", dimension::length, 400e3);
}

TEST_CASE("quantity: plain numbers take the default unit", "[io][quantity]") {
  CHECK(parse_quantity("400", dimension::length, "km") == 400e3);
  CHECK(parse_quantity("7.5", dimension::velocity, "km/s") == 7500.0);
  CHECK(parse_quantity("90", dimension::angle, "deg") == Approx(pi / 2).epsilon(1e-15));
  // A written unit wins over the default.
  CHECK(parse_quantity("400 m", dimension::length, "km") == 400.0);
  // A default unit of the wrong dimension is a programming error, reported as such.
  CHECK_THROWS_WITH(parse_quantity("400", dimension::length, "kg"), Contains("unit 'kg' is a mass"));
}

TEST_CASE("quantity: unit factors", "[io][quantity]") {
  CHECK(unit_factor("km/s", dimension::velocity) == 1000.0);
  CHECK(unit_factor("deg", dimension::angle) == Approx(pi / 180).epsilon(1e-15));
  CHECK_THROWS_WITH(unit_factor("kg", dimension::length), "unit 'kg' is a mass: expected a length, e.g. 400 km");
}

TEST_CASE("quantity: dimension names and examples", "[io][quantity]") {
  CHECK(describe(dimension::length) == "a length");
  CHECK(describe(dimension::angle) == "an angle");
  CHECK(example(dimension::momentum) == "4 N m s");
  CHECK(si_unit(dimension::dipole) == "A m^2");
  CHECK(si_unit(dimension::dimensionless).empty());
  // Every example reads back as its own dimension.
  for (dimension d : {dimension::dimensionless, dimension::length, dimension::mass, dimension::time, dimension::angle,
                      dimension::velocity, dimension::acceleration, dimension::area, dimension::force,
                      dimension::torque, dimension::momentum, dimension::dipole, dimension::magnetic_field,
                      dimension::gravitational_parameter, dimension::power, dimension::temperature}) {
    INFO(example(d));
    CHECK_NOTHROW(parse_quantity(example(d), d));
    if (!si_unit(d).empty()) CHECK(unit_factor(si_unit(d), d) == 1.0);
  }
}

TEST_CASE("quantity: a wrong dimension names both", "[io][quantity]") {
  CHECK(error_of("400 kg", dimension::length) == "value '400 kg' is a mass: expected a length, e.g. 400 km");
  CHECK(error_of("98 deg", dimension::dimensionless) == "value '98 deg' is an angle: expected a number, e.g. 0.001");
  CHECK(error_of("1 rad", dimension::length) == "value '1 rad' is an angle: expected a length, e.g. 400 km");
  CHECK(error_of("3 kg/s", dimension::mass) == "value '3 kg/s' is of dimension kg s^-1: expected a mass, e.g. 55 kg");
  CHECK(error_of("4 N m", dimension::momentum) ==
        "value '4 N m' is a torque: expected an angular momentum, e.g. 4 N m s");
}

TEST_CASE("quantity: malformed text", "[io][quantity]") {
  CHECK(error_of("400 kms", dimension::length) ==
        "value '400 kms' has an unknown unit 'kms' (did you mean 'km'?): expected a length, e.g. 400 km");
  CHECK_THAT(error_of("abc", dimension::length), Contains("value 'abc' is not a number"));
  CHECK_THAT(error_of("nan", dimension::dimensionless), Contains("is not a number"));
  CHECK_THAT(error_of("inf m", dimension::length), Contains("is not a number"));
  CHECK_THAT(error_of("", dimension::length), Contains("value '' is empty"));
  CHECK(error_of("400", dimension::length) == "value '400' has no unit: expected a length, e.g. 400 km");
  CHECK_THAT(error_of("1e999 m", dimension::length), Contains("is out of the range of a double"));
  CHECK_THAT(error_of("1e300 au", dimension::length), Contains("is out of the range of a double"));
  CHECK_THAT(error_of("5 m/s/s", dimension::acceleration), Contains("has more than one '/'"));
  CHECK_THAT(error_of("5 /s", dimension::velocity), Contains("misplaced '/'"));
  CHECK_THAT(error_of("5 m/", dimension::velocity), Contains("ends with '/'"));
  CHECK_THAT(error_of("5 m^x", dimension::area), Contains("bad exponent in 'm^x'"));
  CHECK_THAT(error_of("5 m^0", dimension::area), Contains("bad exponent"));
  CHECK_THAT(error_of("0x10 m", dimension::length), Contains("unknown unit 'x10'"));
}
