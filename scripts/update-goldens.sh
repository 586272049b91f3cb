#!/usr/bin/env bash
# Regenerates the golden outputs of the shipped cases (tests/golden/README.md) with a build's CLI.
#
#   scripts/update-goldens.sh [BUILD_DIR] [CASE...]
#
# BUILD_DIR defaults to build (or $SATFORGE_BUILD_DIR); CASE is a case name (cases/<CASE>.yaml),
# every case in cases/ by default. For each case it runs
#   BUILD_DIR/apps/satforge/satforge run cases/<CASE>.yaml --out <temporary> --format all --force
# exactly as the ctest `case-run:<CASE>` does (SATFORGE_DATA_DIR=<source>/data), then writes
# tests/golden/<CASE>.summary.json and tests/golden/<CASE>/<table>.csv from that run with
# compare_summary.py --update (the source folder and the version masked, otherwise the CLI's files
# byte for byte). With every case, goldens of cases no longer in cases/ are removed.
#
# Run it only for an intended change of the output, from a build of the commit being changed, and
# commit the regenerated files with that change: `git diff tests/golden` is what a user will see.
set -euo pipefail
shopt -s nullglob
source_dir=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-${SATFORGE_BUILD_DIR:-build}}
[ $# -gt 0 ] && shift
build_dir=$(cd "$build_dir" && pwd)
cli="$build_dir/apps/satforge/satforge"
python=${PYTHON:-$(command -v python3)}
golden_dir="$source_dir/tests/golden"
if [ ! -x "$cli" ]; then
  echo "update-goldens: no CLI at $cli: build the satforge_cli target first" >&2
  exit 2
fi

cases=("$@")
if [ ${#cases[@]} -eq 0 ]; then
  for f in "$source_dir"/cases/*.yaml; do cases+=("$(basename "$f" .yaml)"); done
  for g in "$golden_dir"/*.summary.json; do
    name=$(basename "$g" .summary.json)
    if [ ! -f "$source_dir/cases/$name.yaml" ]; then
      echo "update-goldens: $name: no cases/$name.yaml, golden removed"
      rm -rf "$g" "${golden_dir:?}/$name"
    fi
  done
fi

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for name in "${cases[@]}"; do
  case_file="$source_dir/cases/$name.yaml"
  if [ ! -f "$case_file" ]; then
    echo "update-goldens: no case file $case_file" >&2
    exit 2
  fi
  SATFORGE_DATA_DIR="$source_dir/data" "$cli" run "$case_file" --out "$scratch/$name" --format all --force --quiet
  "$python" "$golden_dir/compare_summary.py" --update --case "$name" --output "$scratch/$name" \
    --source-dir "$source_dir" --golden-dir "$golden_dir"
done
