#!/usr/bin/env python3
"""Compares a case run's report files with the committed golden ones (tests/golden/README.md).

    compare_summary.py --case NAME --output DIR --source-dir SRC [--golden-dir DIR] [--tolerances FILE]
    compare_summary.py --update --case NAME --output DIR --source-dir SRC [--golden-dir DIR]

DIR is the run's output folder (`satforge run CASE --out DIR --format all`): its summary.json and
one CSV per table. The golden of case NAME is <golden-dir>/NAME.summary.json and
<golden-dir>/NAME/<table>.csv. Structure is compared exactly (titles, sections, scalar names, units
and notes, table names, titles, files, columns and row counts, section and case notes, text values,
CSV headers and text cells, and the machine ids of sections, scalars and columns, a scalar's unique
in its section and a column's in its table); numbers within the tolerances of tolerances.json. Volatile text is
masked in both before comparing (and in the golden when it is written): the source folder (it
appears in case_file and in notes naming files) becomes "<source>", and the version in the case
note "satforge <version>, epoch ..." becomes "<version>".

--update writes the golden of NAME from DIR instead (masked, otherwise byte for byte the CLI's
files), replacing that case's golden CSVs; scripts/update-goldens.sh calls it for every case.

Exit status: 0 same within tolerances, 1 differences (each one printed: case, section, field,
golden value, new value, tolerance), 2 a usage error, a missing file or a bad tolerance file.
Python standard library only.
"""
import argparse
import csv
import fnmatch
import io
import json
import math
import os
import re
import shutil
import sys

SOURCE_MARK = "<source>"
#: Cells of one table column that fail are summarised after this many are printed.
SHOWN_CELLS = 3


class UsageError(Exception):
    """A missing file, a bad argument or a bad tolerance file (exit status 2)."""


# --- masking volatile text ------------------------------------------------------------------

def source_dirs(source_dir):
    """The spellings of the source folder to mask: as given and resolved, longest first."""
    dirs = {os.path.abspath(source_dir).rstrip("/"), os.path.realpath(source_dir).rstrip("/")}
    return sorted((d for d in dirs if d), key=len, reverse=True)


def mask_text(text, sources):
    """`text` with every spelling of the source folder replaced by <source>."""
    for d in sources:
        text = text.replace(d, SOURCE_MARK)
    return text


def mask_summary_text(text, sources):
    """summary.json text with the source folder and the version masked (text-level, so that a
    written golden is otherwise the CLI's file byte for byte)."""
    text = mask_text(text, sources)
    return re.sub(r'"satforge [^,"\s]+, epoch ', '"satforge <version>, epoch ', text)


# --- reading ---------------------------------------------------------------------------------

def read_text(path, what):
    try:
        with open(path, encoding="utf-8", newline="") as f:
            return f.read()
    except OSError as e:
        raise UsageError(f"cannot read {what} {path}: {e.strerror}") from None


def read_summary(path, sources, what):
    text = mask_summary_text(read_text(path, what), sources)
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise UsageError(f"{what} {path} is not JSON: {e}") from None


def read_csv(path, sources, what):
    return list(csv.reader(io.StringIO(mask_text(read_text(path, what), sources))))


# --- tolerances ------------------------------------------------------------------------------

class Tolerances:
    """tolerances.json: {"about", "default": {"rel", "abs"}, "rules": [{"case", "section", "field",
    "unit", "rel", "abs", "why"}]}. A number passes if |new - golden| <= max(abs, rel * scale).
    Every rule whose case, section and field globs (fnmatch; "*" if left out) and unit (if given)
    match applies in order over the default, a later one overriding an earlier one's rel or abs.
    A field is a scalar's id or name, or "<table>/<column id or name>"; abs is in the rule's unit, so a rule
    with abs must name its unit (a field whose unit changes is then not silently loosened)."""

    KEYS = {"case", "section", "field", "unit", "rel", "abs", "why"}

    def __init__(self, path):
        data = json.loads(read_text(path, "tolerance file")) if path else {}
        self.path = path or "<built-in>"
        default = data.get("default", {"rel": 1e-9, "abs": 0.0})
        self.default = {"rel": float(default.get("rel", 0.0)), "abs": float(default.get("abs", 0.0))}
        self.rules = data.get("rules", [])
        for i, rule in enumerate(self.rules):
            unknown = set(rule) - self.KEYS
            if unknown:
                raise UsageError(f"{self.path}: rules[{i}]: unknown keys {sorted(unknown)}: expected {sorted(self.KEYS)}")
            if "field" not in rule or not ("rel" in rule or "abs" in rule):
                raise UsageError(f"{self.path}: rules[{i}]: expected a 'field' and 'rel' and/or 'abs'")
            if "abs" in rule and "unit" not in rule:
                raise UsageError(f"{self.path}: rules[{i}] ({rule['field']}): 'abs' needs the 'unit' it is in")
            if not rule.get("why"):
                raise UsageError(f"{self.path}: rules[{i}] ({rule['field']}): expected a 'why'")

    def lookup(self, case, section, keys, unit):
        """The tolerance {"rel", "abs"} of a field named by any of `keys` (its id, its display name)."""
        tol = dict(self.default)
        for rule in self.rules:
            if ("unit" in rule and rule["unit"] != unit
                    or not fnmatch.fnmatchcase(case, rule.get("case", "*"))
                    or not fnmatch.fnmatchcase(section, rule.get("section", "*"))
                    or not any(fnmatch.fnmatchcase(k, rule["field"]) for k in keys)):
                continue
            tol.update({k: float(rule[k]) for k in ("rel", "abs") if k in rule})
        return tol


def describe(tol, scale, unit):
    allowed = max(tol["abs"], tol["rel"] * scale)
    return f"rel {tol['rel']:g}, abs {tol['abs']:g} (allowed {allowed:.3g}{' ' + unit if unit else ''})"


def deviation(golden, new, unit):
    """|new - golden|, angles in degrees wrapped into [0, 180] (359.9999999999998 vs 1e-13)."""
    d = abs(new - golden)
    if unit == "deg" and math.isfinite(d):
        d = abs((new - golden + 180.0) % 360.0 - 180.0)
    return d


def numbers_differ(golden, new, unit, tol, scale):
    if math.isnan(golden) or math.isnan(new):
        return not (math.isnan(golden) and math.isnan(new))
    if math.isinf(golden) or math.isinf(new):
        return golden != new
    return deviation(golden, new, unit) > max(tol["abs"], tol["rel"] * scale)


# --- comparing -------------------------------------------------------------------------------

def fmt(v):
    return json.dumps(v, ensure_ascii=False)


class Comparison:
    def __init__(self, case, tolerances):
        self.case = case
        self.tolerances = tolerances
        self.problems = []

    def fail(self, where, message):
        self.problems.append(f"{self.case}: {where}: {message}")

    def same(self, where, golden, new):
        """An exact comparison (structure, text): True if equal."""
        if golden != new:
            self.fail(where, f"golden {fmt(golden)}, new {fmt(new)} (compared exactly)")
            return False
        return True

    def same_names(self, where, golden, new):
        """Two lists of names compared exactly, with what is missing and added spelled out."""
        if golden == new:
            return True
        missing = [n for n in golden if n not in new]
        added = [n for n in new if n not in golden]
        detail = []
        if missing:
            detail.append(f"missing {fmt(missing)}")
        if added:
            detail.append(f"added {fmt(added)}")
        if not detail:
            detail.append("order or repetition changed")
        self.fail(where, f"golden {fmt(golden)}, new {fmt(new)}: {', '.join(detail)} (compared exactly)")
        return False

    def same_texts(self, where, golden, new):
        """Two lists of texts (notes) compared exactly, each differing one named by its index."""
        golden, new = golden or [], new or []
        if len(golden) != len(new):
            self.same_names(where, golden, new)
            return
        for i, (g, n) in enumerate(zip(golden, new)):
            self.same(f"{where} [{i}]", g, n)

    def value(self, where, section, keys, unit, golden, new):
        """A scalar value: numbers within the field's tolerance, text and null exactly."""
        numeric = (int, float)
        if isinstance(golden, numeric) and isinstance(new, numeric) and not isinstance(golden, bool):
            tol = self.tolerances.lookup(self.case, section, keys, unit)
            scale = max(abs(golden), abs(new))
            if numbers_differ(float(golden), float(new), unit, tol, scale):
                self.fail(where, f"golden {golden!r}, new {new!r} {unit}, |diff| "
                                 f"{deviation(golden, new, unit):.3g}: tolerance {describe(tol, scale, unit)}")
        else:
            self.same(where, golden, new)

    def unique_ids(self, where, entries):
        """The ids of a group (a section's scalars, a table's columns) are unique."""
        seen = {}
        for e in entries:
            if "id" in e:
                seen.setdefault(e["id"], []).append(e.get("name"))
        for i, names in seen.items():
            if len(names) > 1:
                self.fail(where, f"id {fmt(i)} is used by {fmt(names)} (ids must be unique)")

    def summary(self, golden, new):
        for key in sorted((set(golden) | set(new)) - {"sections", "notes"}):
            self.same(key, golden.get(key), new.get(key))
        gs, ns = golden.get("sections", []), new.get("sections", [])
        if self.same_names("section titles", [s["title"] for s in gs], [s["title"] for s in ns]):
            for i, (g, n) in enumerate(zip(gs, ns)):
                self.section(section_name(i, g), g["title"], g, n)
        self.same_texts("case notes", golden.get("notes"), new.get("notes"))

    def section(self, where, title, golden, new):
        for key in sorted((set(golden) | set(new)) - {"scalars", "tables", "notes"}):
            self.same(f"{where}: {key}", golden.get(key), new.get(key))
        gsc, nsc = golden.get("scalars", []), new.get("scalars", [])
        self.unique_ids(f"{where}: scalars", nsc)
        for t in new.get("tables", []):
            self.unique_ids(f"{where}: table '{t['name']}' columns", t.get("columns", []))
        if self.same_names(f"{where}: scalar names", [s["name"] for s in gsc], [s["name"] for s in nsc]):
            for g, n in zip(gsc, nsc):
                at = f"{where}: scalar '{g['name']}'"
                for key in sorted(set(g) | set(n)):
                    if key != "value":
                        self.same(f"{at} {key}", g.get(key), n.get(key))
                keys = [g["id"], g["name"]] if "id" in g else [g["name"]]
                self.value(f"{at} value", title, keys, g.get("unit", ""), g.get("value"), n.get("value"))
        gt, nt = golden.get("tables", []), new.get("tables", [])
        if self.same_names(f"{where}: table names", [t["name"] for t in gt], [t["name"] for t in nt]):
            for g, n in zip(gt, nt):
                for key in sorted(set(g) | set(n)):
                    self.same(f"{where}: table '{g['name']}' {key}", g.get(key), n.get(key))
        self.same_texts(f"{where}: notes", golden.get("notes"), new.get("notes"))

    def table_rows(self, where, section, table, ids, golden, new):
        """A table's CSV: the header and row count exactly, every cell (numbers within the column's
        tolerance relative to the largest magnitude in the golden column, text exactly). `ids` are
        the columns' ids from summary.json (tolerance rules may name a column by id or name)."""
        if not golden or not new:
            self.fail(where, f"golden has {len(golden)} lines, new {len(new)} (expected a header)")
            return
        if not self.same(f"{where}: header", golden[0], new[0]):
            return
        if not self.same(f"{where}: rows", len(golden) - 1, len(new) - 1):
            return
        header = golden[0]
        for c, column in enumerate(header):
            m = re.fullmatch(r"(.*) \[(.*)\]", column)
            name, unit = (m.group(1), m.group(2)) if m else (column, "")
            values = [to_number(row[c]) if c < len(row) else None for row in golden[1:]]
            scale = max((abs(v) for v in values if v is not None and math.isfinite(v)), default=0.0)
            keys = ([f"{table}/{ids[c]}"] if c < len(ids) and ids[c] else []) + [f"{table}/{name}"]
            tol = self.tolerances.lookup(self.case, section, keys, unit)
            failed = []
            worst = 0.0
            for r in range(1, len(golden)):
                g = golden[r][c] if c < len(golden[r]) else None
                n = new[r][c] if c < len(new[r]) else None
                gv, nv = values[r - 1], to_number(n) if n is not None else None
                if gv is not None and nv is not None:
                    if numbers_differ(gv, nv, unit, tol, max(scale, abs(nv) if math.isfinite(nv) else 0.0)):
                        failed.append((r, g, n))
                        if math.isfinite(gv) and math.isfinite(nv):
                            worst = max(worst, deviation(gv, nv, unit))
                elif g != n:
                    failed.append((r, g, n))
            for r, g, n in failed[:SHOWN_CELLS]:
                row_name = f"{header[0]} = {golden[r][0]}" if c > 0 else "first column"
                kind = f"tolerance {describe(tol, scale, unit)}" if values[r - 1] is not None else "compared exactly"
                self.fail(f"{where}: column '{column}' row {r} ({row_name})", f"golden {g}, new {n}: {kind}")
            if len(failed) > SHOWN_CELLS:
                self.fail(f"{where}: column '{column}'",
                          f"{len(failed) - SHOWN_CELLS} more rows differ of {len(golden) - 1} (largest |diff| {worst:.3g})")


def section_name(index, section):
    return f"section {index} '{section['title']}'"


def to_number(text):
    """A CSV cell as a number (None for text); to_chars writes nan, inf and -inf."""
    try:
        return float(text)
    except ValueError:
        return None


def golden_paths(golden_dir, case):
    return os.path.join(golden_dir, f"{case}.summary.json"), os.path.join(golden_dir, case)


def compare(case, output, golden_dir, sources, tolerances):
    """Every difference between the golden of `case` and the run in `output`, as lines."""
    summary_path, csv_dir = golden_paths(golden_dir, case)
    if not os.path.exists(summary_path):
        raise UsageError(f"{case}: no golden {summary_path}: run scripts/update-goldens.sh BUILD_DIR {case} "
                         "and commit it (tests/golden/README.md)")
    golden = read_summary(summary_path, sources, "golden")
    new = read_summary(os.path.join(output, "summary.json"), sources, "run output")
    cmp = Comparison(case, tolerances)
    cmp.summary(golden, new)
    for i, g in enumerate(golden.get("sections", [])):
        for t in g.get("tables", []):
            gpath = os.path.join(csv_dir, t["file"])
            npath = os.path.join(output, t["file"])
            if not os.path.exists(gpath):
                raise UsageError(f"{case}: no golden {gpath}: run scripts/update-goldens.sh BUILD_DIR {case}")
            if not os.path.exists(npath):
                cmp.fail(f"{section_name(i, g)}: table '{t['name']}'", f"the run wrote no {t['file']}")
                continue
            ids = [c.get("id") for c in t.get("columns", [])]
            cmp.table_rows(f"{section_name(i, g)}: table '{t['name']}' ({t['file']})", g["title"], t["name"], ids,
                           read_csv(gpath, sources, "golden"), read_csv(npath, sources, "run output"))
    return cmp.problems


def update(case, output, golden_dir, sources):
    """Writes the golden of `case` from the run in `output` (masked), replacing its CSVs."""
    summary_path, csv_dir = golden_paths(golden_dir, case)
    text = mask_summary_text(read_text(os.path.join(output, "summary.json"), "run output"), sources)
    summary = json.loads(text)
    files = [t["file"] for s in summary["sections"] for t in s["tables"]]
    os.makedirs(golden_dir, exist_ok=True)
    if os.path.isdir(csv_dir):
        shutil.rmtree(csv_dir)
    if files:
        os.makedirs(csv_dir)
    for name in files:
        with open(os.path.join(csv_dir, name), "w", encoding="utf-8", newline="") as f:
            f.write(mask_text(read_text(os.path.join(output, name), "run output"), sources))
    with open(summary_path, "w", encoding="utf-8", newline="") as f:
        f.write(text)
    return files


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--case", required=True, help="case name (the case file's name without .yaml)")
    p.add_argument("--output", required=True, help="the run's output folder (summary.json, <table>.csv)")
    p.add_argument("--source-dir", required=True, help="the source folder, masked as <source>")
    p.add_argument("--golden-dir", default=here, help="folder of the goldens (default: this script's)")
    p.add_argument("--tolerances", default=os.path.join(here, "tolerances.json"), help="tolerance file")
    p.add_argument("--update", action="store_true", help="write the golden from --output instead")
    args = p.parse_args(argv)
    sources = source_dirs(args.source_dir)
    try:
        if args.update:
            files = update(args.case, args.output, args.golden_dir, sources)
            print(f"{args.case}: golden summary.json and {len(files)} CSV files written to {args.golden_dir}")
            return 0
        problems = compare(args.case, args.output, args.golden_dir, sources, Tolerances(args.tolerances))
    except UsageError as e:
        print(f"compare_summary: error: {e}", file=sys.stderr)
        return 2
    for line in problems:
        print(line)
    if problems:
        print(f"{args.case}: {len(problems)} differences from the golden (tests/golden/README.md says how to "
              "update it after an intended change)")
        return 1
    print(f"{args.case}: same as the golden within tolerances")
    return 0


if __name__ == "__main__":
    sys.exit(main())
