#!/usr/bin/env python3
"""How far a case's reported numbers move under a rounding-level change (tests/golden/README.md).

    measure_noise.py --cli BUILD/apps/satforge/satforge --source-dir SRC --case NAME [--runs 8]

Runs the case `runs` times with the orbit's size (the first `semi_major_axis:` or `altitude:` in km
under `orbit:`) multiplied by 1 + k * 1e-13 (k = 1..runs, a few hundred units in the last place,
the size of a change a refactor makes by summing in another order) and prints, for every number
of summary.json and of the CSV tables whose deviation from the committed golden exceeds 1e-10 of
its scale (the comparator's: |golden| for a scalar, the largest |golden| of the column for a table
cell, angles in deg wrapped), the largest absolute deviation in its unit and the largest relative
one, and any text that changed. These are the fields tolerances.json has to loosen; everything else
moves by about the perturbation and is held to the default. Python standard library only; the
case is run from a temporary copy (cases with relative file references are not supported).
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_summary as cs  # noqa: E402

REPORTED = 1e-10


def perturbed(text, factor):
    """The case text with the orbit's first size in km multiplied by `factor` (None if none)."""
    orbit = text.find("\norbit:")
    if orbit < 0:
        return None
    m = re.compile(r"((?:semi_major_axis|altitude):\s*)([0-9.eE+-]+)(\s*km)").search(text, orbit)
    if not m:
        return None
    value = repr(float(m.group(2)) * factor)
    return text[:m.start(2)] + value + text[m.end(2):]


class Spread:
    """The largest deviations seen per field."""

    def __init__(self):
        self.fields = {}  # key -> [max abs, max rel, unit]
        self.texts = set()

    def add(self, key, unit, golden, new, scale):
        if not (math.isfinite(golden) and math.isfinite(new)):
            if golden != new and not (math.isnan(golden) and math.isnan(new)):
                self.texts.add(f"{key}: {golden!r} -> {new!r}")
            return
        d = cs.deviation(golden, new, unit)
        rel = d / scale if scale > 0 else (math.inf if d > 0 else 0.0)
        entry = self.fields.setdefault(key, [0.0, 0.0, unit])
        entry[0] = max(entry[0], d)
        entry[1] = max(entry[1], rel)


def numeric(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def measure(spread, golden, new, golden_csv, new_csv):
    for gs, ns in zip(golden["sections"], new["sections"]):
        for g, n in zip(gs["scalars"], ns["scalars"]):
            key = f"{gs['title']} | {g['name']}"
            if numeric(g["value"]) and numeric(n["value"]):
                spread.add(key, g["unit"], float(g["value"]), float(n["value"]), abs(float(g["value"])))
            elif g["value"] != n["value"]:
                spread.texts.add(f"{key}: {g['value']!r} -> {n['value']!r}")
        if gs["notes"] != ns["notes"]:
            spread.texts.add(f"{gs['title']} | notes changed")
        for t in gs["tables"]:
            grows, nrows = golden_csv[t["file"]], new_csv[t["file"]]
            if len(grows) != len(nrows) or grows[0] != nrows[0]:
                spread.texts.add(f"{gs['title']} | {t['name']}: header or row count changed")
                continue
            for c, column in enumerate(grows[0]):
                m = re.fullmatch(r"(.*) \[(.*)\]", column)
                unit = m.group(2) if m else ""
                values = [cs.to_number(r[c]) for r in grows[1:]]
                scale = max((abs(v) for v in values if v is not None and math.isfinite(v)), default=0.0)
                for r in range(1, len(grows)):
                    gv, nv = values[r - 1], cs.to_number(nrows[r][c])
                    key = f"{gs['title']} | {t['name']}/{m.group(1) if m else column}"
                    if gv is not None and nv is not None:
                        spread.add(key, unit, gv, nv, scale)
                    elif grows[r][c] != nrows[r][c]:
                        spread.texts.add(f"{key}: text cell changed")
    if golden["notes"] != new["notes"]:
        spread.texts.add("case notes changed")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--cli", required=True)
    p.add_argument("--source-dir", required=True)
    p.add_argument("--case", required=True)
    p.add_argument("--runs", type=int, default=8)
    args = p.parse_args()
    src = os.path.abspath(args.source_dir)
    sources = cs.source_dirs(src)
    golden_dir = os.path.join(src, "tests", "golden")
    golden = cs.read_summary(os.path.join(golden_dir, f"{args.case}.summary.json"), sources, "golden")
    files = [t["file"] for s in golden["sections"] for t in s["tables"]]
    golden_csv = {f: cs.read_csv(os.path.join(golden_dir, args.case, f), sources, "golden") for f in files}
    with open(os.path.join(src, "cases", f"{args.case}.yaml"), encoding="utf-8") as f:
        text = f.read()
    spread = Spread()
    env = dict(os.environ, SATFORGE_DATA_DIR=os.path.join(src, "data"))
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(1, args.runs + 1):
            case_text = perturbed(text, 1.0 + k * 1e-13)
            if case_text is None:
                print(f"{args.case}: no orbit size (semi_major_axis or altitude in km) to perturb")
                return 2
            case_file = os.path.join(tmp, f"{args.case}.yaml")
            with open(case_file, "w", encoding="utf-8") as f:
                f.write(case_text)
            out = os.path.join(tmp, f"out{k}")
            subprocess.run([args.cli, "run", case_file, "--out", out, "--format", "all", "--force", "--quiet"],
                           check=True, env=env)
            new = cs.read_summary(os.path.join(out, "summary.json"), sources, "run")
            new_csv = {f: cs.read_csv(os.path.join(out, f), sources, "run") for f in files}
            measure(spread, golden, new, golden_csv, new_csv)
    print(f"{args.case}: {args.runs} runs, orbit size x (1 + k 1e-13); fields moving more than {REPORTED:g} "
          "of their scale (largest |diff| in the unit, largest relative):")
    for key, (d, rel, unit) in sorted(spread.fields.items()):
        if rel > REPORTED:
            print(f"  {key}: {d:.3g} {unit}  rel {rel:.3g}")
    for t in sorted(spread.texts):
        print(f"  text: {t}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
