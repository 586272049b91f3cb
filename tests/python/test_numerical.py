"""Numerical propagation from Python: arrays in and out, events, errors, model constants."""
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import satforge

START = satforge.Epoch.parse("2023-03-21T00:00:00Z")
# the reference orbit of tests/data/orekit (500 km, e = 0.001, i = 97.4 deg), GCRF [m, m/s]
STATE = np.array([442493.94224947604, -766421.99001754052, 6814029.2637063218,
                  -6599.3080763074231, -3810.1122943213613, 4.6271791209532307e-13])


def test_two_body_matches_kepler():
    times = np.linspace(0.0, 86400.0, 25)
    r = satforge.propagate_numerical(START, STATE, times, gravity="point_mass", eop="none")
    assert r["states"].shape == (25, 6)
    kepler = satforge.propagate_kepler(STATE, times)
    # two-body: the numerical solution reproduces the analytic one (< 1 mm, the bound)
    assert np.max(np.linalg.norm(r["states"][:, :3] - kepler[:, :3], axis=1)) < 1e-3
    assert r["statistics"]["steps"] > 100


def test_events_by_name_and_from_python():
    times = np.array([0.0, 6000.0])
    crossings = []

    def g(t, state):
        crossings.append(t)
        return state[2]  # z: nodes

    r = satforge.propagate_numerical(START, STATE, times, gravity="zonal", degree=2,
                                     events=["ascending_node", {"g": g, "direction": "decreasing", "name": "mine"}])
    names = [e["name"] for e in r["events"]]
    assert "ascending node" in names and "mine" in names
    for e in r["events"]:
        assert abs(e["state"][2]) < 1e-3  # z = 0 at a node, to the root-finding tolerance
    assert crossings  # the Python g was called


def test_stop_event_and_bad_input():
    r = satforge.propagate_numerical(START, STATE, np.array([0.0, 86400.0]), gravity="point_mass",
                                     events=[{"g": lambda t, s: s[2], "stop": True}])
    assert r["stopped_by_event"] and r["final_time"] < 6000.0
    with pytest.raises(ValueError):
        satforge.propagate_numerical(START, STATE, np.array([0.0, 60.0]), gravity="egm97")
    with pytest.raises(ValueError):
        satforge.propagate_numerical(START, STATE[:5], np.array([0.0, 60.0]))


# --- model constants (issue 11 item 7): solar pressure, shadow radius, ephemeris -------------

SOURCE = pathlib.Path(__file__).parents[2]


def trimmed_de421(folder, start, end, segments=("10:0", "3:0", "399:3", "301:3")):
    """A JPL SPK file in the shipped format: the shipped DE421 extract trimmed to [start, end] by
    tools/trim_spk.py (whole Chebyshev records copied bit for bit, so the same positions)."""
    folder.mkdir(exist_ok=True)
    out = folder / "de421_excerpt.bsp"
    subprocess.run([sys.executable, str(SOURCE / "tools" / "trim_spk.py"),
                    str(SOURCE / "data" / "ephemeris" / "de421_2000_2050.bsp"), str(out), "--start", start,
                    "--end", end, "--segments", *segments,
                    "--source-note", "satforge data/ephemeris/de421_2000_2050.bsp"],
                   check=True, capture_output=True)
    return out


def test_solar_pressure_and_shadow_radius():
    times = np.array([0.0, 5700.0])
    base = dict(gravity="point_mass", srp=True, srp_area=20.0, mass=10.0, eop="none")
    default = satforge.propagate_numerical(START, STATE, times, **base)
    assert "P(1 AU) = 4.53981e-06 N/m^2" in " ".join(default["force_model"])
    two_body = satforge.propagate_numerical(START, STATE, times, **dict(base, srp=False))
    orekit = satforge.propagate_numerical(START, STATE, times, solar_pressure=4.56e-6, **base)
    assert "P(1 AU) = 4.56e-06 N/m^2" in " ".join(orekit["force_model"])
    # The SRP displacement after one revolution is linear in the pressure (a perturbation of
    # 1e-7 of gravity: second-order terms ~1e-7 of it).
    ratio = (np.linalg.norm(orekit["final_state"][:3] - two_body["final_state"][:3])
             / np.linalg.norm(default["final_state"][:3] - two_body["final_state"][:3]))
    assert ratio == pytest.approx(4.56e-6 / (1361.0 / 299792458.0), rel=1e-4)
    # The shadow radius moves the umbra events (and the SRP shadow) by ~0.2 ms for 0.7 m.
    events = ["umbra"]
    small = satforge.propagate_numerical(START, STATE, times, events=events, **base)
    large = satforge.propagate_numerical(START, STATE, times, events=events, shadow_earth_radius=6378137.0, **base)
    assert "Earth radius 6378137 m" in " ".join(large["force_model"])
    entries = [(a["t"], b["t"]) for a, b in zip(small["events"], large["events"]) if not a["increasing"]]
    assert entries
    for t_small, t_large in entries:
        assert 1e-5 < t_small - t_large < 1e-3  # a larger Earth: entry earlier
    with pytest.raises(ValueError, match="earth_radius"):
        satforge.propagate_numerical(START, STATE, times, shadow_earth_radius=-1.0, **base)


def test_ephemeris_choice_and_user_file(tmp_path):
    times = np.array([0.0, 3600.0, 7200.0])
    kwargs = dict(gravity="point_mass", third_bodies=["sun", "moon"], srp=True, eop="none")
    shipped = satforge.propagate_numerical(START, STATE, times, **kwargs)
    assert "Sun and Moon: JPL DE421" in " ".join(shipped["force_model"])
    analytic = satforge.propagate_numerical(START, STATE, times, ephemeris="analytic", **kwargs)
    # another Sun and Moon, another orbit (sub-metre: the series are good to ~1 and ~5 arcmin)
    assert 0.0 < np.max(np.abs(analytic["states"] - shipped["states"]))
    # A user file in the shipped format: the same records, the same orbit to the bit.
    excerpt = trimmed_de421(tmp_path, "2023-03-01", "2023-04-30")
    user = satforge.propagate_numerical(START, STATE, times, ephemeris=str(excerpt), **kwargs)
    assert f"Sun and Moon: JPL SPK file {excerpt}" in " ".join(user["force_model"])
    np.testing.assert_array_equal(user["states"], shipped["states"])
    # Outside the file's span, and an unreadable file: ValueError naming the file.
    late = satforge.Epoch.parse("2023-06-01T00:00:00Z")
    with pytest.raises(ValueError, match="not over the propagation"):
        satforge.propagate_numerical(late, STATE, times, ephemeris=str(excerpt), **kwargs)
    sun_only = trimmed_de421(tmp_path / "sun", "2023-03-01", "2023-04-30", segments=("10:0", "3:0"))
    with pytest.raises(ValueError, match="does not give the geocentric Sun and Moon"):
        satforge.propagate_numerical(START, STATE, times, ephemeris=str(sun_only), **kwargs)
    with pytest.raises(ValueError, match="cannot open SPK file"):
        satforge.propagate_numerical(START, STATE, times, ephemeris=str(tmp_path / "missing.bsp"), **kwargs)
