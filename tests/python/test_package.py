"""The satforge Python package: version, docstrings, case runs and errors."""
import os
import pathlib

import numpy as np
import pytest

import satforge

SOURCE = pathlib.Path(os.environ.get("SATFORGE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
DEMO = SOURCE / "cases" / "two-body-demo.yaml"


def test_version_matches_the_project():
    text = (SOURCE / "CMakeLists.txt").read_text()
    assert f"VERSION {satforge.__version__} " in text


def test_public_functions_have_docstrings():
    public = [getattr(satforge, name) for name in satforge.__all__ if name != "__version__"]
    callables = [obj for obj in public if callable(obj)]
    assert len(callables) >= 5
    for obj in callables:
        assert obj.__doc__ and obj.__doc__.strip(), obj


def test_run_case_returns_tables_as_numpy():
    report = satforge.run_case(str(DEMO))
    assert report["title"].startswith("Two-body demonstration")
    section = report["sections"][0]
    scalars = {s["name"]: s for s in section["scalars"]}
    # the case gives a = 6878.137 km; the report gives the osculating value at the epoch
    assert scalars["semi-major axis"]["value"] == pytest.approx(6878.137, rel=1e-12)
    assert scalars["semi-major axis"]["unit"] == "km"
    table = section["tables"]["state_gcrf"]
    x = table["data"]["x"]
    assert isinstance(x, np.ndarray) and x.shape == (145,)  # 1 day every 10 min, both ends
    r = np.sqrt(table["data"]["x"] ** 2 + table["data"]["y"] ** 2 + table["data"]["z"] ** 2)
    # e = 0.001: the radius stays within a(1 -+ e)
    assert r.min() >= 6878.137 * (1 - 0.001) - 1e-6 and r.max() <= 6878.137 * (1 + 0.001) + 1e-6


def test_run_case_gives_the_machine_ids_of_summary_json():
    # docs/report-ids.md: the section id is the analysis name, scalar and column ids derived from
    # the display names ("semi-major axis" -> "semi_major_axis", "epoch (UTC)" -> "epoch_utc").
    section = satforge.run_case(str(DEMO))["sections"][0]
    assert section["id"] == "propagate"
    scalars = {s["id"]: s for s in section["scalars"]}
    assert scalars["semi_major_axis"]["name"] == "semi-major axis"
    assert scalars["orbital_period"]["unit"] == "min"
    table = section["tables"]["state_gcrf"]
    assert table["column_ids"] == ["time", "epoch_utc", "x", "y", "z", "vx", "vy", "vz"]
    assert len(table["column_ids"]) == len(table["columns"])


def test_invalid_case_raises_value_error_with_location(tmp_path):
    case = tmp_path / "bad.yaml"
    case.write_text("name: x\nepoch: 2005-01-01T00:00:00Z\norbit:\n  keplerian:\n"
                    "    semi_major_axis: 7000 km\n    eccentricity: -1\n    inclination: 10 deg\n"
                    "analyses:\n  - propagate\n")
    with pytest.raises(ValueError) as error:
        satforge.validate_case(str(case))
    assert isinstance(error.value, satforge.InvalidInputError)
    assert "bad.yaml:6:" in str(error.value) and "eccentricity" in str(error.value)
