#pragma once
/// @file gravity_coefficients.hpp  Fully normalised spherical-harmonic gravity coefficients and
/// the ICGEM .gfc reader.
///
/// File format: ICGEM, "Format of the gravity field models (gfc)", Barthelmes & Foerste, GFZ
/// Potsdam, ICGEM format 1.0/2.0 (static part). A header of "keyword value" lines ending with a
/// line starting "end_of_head", then one line per coefficient:
///     gfc  L  M  C_LM  S_LM  [sigma_C  sigma_S]
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace satforge {

/// Gravity-field coefficients C_nm, S_nm, fully normalised (4 pi, no Condon-Shortley phase),
/// packed row by row at index(n, m) = n (n + 1) / 2 + m, for 0 <= m <= min(n, max_order),
/// n <= max_degree (entries with m > max_order are held as 0).
struct gravity_coefficients {
  std::string model_name;              ///< ICGEM "modelname" (empty if absent)
  double gm = 0.0;                     ///< earth_gravity_constant [m^3/s^2]
  double radius = 0.0;                 ///< reference radius [m]
  int max_degree = 0;                  ///< highest degree held
  int max_order = 0;                   ///< highest order held (<= max_degree)
  std::string tide_system = "unknown"; ///< ICGEM tide_system: tide_free, zero_tide, mean_tide, unknown
  std::string errors = "no";           ///< ICGEM errors: no, formal, calibrated, calibrated_and_formal
  std::vector<double> cnm;             ///< C_nm, packed
  std::vector<double> snm;             ///< S_nm, packed (S_n0 = 0)
  std::vector<double> sigma_cnm;       ///< standard deviations of C_nm, packed; empty if errors == "no"
  std::vector<double> sigma_snm;       ///< standard deviations of S_nm, packed; empty if errors == "no"

  /// Empty coefficients (degree 0, no arrays): fill them, or use read_icgem.
  gravity_coefficients() = default;
  /// All coefficients zero, for degree 0..max_degree and order 0..max_order.
  /// @param gm  [m^3/s^2], > 0;  @param radius  [m], > 0;  0 <= max_order <= max_degree <= 2700.
  /// Throws invalid_input otherwise.
  gravity_coefficients(double gm, double radius, int max_degree, int max_order);

  /// Packed index of (n, m).
  static constexpr std::size_t index(int n, int m) {
    return static_cast<std::size_t>(n) * static_cast<std::size_t>(n + 1) / 2 +
           static_cast<std::size_t>(m);
  }
  /// C_nm (dimensionless), 0 <= m <= n <= max_degree.
  double c(int n, int m) const { return cnm[index(n, m)]; }
  /// S_nm (dimensionless), 0 <= m <= n <= max_degree.
  double s(int n, int m) const { return snm[index(n, m)]; }
  /// Mutable C_nm.
  double& c(int n, int m) { return cnm[index(n, m)]; }
  /// Mutable S_nm.
  double& s(int n, int m) { return snm[index(n, m)]; }

  /// Unnormalised zonal coefficients j[n] = J_n = -C_n0 sqrt(2n+1) for n = 2..min(6, max_degree)
  /// (j[0], j[1] and degrees above max_degree are 0), for zonal_acceleration (zonal.hpp).
  /// Reference: Heiskanen & Moritz (1967), chapter 1 (fully normalised harmonics); Montenbruck &
  /// Gill (2000), section 3.2.
  std::array<double, 7> zonal_j() const;
};

/// The header of an ICGEM .gfc file (the keys read_icgem uses).
struct icgem_header {
  std::string model_name;               ///< modelname ("" if absent)
  double gm = 0.0;                      ///< earth_gravity_constant [m^3/s^2]
  double radius = 0.0;                  ///< [m]
  int max_degree = 0;                   ///< the file's max_degree
  std::string tide_system = "unknown";
  std::string errors = "no";
  std::string norm = "fully_normalized";
};

/// Reads only the header of an ICGEM .gfc file (up to end_of_head), with read_icgem's checks
/// and messages (a file that cannot be opened, a missing or malformed required key).
icgem_header read_icgem_header(const std::string& path);

/// Reads an ICGEM .gfc gravity-field file (static field), truncated at load to degree
/// max_degree and order max_order.
///
/// @param path        file to read.
/// @param max_degree  highest degree kept; -1 for the file's max_degree. Must not exceed it, nor
///                    2700 (spherical_harmonic_gravity evaluates up to degree 1200).
/// @param max_order   highest order kept; -1 for min(max_degree, file's max_degree). Must not
///                    exceed max_degree.
/// Header keys used: earth_gravity_constant [m^3/s^2], radius [m], max_degree (required);
/// modelname, product_type (must be gravity_field if present), tide_system (default "unknown"),
/// norm (fully_normalized, the default, or unnormalized: then converted to fully normalised),
/// errors (default "no"; when not "no", sigma columns are read where present).
/// Coefficients absent from the file are 0 (EGM96 omits degree 1).
/// Throws invalid_input naming the file and line (file:line: what, and the offending text) for:
/// a file that cannot be opened, a missing required key or end_of_head, a malformed key value,
/// a malformed gfc line (fewer than 5 fields, a non-number, M > L, L or M negative, L above the
/// header's max_degree, a duplicate (L, M)), time-variable lines (gfct, trnd, asin, acos: not
/// supported), and a requested degree or order beyond the file's.
gravity_coefficients read_icgem(const std::string& path, int max_degree = -1, int max_order = -1);

/// Path of a gravity model shipped in data/gravity/: "egm96" (EGM96.gfc, degree 120) or "jgm3"
/// (JGM3.gfc, degree 70), case-insensitive ("JGM-3" accepted), in data_path("gravity/...")
/// (core/data_directory.hpp: set_data_directory(), else $SATFORGE_DATA_DIR, else the build or
/// install tree). Throws invalid_input for an unknown model name (listing the known ones) or
/// when the file is not there (naming the path).
std::string gravity_model_path(const std::string& model);

/// read_icgem(gravity_model_path(model), max_degree, max_order).
gravity_coefficients load_gravity_model(const std::string& model, int max_degree = -1,
                                        int max_order = -1);

}  // namespace satforge
