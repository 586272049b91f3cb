"""Orbit events and gravity files from Python: the same settings, factory and checks as case files."""
import os
import shutil

import numpy as np
import pytest

import satforge

START = satforge.Epoch.parse("2023-03-21T00:00:00Z")
# the reference orbit of tests/data/orekit (500 km, e = 0.001, i = 97.4 deg), GCRF [m, m/s]
STATE = np.array([442493.94224947604, -766421.99001754052, 6814029.2637063218,
                  -6599.3080763074231, -3810.1122943213613, 4.6271791209532307e-13])
GM = 3.986004415e14  # EGM96 GM of the 'point_mass' model [m^3/s^2]
SOURCE = os.environ.get("SATFORGE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def test_event_settings_and_names():
    e = satforge.EventSettings.altitude(150e3, direction="decreasing", stop=True)
    assert (e.kind, e.direction, e.stop) == ("altitude", "decreasing", True)
    assert satforge.EventSettings.crossing("umbra").direction is None
    with pytest.raises(ValueError, match="did you mean 'apoapsis'"):
        satforge.EventSettings.crossing("apoapsys")
    with pytest.raises(ValueError, match="needs parameters"):
        satforge.EventSettings.crossing("altitude")
    with pytest.raises(ValueError, match="did you mean 'rsw'"):
        satforge.EventSettings.manoeuvre(60.0, [0.0, 1.0, 0.0], frame="rws")
    # names as before, with a suggestion for a misspelt one
    with pytest.raises(ValueError, match="did you mean 'periapsis'"):
        satforge.propagate_numerical(START, STATE, np.array([0.0, 60.0]), events=["periapsys"])


def test_nodes_over_a_period_and_a_stop_at_an_instant():
    # two-body: nodes one period P = 2 pi sqrt(a^3 / GM) apart (Kepler's third law)
    r, v = STATE[:3], STATE[3:]
    a = 1.0 / (2.0 / np.linalg.norm(r) - v @ v / GM)
    period = 2.0 * np.pi * np.sqrt(a ** 3 / GM)
    out = satforge.propagate_numerical(
        START, STATE, np.array([0.0, 3.0 * period]), gravity="point_mass", eop="none",
        events=["ascending_node", satforge.EventSettings.date(2.5 * period, stop=True)])
    nodes = [e["t"] for e in out["events"] if e["name"] == "ascending node"]
    assert len(nodes) == 2
    assert abs(nodes[1] - nodes[0] - period) < 1e-3
    assert out["stopped_by_event"]
    assert out["final_time"] == pytest.approx(2.5 * period, abs=1e-6)
    # an instant outside the propagation is an error naming the event
    with pytest.raises(ValueError, match=r"events\[0\]\.at: value .* is not inside the propagation"):
        satforge.propagate_numerical(START, STATE, np.array([0.0, 60.0]),
                                     events=[satforge.EventSettings.date(120.0)])


def test_manoeuvre_changes_the_semi_major_axis_as_vis_viva():
    # an along-track burn dv: a1 = 1 / (2 / r - |v + dv v^|^2 / GM) (vis-viva), at the burn's r
    out = satforge.propagate_numerical(
        START, STATE, np.array([0.0, 1800.0, 3600.0]), gravity="point_mass", eop="none", mass=50.0,
        events=[satforge.EventSettings.manoeuvre(1000.0, [5.0, 0.0, 0.0], frame="vnc", isp=220.0)])
    (burn,) = out["events"]
    r, v = burn["state"][:3], burn["state"][3:]
    speed = np.linalg.norm(v) + 5.0  # vnc: V along the velocity; the burn is all along it
    a1 = 1.0 / (2.0 / np.linalg.norm(r) - speed ** 2 / GM)
    s = out["final_state"]
    a_end = 1.0 / (2.0 / np.linalg.norm(s[:3]) - s[3:] @ s[3:] / GM)
    assert abs(a_end - a1) < 1e-2
    # rocket equation m1 = m0 exp(-dv / (g0 Isp))
    assert out["masses"][-1] == pytest.approx(50.0 * np.exp(-5.0 / (9.80665 * 220.0)), rel=1e-12)


def test_altitude_tuple_and_settings_give_the_same_event():
    times = np.array([0.0, 6000.0])
    a = satforge.propagate_numerical(START, STATE, times, gravity="zonal", eop="none", events=[("altitude", 515e3)])
    b = satforge.propagate_numerical(START, STATE, times, gravity="zonal", eop="none",
                                     events=[satforge.EventSettings.altitude(515e3)])
    assert [e["t"] for e in a["events"]] == [e["t"] for e in b["events"]]
    # a 500 km orbit over the oblate Earth: up through 515 km (geodetic) and down again
    assert [(e["name"], e["increasing"]) for e in a["events"]] == [("altitude 515 km", True), ("altitude 515 km", False)]


def test_gravity_file_propagates_as_the_shipped_model():
    gfc = os.path.join(SOURCE, "tests", "data", "gravity", "egm96_degree4.gfc")
    times = np.linspace(0.0, 3600.0, 7)
    mine = satforge.propagate_numerical(START, STATE, times, gravity_file=gfc, degree=4, order=4, eop="none")
    shipped = satforge.propagate_numerical(START, STATE, times, gravity="egm96", degree=4, order=4, eop="none")
    # the same coefficients (tests/data/gravity/README.md): the same propagation to round-off
    assert np.max(np.abs(mine["states"] - shipped["states"])) < 1e-6
    assert any("egm96_degree4.gfc" in line for line in mine["force_model"])
    with pytest.raises(ValueError, match="exceeds the file's max_degree 4"):
        satforge.propagate_numerical(START, STATE, times, gravity_file=gfc, degree=5, order=0)
    with pytest.raises(ValueError, match="cannot open"):
        satforge.propagate_numerical(START, STATE, times, gravity_file=gfc + ".missing")
    with pytest.raises(ValueError, match="gravity_file"):
        satforge.propagate_numerical(START, STATE, times, gravity="jgm3", gravity_file=gfc)


def test_set_data_directory_is_what_the_gravity_lookup_reads(tmp_path):
    before = satforge.data_directory()
    (tmp_path / "gravity").mkdir()
    shutil.copy(os.path.join(before, "gravity", "JGM3.gfc"), tmp_path / "gravity")
    try:
        satforge.set_data_directory(str(tmp_path))  # JGM3 there, no EGM96: whatever SATFORGE_DATA_DIR says
        with pytest.raises(ValueError, match=str(tmp_path / "gravity" / "EGM96.gfc")):
            satforge.propagate_numerical(START, STATE, np.array([0.0, 60.0]), gravity="egm96", degree=4, eop="none")
        # the force model is built from the folder's JGM3 (the ephemeris then is not there)
        with pytest.raises(ValueError, match=str(tmp_path / "ephemeris")):
            satforge.propagate_numerical(START, STATE, np.array([0.0, 60.0]), gravity="jgm3", degree=4, eop="none")
    finally:
        satforge.set_data_directory(before)
    assert satforge.data_directory() == before
