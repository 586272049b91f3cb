#pragma once
/// @file gravity_model.hpp  The Earth gravity models a force model (forces.gravity.model) or a
/// Python propagation (`gravity=`) chooses from, and their one name table.
#include <string_view>

#include "satforge/core/name_table.hpp"

namespace satforge {

/// An Earth gravity model.
enum class gravity_model_kind {
  point_mass,  ///< GM only
  zonal,       ///< closed-form J2..J6 (EGM96 values)
  egm96,       ///< the shipped EGM96 spherical harmonics, to degree 120
  jgm3,        ///< the shipped JGM-3 spherical harmonics, to degree 70
  file,        ///< the spherical harmonics of an ICGEM .gfc file (gravity_settings::file)
};

/// The one name table of gravity_model_kind.
inline constexpr name_table<gravity_model_kind, 5> gravity_model_names{
    {{{gravity_model_kind::point_mass, "point_mass"},
      {gravity_model_kind::zonal, "zonal"},
      {gravity_model_kind::egm96, "egm96"},
      {gravity_model_kind::jgm3, "jgm3"},
      {gravity_model_kind::file, "file"}}},
    "a known gravity model"};

/// "point_mass", "zonal", "egm96", "jgm3" or "file".
inline std::string_view to_string(gravity_model_kind model) { return gravity_model_names.to_string(model); }

}  // namespace satforge
