/// @file quantity.cpp  Units, dimensions and the parsing of quantities written as text.
#include "satforge/io/quantity.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "did_you_mean.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"

namespace satforge {
namespace {

/// Exponents over the base quantities: length, mass, time, current, temperature, angle.
using exponents = std::array<int, 6>;

struct dimension_info {
  dimension dim;
  exponents exps;
  std::string_view description;
  std::string_view example;
  std::string_view si_unit;
};

// clang-format off
constexpr dimension_info dimensions[] = {
  {dimension::dimensionless,           {0, 0, 0, 0, 0, 0},  "a number",                  "0.001",                  ""},
  {dimension::length,                  {1, 0, 0, 0, 0, 0},  "a length",                  "400 km",                 "m"},
  {dimension::mass,                    {0, 1, 0, 0, 0, 0},  "a mass",                    "55 kg",                  "kg"},
  {dimension::time,                    {0, 0, 1, 0, 0, 0},  "a time",                    "10 min",                 "s"},
  {dimension::angle,                   {0, 0, 0, 0, 0, 1},  "an angle",                  "98 deg",                 "rad"},
  {dimension::velocity,                {1, 0, -1, 0, 0, 0}, "a velocity",                "7.67 km/s",              "m/s"},
  {dimension::acceleration,            {1, 0, -2, 0, 0, 0}, "an acceleration",           "9.81 m/s^2",             "m/s^2"},
  {dimension::area,                    {2, 0, 0, 0, 0, 0},  "an area",                   "0.25 m^2",               "m^2"},
  {dimension::force,                   {1, 1, -2, 0, 0, 0}, "a force",                   "1.5 mN",                 "N"},
  {dimension::torque,                  {2, 1, -2, 0, 0, 0}, "a torque",                  "1.2e-5 N m",             "N m"},
  {dimension::momentum,                {2, 1, -1, 0, 0, 0}, "an angular momentum",       "4 N m s",                "N m s"},
  {dimension::dipole,                  {2, 0, 0, 1, 0, 0},  "a magnetic dipole moment",  "0.017 A m^2",            "A m^2"},
  {dimension::magnetic_field,          {0, 1, -2, -1, 0, 0},"a magnetic field",          "30000 nT",               "T"},
  {dimension::gravitational_parameter, {3, 0, -2, 0, 0, 0}, "a gravitational parameter", "3.986004415e14 m^3/s^2", "m^3/s^2"},
  {dimension::power,                   {2, 1, -3, 0, 0, 0}, "a power",                   "20 W",                   "W"},
  {dimension::temperature,             {0, 0, 0, 0, 1, 0},  "a temperature",             "293 K",                  "K"},
  {dimension::angular_rate,            {0, 0, -1, 0, 0, 1}, "an angular rate",           "10 deg/s",               "rad/s"},
  {dimension::pressure,                {-1, 1, -2, 0, 0, 0},"a pressure",                "4.56e-6 N/m^2",          "N/m^2"},
  {dimension::irradiance,              {0, 1, -3, 0, 0, 0}, "an irradiance",             "1361 W/m^2",             "W/m^2"},
};

struct unit_symbol {
  std::string_view symbol;
  double factor;  // SI value of one unit
  exponents exps;
};

constexpr exponents L{1, 0, 0, 0, 0, 0}, M{0, 1, 0, 0, 0, 0}, T{0, 0, 1, 0, 0, 0},
    I{0, 0, 0, 1, 0, 0}, K{0, 0, 0, 0, 1, 0}, A{0, 0, 0, 0, 0, 1}, F{1, 1, -2, 0, 0, 0},
    B{0, 1, -2, -1, 0, 0}, P{2, 1, -3, 0, 0, 0}, E{2, 1, -2, 0, 0, 0};
constexpr double day = constants::seconds_per_day;

/// Every unit symbol a quantity may use (SI prefixes only where listed).
constexpr unit_symbol units[] = {
  // length
  {"m", 1.0, L}, {"km", 1e3, L}, {"cm", 1e-2, L}, {"mm", 1e-3, L}, {"um", 1e-6, L},
  {"\xC2\xB5m", 1e-6, L}, {"au", constants::au, L},
  // mass
  {"kg", 1.0, M}, {"g", 1e-3, M},
  // time (the year is the Julian year of 365.25 days)
  {"s", 1.0, T}, {"min", 60.0, T}, {"h", 3600.0, T}, {"hour", 3600.0, T}, {"hours", 3600.0, T},
  {"d", day, T}, {"day", day, T}, {"days", day, T},
  {"yr", 365.25 * day, T}, {"year", 365.25 * day, T}, {"years", 365.25 * day, T},
  // angle
  {"rad", 1.0, A}, {"mrad", 1e-3, A}, {"deg", deg, A}, {"arcmin", deg / 60.0, A}, {"arcsec", arcsec, A},
  // force, energy
  {"N", 1.0, F}, {"kN", 1e3, F}, {"mN", 1e-3, F}, {"uN", 1e-6, F}, {"\xC2\xB5N", 1e-6, F},
  {"J", 1.0, E},
  // current
  {"A", 1.0, I}, {"mA", 1e-3, I},
  // magnetic flux density (1 G = 1e-4 T)
  {"T", 1.0, B}, {"mT", 1e-3, B}, {"uT", 1e-6, B}, {"\xC2\xB5T", 1e-6, B}, {"nT", 1e-9, B},
  {"G", 1e-4, B}, {"mG", 1e-7, B},
  // power
  {"W", 1.0, P}, {"mW", 1e-3, P}, {"kW", 1e3, P},
  // temperature
  {"K", 1.0, K},
};
// clang-format on

const dimension_info& info(dimension dim) {
  for (const auto& d : dimensions) {
    if (d.dim == dim) return d;
  }
  throw invalid_input("quantity: unknown dimension");
}

/// "kg m^2 s^-1" for exponents that match no named dimension.
std::string format_exponents(const exponents& e) {
  static constexpr std::array<std::string_view, 6> base{"m", "kg", "s", "A", "K", "rad"};
  std::string s;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e[i] == 0) continue;
    if (!s.empty()) s += ' ';
    s += base[i];
    if (e[i] != 1) s += "^" + std::to_string(e[i]);
  }
  return s.empty() ? "dimensionless" : s;
}

/// "a mass" (or "dimension kg s^-1") for a parsed unit's exponents.
std::string describe_exponents(const exponents& e) {
  for (const auto& d : dimensions) {
    if (d.exps == e) return std::string(d.description);
  }
  return "of dimension " + format_exponents(e);
}

struct parsed_unit {
  double factor = 1.0;
  exponents exps{};
};

bool is_space(char c) { return c == ' ' || c == '\t'; }

/// Parses a unit expression; on failure returns false and sets `problem` (e.g. "has an unknown
/// unit 'kms' (did you mean 'km'?)").
bool parse_unit(std::string_view text, parsed_unit& out, std::string& problem) {
  // Tokens: factors separated by spaces, '*' or a middle dot; '/' is a token of its own.
  std::string normalised;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "\xC2\xB7") == 0) {
      normalised += ' ';
      ++i;
    } else if (text[i] == '*') {
      normalised += ' ';
    } else if (text[i] == '/') {
      normalised += " / ";
    } else {
      normalised += text[i];
    }
  }
  std::vector<std::string> tokens;
  std::string current;
  for (char c : normalised) {
    if (is_space(c)) {
      if (!current.empty()) tokens.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) tokens.push_back(current);

  out = parsed_unit{};
  int sign = 1;
  bool expect_factor = true;
  bool seen_slash = false;
  for (const std::string& token : tokens) {
    if (token == "/") {
      if (seen_slash || expect_factor) {
        problem = seen_slash ? "has more than one '/' in its unit" : "has a misplaced '/' in its unit";
        return false;
      }
      seen_slash = true;
      sign = -1;
      expect_factor = true;
      continue;
    }
    std::string_view symbol = token;
    int power = 1;
    if (const auto caret = token.find('^'); caret != std::string::npos) {
      symbol = std::string_view(token).substr(0, caret);
      const std::string_view exp_text = std::string_view(token).substr(caret + 1);
      const char* first = exp_text.data();
      if (!exp_text.empty() && exp_text.front() == '+') ++first;
      const auto [ptr, ec] = std::from_chars(first, exp_text.data() + exp_text.size(), power);
      if (ec != std::errc() || ptr != exp_text.data() + exp_text.size() || first == ptr || power == 0) {
        problem = "has a bad exponent in '" + token + "' (expected a non-zero integer, as in m^2)";
        return false;
      }
    }
    const unit_symbol* found = nullptr;
    for (const auto& u : units) {
      if (u.symbol == symbol) found = &u;
    }
    if (found == nullptr) {
      std::vector<std::string_view> names;
      for (const auto& u : units) names.push_back(u.symbol);
      problem = "has an unknown unit '" + std::string(symbol) + "'" + io_detail::did_you_mean(symbol, names);
      return false;
    }
    out.factor *= std::pow(found->factor, sign * power);
    for (std::size_t i = 0; i < out.exps.size(); ++i) out.exps[i] += sign * power * found->exps[i];
    expect_factor = false;
  }
  if (expect_factor) {
    problem = tokens.empty() ? "has no unit" : "ends with '/' (a unit is missing after it)";
    return false;
  }
  return true;
}

/// Strict decimal number at the start of `text`; returns the number of characters used (0 if
/// `text` does not start with a number).
std::size_t scan_number(std::string_view text) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i - start;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    std::size_t k = j;
    while (k < text.size() && text[k] >= '0' && text[k] <= '9') ++k;
    if (k > j) i = k;  // otherwise the 'e' starts a unit
  }
  return i;
}

std::string expected_text(dimension dim) {
  const auto& d = info(dim);
  return "expected " + std::string(d.description) + ", e.g. " + std::string(d.example);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view describe(dimension dim) { return info(dim).description; }
std::string_view example(dimension dim) { return info(dim).example; }
std::string_view si_unit(dimension dim) { return info(dim).si_unit; }

double unit_factor(std::string_view unit, dimension expected) {
  parsed_unit u;
  std::string problem;
  if (!parse_unit(trim(unit), u, problem)) {
    throw invalid_input("unit '" + std::string(unit) + "' " + problem + ": " + expected_text(expected));
  }
  if (u.exps != info(expected).exps) {
    throw invalid_input("unit '" + std::string(unit) + "' is " + describe_exponents(u.exps) + ": " +
                        expected_text(expected));
  }
  return u.factor;
}

double parse_quantity(std::string_view text, dimension expected, std::string_view default_unit) {
  const std::string written(text);
  const auto fail = [&](const std::string& problem) -> double {
    throw invalid_input("value '" + written + "' " + problem + ": " + expected_text(expected));
  };
  const std::string_view t = trim(text);
  if (t.empty()) return fail("is empty");
  const std::size_t n = scan_number(t);
  if (n == 0) return fail("is not a number");
  double number = 0.0;
  {
    // from_chars does not accept a leading '+'.
    const char* first = t.data() + (t.front() == '+' ? 1 : 0);
    const auto [ptr, ec] = std::from_chars(first, t.data() + n, number);
    if (ec == std::errc::result_out_of_range) return fail("is out of the range of a double");
    if (ec != std::errc() || ptr != t.data() + n) return fail("is not a number");
  }
  const std::string_view unit_text = trim(t.substr(n));
  double factor = 1.0;
  if (unit_text.empty()) {
    if (!default_unit.empty()) {
      factor = unit_factor(default_unit, expected);
    } else if (expected != dimension::dimensionless) {
      return fail("has no unit");
    }
  } else {
    parsed_unit u;
    std::string problem;
    if (!parse_unit(unit_text, u, problem)) return fail(problem);
    if (u.exps != info(expected).exps) return fail("is " + describe_exponents(u.exps));
    factor = u.factor;
  }
  const double value = number * factor;
  if (!std::isfinite(value)) return fail("is out of the range of a double");
  return value;
}

}  // namespace satforge
