"""The CLI with the model constants a user matches to compare with another tool (issue 11 item
7): forces.ephemeris {file: ...} relative to the case (a user SPK file in the shipped format gives
the same orbit as the shipped DE421 extract it was cut from), forces.srp solar_pressure and
earth_radius in the report, and the run-time errors of an unusable file naming the case's
file:line:column, the key and the file, before anything is written."""
import json
import subprocess
import sys

from test_cli import SOURCE, satforge, write_case

# forces.ephemeris is on line 18 when {ephemeris} is given.
CASE = """\
name: ephemeris test
epoch: {epoch}
orbit:
  keplerian:
    semi_major_axis: 6878.137 km
    eccentricity: 0.001
    inclination: 97.4 deg
    raan: 30 deg
propagation:
  propagator: numerical
  duration: 3 h
  step: 30 min
  eop: none
forces:
  gravity: {{model: zonal, degree: 2}}
  third_body: [sun, moon]
  srp: {srp}
{ephemeris}analyses:
  - propagate: {{frames: [gcrf], geodetic: false, elements: false}}
"""


def case_text(epoch="2023-03-21T00:00:00Z", srp="{shadow: conical}", ephemeris=""):
    return CASE.format(epoch=epoch, srp=srp, ephemeris=ephemeris)


def run(tmp_path, text, name):
    result = satforge("run", write_case(tmp_path, text), "--format", "all", "--out", tmp_path / name)
    assert result.returncode == 0, result.stderr
    summary = json.loads((tmp_path / name / "summary.json").read_text())
    notes = [n for s in summary["sections"] for n in s.get("notes", [])] + summary.get("notes", [])
    return (tmp_path / name / "state_gcrf.csv").read_text(), notes


def excerpt(folder, start="2023-03-01", end="2023-04-30"):
    folder.mkdir(exist_ok=True)
    out = folder / "de421_excerpt.bsp"
    subprocess.run([sys.executable, str(SOURCE / "tools" / "trim_spk.py"),
                    str(SOURCE / "data" / "ephemeris" / "de421_2000_2050.bsp"), str(out), "--start", start, "--end", end,
                    "--segments", "10:0", "3:0", "399:3", "301:3"], check=True, capture_output=True)
    return out


def test_a_user_file_relative_to_the_case_gives_the_shipped_orbit(tmp_path):
    excerpt(tmp_path / "eph")
    shipped, notes = run(tmp_path, case_text(), "shipped")
    assert "forces.ephemeris = de421 (default)" in notes, notes
    assert any(n.startswith("Force model: Sun and Moon: JPL DE421") for n in notes), notes
    user, notes = run(tmp_path, case_text(ephemeris="  ephemeris: {file: eph/de421_excerpt.bsp}\n"), "user")
    assert any("Sun and Moon: JPL SPK file" in n and "de421_excerpt.bsp" in n for n in notes), notes
    assert user == shipped
    analytic, _ = run(tmp_path, case_text(ephemeris="  ephemeris: analytic\n"), "analytic")
    assert analytic != shipped


def test_srp_constants_are_reported(tmp_path):
    _, notes = run(tmp_path, case_text(), "defaults")
    assert "forces.srp.solar_pressure = 4.53980733564685e-06 N/m^2 (1361 W/m^2 / c) (default)" in notes, notes
    assert "forces.srp.earth_radius = 6378.1363 km (default)" in notes, notes
    given, notes = run(tmp_path, case_text(srp="{shadow: conical, solar_pressure: 4.56e-6 N/m^2, earth_radius: 6378.137 km}"),
                       "given")
    srp = next(n for n in notes if n.startswith("Force model: solar radiation pressure"))
    assert "P(1 AU) = 4.56e-06 N/m^2" in srp and "Earth radius 6378137 m" in srp, srp
    assert not any(n.startswith("forces.srp.solar_pressure") or n.startswith("forces.srp.earth_radius") for n in notes)
    assert given != run(tmp_path, case_text(), "again")[0]


def test_unusable_files_name_the_case_location(tmp_path):
    excerpt(tmp_path / "eph")
    given = "  ephemeris: {file: eph/de421_excerpt.bsp}\n"
    # The excerpt ends 2023-04-30: a propagation in June is outside it.
    result = satforge("run", write_case(tmp_path, case_text("2023-06-01T00:00:00Z", ephemeris=given)), "--out", tmp_path / "out")
    assert result.returncode == 2, result.stderr
    for text in ("case.yaml:18:21", "forces.ephemeris", "de421_excerpt.bsp", "not over the propagation",
                 "2023-06-01T00:00:00Z to 2023-06-01T03:00:00Z"):
        assert text in result.stderr, (text, result.stderr)
    assert not (tmp_path / "out").exists()
    (tmp_path / "eph" / "text.bsp").write_text("not an SPK file\n")
    result = satforge("run", write_case(tmp_path, case_text(ephemeris="  ephemeris: {file: eph/text.bsp}\n")))
    assert result.returncode == 2, result.stderr
    assert "case.yaml:18:21" in result.stderr and "forces.ephemeris" in result.stderr and "text.bsp" in result.stderr, result.stderr
    result = satforge("validate", write_case(tmp_path, case_text(ephemeris="  ephemeris: de440\n")))
    assert result.returncode == 2 and "did you mean 'de421'?" in result.stderr, result.stderr
