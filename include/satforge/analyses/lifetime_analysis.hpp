#pragma once
/// @file lifetime_analysis.hpp  The `lifetime` case analysis: the re-entry epoch and the decay
/// history of the case's orbit, by the averaged propagator (mean elements, orbit-averaged forces
/// of the case's force model, atmosphere and space weather) and/or the case's numerical
/// trajectory stopped at the re-entry altitude, with a verdict against a disposal rule. The
/// schema is cases/README.md.
#include <vector>

#include "satforge/analyses/analysis_entry.hpp"
#include "satforge/analyses/lifetime_settings.hpp"
#include "satforge/propagation/event_settings.hpp"

namespace satforge {

template <>
struct analysis_entry<lifetime_analysis_settings> {
  static constexpr analysis_info info{"lifetime", true, false, false, true};
  static void validate(const lifetime_analysis_settings& s, const analysis_check& check);
  static report_section run(const lifetime_analysis_settings& s, analysis_context& context);
  /// numerical, both: the history's days up to the cap.
  static void request(const lifetime_analysis_settings& s, const case_settings& c, std::vector<double>& times);
  /// numerical, both: the re-entry stop (geodetic altitude, decreasing).
  static void events(const lifetime_analysis_settings& s, const case_settings& c, std::vector<event_settings>& events);
};

/// The span a lifetime analysis propagates [s]: its max_duration, or the default of its method.
double lifetime_cap(const lifetime_analysis_settings& s, const case_settings& c);

}  // namespace satforge
