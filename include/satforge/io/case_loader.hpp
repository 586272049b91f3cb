#pragma once
/// @file case_loader.hpp  Reads a case file (YAML, schema in cases/README.md) into
/// case_settings: every value converted to SI, every default that was applied recorded in
/// case_settings::defaults_applied. The loader reads; the one check of the settings is
/// case_settings::validate(), which run_case() runs (and `satforge validate`).
///
/// Errors are satforge::invalid_input with one message of the form
/// `<file>:<line>:<column>: <dotted.key>: <problem>: expected <what>`, for example
/// `cases/x.yaml:7:19: orbit.keplerian.eccentricity: value '-0.1' is out of range: expected a number >= 0`.
#include <string>

#include "satforge/analyses/case_settings.hpp"

namespace satforge {

/// Loads the case file at `path` (messages name the file as `path` is written). A missing or
/// unreadable file, a YAML syntax error or any schema violation throws invalid_input.
case_settings load_case_file(const std::string& path);

/// Loads a case from YAML text; `display_name` stands for the file in messages and in
/// case_settings::file (e.g. "<stdin>" or the original path).
case_settings load_case_text(const std::string& yaml_text, const std::string& display_name);

}  // namespace satforge
