"""Disturbance torques and actuator sizing from Python, against the IAC 2004 microsatellite paper
("Microsatellite in LEO to MEO orbits: mission analysis and control stability", IAC-04-IAF-W.P.03, sec. D; equations at each check) and closed
forms."""
import math

import numpy as np
import pytest

import satforge

CM = 0.01
PAPER_MU = 3.986012e14              # sec. C.1
PAPER_RADIUS = 6378.145e3 + 400e3   # R_E + 400 km
PAPER_PERIOD = 2 * math.pi * math.sqrt(PAPER_RADIUS**3 / PAPER_MU)


def microsat():
    panels = satforge.box_panels(0.468, 0.468, 0.680, drag_coefficient=2.0)
    mass = satforge.make_mass_properties(55.0, np.array([22.04, 24.66, 33.14]) * CM, np.diag([2.0, 2.1, 1.5]))
    return panels, mass


def test_worst_case_budget_reproduces_the_paper():
    panels, mass = microsat()
    budget = satforge.worst_case_torques(
        panels, mass, orbit_radius=PAPER_RADIUS, density=2.8031e-12, speed=math.sqrt(PAPER_MU / PAPER_RADIUS),
        velocity_direction=np.array([1.0, 0, 0]), drag_area=0.337, solar_pressure=4.5e-6,
        sun_direction=np.array([0, -1.0, 0]), srp_area=0.337, gm=PAPER_MU)
    assert budget.aerodynamic.force == pytest.approx(5.56e-5, rel=0.01)      # eq. 9
    assert budget.aerodynamic.torque == pytest.approx(1.378e-5, rel=0.01)    # eq. 10
    # 24.807 cm from the paper's own CP and CM (it prints 24.79 cm: inconsistent by 0.07 %)
    assert np.linalg.norm(budget.aerodynamic.arm) == pytest.approx(0.24807, rel=2e-4)
    assert budget.solar_radiation.force == pytest.approx(1.517e-6, rel=0.01)  # eq. 12
    assert budget.solar_radiation.torque == pytest.approx(3.747e-7, rel=0.01)  # eq. 13
    assert budget.aerodynamic.assumptions  # every line states its assumptions


def test_gravity_gradient_and_magnetic_closed_forms():
    mu, r, theta = 3.986004415e14, 6778e3, math.radians(30)
    j = np.diag([2.0, 3.0, 5.5])
    t = satforge.gravity_gradient_torque(mu, r * np.array([0, math.sin(theta), math.cos(theta)]), j)
    # 3 mu / (2 r^3) (Iz - Iy) sin 2 theta about x
    assert t[0] == pytest.approx(1.5 * mu / r**3 * 2.5 * math.sin(2 * theta), rel=1e-12)
    assert abs(t[1]) < 1e-20 and abs(t[2]) < 1e-20
    np.testing.assert_allclose(satforge.magnetic_torque(np.array([0, 0, 2.0]), np.array([3e-5, 0, 0])),
                               [0, 6e-5, 0], atol=1e-20)  # z x x = y


def test_panel_loads_face_on():
    plate = satforge.make_panel(2.0, np.array([0, 0, 1.0]), np.zeros(3), specular_reflectivity=1.0, absorptivity=0.0)
    load = satforge.solar_radiation_load([plate], np.zeros(3), np.array([0, 0, 1.0]), 4.5e-6)
    np.testing.assert_allclose(load.force, [0, 0, -2 * 4.5e-6 * 2.0], rtol=1e-12)  # mirror: 2 P A along -n
    drag = satforge.aerodynamic_load([plate], np.zeros(3), np.array([0, 0, 7500.0]), 1e-12)
    assert drag.force[2] == pytest.approx(-0.5 * 1e-12 * 7500.0**2 * 2.0 * 2.0, rel=1e-12)


def test_statistics_of_a_sine():
    period = 5400.0
    t = np.linspace(0, 2 * period, 2001)
    w = 2 * math.pi / period
    torques = np.column_stack([1e-6 + 3e-6 * np.sin(w * t), np.zeros_like(t), np.zeros_like(t)])
    s = satforge.torque_statistics(t.tolist(), torques, period)
    assert s.orbits == 2
    assert s.secular_torque[0] == pytest.approx(1e-6, rel=1e-6)
    assert s.cyclic_momentum[0] == pytest.approx(3e-6 / w, rel=1e-5)  # b / w
    assert s.rms[0] == pytest.approx(math.sqrt(1e-12 + 9e-12 / 2), rel=1e-5)


def test_actuator_sizing_reproduces_the_paper():
    wheel = satforge.size_reaction_wheel(1.378e-5, 1.378e-5, 0.0, PAPER_PERIOD, 4.0)
    assert wheel.time_to_saturation / 3600 == pytest.approx(80, rel=0.01)   # "about 80 hours"
    assert wheel.orbits_to_saturation == pytest.approx(52, rel=0.01)        # "every 52 orbits"
    assert satforge.magnetorquer_dipole(3.747e-7, 2.2e-5) == pytest.approx(0.017, rel=0.01)  # eq. 18
    u = satforge.size_momentum_unloading(4.0, 2 * PAPER_PERIOD, 1.378e-5, 2.2e-5)
    assert u.unloading_torque == pytest.approx(3.60e-4, rel=0.01)  # eq. 19
    assert u.dipole == pytest.approx(17, rel=0.01)                 # eq. 20
    t = satforge.bdot_detumbling_time(2.0, 0.1, 0.0, 1.0, 1e-5, 1.0)
    assert t == pytest.approx(2.0 * 0.1 / 1e-5, rel=1e-12)


def test_bad_input_is_a_value_error():
    with pytest.raises(ValueError):
        satforge.magnetorquer_dipole(1e-6, 0.0)
    with pytest.raises(ValueError):
        satforge.torque_statistics([0.0, 1.0], np.zeros((2, 3)), 5400.0)


def test_microsat_case_from_python():
    import os
    import pathlib
    source = pathlib.Path(os.environ.get("SATFORGE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
    report = satforge.run_case(str(source / "cases" / "microsat-leo-meo.yaml"))
    titles = [s["title"] for s in report["sections"]]
    assert "Actuator sizing" in titles
    sizing = next(s for s in report["sections"] if s["title"] == "Actuator sizing")
    saturation = next(v for v in sizing["scalars"] if v["name"] == "wheel time to saturation")
    assert saturation["value"] == pytest.approx(80, rel=0.01)  # IAC 2004 sec. D.5: about 80 h
    table = sizing["tables"]["actuator_sizing"]["data"]
    assert "-" in table["selected"] and 30.0 in table["selected"]  # a mixed column stays a list


def test_torque_history_gravity_gradient_of_an_inertial_body():
    # r = R (0, cos u, sin u), body = GCRF axes, J = diag(2, 3, 5.5): T_x = 3 mu/(2 R^3)(Jz - Jy) sin 2u
    mu, r = 3.986004415e14, 7000e3
    n = math.sqrt(mu / r**3)
    t0 = satforge.Epoch.parse("2005-01-01T00:00:00Z")
    times = np.linspace(0, 2 * math.pi / n, 181)
    u = n * times
    v = math.sqrt(mu / r)
    states = np.column_stack([0 * u, r * np.cos(u), r * np.sin(u), 0 * u, -v * np.sin(u), v * np.cos(u)])
    mass = satforge.make_mass_properties(10.0, np.zeros(3), np.diag([2.0, 3.0, 5.5]))
    h = satforge.torque_history([t0 + float(t) for t in times], states, [], mass, attitude="inertial",
                                atmosphere="", field=False)
    np.testing.assert_allclose(h["gravity_gradient"][:, 0], 1.5 * mu / r**3 * 2.5 * np.sin(2 * u), atol=1e-15)
    assert h["total"].shape == (181, 3)
    with pytest.raises(ValueError):
        satforge.torque_history([t0], np.zeros((1, 6)), [], mass, attitude="tumbling")
