"""Machine ids in summary.json (docs/report-ids.md): every shipped case's golden summary has valid,
unique ids, docs/report-ids.md lists what the goldens hold, and the CLI writes the ids (the
design command's sections too). The rule itself: tests/unit/analyses/test_report_ids.cpp."""
import glob
import json
import os
import pathlib
import re
import subprocess
import sys

import pytest

CLI = os.environ.get("SATFORGE_CLI", "satforge")
SOURCE = pathlib.Path(os.environ.get("SATFORGE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
SNAKE = re.compile(r"[a-z][a-z0-9]*(_[a-z0-9]+)*")
GOLDENS = sorted(glob.glob(str(SOURCE / "tests" / "golden" / "*.summary.json")))
# The analysis names a case file may list (cases/README.md, "Analyses"): the section ids.
ANALYSES = {"propagate", "disturbance_torques", "actuator_sizing", "design_sso", "design_rgt", "design_frozen",
            "design_walker", "atomic_oxygen", "meteoroids", "debris", "impacts", "lifetime"}


def repeated(ids):
    return sorted({i for i in ids if ids.count(i) > 1})


def test_every_shipped_case_has_a_golden():
    cases = {p.stem for p in (SOURCE / "cases").glob("*.yaml")}
    assert cases and cases == {pathlib.Path(g).name[: -len(".summary.json")] for g in GOLDENS}


@pytest.mark.parametrize("golden", GOLDENS, ids=lambda g: pathlib.Path(g).name)
def test_golden_ids_are_snake_case_and_unique(golden):
    with open(golden, encoding="utf-8") as f:
        summary = json.load(f)
    for s in summary["sections"]:
        assert s["id"] in ANALYSES, s["title"]
        scalar_ids = [v["id"] for v in s["scalars"]]
        assert all(SNAKE.fullmatch(i) for i in scalar_ids), scalar_ids
        assert repeated(scalar_ids) == [], s["title"]
        for t in s["tables"]:
            column_ids = [c["id"] for c in t["columns"]]
            assert all(SNAKE.fullmatch(i) for i in column_ids), column_ids
            assert repeated(column_ids) == [], t["name"]


def test_docs_report_ids_lists_what_the_goldens_hold():
    r = subprocess.run([sys.executable, str(SOURCE / "scripts" / "report-ids-doc.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.parametrize("args, section_id, scalar_id", [
    (["frozen", "--altitude", "800 km", "--inclination", "98.6 deg"], "design_frozen", "frozen_eccentricity"),
    (["rgt", "--revolutions", "15", "--days", "1"], "design_rgt", "altitude"),  # "altitude (a - R)"
])
def test_the_design_command_writes_ids(args, section_id, scalar_id):
    r = subprocess.run([CLI, "design", "--json", *args], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    section = json.loads(r.stdout)["sections"][0]
    assert section["id"] == section_id
    assert scalar_id in [v["id"] for v in section["scalars"]]
