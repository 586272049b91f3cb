/// @file read_output.cpp  The case file's `output:` (case_reader.hpp).
#include "case_reader.hpp"

namespace satforge::io_detail {

void case_reader::read_output(const std::optional<yaml_value>& v) {
  output_settings& out = m_out.output;
  std::optional<yaml_map> m;
  if (v && !v->is_null()) m = v->as_map({"formats"}, "a map with formats, e.g. {formats: [text, json, csv]}");
  if (auto formats = entry(m, "formats")) {
    out.formats.clear();
    for (const yaml_value& f : formats->as_list("a list of report formats, e.g. [text, json, csv]")) {
      out.formats.push_back(read_choice(f, report_format_names));
    }
  } else {
    note_default("output.formats", list_text(out.formats));
  }
}

}  // namespace satforge::io_detail
