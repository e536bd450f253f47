#!/usr/bin/env bash
# The CI set detects what its sensitivity says it detects (CTest labels
# `verification;long`, ~4 min): for each case of cases/ci_*.toml, tbeam's own
# FE passes `verify` (exit 0), and for every input the case's closed-form
# sensitivity calls detectable (verify's JSON, compare/sensitivity.hpp), the
# FE run with that input 3 % wrong (fem.defect_input) fails it (exit 1).
# Prints the table of docs/verification.md, "A CI set that detects every
# input": case, input, the closed form's predicted change, the FE's error.
set -euo pipefail
tbeam="$1"
cases="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
tested=""
printf '%-16s %-6s %10s %10s  %s\n' case input predicted measured result
for case_file in "$cases"/ci_*.toml; do
  stem="$(basename "$case_file" .toml)"
  rc=0
  "$tbeam" verify "$case_file" --json "$work/base.json" >/dev/null 2>"$work/err" || rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "$stem: the correct FE run exits $rc, not 0"; cat "$work/err"; status=1; continue
  fi
  # the inputs the closed form says this case detects (non-zero, detectable)
  inputs="$(python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))["sensitivity"]["inputs"]
print("\n".join(n for n, i in s.items() if i["detectable"] and not i["zero"]))' "$work/base.json")"
  while IFS= read -r input; do
    tested="$tested$input"$'\n'
    rc=0
    "$tbeam" verify "$case_file" --set "fem.defect_input=\"$input\"" --json "$work/wrong.json" \
      >/dev/null 2>"$work/err" || rc=$?
    row="$(python3 -c '
import json, sys
base, wrong, name = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
gated = [q for q in ("Phi", "Psi", "M", "V") if q in wrong["quantities"]]
pred = max(base["sensitivity"]["inputs"][name]["at_factor"][q] for q in gated)
meas = max(wrong["quantities"][q]["away"]["rel_max"] for q in gated)
print("%.3g %.3g" % (pred, meas))' "$work/base.json" "$work/wrong.json" "$input" 2>/dev/null || echo "- -")"
    verdict=FAIL-caught
    if [ "$rc" -ne 1 ]; then verdict="NOT CAUGHT (exit $rc)"; status=1; fi
    printf '%-16s %-6s %10s %10s  %s\n' "$stem" "$input" ${row} "$verdict"
  done <<<"$inputs"
done
# the set's claim: every physical input is among those tested (and caught)
for input in m J EI "k'AG" k_s c_d N F0 M0 v omega; do
  grep -qxF "$input" <<<"$tested" || { echo "no case of the set detects $input"; status=1; }
done
exit "$status"
