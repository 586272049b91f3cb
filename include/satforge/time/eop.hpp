#pragma once
/// @file eop.hpp  Earth orientation parameters (EOP): UT1-UTC, length of day, polar motion and
/// celestial-pole offsets, read from CelesTrak's EOP-All.csv or IERS finals2000A files and
/// interpolated linearly in time.
#include <string>
#include <string_view>
#include <vector>

#include "satforge/core/name_table.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// Earth orientation parameters at one instant (IERS Conventions 2010, TN 36, chapter 5).
/// All zero means "no EOP": UT1 = UTC, no polar motion, bare IAU 2006/2000A precession-nutation.
struct eop_values {
  double ut1_minus_utc = 0.0;  ///< UT1 - UTC [s]
  double lod = 0.0;            ///< excess length of day [s]
  double x_pole = 0.0;         ///< polar motion x_p [rad]
  double y_pole = 0.0;         ///< polar motion y_p [rad]
  double dx = 0.0;             ///< CIP offset dX with respect to IAU 2006/2000A [rad]
  double dy = 0.0;             ///< CIP offset dY with respect to IAU 2006/2000A [rad]
};

/// A table of daily Earth orientation parameters, interpolated linearly in UTC MJD.
///
/// UT1-UTC jumps by 1 s at each leap second, so the table interpolates UT1-TAI (continuous) and
/// adds TAI-UTC (ERFA's leap-second table) back at the requested instant: interpolation across a
/// leap second is correct. A default-constructed table is empty and returns all-zero values for
/// every epoch (no EOP).
class eop_table {
 public:
  /// One row of the table (values in SI units, as in eop_values).
  struct row {
    double mjd_utc = 0.0;        ///< UTC Modified Julian Date of the row (0h UTC)
    double ut1_minus_tai = 0.0;  ///< UT1 - TAI [s] (= UT1-UTC - (TAI-UTC)), continuous
    double lod = 0.0;            ///< excess length of day [s]
    double x_pole = 0.0, y_pole = 0.0;  ///< polar motion [rad]
    double dx = 0.0, dy = 0.0;          ///< CIP offsets [rad]
  };

  /// An empty table: at() returns zeros everywhere.
  eop_table() = default;

  /// Builds a table from rows sorted by strictly increasing MJD (throws invalid_input otherwise);
  /// `source` names the origin in error messages.
  eop_table(std::vector<row> rows, std::string source);

  /// Reads an EOP file, recognising the format from its content:
  /// - CelesTrak EOP-All.csv (header `DATE,MJD,X,Y,UT1-UTC,LOD,DPSI,DEPS,DX,DY,DAT,DATA_TYPE`;
  ///   X, Y, DX, DY in arcsec, UT1-UTC and LOD in s; https://celestrak.org/SpaceData/);
  /// - IERS/USNO finals2000A.all / .data / .daily (fixed columns per its readme: Bulletin A
  ///   PM-x, PM-y [arcsec], UT1-UTC [s], LOD [ms], dX, dY [mas]; rows without UT1-UTC, i.e.
  ///   past the predictions, end the table; a missing LOD or dX/dY counts as 0).
  /// Throws invalid_input naming the file (and line) when it cannot be read or parsed.
  static eop_table load(const std::string& path);

  /// The default table: `data_directory()/eop/EOP-All.csv` (see core/data_directory.hpp).
  static eop_table load_default();

  /// EOP at `t`: linear interpolation between the two rows around t's UTC MJD (UT1-UTC through
  /// UT1-TAI, see the class comment). An empty table returns zeros. Throws invalid_input naming
  /// the source file, the requested date and the table's range when t is outside the table.
  /// Cost: a binary search and a few ERFA leap-second look-ups (~0.6 us).
  eop_values at(const epoch& t) const;

  /// True when the table has no rows.
  bool empty() const { return m_rows.empty(); }
  /// at(t), or zero EOP (UT1 = UTC, no polar motion) for an empty table.
  eop_values at_or_zero(const epoch& t) const { return empty() ? eop_values{} : at(t); }
  /// Number of rows.
  std::size_t size() const { return m_rows.size(); }
  /// UTC MJD of the first row (throws invalid_input for an empty table).
  double first_mjd() const;
  /// UTC MJD of the last row (throws invalid_input for an empty table).
  double last_mjd() const;
  /// The rows, sorted by MJD.
  const std::vector<row>& rows() const { return m_rows; }
  /// The file the table came from (empty when built in memory).
  const std::string& source() const { return m_source; }

 private:
  std::vector<row> m_rows;
  std::string m_source;
};

/// Where the Earth orientation parameters of a case (propagation.eop) or of a Python
/// propagation (`eop=`) come from.
enum class eop_source {
  shipped,  ///< "default": the shipped data_directory()/eop/EOP-All.csv (eop_table::load_default)
  none,     ///< "none": zero EOP (UT1 = UTC, no polar motion)
  file,     ///< a CelesTrak CSV or IERS finals2000A file, eop_settings::file
};

/// The words of eop_source; any other text is the path of a file (eop_source::file).
inline constexpr name_table<eop_source, 2> eop_source_names{
    {{{eop_source::shipped, "default"}, {eop_source::none, "none"}}}, "an EOP choice"};

/// The EOP choice: a source and, for eop_source::file, the path.
struct eop_settings {
  eop_source source = eop_source::shipped;
  std::string file;  ///< eop_source::file: the path (as given: the case loader makes it case-relative)

  /// "default", "none" or a file's path (eop_source::file; "" is an error).
  static eop_settings parse(std::string_view text);
  /// "default", "none" or the file's path, as a case file writes it.
  std::string text() const;
  /// The table of the choice (empty for none); throws invalid_input naming the file.
  eop_table load() const;

  friend bool operator==(const eop_settings& a, const eop_settings& b) {
    return a.source == b.source && a.file == b.file;
  }
  friend bool operator!=(const eop_settings& a, const eop_settings& b) { return !(a == b); }
};

}  // namespace satforge
