/// @file icgem.cpp  ICGEM .gfc reader and gravity_coefficients helpers
/// (format: Barthelmes & Foerste, ICGEM "Format of the gravity field models (gfc)", GFZ Potsdam).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/input_location.hpp"
#include "satforge/gravity/gravity_coefficients.hpp"

namespace satforge {

gravity_coefficients::gravity_coefficients(double gm_, double radius_, int max_degree_,
                                           int max_order_)
    : gm(gm_), radius(radius_), max_degree(max_degree_), max_order(max_order_) {
  if (!(gm_ > 0.0) || !std::isfinite(gm_))
    throw invalid_input("gravity_coefficients: gm must be positive, got " + std::to_string(gm_));
  if (!(radius_ > 0.0) || !std::isfinite(radius_))
    throw invalid_input("gravity_coefficients: radius must be positive, got " +
                        std::to_string(radius_));
  if (max_degree_ < 0 || max_degree_ > 2700)
    throw invalid_input("gravity_coefficients: max_degree must be 0..2700, got " +
                        std::to_string(max_degree_));
  if (max_order_ < 0 || max_order_ > max_degree_)
    throw invalid_input("gravity_coefficients: max_order must be 0..max_degree (" +
                        std::to_string(max_degree_) + "), got " + std::to_string(max_order_));
  const std::size_t count = index(max_degree_, max_degree_) + 1;
  cnm.assign(count, 0.0);
  snm.assign(count, 0.0);
}

std::array<double, 7> gravity_coefficients::zonal_j() const {
  std::array<double, 7> j{};
  for (int n = 2; n <= std::min(6, max_degree); ++n) j[static_cast<std::size_t>(n)] =
      -c(n, 0) * std::sqrt(2.0 * n + 1.0);
  return j;
}

namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

/// A double in C or Fortran notation (1.5e-3, 1.5D-03, +1.5E-03), the whole field.
std::optional<double> parse_double(std::string_view text) {
  std::string s(text);
  std::replace(s.begin(), s.end(), 'D', 'E');
  std::replace(s.begin(), s.end(), 'd', 'e');
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> parse_int(std::string_view text) {
  int value = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& key,
                       const std::string& what) {
  const input_location where{path, line, line > 0 ? 1 : 0, key};
  throw invalid_input(where.describe() + ": " + what);
}

/// Full normalisation factor N_nm = sqrt((2 - delta_m0)(2n + 1)(n - m)! / (n + m)!)
/// (Heiskanen & Moritz 1967, chapter 1), by log-gamma to avoid overflow.
double normalisation_factor(int n, int m) {
  const double log_n = 0.5 * (std::log(m == 0 ? 1.0 : 2.0) + std::log(2.0 * n + 1.0) +
                              std::lgamma(n - m + 1.0) - std::lgamma(n + m + 1.0));
  return std::exp(log_n);
}

/// Reads the header of `in` (an ICGEM file at `path`) up to and including end_of_head;
/// `line_number` is left at that line.
icgem_header read_header(std::istream& in, const std::string& path, int& line_number) {
  std::optional<double> gm, radius;
  std::optional<int> file_max_degree;
  std::string model_name, tide_system = "unknown", errors = "no", norm = "fully_normalized";
  std::string line;
  bool header_done = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto fields = split_fields(line);
    if (fields.empty()) continue;
    const std::string key(fields[0]);
    if (key.rfind("end_of_head", 0) == 0) {
      header_done = true;
      break;
    }
    const auto value_of = [&]() -> std::string {
      if (fields.size() < 2) fail(path, line_number, key, "header key '" + key + "' has no value");
      return std::string(fields[1]);
    };
    if (key == "earth_gravity_constant") {
      const std::string v = value_of();
      gm = parse_double(v);
      if (!gm || !(*gm > 0.0))
        fail(path, line_number, key, "earth_gravity_constant must be a positive number [m^3/s^2], got '" + v + "'");
    } else if (key == "radius") {
      const std::string v = value_of();
      radius = parse_double(v);
      if (!radius || !(*radius > 0.0))
        fail(path, line_number, key, "radius must be a positive number [m], got '" + v + "'");
    } else if (key == "max_degree") {
      const std::string v = value_of();
      file_max_degree = parse_int(v);
      if (!file_max_degree || *file_max_degree < 0 || *file_max_degree > 100000)
        fail(path, line_number, key, "max_degree must be a non-negative integer, got '" + v + "'");
    } else if (key == "modelname") {
      model_name = value_of();
    } else if (key == "product_type") {
      const std::string v = value_of();
      if (v != "gravity_field")
        fail(path, line_number, key, "product_type must be gravity_field, got '" + v + "'");
    } else if (key == "tide_system") {
      tide_system = value_of();
    } else if (key == "errors") {
      errors = value_of();
      if (errors != "no" && errors != "formal" && errors != "calibrated" &&
          errors != "calibrated_and_formal")
        fail(path, line_number, key,
             "errors must be no, formal, calibrated or calibrated_and_formal, got '" + errors + "'");
    } else if (key == "norm") {
      norm = value_of();
      if (norm != "fully_normalized" && norm != "unnormalized")
        fail(path, line_number, key,
             "norm must be fully_normalized or unnormalized, got '" + norm + "'");
    }
    // Other header lines (free text, references, unknown keys) are ignored, as the format allows.
  }
  if (!header_done) fail(path, line_number, "end_of_head", "no end_of_head line: not an ICGEM .gfc file");
  if (!gm) fail(path, line_number, "earth_gravity_constant", "header lacks earth_gravity_constant");
  if (!radius) fail(path, line_number, "radius", "header lacks radius");
  if (!file_max_degree) fail(path, line_number, "max_degree", "header lacks max_degree");
  icgem_header h;
  h.model_name = model_name;
  h.gm = *gm;
  h.radius = *radius;
  h.max_degree = *file_max_degree;
  h.tide_system = tide_system;
  h.errors = errors;
  h.norm = norm;
  return h;
}

}  // namespace

icgem_header read_icgem_header(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, 0, "", "cannot open the ICGEM gravity-field file");
  int line_number = 0;
  return read_header(in, path, line_number);
}

gravity_coefficients read_icgem(const std::string& path, int max_degree, int max_order) {
  std::ifstream in(path);
  if (!in) fail(path, 0, "", "cannot open the ICGEM gravity-field file");
  int line_number = 0;
  const icgem_header header = read_header(in, path, line_number);
  const std::optional<int> file_max_degree = header.max_degree;
  const std::string& errors = header.errors;
  std::string line;

  const int degree = max_degree < 0 ? *file_max_degree : max_degree;
  if (degree > *file_max_degree)
    fail(path, 0, "max_degree",
         "requested degree " + std::to_string(degree) + " exceeds the file's max_degree " +
             std::to_string(*file_max_degree));
  if (degree > 2700)
    fail(path, 0, "max_degree",
         "degree " + std::to_string(degree) + " is above the 2700 satforge holds; request a lower one");
  const int order = max_order < 0 ? degree : max_order;
  if (order > degree)
    fail(path, 0, "max_order",
         "requested order " + std::to_string(order) + " exceeds the degree " +
             std::to_string(degree));

  gravity_coefficients g(header.gm, header.radius, degree, order);
  g.model_name = header.model_name;
  g.tide_system = header.tide_system;
  g.errors = errors;
  const bool with_sigma = errors != "no";
  if (with_sigma) {
    g.sigma_cnm.assign(g.cnm.size(), 0.0);
    g.sigma_snm.assign(g.snm.size(), 0.0);
  }
  const bool unnormalized = header.norm == "unnormalized";
  std::vector<char> seen(g.cnm.size(), 0);
  const std::string expected = "expected 'gfc L M C S [sigma_C sigma_S]' with 0 <= M <= L <= " +
                               std::to_string(*file_max_degree);

  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto fields = split_fields(line);
    if (fields.empty()) continue;
    const std::string key(fields[0]);
    if (key == "gfct" || key == "trnd" || key == "asin" || key == "acos" || key == "dot")
      fail(path, line_number, key,
           "time-variable coefficient lines ('" + key + "') are not supported; use a static field");
    if (key != "gfc") fail(path, line_number, key, "unknown line key '" + key + "', " + expected + ": '" + line + "'");
    if (fields.size() < 5) fail(path, line_number, key, "malformed gfc line, " + expected + ": '" + line + "'");
    const auto n = parse_int(fields[1]);
    const auto m = parse_int(fields[2]);
    const auto c = parse_double(fields[3]);
    const auto s = parse_double(fields[4]);
    if (!n || !m || !c || !s || *n < 0 || *m < 0 || *m > *n || *n > *file_max_degree)
      fail(path, line_number, key, "malformed gfc line, " + expected + ": '" + line + "'");
    std::optional<double> sc, ss;
    if (fields.size() >= 7) {
      sc = parse_double(fields[5]);
      ss = parse_double(fields[6]);
      if (!sc || !ss)
        fail(path, line_number, key, "malformed gfc line (sigma columns), " + expected + ": '" + line + "'");
    } else if (fields.size() == 6) {
      fail(path, line_number, key, "malformed gfc line (one sigma column of two), " + expected + ": '" + line + "'");
    }
    if (*n > degree || *m > order) continue;  // truncation at load
    const std::size_t i = gravity_coefficients::index(*n, *m);
    if (seen[i])
      fail(path, line_number, key,
           "duplicate coefficient (L, M) = (" + std::to_string(*n) + ", " + std::to_string(*m) + ")");
    seen[i] = 1;
    const double scale = unnormalized ? 1.0 / normalisation_factor(*n, *m) : 1.0;
    g.cnm[i] = *c * scale;
    g.snm[i] = *m == 0 ? 0.0 : *s * scale;
    if (with_sigma && sc) {
      g.sigma_cnm[i] = *sc * scale;
      g.sigma_snm[i] = *m == 0 ? 0.0 : *ss * scale;
    }
  }
  return g;
}

std::string gravity_model_path(const std::string& model) {
  std::string key;
  for (char ch : model)
    if (ch != '-' && ch != '_') key += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  std::string file;
  if (key == "egm96") file = "gravity/EGM96.gfc";
  else if (key == "jgm3") file = "gravity/JGM3.gfc";
  else
    throw invalid_input("gravity model '" + model + "' is not shipped; known models: egm96, jgm3 " +
                        "(or read any ICGEM .gfc file with read_icgem)");
  const std::string path = data_path(file);
  if (std::ifstream(path).good()) return path;
  throw invalid_input("gravity model '" + model + "': file not found: " + path +
                      " (the data directory is set with set_data_directory() or SATFORGE_DATA_DIR)");
}

gravity_coefficients load_gravity_model(const std::string& model, int max_degree, int max_order) {
  return read_icgem(gravity_model_path(model), max_degree, max_order);
}

}  // namespace satforge
