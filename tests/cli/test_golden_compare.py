"""The golden comparator (tests/golden/compare_summary.py) fails on every kind of change it is meant
to catch and passes on what it is meant to ignore. The "run outputs" here are copies of the
committed golden of two-body-demo, unmasked into a fake source folder and then changed."""
import json
import os
import shutil
import sys

import pytest

SOURCE = os.environ.get("SATFORGE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
GOLDEN_DIR = os.path.join(SOURCE, "tests", "golden")
sys.path.insert(0, GOLDEN_DIR)
import compare_summary  # noqa: E402

CASE = "two-body-demo"
SECTION = "Propagation (kepler, two-body)"


@pytest.fixture
def run(tmp_path):
    """A run output folder equal to the golden, as the CLI would write it from another source
    folder and version; returns (folder, fake source folder)."""
    fake_source = tmp_path / "elsewhere" / "satforge-src"
    out = tmp_path / "out"
    out.mkdir()
    with open(os.path.join(GOLDEN_DIR, f"{CASE}.summary.json"), encoding="utf-8") as f:
        text = f.read()
    assert "<source>" in text and "<version>" in text  # the masked fields this test exercises
    text = text.replace("<source>", str(fake_source)).replace("satforge <version>", "satforge 9.8.7-dev")
    (out / "summary.json").write_text(text, encoding="utf-8")
    for name in os.listdir(os.path.join(GOLDEN_DIR, CASE)):
        shutil.copy(os.path.join(GOLDEN_DIR, CASE, name), out / name)
    return out, fake_source


def compare(run, capsys, *extra):
    out, fake_source = run
    code = compare_summary.main(["--case", CASE, "--output", str(out), "--source-dir", str(fake_source), *extra])
    return code, capsys.readouterr()


def edit_summary(out, change):
    path = out / "summary.json"
    summary = json.loads(path.read_text(encoding="utf-8"))
    change(summary)
    path.write_text(json.dumps(summary, indent=2), encoding="utf-8")


def scalar(summary, name):
    return next(s for s in summary["sections"][0]["scalars"] if s["name"] == name)


def edit_csv(out, name, row, column, value):
    path = out / name
    lines = [line.split(",") for line in path.read_text(encoding="utf-8").splitlines()]
    lines[row][column] = value
    path.write_text("\n".join(",".join(line) for line in lines) + "\n", encoding="utf-8")


def test_a_copy_from_another_source_folder_and_version_is_the_same(run, capsys):
    code, printed = compare(run, capsys)
    assert code == 0, printed.out
    assert "same as the golden" in printed.out


def test_a_scalar_beyond_its_tolerance_fails_naming_case_section_field_values_and_tolerance(run, capsys):
    out, _ = run
    golden = {}

    def change(summary):
        s = scalar(summary, "semi-major axis")
        golden["value"] = s["value"]
        s["value"] = s["value"] * (1 + 1e-8)  # 10 x the default relative tolerance
    edit_summary(out, change)
    code, printed = compare(run, capsys)
    assert code == 1
    line = next(line for line in printed.out.splitlines() if "semi-major axis" in line)
    assert line.startswith(f"{CASE}: section 0 '{SECTION}': scalar 'semi-major axis' value: ")
    assert f"golden {golden['value']!r}, new {golden['value'] * (1 + 1e-8)!r} km" in line
    assert "tolerance rel 1e-09, abs 0" in line


def test_a_scalar_within_its_tolerance_passes(run, capsys):
    out, _ = run
    edit_summary(out, lambda s: scalar(s, "semi-major axis").update(value=scalar(s, "semi-major axis")["value"] * (1 + 1e-11)))
    code, printed = compare(run, capsys)
    assert code == 0, printed.out


@pytest.mark.parametrize("what, change", [
    ("unit", lambda s: scalar(s, "duration").update(unit="min")),
    ("scalar note", lambda s: scalar(s, "semi-major axis").update(note="mean, TEME")),
    ("scalar removed", lambda s: s["sections"][0]["scalars"].pop()),
    ("scalar renamed", lambda s: scalar(s, "RAAN").update(name="right ascension")),
    ("text value", lambda s: scalar(s, "start epoch").update(value="2005-01-01T00:00:00.001Z")),
    ("number to text", lambda s: scalar(s, "duration").update(value="86400")),
    ("number to null", lambda s: scalar(s, "duration").update(value=None)),
    ("column renamed", lambda s: s["sections"][0]["tables"][0]["columns"][2].update(name="X")),
    ("column unit", lambda s: s["sections"][0]["tables"][0]["columns"][2].update(unit="m")),
    ("row count", lambda s: s["sections"][0]["tables"][0].update(rows=144)),
    ("table removed", lambda s: s["sections"][0]["tables"].pop()),
    ("section note", lambda s: s["sections"][0]["notes"].pop()),
    ("section title", lambda s: s["sections"][0].update(title="Propagation")),
    ("case note", lambda s: s["notes"].__setitem__(1, s["notes"][1].replace("(default)", "(given)"))),
    ("version note's epoch", lambda s: s["notes"].__setitem__(0, s["notes"][0].replace("2005", "2006"))),
    ("title", lambda s: s.update(title="demo")),
    ("scalar id", lambda s: scalar(s, "duration").update(id="span")),
    ("column id", lambda s: s["sections"][0]["tables"][0]["columns"][1].update(id="epoch")),
    ("section id", lambda s: s["sections"][0].update(id="kepler")),
])
def test_every_structural_or_text_change_fails(run, capsys, what, change):
    out, _ = run
    edit_summary(out, change)
    code, printed = compare(run, capsys)
    assert code == 1, f"{what}: {printed.out}"
    assert "(compared exactly)" in printed.out or "tolerance" in printed.out


def test_a_repeated_id_fails(run, capsys):
    out, _ = run
    edit_summary(out, lambda s: scalar(s, "output step").update(id="duration"))
    code, printed = compare(run, capsys)
    assert code == 1
    assert 'scalars: id "duration" is used by ["duration", "output step"] (ids must be unique)' in printed.out


def test_a_tolerance_rule_may_name_a_field_by_id(run, capsys, tmp_path):
    out, _ = run
    edit_summary(out, lambda s: scalar(s, "orbital period").update(value=scalar(s, "orbital period")["value"] + 1e-6))
    path = tmp_path / "tolerances.json"
    path.write_text(json.dumps({"rules": [{"field": "orbital_period", "unit": "min", "abs": 1e-5, "why": "test"}]}))
    assert compare(run, capsys)[0] == 1
    assert compare(run, capsys, "--tolerances", str(path))[0] == 0


def test_a_csv_cell_beyond_its_tolerance_fails_naming_table_column_and_row(run, capsys):
    out, _ = run
    edit_csv(out, "state_gcrf.csv", 5, 2, "1234.5")
    code, printed = compare(run, capsys)
    assert code == 1
    assert (f"{CASE}: section 0 '{SECTION}': table 'state_gcrf' (state_gcrf.csv): column 'x [km]' row 5 "
            "(time [s] = 2400): golden ") in printed.out
    assert ", new 1234.5: tolerance rel 1e-09" in printed.out


def test_a_csv_cell_is_compared_relative_to_its_column(run, capsys):
    # A time series near a zero crossing: 1e-10 of the column's largest |value| passes even where
    # the cell itself is small; 1e-8 of it fails.
    out, _ = run
    path = out / "state_gcrf.csv"
    rows = [line.split(",") for line in path.read_text(encoding="utf-8").splitlines()]
    column = [abs(float(r[4])) for r in rows[1:]]
    scale, r = max(column), 1 + column.index(min(column))
    original = float(rows[r][4])
    edit_csv(out, "state_gcrf.csv", r, 4, repr(original + 1e-10 * scale))
    assert compare(run, capsys)[0] == 0
    edit_csv(out, "state_gcrf.csv", r, 4, repr(original + 1e-8 * scale))
    assert compare(run, capsys)[0] == 1


@pytest.mark.parametrize("what, edit", [
    ("header", lambda p: p.write_text(p.read_text().replace("x [km]", "x [m]", 1))),
    ("row removed", lambda p: p.write_text("\n".join(p.read_text().splitlines()[:-1]) + "\n")),
    ("text cell", lambda p: p.write_text(p.read_text().replace("2005-01-01T00:10:00.000Z", "2005-01-01T00:10:00Z"))),
    ("file missing", lambda p: p.unlink()),
])
def test_csv_structure_changes_fail(run, capsys, what, edit):
    out, _ = run
    edit(out / "state_gcrf.csv")
    code, printed = compare(run, capsys)
    assert code == 1, f"{what}: {printed.out}"


def test_angles_are_compared_modulo_360(run, capsys):
    out, _ = run
    # The golden true anomaly is 359.9999999999998 deg (osculating, at a periapsis): 1e-13 deg is
    # the same angle, 1e-6 deg is not.
    assert 359.999 < scalar(json.loads((out / "summary.json").read_text()), "true anomaly")["value"] < 360
    edit_summary(out, lambda s: scalar(s, "true anomaly").update(value=1e-13))
    assert compare(run, capsys)[0] == 0
    edit_summary(out, lambda s: scalar(s, "true anomaly").update(value=1e-6))
    assert compare(run, capsys)[0] == 1


def test_a_tolerance_rule_loosens_only_its_field_in_its_unit(run, capsys, tmp_path):
    out, _ = run
    edit_summary(out, lambda s: scalar(s, "semi-major axis").update(value=scalar(s, "semi-major axis")["value"] + 1e-4))

    def rules(unit):
        path = tmp_path / f"tolerances-{unit}.json"
        path.write_text(json.dumps({"default": {"rel": 1e-9, "abs": 0}, "rules": [
            {"case": CASE, "field": "semi-major axis", "unit": unit, "abs": 1e-3, "why": "test"}]}))
        return str(path)
    assert compare(run, capsys, "--tolerances", rules("km"))[0] == 0
    assert compare(run, capsys, "--tolerances", rules("m"))[0] == 1  # a rule in another unit does not apply
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"rules": [{"field": "semi-major axis", "abs": 1e-3, "why": "no unit"}]}))
    code, printed = compare(run, capsys, "--tolerances", str(bad))
    assert code == 2 and "'abs' needs the 'unit'" in printed.err


def test_a_case_without_a_golden_is_an_error_saying_how_to_make_one(run, capsys, tmp_path):
    code, printed = compare(run, capsys, "--golden-dir", str(tmp_path / "none"))
    assert code == 2
    assert "scripts/update-goldens.sh" in printed.err


def test_update_writes_a_masked_golden_that_then_compares_equal(run, capsys, tmp_path):
    out, fake_source = run
    golden_dir = tmp_path / "golden"
    assert compare(run, capsys, "--update", "--golden-dir", str(golden_dir))[0] == 0
    written = (golden_dir / f"{CASE}.summary.json").read_text(encoding="utf-8")
    assert str(fake_source) not in written and "9.8.7-dev" not in written
    with open(os.path.join(GOLDEN_DIR, f"{CASE}.summary.json"), encoding="utf-8") as f:
        assert written == f.read()  # byte for byte the committed golden
    assert sorted(os.listdir(golden_dir / CASE)) == sorted(os.listdir(os.path.join(GOLDEN_DIR, CASE)))
    assert compare(run, capsys, "--golden-dir", str(golden_dir))[0] == 0
