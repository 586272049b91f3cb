#pragma once
/// @file design_analysis.hpp  The orbit-design analyses: each turns its settings into a report
/// section (scalars with units and sources, tables). Used by run_case (case files) and by the
/// CLI's `satforge design` subcommands, so both print the same thing.
#include "satforge/analyses/analysis_entry.hpp"
#include "satforge/analyses/design_settings.hpp"
#include "satforge/analyses/report.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// Checks the settings (throws invalid_input naming the key, value and what was expected; the
/// `key` prefix is e.g. "analyses[0].design_sso").
void validate_design(const design_sso_settings& s, const std::string& key);
void validate_design(const design_rgt_settings& s, const std::string& key);
void validate_design(const design_frozen_settings& s, const std::string& key);
void validate_design(const design_walker_settings& s, const std::string& key);

/// The runners take settings that passed validate_design (the case's validate() or the CLI checks
/// them once).
/// design_sso at `epoch` (the node's local time and the beta history start there).
report_section run_design_sso(const design_sso_settings& s, const epoch& at);
/// design_rgt.
report_section run_design_rgt(const design_rgt_settings& s);
/// design_frozen.
report_section run_design_frozen(const design_frozen_settings& s);
/// design_walker.
report_section run_design_walker(const design_walker_settings& s);

/// Registry entries of the design analyses: validate_design with the analysis's location, and
/// the run_design_* functions above (design_sso at the case epoch).
template <>
struct analysis_entry<design_sso_settings> {
  static constexpr analysis_info info{"design_sso"};
  static void validate(const design_sso_settings& s, const analysis_check& check);
  static report_section run(const design_sso_settings& s, analysis_context& context);
};
template <>
struct analysis_entry<design_rgt_settings> {
  static constexpr analysis_info info{"design_rgt"};
  static void validate(const design_rgt_settings& s, const analysis_check& check);
  static report_section run(const design_rgt_settings& s, analysis_context& context);
};
template <>
struct analysis_entry<design_frozen_settings> {
  static constexpr analysis_info info{"design_frozen"};
  static void validate(const design_frozen_settings& s, const analysis_check& check);
  static report_section run(const design_frozen_settings& s, analysis_context& context);
};
template <>
struct analysis_entry<design_walker_settings> {
  static constexpr analysis_info info{"design_walker"};
  static void validate(const design_walker_settings& s, const analysis_check& check);
  static report_section run(const design_walker_settings& s, analysis_context& context);
};

}  // namespace satforge
