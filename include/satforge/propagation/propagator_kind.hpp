#pragma once
/// @file propagator_kind.hpp  Which propagator a case (propagation.propagator) or a caller
/// chooses: the one name table of the choice, shared by the case loader, the propagator factory
/// (analyses/case_propagator.hpp), the reports and the bindings.
#include <string_view>

#include "satforge/core/name_table.hpp"

namespace satforge {

/// The propagators of a case.
enum class propagator_kind {
  kepler,      ///< universal-variable two-body, analytic (kepler_propagator.hpp)
  numerical,   ///< CVODE with the case's forces (numerical_propagator.hpp)
  j2_secular,  ///< secular J2 drift of the mean elements, analytic (j2_secular_propagator.hpp)
  sgp4,        ///< SGP4/SDP4 of a TLE (sgp4.hpp)
};

/// The one name table of propagator_kind.
inline constexpr name_table<propagator_kind, 4> propagator_kind_names{
    {{{propagator_kind::kepler, "kepler"},
      {propagator_kind::numerical, "numerical"},
      {propagator_kind::j2_secular, "j2_secular"},
      {propagator_kind::sgp4, "sgp4"}}},
    "a known propagator"};

/// "kepler", "numerical", "j2_secular" or "sgp4".
inline std::string_view to_string(propagator_kind kind) { return propagator_kind_names.to_string(kind); }

}  // namespace satforge
