#pragma once
/// @file mass_component.hpp  Components of a spacecraft's mass model: point masses, solid boxes
/// of uniform density, thin-walled box shells (structure) and thin-walled open cylinders, each
/// with its mass properties in body axes (formulas: Markley & Crassidis, Fundamentals of
/// Spacecraft Attitude Determination and Control, 2014, sec. 3.3; any mechanics text, e.g.
/// Meriam & Kraige, Engineering Mechanics: Dynamics, table D/4).
#include <string>
#include <string_view>

#include "satforge/core/name_table.hpp"
#include "satforge/core/types.hpp"
#include "satforge/spacecraft/mass_properties.hpp"

namespace satforge {

/// The shape of a mass component.
enum class component_shape {
  point_mass,      ///< all mass at `centre`; no inertia about itself
  solid_box,       ///< uniform-density box of edges `size`: J = m/12 diag(b^2+c^2, a^2+c^2, a^2+b^2)
  box_shell,       ///< mass spread uniformly over the six faces (by area) of a box of edges `size`
  cylinder_shell,  ///< thin-walled open tube (no end caps), radius `radius`, length `length`, axis = component z
};

/// The one name table of component_shape (spacecraft.components[i].kind), in the order
/// messages list them.
inline constexpr name_table<component_shape, 4> component_shape_names{
    {{{component_shape::solid_box, "solid_box"},
      {component_shape::box_shell, "box_shell"},
      {component_shape::point_mass, "point_mass"},
      {component_shape::cylinder_shell, "cylinder_shell"}}},
    "a component kind"};

/// "point_mass", "solid_box", "box_shell" or "cylinder_shell".
inline std::string_view to_string(component_shape shape) { return component_shape_names.to_string(shape); }

/// One component, placed in body axes.
struct mass_component {
  std::string name;                          ///< used in error messages
  component_shape shape = component_shape::point_mass;
  double mass = 0.0;                         ///< [kg], finite and >= 0
  vec3 size = vec3::Zero();                  ///< box edges along the component's own x, y, z [m], >= 0 (boxes)
  double radius = 0.0;                       ///< cylinder radius [m], >= 0 (cylinder_shell)
  double length = 0.0;                       ///< cylinder length along its axis [m], >= 0 (cylinder_shell)
  vec3 centre = vec3::Zero();                ///< geometric centre (= centre of mass), body axes [m]
  /// Orientation: columns are the component's own x, y, z axes expressed in body axes (a proper
  /// rotation, orthonormal within 1e-9 with determinant +1). The tensor in body axes is
  /// R J_component R^T.
  mat3 rotation = mat3::Identity();

  /// Throws satforge::invalid_input naming the component and the value on a negative or
  /// non-finite mass or size, a non-finite centre or an improper rotation.
  void validate() const;

  /// The component's own mass properties in body axes (about its centre). Validates first.
  /// A component of zero mass gives mass 0 and a zero tensor (the principal fields then hold
  /// zero moments and identity axes).
  mass_properties properties() const;

  /// Minimum corner of the component's axis-aligned bounding box in body axes [m] (exact for a
  /// rotated box or cylinder).
  vec3 bounds_min() const;
  /// Maximum corner of the component's axis-aligned bounding box in body axes [m].
  vec3 bounds_max() const;

 private:
  vec3 half_extents() const;
};

/// A point mass [kg] at `position` (body axes [m]).
mass_component point_mass(const std::string& name, double mass, const vec3& position);

/// A solid box of uniform density: mass [kg], edges `size` along its own axes [m], centre in body
/// axes [m], orientation `rotation` (columns: its axes in body axes).
mass_component solid_box(const std::string& name, double mass, const vec3& size, const vec3& centre,
                         const mat3& rotation = mat3::Identity());

/// A solid box aligned with the body axes, placed by its minimum corner (body axes [m]): it spans
/// [min_corner, min_corner + size].
mass_component solid_box_at_corner(const std::string& name, double mass, const vec3& size, const vec3& min_corner);

/// A thin-walled box shell (e.g. a structure of panels): mass [kg] spread over the six faces in
/// proportion to their areas, edges `size` [m], centre in body axes [m], orientation `rotation`.
/// With surface density s = m / (2 (ab + bc + ca)) for edges (a, b, c), its own inertia is
///   J_xx = 2 s b c (b^2 + c^2)/12 + 2 s a c (c^2/12 + b^2/4) + 2 s a b (b^2/12 + c^2/4)
/// and cyclically (each face: a plate's own moment plus its parallel-axis offset).
mass_component box_shell(const std::string& name, double mass, const vec3& size, const vec3& centre,
                         const mat3& rotation = mat3::Identity());

/// A thin-walled box shell aligned with the body axes, placed by its minimum corner.
mass_component box_shell_at_corner(const std::string& name, double mass, const vec3& size, const vec3& min_corner);

/// A thin-walled open cylinder (tube without end caps): mass [kg], radius [m], length [m], centre
/// in body axes [m], axis direction in body axes (any non-zero length). Own inertia:
/// J_axis = m r^2, J_transverse = m (r^2/2 + L^2/12).
/// @throws satforge::invalid_input on a zero axis (and as mass_component::validate).
mass_component cylinder_shell(const std::string& name, double mass, double radius, double length,
                              const vec3& centre, const vec3& axis);

}  // namespace satforge
