/// @file data_directory.cpp  Run-time location of the data folder (see data_directory.hpp).
#include "satforge/core/data_directory.hpp"

#include <cstdlib>
#include <filesystem>

#ifndef SATFORGE_BUILD_DATA_DIR
#error "SATFORGE_BUILD_DATA_DIR must be defined by the build (CMakeLists.txt)"
#endif
#ifndef SATFORGE_INSTALL_DATA_DIR
#error "SATFORGE_INSTALL_DATA_DIR must be defined by the build (CMakeLists.txt)"
#endif

namespace satforge {
namespace {

std::string& override_folder() {
  static std::string folder;
  return folder;
}

}  // namespace

std::string data_directory() {
  if (!override_folder().empty()) return override_folder();
  if (const char* env = std::getenv("SATFORGE_DATA_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  if (std::filesystem::is_directory(SATFORGE_BUILD_DATA_DIR, ec)) return SATFORGE_BUILD_DATA_DIR;
  return SATFORGE_INSTALL_DATA_DIR;
}

std::string data_path(std::string_view relative) { return data_directory() + "/" + std::string(relative); }

void set_data_directory(const std::string& folder) {
  std::string f = folder;
  while (f.size() > 1 && (f.back() == '/' || f.back() == '\\')) f.pop_back();
  override_folder() = f;
}

}  // namespace satforge
