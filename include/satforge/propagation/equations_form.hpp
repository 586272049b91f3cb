#pragma once
/// @file equations_form.hpp  The form of the equations of motion of the numerical propagator
/// (numerical_propagator.hpp) and its one name table (propagation.equations, Python's
/// `equations=`).
#include <string_view>

#include "satforge/core/name_table.hpp"

namespace satforge {

/// Form of the equations of motion.
enum class equations_form {
  cowell,                ///< Cartesian r, v
  modified_equinoctial,  ///< p, f, g, h, k and lambda = L - n0 t (Walker et al. 1985)
  encke,                 ///< deviation from an osculating Kepler orbit, rectified when it grows
};

/// The one name table of equations_form (propagation.equations, Python's `equations=`).
inline constexpr name_table<equations_form, 3> equations_form_names{
    {{{equations_form::modified_equinoctial, "equinoctial"},
      {equations_form::cowell, "cowell"},
      {equations_form::encke, "encke"}}},
    "a known form of the equations of motion"};

/// "equinoctial", "cowell" or "encke".
inline std::string_view to_string(equations_form form) { return equations_form_names.to_string(form); }

}  // namespace satforge
