/// @file test_name_table.cpp  The one name table per enum (core/name_table.hpp) and the
/// suggestion helpers it uses.
#include <catch2/catch.hpp>

#include "satforge/core/errors.hpp"
#include "satforge/core/name_table.hpp"

using namespace satforge;
using Catch::Matchers::Equals;

namespace {

enum class colour { red, green, blue };

constexpr name_table<colour, 3> colour_names{
    {{{colour::red, "red"}, {colour::green, "green"}, {colour::blue, "blue"}}}, "a colour"};

constexpr name_table<colour, 3, 3> colour_names_with_aliases{
    {{{colour::red, "red"}, {colour::green, "green"}, {colour::blue, "blue"}}},
    "a colour",
    {{{colour::red, "rouge"}, {colour::blue, "bleu"}, {colour::blue, "blau"}}}};

std::string parse_error(std::string_view name, std::string_view context) {
  try {
    (void)colour_names.parse(name, context);
  } catch (const invalid_input& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("edit_distance is the optimal-string-alignment distance, case-insensitive", "[core][name_table]") {
  // Levenshtein's classic example: kitten -> sitting is 3 edits (2 substitutions, 1 insertion).
  CHECK(edit_distance("kitten", "sitting") == 3);
  // An adjacent transposition is one edit (Damerau), not two.
  CHECK(edit_distance("cowlel", "cowell") == 1);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("SGP4", "sgp4") == 0);
}

TEST_CASE("closest_name suggests only plausible misspellings", "[core][name_table]") {
  const std::vector<std::string_view> names{"kepler", "numerical", "j2_secular", "sgp4"};
  CHECK(closest_name("numerial", names) == "numerical");  // one deletion
  CHECK(closest_name("keppler", names) == "kepler");      // one insertion
  CHECK(closest_name("cowell", names).empty());           // no name within 2 edits
  // Words of 1 to 3 letters allow one edit only ((size - 1) / 2 rounded down, at least 1).
  CHECK(closest_name("sgp", names) == "sgp4");
  CHECK(did_you_mean("numerial", names) == " (did you mean 'numerical'?)");
  CHECK(did_you_mean("xyz", names).empty());
  CHECK(join_names(names) == "kepler, numerical, j2_secular, sgp4");
}

TEST_CASE("name_table maps values and names both ways", "[core][name_table]") {
  STATIC_REQUIRE(colour_names.to_string(colour::green) == "green");
  STATIC_REQUIRE(colour_names.find("blue") == colour::blue);
  CHECK_FALSE(colour_names.find("Blue").has_value());  // exact, as case files write names
  CHECK_FALSE(colour_names.find("").has_value());
  CHECK(colour_names.to_string(static_cast<colour>(7)) == "?");
  CHECK(colour_names.names() == std::vector<std::string_view>{"red", "green", "blue"});
  CHECK(colour_names.one_of() == "one of red, green, blue");
  for (const auto& [value, name] : colour_names.entries) CHECK(colour_names.parse(name) == value);
}

TEST_CASE("name_table::parse names the context, the value, a suggestion and the names", "[core][name_table]") {
  CHECK_THAT(parse_error("gren", "paint.colour"),
             Equals("paint.colour: value 'gren' is not a colour (did you mean 'green'?): expected one of red, green, "
                    "blue"));
  CHECK_THAT(parse_error("purple", ""), Equals("value 'purple' is not a colour: expected one of red, green, blue"));
}

TEST_CASE("name_table aliases are accepted and shown after their name", "[core][name_table]") {
  const auto& t = colour_names_with_aliases;
  CHECK(t.find("rouge") == colour::red);
  CHECK(t.find("bleu") == colour::blue);
  CHECK(t.find("blau") == colour::blue);
  CHECK(t.to_string(colour::red) == "red");  // the table's own name, never the alias
  CHECK(t.names() == std::vector<std::string_view>{"red", "green", "blue"});
  CHECK(t.one_of() == "one of red (or rouge), green, blue (or bleu, blau)");
}
