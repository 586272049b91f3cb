#pragma once
/// @file surface_facing.hpp  The orientation of an exposed surface as a case or Python names it
/// (the atomic_oxygen analysis; atomic_oxygen.hpp, surface_orientation_of, builds the
/// orientation).
#include <string_view>

#include "satforge/core/name_table.hpp"

namespace satforge {

/// How a case (atomic_oxygen.surface) or Python names a surface's orientation: facing the ram,
/// or a fixed normal in one of the local orbital frames (the names of local_frame; "qsw" and
/// "ric" are accepted for rsw, as parse_local_frame accepts them).
enum class surface_facing { ram, rsw, lvlh, lvlh_ccsds, vnc };

/// The one name table of surface_facing.
inline constexpr name_table<surface_facing, 5, 2> surface_facing_names{
    {{{surface_facing::ram, "ram"},
      {surface_facing::rsw, "rsw"},
      {surface_facing::lvlh, "lvlh"},
      {surface_facing::lvlh_ccsds, "lvlh_ccsds"},
      {surface_facing::vnc, "vnc"}}},
    "a surface orientation (ram or a local orbital frame)",
    {{{surface_facing::rsw, "qsw"}, {surface_facing::rsw, "ric"}}}};

/// "ram", "rsw", "lvlh", "lvlh_ccsds" or "vnc".
inline std::string_view to_string(surface_facing facing) { return surface_facing_names.to_string(facing); }

}  // namespace satforge
