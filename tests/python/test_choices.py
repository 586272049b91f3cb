"""Choices given by name from Python go through the same name tables as case files: the same
names (and aliases) are accepted, and an unknown one is a ValueError naming the value, a
suggestion and the names."""
import numpy as np
import pytest

import satforge
from satforge import atmosphere

START = satforge.Epoch.parse("2023-03-21T00:00:00Z")
# the reference orbit of tests/data/orekit (500 km, e = 0.001, i = 97.4 deg), GCRF [m, m/s]
STATE = np.array([442493.94224947604, -766421.99001754052, 6814029.2637063218,
                  -6599.3080763074231, -3810.1122943213613, 4.6271791209532307e-13])
# Vanguard 1 (the AIAA 2006-6753 verification set's first TLE)
L1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753"
L2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667"


def test_atmosphere_settings_model_is_a_name():
    s = atmosphere.AtmosphereSettings()
    assert s.model == "exponential"
    for name in atmosphere.model_names:
        s.model = name
        assert s.model == name
    with pytest.raises(ValueError, match=r"atmosphere: value 'nrlmsise01' is not a known atmosphere "
                                         r"\(did you mean 'nrlmsise00'\?\): expected one of exponential"):
        s.model = "nrlmsise01"


def test_numerical_equations_and_eop_names():
    times = np.array([0.0, 600.0])
    for equations in ("equinoctial", "cowell", "encke"):
        r = satforge.propagate_numerical(START, STATE, times, gravity="point_mass", equations=equations, eop="none")
        assert r["states"].shape == (2, 6)
    with pytest.raises(ValueError, match=r"equations: value 'cowel' is not a known form of the equations of motion "
                                         r"\(did you mean 'cowell'\?\)"):
        satforge.propagate_numerical(START, STATE, times, gravity="point_mass", equations="cowel", eop="none")
    with pytest.raises(ValueError, match="no/such/eop.csv"):
        satforge.propagate_numerical(START, STATE, times, gravity="point_mass", eop="no/such/eop.csv")


def test_sgp4_opsmode_names_and_letters():
    # 'i' and 'a' are the reference code's letters for improved and afspc.
    for improved, afspc in (("i", "a"), ("improved", "afspc")):
        si, ri, vi = satforge.Sgp4(L1, L2, opsmode=improved).propagate_minutes(360.0)
        sa, ra, va = satforge.Sgp4(L1, L2, opsmode=afspc).propagate_minutes(360.0)
        assert si == 0 and sa == 0
    with pytest.raises(ValueError, match=r"opsmode: value 'b' is not an SGP4 operation mode: expected one of "
                                         r"improved \(or i\), afspc \(or a\)"):
        satforge.Sgp4(L1, L2, opsmode="b")


def test_atomic_oxygen_surface_names():
    duration = 600.0
    common = dict(space_weather={"f107": 150.0}, step=60.0)
    ram = satforge.atomic_oxygen_exposure(STATE, START, START, duration, surface="ram", **common)
    along = satforge.atomic_oxygen_exposure(STATE, START, START, duration, surface="RSW", normal=[0, 1, 0], **common)
    # A near-circular orbit: +S in RSW is close to the velocity, so its fluence is close to the ram's
    # (the atmosphere's co-rotation tilts the flow by < 4 deg: cos 4 deg = 0.998).
    assert along["fluence"] == pytest.approx(ram["fluence"], rel=0.01)
    with pytest.raises(ValueError, match=r"surface: value 'rams' is not a surface orientation .*\(did you mean 'ram'\?\)"):
        satforge.atomic_oxygen_exposure(STATE, START, START, duration, surface="rams", **common)


def test_numerical_shadow_and_third_body_names():
    times = np.array([0.0, 600.0])
    r = satforge.propagate_numerical(START, STATE, times, gravity="point_mass", srp=True, shadow="cylindrical",
                                     third_bodies=["sun", "moon"], eop="none")
    assert any("shadow cylindrical" in line for line in r["force_model"])
    with pytest.raises(ValueError, match=r"shadow: value 'conic' is not a known shadow model \(did you mean 'conical'\?\)"):
        satforge.propagate_numerical(START, STATE, times, gravity="point_mass", srp=True, shadow="conic", eop="none")
    with pytest.raises(ValueError, match=r"third_bodies: value 'jupiter' is not a third body: expected one of sun, moon"):
        satforge.propagate_numerical(START, STATE, times, gravity="point_mass", third_bodies=["jupiter"], eop="none")


def test_numerical_gravity_names():
    times = np.array([0.0, 600.0])
    r = satforge.propagate_numerical(START, STATE, times, gravity="jgm3", degree=4, order=4, eop="none")
    assert any("jgm3 spherical harmonics 4x4" in line for line in r["force_model"])
    with pytest.raises(ValueError, match=r"gravity: value 'egm69' is not a known gravity model \(did you mean 'egm96'\?\)"):
        satforge.propagate_numerical(START, STATE, times, gravity="egm69", eop="none")
