#!/usr/bin/env bash
# CalculiX's observed order in h, end to end (CTest labels `external;long`:
# ~30 min of ccx, not in the default run): `tbeam export calculix --h` writes
# a deck family of the CI case, ccx solves each, `tbeam converge --study`
# judges the order against B31's formal 2 (docs/external-codes.md, "Verify the
# order of your code"). Expected: exit 0, Φ's observed order within the band.
# Skipped (77) without ccx.
set -euo pipefail
tbeam="$1"
src="$(cd "$(dirname "$0")" && pwd)"
case_file="$src/data/ccx_fast.toml"
command -v ccx >/dev/null || { echo "ccx not installed (Debian calculix-ccx): skipped"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$tbeam" export calculix "$case_file" "$work/fam" --h 0.2,0.1,0.05 --no-section-forces
for d in "$work"/fam/run_*/; do
  (cd "$d" && ccx -i beam > ccx.log 2>&1) || { tail -20 "$d/ccx.log"; exit 1; }
done
"$tbeam" converge "$case_file" --study "$work/fam" --formal-order Phi=2 --junit "$work/order.xml"
grep -q 'failures="0" errors="0"' "$work/order.xml" || { cat "$work/order.xml"; exit 1; }
