/// @file bind_attitude.cpp  satforge._core: the spacecraft panel and mass models, the
/// disturbance torques (attitude/) and actuator sizing (actuators/). SI units throughout
/// (m, kg, s, N, N m, A m^2, T); vectors are numpy arrays of shape (3,) in body axes.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "satforge/actuators/detumbling.hpp"
#include "satforge/actuators/magnetorquer_sizing.hpp"
#include "satforge/actuators/reaction_wheel_sizing.hpp"
#include "satforge/attitude/gravity_gradient.hpp"
#include "satforge/attitude/magnetic_torque.hpp"
#include "satforge/attitude/panel_torques.hpp"
#include "satforge/attitude/torque_history.hpp"
#include "satforge/attitude/torque_statistics.hpp"
#include "satforge/attitude/worst_case_torques.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/spacecraft/box_panels.hpp"
#include "satforge/spacecraft/mass_properties.hpp"

namespace satforge::python {

void bind_attitude(py::module_& m) {
  py::class_<panel>(m, "Panel", "A flat one-sided panel in body axes (spacecraft/panel.hpp).")
      .def_readonly("area", &panel::area, "[m^2]")
      .def_readonly("normal", &panel::normal, "outward unit normal, body axes")
      .def_readonly("centre", &panel::centre, "centroid, body axes [m]")
      .def_readonly("drag_coefficient", &panel::drag_coefficient)
      .def_readonly("absorptivity", &panel::absorptivity)
      .def_readonly("specular_reflectivity", &panel::specular_reflectivity)
      .def_readonly("diffuse_reflectivity", &panel::diffuse_reflectivity);
  m.def(
      "make_panel",
      [](double area, const vec3& normal, const vec3& centre, double cd, double a, double s, double d) {
        return make_panel(area, normal, centre, {cd, a, s, d});
      },
      py::arg("area"), py::arg("normal"), py::arg("centre"), py::arg("drag_coefficient") = 2.0,
      py::arg("absorptivity") = 1.0, py::arg("specular_reflectivity") = 0.0, py::arg("diffuse_reflectivity") = 0.0,
      "A validated panel (the normal is normalised). InvalidInputError on a bad area, normal or surface.");
  m.def(
      "box_panels",
      [](double x, double y, double z, const vec3& corner, double cd, double a, double s, double d) {
        return box_panels(x, y, z, corner, {cd, a, s, d});
      },
      py::arg("length_x"), py::arg("width_y"), py::arg("height_z"), py::arg("corner") = vec3::Zero(),
      py::arg("drag_coefficient") = 2.0, py::arg("absorptivity") = 1.0, py::arg("specular_reflectivity") = 0.0,
      py::arg("diffuse_reflectivity") = 0.0,
      "The six outward faces (+x, -x, +y, -y, +z, -z) of a box with its minimum corner at `corner` [m].");

  py::class_<mass_properties>(m, "MassProperties", "Mass, centre of mass and inertia about it (body axes).")
      .def_readonly("mass", &mass_properties::mass, "[kg]")
      .def_readonly("centre_of_mass", &mass_properties::centre_of_mass, "[m]")
      .def_readonly("inertia_about_com", &mass_properties::inertia_about_com, "[kg m^2]")
      .def_readonly("principal_moments", &mass_properties::principal_moments, "ascending [kg m^2]")
      .def_readonly("principal_axes", &mass_properties::principal_axes, "columns: principal axes");
  m.def("make_mass_properties", &make_mass_properties, py::arg("mass"), py::arg("centre_of_mass"),
        py::arg("inertia_about_com"), "Mass properties with principal moments and axes filled in.");

  py::class_<panel_load>(m, "PanelLoad", "Force and torque on a panel set (attitude/panel_torques.hpp).")
      .def_readonly("force", &panel_load::force, "[N], body axes")
      .def_readonly("torque", &panel_load::torque, "[N m] about the reference point")
      .def_readonly("projected_area", &panel_load::projected_area, "[m^2]")
      .def_readonly("centre_of_pressure", &panel_load::centre_of_pressure, "[m]");
  m.def("aerodynamic_load", &aerodynamic_load, py::arg("panels"), py::arg("reference"), py::arg("velocity_body"),
        py::arg("density"),
        "Free-molecular drag on flat panels: F_i = -1/2 rho v^2 C_D,i A_i (n.v^) v^ (Wertz 1978 sec. 17.2); "
        "velocity relative to the atmosphere [m/s], density [kg/m^3].");
  m.def("solar_radiation_load", &solar_radiation_load, py::arg("panels"), py::arg("reference"), py::arg("sun_body"),
        py::arg("pressure"),
        "Radiation force on flat panels with absorbed, specular and diffuse fractions (Montenbruck & Gill 2000 "
        "sec. 3.4.2); sun_body towards the Sun, pressure [N/m^2].");
  m.def("gravity_gradient_torque", &gravity_gradient_torque, py::arg("gm"), py::arg("r_body"), py::arg("inertia"),
        "T = 3 mu / r^5 (r x J r) [N m] (Markley & Crassidis 2014 sec. 3.3.6.1).");
  m.def("gravity_gradient_worst_case", &gravity_gradient_worst_case, py::arg("gm"), py::arg("radius"),
        py::arg("principal_moments"), py::arg("theta"), "3 mu / (2 r^3) |J_max - J_min| |sin 2 theta| [N m].");
  m.def("magnetic_torque", &magnetic_torque, py::arg("dipole"), py::arg("field"), "m x B [N m].");

  py::class_<worst_case_torque>(m, "WorstCaseTorque", "One line of the worst-case budget.")
      .def_readonly("name", &worst_case_torque::name)
      .def_readonly("force", &worst_case_torque::force, "[N]")
      .def_readonly("direction", &worst_case_torque::direction)
      .def_readonly("area", &worst_case_torque::area, "[m^2]")
      .def_readonly("panel_area", &worst_case_torque::panel_area, "[m^2]")
      .def_readonly("centre_of_pressure", &worst_case_torque::centre_of_pressure, "[m]")
      .def_readonly("arm", &worst_case_torque::arm, "CP - CM [m]")
      .def_readonly("torque", &worst_case_torque::torque, "[N m]")
      .def_readonly("torque_vector", &worst_case_torque::torque_vector, "[N m]")
      .def_readonly("assumptions", &worst_case_torque::assumptions);
  py::class_<worst_case_budget>(m, "WorstCaseBudget", "The four worst-case torques and their sum.")
      .def_readonly("aerodynamic", &worst_case_budget::aerodynamic)
      .def_readonly("solar_radiation", &worst_case_budget::solar_radiation)
      .def_readonly("gravity_gradient", &worst_case_budget::gravity_gradient)
      .def_readonly("magnetic", &worst_case_budget::magnetic)
      .def_readonly("total", &worst_case_budget::total, "[N m]");
  m.def(
      "worst_case_torques",
      [](const std::vector<panel>& panels, const mass_properties& mass, double orbit_radius, double density,
         double speed, const vec3& velocity_direction, double drag_area, double solar_pressure,
         const vec3& sun_direction, double srp_area, double gravity_gradient_angle, double field_max,
         const vec3& residual_dipole, double gm, bool normal_arm) {
        worst_case_inputs in;
        in.panels = panels;
        in.mass = mass;
        in.orbit_radius = orbit_radius;
        in.density = density;
        in.speed = speed;
        in.velocity_direction = velocity_direction;
        in.drag_area = drag_area;
        in.solar_pressure = solar_pressure;
        in.sun_direction = sun_direction;
        in.srp_area = srp_area;
        in.gravity_gradient_angle = gravity_gradient_angle;
        in.field_max = field_max;
        in.residual_dipole = residual_dipole;
        in.gm = gm;
        in.normal_arm = normal_arm;
        py::gil_scoped_release release;
        return compute_worst_case_torques(in);
      },
      py::arg("panels"), py::arg("mass"), py::kw_only(), py::arg("orbit_radius"), py::arg("density"), py::arg("speed"),
      py::arg("velocity_direction") = vec3::Zero(), py::arg("drag_area") = 0.0,
      py::arg("solar_pressure") = constants::solar_pressure_1au, py::arg("sun_direction") = vec3::Zero(),
      py::arg("srp_area") = 0.0, py::arg("gravity_gradient_angle") = pi / 4.0, py::arg("field_max") = 0.0,
      py::arg("residual_dipole") = vec3::Zero(), py::arg("gm") = constants::earth_gm, py::arg("normal_arm") = false,
      "The worst-case hand budget (attitude/worst_case_torques.hpp); zero directions are searched.");

  py::class_<torque_statistics>(m, "TorqueStatistics", "Per-axis statistics over whole orbits.")
      .def_readonly("period", &torque_statistics::period, "[s]")
      .def_readonly("orbits", &torque_statistics::orbits)
      .def_readonly("max_abs", &torque_statistics::max_abs, "[N m]")
      .def_readonly("max_magnitude", &torque_statistics::max_magnitude, "[N m]")
      .def_readonly("rms", &torque_statistics::rms, "[N m]")
      .def_readonly("secular_torque", &torque_statistics::secular_torque, "[N m]")
      .def_readonly("secular_momentum_per_orbit", &torque_statistics::secular_momentum_per_orbit, "[N m s]")
      .def_readonly("cyclic_momentum", &torque_statistics::cyclic_momentum, "half peak-to-peak [N m s]");
  m.def(
      "torque_statistics",
      [](const std::vector<double>& times, const input_array& torques, double period) {
        const rows_view rows = rows_of(torques, 3, "torque_statistics: torques");
        std::vector<vec3> t(static_cast<std::size_t>(rows.count));
        for (std::size_t i = 0; i < t.size(); ++i) t[i] = rows.vector(static_cast<py::ssize_t>(i));
        return compute_torque_statistics(times, t, period);
      },
      py::arg("times"), py::arg("torques"), py::arg("period"),
      "Max, RMS, secular and cyclic parts of a torque history (N,) x (N, 3) over whole orbits of `period` [s].");

  m.def(
      "torque_history",
      [](const std::vector<epoch>& epochs, const input_array& states,
         const std::vector<panel>& panels, const mass_properties& mass, const std::string& attitude,
         const vec3& sun_axis, const vec3& residual_dipole, const std::string& atmosphere, bool field,
         double solar_pressure, bool eclipse, double gm) {
        const rows_view rows = rows_of(states, 6, "torque_history: states (GCRF, m and m/s)");
        if (static_cast<std::size_t>(rows.count) != epochs.size()) {
          throw invalid_input("torque_history: states: " + std::to_string(rows.count) + " rows for " +
                              std::to_string(epochs.size()) + " epochs (expected one state per epoch)");
        }
        std::vector<cartesian_state> s(epochs.size());
        for (std::size_t i = 0; i < s.size(); ++i) s[i] = rows.state(static_cast<py::ssize_t>(i));
        attitude_profile_settings profile;
        profile.profile = parse_attitude_profile(attitude);
        profile.sun_axis = sun_axis;
        profile.secondary_axis = default_secondary_axis(sun_axis);
        torque_spacecraft sc{panels, mass, residual_dipole};
        torque_environment env;
        if (!atmosphere.empty()) {
          atmosphere_settings model;
          model.model = atmosphere_kind_names.parse(atmosphere, "atmosphere");
          env.atmosphere = make_atmosphere(model);
        }
        if (field) env.field = std::make_shared<const igrf_model>(igrf_model::load_default());
        env.solar_pressure_1au = solar_pressure;
        env.eclipse = eclipse;
        env.gm = gm;
        torque_history h;
        {
          py::gil_scoped_release release;
          h = compute_torque_history(epochs, s, profile, sc, env);
        }
        py::dict out;
        out["times"] = py::array_t<double>(static_cast<py::ssize_t>(h.times.size()), h.times.data());
        out["aerodynamic"] = rows_array(h.aerodynamic);
        out["solar_radiation"] = rows_array(h.solar_radiation);
        out["gravity_gradient"] = rows_array(h.gravity_gradient);
        out["magnetic"] = rows_array(h.magnetic);
        out["total"] = rows_array(h.total);
        out["density"] = py::array_t<double>(static_cast<py::ssize_t>(h.density.size()), h.density.data());
        out["sunlit_fraction"] =
            py::array_t<double>(static_cast<py::ssize_t>(h.sunlit_fraction.size()), h.sunlit_fraction.data());
        out["field_magnitude"] =
            py::array_t<double>(static_cast<py::ssize_t>(h.field_magnitude.size()), h.field_magnitude.data());
        return out;
      },
      py::arg("epochs"), py::arg("states"), py::arg("panels"), py::arg("mass"), py::kw_only(),
      py::arg("attitude") = "nadir", py::arg("sun_axis") = vec3::UnitZ(), py::arg("residual_dipole") = vec3::Zero(),
      py::arg("atmosphere") = "us1976", py::arg("field") = true,
      py::arg("solar_pressure") = constants::solar_pressure_1au, py::arg("eclipse") = true,
      py::arg("gm") = constants::earth_gm,
      "The four disturbance torques [N m] in body axes along GCRF states (N, 6) at `epochs` for an attitude\n"
      "profile (nadir, inertial = GCRF axes, sun_pointing with `sun_axis`): a dict of (N, 3) arrays\n"
      "aerodynamic, solar_radiation, gravity_gradient, magnetic, total, and (N,) times [s], density\n"
      "[kg/m^3], sunlit_fraction, field_magnitude [T]. atmosphere: a model name without parameters\n"
      "('' for none; nrlmsise00 reads the shipped space-weather file);\n"
      "field: IGRF-14 for the residual dipole (attitude/torque_history.hpp).");

  py::class_<wheel_sizing>(m, "WheelSizing", "Reaction-wheel sizing (actuators/reaction_wheel_sizing.hpp).")
      .def_readonly("required_torque", &wheel_sizing::required_torque, "[N m]")
      .def_readonly("secular_momentum_per_orbit", &wheel_sizing::secular_momentum_per_orbit, "[N m s]")
      .def_readonly("required_momentum_per_orbit", &wheel_sizing::required_momentum_per_orbit, "[N m s]")
      .def_readonly("time_to_saturation", &wheel_sizing::time_to_saturation, "[s]")
      .def_readonly("orbits_to_saturation", &wheel_sizing::orbits_to_saturation);
  m.def(
      "size_reaction_wheel",
      [](double disturbance, double secular, double cyclic, double period, double capacity, double torque_margin,
         double momentum_margin) {
        return size_reaction_wheel({disturbance, secular, cyclic, period, capacity, torque_margin, momentum_margin});
      },
      py::arg("disturbance_torque"), py::arg("secular_torque"), py::arg("cyclic_momentum"), py::arg("orbit_period"),
      py::arg("momentum_capacity"), py::arg("torque_margin") = 0.0, py::arg("momentum_margin") = 0.0,
      "Required torque, momentum per orbit and time to saturation (IAC 2004 paper eq. 15).");
  m.def("magnetorquer_dipole", &magnetorquer_dipole, py::arg("torque"), py::arg("field_min"), py::arg("margin") = 0.0,
        "m = T (1 + margin) / B_min [A m^2] (IAC 2004 paper eq. 18).");
  py::class_<unloading_sizing>(m, "UnloadingSizing", "Momentum unloading by magnetorquers.")
      .def_readonly("unloading_torque", &unloading_sizing::unloading_torque, "[N m]")
      .def_readonly("total_torque", &unloading_sizing::total_torque, "[N m]")
      .def_readonly("dipole", &unloading_sizing::dipole, "[A m^2]");
  m.def("size_momentum_unloading", &size_momentum_unloading, py::arg("momentum"), py::arg("unloading_time"),
        py::arg("disturbance_torque"), py::arg("field_min"), py::arg("margin") = 0.0,
        "T_W = H / dt and m = (T_d + T_W)(1 + margin) / B_min (IAC 2004 paper eqs. 19-20).");
  m.def("bdot_detumbling_time", &bdot_detumbling_time, py::arg("inertia"), py::arg("initial_rate"),
        py::arg("final_rate"), py::arg("dipole"), py::arg("field"), py::arg("efficiency") = bdot_sweep_efficiency,
        "Saturated B-dot estimate t = J (w0 - wf) / (eta m B) [s] (actuators/detumbling.hpp).");
}

}  // namespace satforge::python
