"""The settings classes from Python (ForceSettings, SpacecraftSettings, EnvironmentSettings,
PropagationSettings) are the case file's settings: written by hand they equal a loaded case's,
describe the same force model as its report, and propagate to the same states; the flat keyword
arguments of propagate_numerical build the same settings."""
import os

import numpy as np
import pytest

import satforge
from satforge import atmosphere

SOURCE = os.environ.get("SATFORGE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
LEO = os.path.join(SOURCE, "cases", "leo-numerical.yaml")
MSIS = os.path.join(SOURCE, "cases", "leo-nrlmsise00-drag.yaml")


def leo_by_hand():
    """What cases/leo-numerical.yaml says, written with the settings classes."""
    forces = satforge.ForceSettings(gravity=satforge.GravitySettings(model="egm96", degree=8, order=8), drag=True,
                                    srp=satforge.SrpSettings(enabled=True, shadow="conical"),
                                    third_bodies=["sun", "moon"], relativity=False)
    spacecraft = satforge.SpacecraftSettings(mass=100.0, drag_area=1.0, drag_coefficient=2.2, srp_area=1.0,
                                             reflectivity_coefficient=1.3)
    environment = satforge.EnvironmentSettings(atmosphere=atmosphere.AtmosphereSettings(model="exponential"))
    propagation = satforge.PropagationSettings(propagator="numerical", equations="equinoctial",
                                               position_tolerance=1e-5, eop="default", duration=86400.0, step=600.0)
    return forces, spacecraft, environment, propagation


def report_force_model(report):
    """The report's 'Force model: <line>.' notes, as lines."""
    return [note[len("Force model: "):-1] for section in report["sections"] for note in section["notes"]
            if note.startswith("Force model: ")]


def test_settings_by_hand_are_the_case_files():
    case = satforge.load_case(LEO)
    forces, spacecraft, environment, propagation = leo_by_hand()
    assert case.forces == forces
    assert case.spacecraft == spacecraft
    assert case.environment.atmosphere == environment.atmosphere
    assert (case.propagation.propagator, case.propagation.equations, case.propagation.eop) == (
        "numerical", "equinoctial", "default")
    assert (case.propagation.duration, case.propagation.step) == (86400.0, 600.0)
    assert case.analyses == ["propagate"]
    # the same force model, term by term, as the case's own report prints it
    described = forces.describe(spacecraft, environment)
    assert described == case.forces.describe(case.spacecraft, case.environment)
    case.propagation.duration = 3600.0  # a short run: the same force model
    assert report_force_model(satforge.run_case_settings(case)) == described
    assert any("egm96 spherical harmonics 8x8" in line for line in described) and any("Moon" in line for line in described)


def test_settings_by_hand_propagate_as_the_case():
    case = satforge.load_case(LEO)
    case.propagation.duration = 3600.0
    forces, spacecraft, environment, propagation = leo_by_hand()
    times = np.arange(0.0, 3600.0 + 1.0, 600.0)
    mine = satforge.propagate_numerical(case.start, case.initial_state(), times, forces=forces,
                                        spacecraft=spacecraft, environment=environment, propagation=propagation)
    loaded = satforge.propagate_numerical(case.start, case.initial_state(), times, forces=case.forces,
                                          spacecraft=case.spacecraft, environment=case.environment,
                                          propagation=case.propagation)
    np.testing.assert_array_equal(mine["states"], loaded["states"])
    assert mine["force_model"] == loaded["force_model"]
    # the case run integrates the same settings through the same setup: its GCRF table (km) is
    # our states / 1000 (round-off of the unit conversion only)
    (section,) = satforge.run_case_settings(case)["sections"]
    table = section["tables"]["state_gcrf"]["data"]
    km = np.column_stack([table[c] for c in ("x", "y", "z", "vx", "vy", "vz")])
    np.testing.assert_allclose(km * 1000.0, mine["states"], rtol=1e-14, atol=1e-9)


def test_nrlmsise00_case_with_the_shipped_space_weather():
    case = satforge.load_case(MSIS)
    forces = satforge.ForceSettings(gravity=satforge.GravitySettings(model="egm96", degree=4, order=4), drag=True)
    spacecraft = satforge.SpacecraftSettings(mass=20.0, drag_area=0.1, drag_coefficient=2.2)
    environment = satforge.EnvironmentSettings(atmosphere=atmosphere.AtmosphereSettings(model="nrlmsise00"),
                                               space_weather=atmosphere.SpaceWeather.default())
    assert case.forces == forces and case.spacecraft == spacecraft
    described = forces.describe(spacecraft, environment)
    assert described == case.forces.describe(case.spacecraft, case.environment)
    assert any("NRLMSISE-00" in line for line in described)


def test_keywords_build_the_same_settings():
    # the flat keywords are a convenience over the settings: bit-identical states
    case = satforge.load_case(LEO)
    forces, spacecraft, environment, propagation = leo_by_hand()
    times = np.array([0.0, 1800.0, 3600.0])
    by_settings = satforge.propagate_numerical(case.start, case.initial_state(), times, forces=forces,
                                               spacecraft=spacecraft, environment=environment,
                                               propagation=propagation)
    by_keywords = satforge.propagate_numerical(case.start, case.initial_state(), times, gravity="egm96", degree=8,
                                               order=8, drag=True, srp=True, shadow="conical",
                                               third_bodies=["sun", "moon"], mass=100.0, atmosphere="exponential",
                                               equations="equinoctial", eop="default")
    np.testing.assert_array_equal(by_settings["states"], by_keywords["states"])
    assert by_settings["force_model"] == by_keywords["force_model"]
    # a keyword replaces its field of the settings given, and only that one
    no_drag = satforge.propagate_numerical(case.start, case.initial_state(), times, forces=forces, drag=False,
                                           spacecraft=spacecraft, environment=environment, propagation=propagation)
    forces.drag = False
    expected = satforge.propagate_numerical(case.start, case.initial_state(), times, forces=forces,
                                            spacecraft=spacecraft, environment=environment, propagation=propagation)
    np.testing.assert_array_equal(no_drag["states"], expected["states"])
    assert not any("drag" in line.lower() for line in no_drag["force_model"])


def test_events_of_the_propagation_settings():
    # PropagationSettings.events are detected; events= replaces them
    start = satforge.Epoch.parse("2023-03-21T00:00:00Z")
    state = satforge.load_case(LEO).initial_state()
    propagation = satforge.PropagationSettings(eop="none", events=[satforge.EventSettings.crossing("ascending_node")])
    forces = satforge.ForceSettings(gravity=satforge.GravitySettings(model="point_mass"))
    times = np.array([0.0, 6000.0])
    r = satforge.propagate_numerical(start, state, times, forces=forces, propagation=propagation)
    assert [e["name"] for e in r["events"]] == ["ascending node"]
    r = satforge.propagate_numerical(start, state, times, forces=forces, propagation=propagation, events=["apoapsis"])
    assert [e["name"] for e in r["events"]] == ["apoapsis"]
    late = satforge.PropagationSettings(events=[satforge.EventSettings.date(9000.0)])
    with pytest.raises(ValueError, match=r"propagation\.events\[0\]\.at"):
        satforge.propagate_numerical(start, state, times, forces=forces, propagation=late)


def test_attributes_choices_and_repr():
    f = satforge.ForceSettings()
    # the C++ defaults (force_settings.hpp)
    assert (f.gravity.model, f.gravity.degree, f.gravity.order, f.drag, f.srp.shadow, f.ephemeris) == (
        "egm96", 2, 0, False, "conical", "de421")
    f.gravity = satforge.GravitySettings(model="zonal", degree=4)
    f.third_bodies = ["moon"]
    f.ephemeris = "analytic"
    assert (f.gravity.model, f.third_bodies, f.ephemeris) == ("zonal", ["moon"], "analytic")
    # the repr is the keyword constructor: it evaluates to equal settings
    assert eval(repr(f), vars(satforge)) == f
    assert f != satforge.ForceSettings()
    with pytest.raises(ValueError, match=r"shadow: value 'conic' is not .*did you mean 'conical'"):
        satforge.SrpSettings(shadow="conic")
    with pytest.raises(ValueError, match=r"third_bodies: value 'mars'"):
        f.third_bodies = ["mars"]
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'gravty' \(did you mean 'gravity'\?\)"):
        satforge.ForceSettings(gravty=satforge.GravitySettings())
    p = satforge.PropagationSettings(equations="cowell", eop="none", sgp4_opsmode="a")
    assert (p.propagator, p.equations, p.eop, p.sgp4_opsmode) == ("kepler", "cowell", "none", "afspc")
    e = satforge.EnvironmentSettings()
    assert e.atmosphere.model == "exponential" and "SW-All" in repr(e.space_weather)


def test_the_case_propagator_from_python():
    # propagate_case builds the case's own propagator: numerical, the same states as
    # propagate_numerical with the case's settings (one setup, analyses/numerical_setup.hpp)
    case = satforge.load_case(LEO)
    case.propagation.duration = 1800.0
    times = np.array([0.0, 900.0, 1800.0])
    own = satforge.propagate_case(case, times)
    assert own["propagator"].startswith("numerical") and own["notes"][0].startswith("Force model: gravity")
    direct = satforge.propagate_numerical(case.start, case.initial_state(), times, forces=case.forces,
                                          spacecraft=case.spacecraft, environment=case.environment,
                                          propagation=case.propagation)
    np.testing.assert_array_equal(own["states"], direct["states"])
    # another propagator by name: the case's Kepler propagator is the universal-variable two-body
    # solution of propagate_kepler from the same initial state (with the orbit's GM, EGM96)
    case.propagation.propagator = "kepler"
    with pytest.raises(ValueError, match="forces are used only by propagator: numerical"):
        satforge.propagate_case(case, times)  # checked as a case file: kepler with forces
    case.forces = satforge.ForceSettings()
    kepler = satforge.propagate_case(case, times)
    np.testing.assert_allclose(kepler["states"], satforge.propagate_kepler(case.initial_state(), times),
                               rtol=0, atol=1e-6)
    case.propagation.step = 0.0
    with pytest.raises(ValueError, match="propagation.step"):
        satforge.propagate_case(case, times)
