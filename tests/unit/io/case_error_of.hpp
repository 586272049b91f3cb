#pragma once
// Test support for the case-loader tests: the message of loading a case text that must fail.
#include <catch2/catch.hpp>

#include <string>

#include "satforge/core/errors.hpp"
#include "satforge/io/case_loader.hpp"

namespace satforge::test {

/// The invalid_input message of loading `yaml` as "x.yaml" and checking it (validate(), as
/// run_case and `satforge validate` do); fails the test if it loads and passes.
inline std::string error_of(const std::string& yaml) {
  try {
    load_case_text(yaml, "x.yaml").validate();
  } catch (const invalid_input& e) {
    return e.what();
  }
  FAIL("no invalid_input for:\n" << yaml);
  return {};
}

/// The invalid_input message of validate() on settings built in code; fails the test if they pass.
inline std::string error_of(const case_settings& s) {
  try {
    s.validate();
  } catch (const invalid_input& e) {
    return e.what();
  }
  FAIL("validate() accepted the settings");
  return {};
}

}  // namespace satforge::test
