#pragma once
/// @file analysis_registry.hpp  The one table of the case analyses. Each analysis is one
/// alternative of `analysis_parameters` (case_settings.hpp: the registry line) whose settings
/// type has an `analysis_entry` specialisation beside its runner:
///
///     template <> struct analysis_entry<my_settings> {
///       static constexpr analysis_info info{"my_analysis", true};  // name, uses_orbit, ...
///       static void validate(const my_settings&, const analysis_check&);
///       static report_section run(const my_settings&, analysis_context&);
///       // optional, for a numerical trajectory: every time [s since the case epoch] run() reads
///       static void request(const my_settings&, const case_settings&, std::vector<double>& times);
///       // optional, for a numerical trajectory: events it needs besides propagation.events
///       static void events(const my_settings&, const case_settings&, std::vector<event_settings>& events);
///     };
///
/// and a YAML reader in src/io/ (an overload of read_parameters there). A missing entry or reader
/// fails to compile. docs/adding-an-analysis.md lists the steps.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "satforge/analyses/analysis_context.hpp"
#include "satforge/analyses/analysis_entry.hpp"
#include "satforge/analyses/case_settings.hpp"
#include "satforge/analyses/report.hpp"
#include "satforge/core/input_location.hpp"
#include "satforge/propagation/event_settings.hpp"

namespace satforge {

/// The number of analyses (alternatives of analysis_parameters).
inline constexpr std::size_t analysis_count = std::variant_size_v<analysis_parameters>;

/// The analyses in the order of analysis_parameters: the one name table of the analyses.
const std::array<analysis_info, analysis_count>& analysis_table();
/// "propagate, disturbance_torques, ...": the names for "expected one of" messages.
std::string analysis_names_text();
/// The index of the analysis called `name`, or nullopt.
std::optional<std::size_t> analysis_index(std::string_view name);
/// The name of the analysis whose settings `parameters` holds.
std::string_view analysis_name(const analysis_parameters& parameters);
/// Default settings of analysis `index`.
analysis_parameters default_analysis_parameters(std::size_t index);
/// The table row of the analysis whose settings `parameters` holds.
const analysis_info& analysis_info_of(const analysis_parameters& parameters);

/// Checks one analysis of a case (its entry's validate). Throws invalid_input.
void validate_analysis(const analysis_settings& analysis, std::size_t index, const case_settings& settings);
/// Appends the times the analysis reads from a numerical trajectory.
void request_analysis_times(const analysis_settings& analysis, const case_settings& settings, std::vector<double>& times);
/// Appends the events the analysis adds to a numerical trajectory (e.g. the lifetime's re-entry stop).
void request_analysis_events(const analysis_settings& analysis, const case_settings& settings,
                             std::vector<event_settings>& events);
/// Runs one analysis (its entry's run) in `context` (context.begin() already called).
report_section run_analysis(const analysis_settings& analysis, analysis_context& context);

}  // namespace satforge
