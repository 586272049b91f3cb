/// @file run_case.cpp  Runs the analyses of a case in order through the analysis registry.
#include "satforge/analyses/run_case.hpp"

#include "satforge/analyses/analysis_context.hpp"
#include "satforge/analyses/analysis_registry.hpp"
#include "satforge/analyses/report_ids.hpp"
#include "satforge/version.hpp"

namespace satforge {

report run_case(const case_settings& settings) {
  settings.validate();
  report out;
  out.title = settings.name;
  out.case_file = settings.file;
  // Every time an analysis reads from a numerical trajectory, and the events it adds, asked for
  // once before it is propagated.
  analysis_context context(settings, [&settings] {
    trajectory_request request;
    for (const analysis_settings& a : settings.analyses) {
      request_analysis_times(a, settings, request.times);
      request_analysis_events(a, settings, request.events);
    }
    return request;
  });
  for (std::size_t index = 0; index < settings.analyses.size(); ++index) {
    const analysis_settings& analysis = settings.analyses[index];
    context.begin(analysis, index);
    out.sections.push_back(run_analysis(analysis, context));
    out.sections.back().id = std::string(analysis.type());
    // Table names are file names (CSV): an analysis listed twice gets "_<its index>" on a name
    // an earlier section already uses.
    for (report_table& table : out.sections.back().tables) {
      bool taken = false;
      for (std::size_t s = 0; s + 1 < out.sections.size(); ++s) {
        for (const report_table& earlier : out.sections[s].tables) taken = taken || earlier.name == table.name;
      }
      if (taken) table.name += "_" + std::to_string(index);
    }
  }
  out.notes.push_back(std::string("satforge ") + version_string + ", epoch " +
                      settings.start.to_iso8601(time_scale::utc, 3));
  for (const std::string& d : settings.defaults_applied) out.notes.push_back(d);
  check_report_ids(out);
  return out;
}

}  // namespace satforge
