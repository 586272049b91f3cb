#pragma once
// Test support for the case-loader tests: the ```yaml examples of cases/README.md.
#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <string>

namespace satforge::test {

/// The `index`-th (from 0) ```yaml block of cases/README.md.
inline std::string readme_example(std::size_t index) {
  std::ifstream in(std::string(SATFORGE_SOURCE_DIR) + "/cases/README.md");
  REQUIRE(in);
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t begin = std::string::npos;
  for (std::size_t i = 0, from = 0; i <= index; ++i, from = begin + 8) {
    begin = readme.find("```yaml\n", from);
    REQUIRE(begin != std::string::npos);
  }
  const auto end = readme.find("```", begin + 8);
  REQUIRE(end != std::string::npos);
  return readme.substr(begin + 8, end - begin - 8);
}

}  // namespace satforge::test
