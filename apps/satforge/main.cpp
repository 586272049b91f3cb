/// @file main.cpp  The satforge command-line program: run, validate.
///
/// Exit codes: 0 ok, 1 run failure (numerical or I/O failure while running), 2 usage error or
/// invalid input (bad case file, output folder exists without --force).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>
#include <vector>

#include "design_command.hpp"
#include "satforge/analyses/run_case.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/io/case_loader.hpp"
#include "satforge/io/report_writers.hpp"
#include "satforge/version.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int exit_ok = 0;
constexpr int exit_run_failure = 1;
constexpr int exit_invalid = 2;

/// The `--format` values: the report formats' names and "all".
std::vector<std::string> format_choices() {
  std::vector<std::string> names;
  for (std::string_view name : satforge::report_format_names.names()) names.emplace_back(name);
  names.emplace_back("all");
  return names;
}

/// The report formats `--format` values stand for (checked against format_choices(): a value
/// that is no format's name is "all").
std::vector<satforge::report_format> parse_formats(const std::vector<std::string>& requested) {
  std::vector<satforge::report_format> out;
  for (const std::string& name : requested) {
    const std::optional<satforge::report_format> f = satforge::report_format_names.find(name);
    if (!f) return {satforge::report_format::text, satforge::report_format::markdown, satforge::report_format::json,
                    satforge::report_format::csv};
    if (std::find(out.begin(), out.end(), *f) == out.end()) out.push_back(*f);
  }
  return out;
}

/// Writes the report into `directory` atomically: a temporary sibling folder is filled, then
/// renamed into place (replacing an existing folder only when `force`).
void write_output_folder(const satforge::report& rep, const std::vector<satforge::report_format>& formats,
                         const fs::path& directory, bool force) {
  const fs::path target = fs::absolute(directory);
  const fs::path parent = target.parent_path();
  fs::create_directories(parent);
  const std::string stamp = std::to_string(::getpid());
  const fs::path temporary = parent / ("." + target.filename().string() + ".tmp-" + stamp);
  fs::remove_all(temporary);
  fs::create_directory(temporary);
  try {
    satforge::write_report_files(rep, formats, temporary.string());
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(temporary, ignored);
    throw;
  }
  if (fs::exists(target)) {
    if (!force) {  // checked before the run too; re-checked here in case it appeared meanwhile
      fs::remove_all(temporary);
      throw satforge::invalid_input("output folder '" + directory.string() + "' exists: use --force to replace it");
    }
    const fs::path old = parent / ("." + target.filename().string() + ".old-" + stamp);
    fs::rename(target, old);
    fs::rename(temporary, target);
    fs::remove_all(old);
  } else {
    fs::rename(temporary, target);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"satforge - mission analysis for small satellites: orbit, environment, torques, "
               "actuators, lifetime.\nRun a case file: satforge run cases/two-body-demo.yaml"};
  app.set_version_flag("--version", std::string("satforge ") + satforge::version_string);
  app.require_subcommand(1);

  std::string case_path;
  std::string out_dir;
  std::vector<std::string> formats;
  bool force = false;
  bool quiet = false;

  CLI::App* run = app.add_subcommand("run", "Run a case file and print its report");
  run->add_option("case", case_path, "Case file (YAML), see cases/README.md")->required();
  run->add_option("--out,-o", out_dir, "Write the report files into this folder (atomically)");
  run->add_option("--format,-f", formats,
                  "Report formats written to --out: text, markdown, json, csv or all (repeatable; "
                  "default: the case's output.formats). Without --out, 'json' prints summary.json "
                  "instead of the text report")
      ->check(CLI::IsMember(format_choices()));
  run->add_flag("--force", force, "Replace the --out folder if it exists");
  run->add_flag("--quiet,-q", quiet, "Do not print the report on the terminal");

  CLI::App* validate = app.add_subcommand("validate", "Check a case file without running it");
  validate->add_option("case", case_path, "Case file (YAML)")->required();

  satforge_cli::design_options design;
  satforge_cli::add_design_command(app, design);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_ok : exit_invalid;
  }
  if (*design.command) return satforge_cli::run_design_command(design);

  try {
    const satforge::case_settings settings = satforge::load_case_file(case_path);
    if (*validate) {
      settings.validate();
      std::cout << case_path << ": valid case '" << settings.name << "' with " << settings.analyses.size()
                << (settings.analyses.size() == 1 ? " analysis" : " analyses") << "\n";
      return exit_ok;
    }
    if (!out_dir.empty() && fs::exists(out_dir) && !force) {
      std::cerr << "satforge: error: output folder '" << out_dir << "' exists: use --force to replace it\n";
      return exit_invalid;
    }
    const satforge::report rep = satforge::run_case(settings);
    const std::vector<satforge::report_format> requested = parse_formats(formats);
    if (!out_dir.empty()) write_output_folder(rep, formats.empty() ? settings.output.formats : requested, out_dir, force);
    if (!quiet) {
      const bool json_only =
          out_dir.empty() && formats.size() == 1 && requested == std::vector{satforge::report_format::json};
      std::cout << (json_only ? satforge::render_json(rep) : satforge::render_text(rep));
      if (!out_dir.empty()) std::cout << "\nReport files written to " << out_dir << "\n";
    }
    return exit_ok;
  } catch (const satforge::invalid_input& e) {
    std::cerr << "satforge: error: " << e.what() << "\n";
    return exit_invalid;
  } catch (const std::exception& e) {
    std::cerr << "satforge: run failed: " << e.what() << "\n";
    return exit_run_failure;
  }
}
