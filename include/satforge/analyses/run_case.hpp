#pragma once
/// @file run_case.hpp  Runs a case's analyses in order and collects their report.
#include "satforge/analyses/case_settings.hpp"
#include "satforge/analyses/report.hpp"

namespace satforge {

/// Validates `settings` (case_settings::validate, the one check) and runs every analysis in
/// order through the analysis registry (analysis_registry.hpp), sharing one analysis_context: the
/// case's one trajectory is propagated once, on first use, over the times every analysis
/// requested. Returns the report (one section per analysis, its id the analysis name, e.g.
/// "propagate"; the defaults applied as notes; a table whose name an earlier section uses gets
/// "_<analysis index>" appended, e.g. a second actuator_sizing's "actuator_sizing_3"). Throws
/// invalid_input for settings that fail validation, propagation_error for a numerical failure and
/// std::logic_error if an analysis's report ids are not valid and unique (check_report_ids,
/// report_ids.hpp).
report run_case(const case_settings& settings);

}  // namespace satforge
