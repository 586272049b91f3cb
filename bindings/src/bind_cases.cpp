/// @file bind_cases.cpp  Exceptions, case loading and case runs for satforge._core.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "satforge/analyses/report_ids.hpp"
#include "satforge/analyses/run_case.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/io/case_loader.hpp"
#include "satforge/io/report_writers.hpp"

namespace satforge::python {
namespace {

py::object to_python(const report_value& value) {
  if (const double* d = std::get_if<double>(&value)) return py::float_(*d);
  return py::str(std::get<std::string>(value));
}

/// A table as a dict: name, title, columns [(name, unit)], column_ids, and per column a numpy float array
/// (numeric columns) or a list of str and float (text or mixed columns).
py::dict table_to_python(const report_table& table) {
  py::dict out;
  out["name"] = table.name;
  out["title"] = table.title;
  py::list columns, column_ids;
  py::dict data;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    columns.append(py::make_tuple(table.columns[c].name, table.columns[c].unit));
    column_ids.append(report_id(table.columns[c]));
    // Numeric when every cell is a number (a summary table may mix numbers and "-").
    bool numeric = !table.rows.empty();
    for (const auto& row : table.rows) numeric = numeric && std::holds_alternative<double>(row[c]);
    if (numeric) {
      py::array_t<double> column(static_cast<py::ssize_t>(table.rows.size()));
      auto view = column.mutable_unchecked<1>();
      for (std::size_t r = 0; r < table.rows.size(); ++r) view(static_cast<py::ssize_t>(r)) = std::get<double>(table.rows[r][c]);
      data[py::str(table.columns[c].name)] = column;
    } else {
      py::list column;
      for (const auto& row : table.rows) column.append(to_python(row[c]));
      data[py::str(table.columns[c].name)] = column;
    }
  }
  out["columns"] = columns;
  out["column_ids"] = column_ids;
  out["data"] = data;
  return out;
}

py::dict report_to_python(const report& rep) {
  py::dict out;
  out["title"] = rep.title;
  out["case_file"] = rep.case_file;
  py::list sections;
  for (const report_section& s : rep.sections) {
    py::dict section;
    section["id"] = report_id(s);
    section["title"] = s.title;
    py::list scalars;
    for (const report_scalar& v : s.scalars) {
      py::dict scalar;
      scalar["id"] = report_id(v);
      scalar["name"] = v.name;
      scalar["value"] = to_python(v.value);
      scalar["unit"] = v.unit;
      scalar["note"] = v.note;
      scalars.append(scalar);
    }
    section["scalars"] = scalars;
    py::dict tables;
    for (const report_table& t : s.tables) tables[py::str(t.name)] = table_to_python(t);
    section["tables"] = tables;
    section["notes"] = s.notes;
    sections.append(section);
  }
  out["sections"] = sections;
  out["notes"] = rep.notes;
  return out;
}

}  // namespace

void register_exceptions(py::module_& m) {
  // invalid_input derives from std::invalid_argument (ValueError); give it its own subclass.
  auto document = [](py::handle type, const char* text) { py::setattr(type, "__doc__", py::str(text)); };
  document(py::register_exception<invalid_input>(m, "InvalidInputError", PyExc_ValueError),
           "Bad arguments or a bad case file: the message names file:line:column, key, value and what was expected.");
  document(py::register_exception<satforge::domain_error>(m, "DomainError", PyExc_ValueError),
           "Mathematics outside a model's validity (e.g. Kepler's equation for e < 0).");
  document(py::register_exception<propagation_error>(m, "PropagationError", PyExc_RuntimeError),
           "Numerical failure of an integrator or an iteration, with its context (time, flag, message).");
}

void bind_cases(py::module_& m) {
  m.def("load_case", &load_case_file, py::arg("path"),
        "Loads a case file into a CaseSettings (its forces, spacecraft, environment and propagation as the\n"
        "settings classes propagate_numerical takes) without running it; InvalidInputError as validate_case.");
  m.def("load_case_text", &load_case_text, py::arg("yaml_text"), py::arg("name") = "<python>",
        "Loads a case given as YAML text (see load_case).");
  m.def(
      "validate_case",
      [](const std::string& path) {
        const case_settings settings = load_case_file(path);
        settings.validate();
        return settings.name;
      },
      py::arg("path"),
      "Loads and checks a case file without running it; returns the case name.\n"
      "Raises InvalidInputError (a ValueError) naming file:line:column, key, value and what was expected.");
  m.def(
      "run_case",
      [](const std::string& path) {
        report rep;
        {
          py::gil_scoped_release release;
          rep = run_case(load_case_file(path));
        }
        return report_to_python(rep);
      },
      py::arg("path"),
      "Runs a case file and returns its report as a dict: title, case_file, notes, and sections\n"
      "(id, title, scalars [{id, name, value, unit, note}], tables {name: {columns [(name, unit)],\n"
      "column_ids, data {column: numpy array or list}}}, notes). Units are those of the report (km,\n"
      "km/s, deg, s); the ids are the machine ids of summary.json (docs/report-ids.md).");
  m.def(
      "run_case_text",
      [](const std::string& yaml_text, const std::string& name) {
        report rep;
        {
          py::gil_scoped_release release;
          rep = run_case(load_case_text(yaml_text, name));
        }
        return report_to_python(rep);
      },
      py::arg("yaml_text"), py::arg("name") = "<python>",
      "Runs a case given as YAML text (see run_case).");
  m.def(
      "run_case_settings",
      [](const case_settings& settings) {
        report rep;
        {
          py::gil_scoped_release release;
          rep = run_case(settings);
        }
        return report_to_python(rep);
      },
      py::arg("case"),
      "Runs a loaded (and possibly changed) CaseSettings and returns its report (see run_case); the\n"
      "settings are checked as a case file's (InvalidInputError).");
  m.def(
      "render_case_report",
      [](const std::string& path, const std::string& format) {
        const report_format f = report_format_names.parse(format, "render_case_report: format");
        if (f == report_format::csv) {
          throw invalid_input("render_case_report: format: value 'csv' is one file per table: expected text, markdown "
                              "or json");
        }
        report rep;
        {
          py::gil_scoped_release release;
          rep = run_case(load_case_file(path));
        }
        return f == report_format::text ? render_text(rep) : f == report_format::markdown ? render_markdown(rep) : render_json(rep);
      },
      py::arg("path"), py::arg("format") = "text",
      "Runs a case file and returns its report rendered as text, markdown or json.");
}

}  // namespace satforge::python
