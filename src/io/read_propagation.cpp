/// @file read_propagation.cpp  The case file's `propagation:` (case_reader.hpp; its events:
/// event_reader.cpp).
#include "case_reader.hpp"

#include "event_reader.hpp"

namespace satforge::io_detail {

void case_reader::read_propagation(const std::optional<yaml_value>& v) {
  propagation_settings& p = m_out.propagation;
  const propagation_settings defaults;
  p.where = v ? v->location() : input_location{m_out.file, 0, 0, "propagation"};
  std::optional<yaml_map> m;
  if (v && !v->is_null()) {
    m = v->as_map({"propagator", "equations", "position_tolerance", "eop", "duration", "step", "sgp4_constants",
                   "sgp4_opsmode", "events"},
                  "a map with propagator, duration and step (and for numerical: equations, position_tolerance, "
                  "events; for sgp4: sgp4_constants, sgp4_opsmode; eop)");
  }
  if (auto name = entry(m, "propagator")) {
    p.propagator = read_choice(*name, propagator_kind_names);
    m_propagator_at = name->position();  // (validate() checks that it fits the orbit)
  } else {
    note_default("propagation.propagator", std::string(to_string(defaults.propagator)));
  }
  p.duration = optional_quantity(m, "propagation", "duration", dimension::time, time_unit,
                                 defaults.duration);
  p.step = optional_quantity(m, "propagation", "step", dimension::time, time_unit, defaults.step);

  // Options of the numerical propagator: an error with any other, defaults recorded only for it.
  const auto equations = entry(m, "equations");
  const auto tolerance = entry(m, "position_tolerance");
  const auto events = entry(m, "events");
  require_numerical(equations);
  require_numerical(tolerance);
  require_numerical(events);
  if (events) p.events = io_detail::read_events(*events);
  m_notes = p.propagator == propagator_kind::numerical;
  if (equations) {
    p.equations = read_choice(*equations, equations_form_names);
  } else {
    note_default("propagation.equations", std::string(to_string(defaults.equations)));
  }
  p.position_tolerance = optional_quantity(m, "propagation", "position_tolerance", dimension::length, tolerance_unit, defaults.position_tolerance);
  m_notes = true;

  // Options of the sgp4 propagator: an error with any other, defaults recorded only for it.
  const bool sgp4 = p.propagator == propagator_kind::sgp4;
  for (std::string_view option : {"sgp4_constants", "sgp4_opsmode"}) {
    if (auto x = entry(m, option); x && !sgp4) {
      x->fail("value '" + x->written() + "' is used only by propagator: sgp4, but " + propagator_text(),
              "propagation.propagator: sgp4 (or no " + std::string(option) + ")");
    }
  }
  if (auto x = entry(m, "sgp4_constants")) {
    p.sgp4_constants = read_choice(*x, sgp4_gravity_model_names);
  } else if (sgp4) {
    note_default("propagation.sgp4_constants", std::string(to_string(defaults.sgp4_constants)));
  }
  if (auto x = entry(m, "sgp4_opsmode")) {
    p.sgp4_opsmode = read_choice(*x, sgp4_opsmode_names);
  } else if (sgp4) {
    note_default("propagation.sgp4_opsmode", std::string(to_string(defaults.sgp4_opsmode)));
  }

  if (auto eop = entry(m, "eop")) {
    p.eop = eop_settings::parse(
        eop->as_nonempty_text("default, none or the path of an EOP file (CelesTrak CSV or IERS finals2000A)"));
    // A relative path is relative to the case file's folder.
    if (p.eop.source == eop_source::file) p.eop.file = case_relative(p.eop.file);
  } else {
    note_default("propagation.eop", defaults.eop.text());
  }
}

}  // namespace satforge::io_detail
