#pragma once
/// @file data_directory.hpp  Where satforge finds its shipped data files (data/ in the source
/// tree, share/satforge when installed, satforge/data inside the Python package).
#include <string>
#include <string_view>

namespace satforge {

/// The folder holding satforge's data files (EOP tables, model coefficients; see data/README.md),
/// without a trailing slash. Resolution order: a folder set with set_data_directory(); else the
/// environment variable SATFORGE_DATA_DIR if set and non-empty; else the source tree's data/
/// folder the library was built from, if it still exists; else the install location
/// (<prefix>/share/satforge). The folder is not required to exist: opening a file in it reports
/// the full path when it is missing.
std::string data_directory();

/// The path of a data file: data_directory() + "/" + `relative` (e.g. "gravity/EGM96.gfc").
/// Every lookup of a shipped data file goes through this one function, so set_data_directory()
/// and SATFORGE_DATA_DIR apply to all of them alike.
std::string data_path(std::string_view relative);

/// Overrides data_directory() for this process (the Python package points it at its bundled
/// data folder). An empty string removes the override. Not synchronised: call it at start-up,
/// before other threads read data files.
void set_data_directory(const std::string& folder);

}  // namespace satforge
