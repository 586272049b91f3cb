#pragma once
/// @file frame_id.hpp  Names of the reference frames satforge converts between.
#include <string_view>

#include "satforge/core/name_table.hpp"

namespace satforge {

/// A reference frame.
enum class frame_id {
  gcrf,     ///< Geocentric Celestial Reference Frame (ICRS axes, geocentre)
  eme2000,  ///< mean equator and equinox of J2000.0 (GCRF rotated by the IERS frame bias, ~23 mas)
  itrf,     ///< International Terrestrial Reference Frame (IAU 2006/2000A, CIO based, with EOP)
  teme,     ///< True Equator Mean Equinox of date, the output frame of SGP4
};

/// The one name table of frame_id ("j2000" is accepted for eme2000, "ecef" for itrf).
inline constexpr name_table<frame_id, 4, 2> frame_id_names{
    {{{frame_id::gcrf, "gcrf"}, {frame_id::eme2000, "eme2000"}, {frame_id::itrf, "itrf"}, {frame_id::teme, "teme"}}},
    "a frame",
    {{{frame_id::eme2000, "j2000"}, {frame_id::itrf, "ecef"}}}};

/// Lower-case name: "gcrf", "eme2000", "itrf", "teme".
inline std::string_view to_string(frame_id frame) { return frame_id_names.to_string(frame); }
/// Parses a frame name (case-insensitive; "j2000" is accepted for eme2000, "ecef" for itrf);
/// throws invalid_input listing the accepted names.
frame_id parse_frame_id(std::string_view name);

}  // namespace satforge
