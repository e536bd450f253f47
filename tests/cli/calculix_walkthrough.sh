#!/usr/bin/env bash
# The CalculiX walk-through of docs/external-codes.md ("CalculiX, step by
# step"), its commands taken from the page and run as written by bash, with
# `tbeam` on PATH and the source tree's cases beside them (CTest labels
# `external;long`: ~6 min of ccx). Expected: exit 0 (PASS), and the JUnit and
# JSON written. Skipped (77) without ccx.
set -euo pipefail
tbeam="$1"
src="$(cd "$(dirname "$0")/../.." && pwd)"
command -v ccx >/dev/null || { echo "ccx not installed (Debian calculix-ccx): skipped"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin"
ln -s "$(cd "$(dirname "$tbeam")" && pwd)/$(basename "$tbeam")" "$work/bin/tbeam"
ln -s "$src/cases" "$work/cases"
python3 "$src/tests/cli/walkthrough_script.py" "$src/docs/external-codes.md" > "$work/walkthrough.sh"
cat "$work/walkthrough.sh"
(cd "$work" && PATH="$work/bin:$PATH" bash -e walkthrough.sh)
python3 -c 'import json, sys; sys.exit(json.load(open(sys.argv[1]))["verdict"] != "pass")' \
  "$work/run/verify.json" || { echo "verify.json: the verdict is not pass"; exit 1; }
grep -q 'failures="0" errors="0"' "$work/run/junit.xml" || { cat "$work/run/junit.xml"; exit 1; }
