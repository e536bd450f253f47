#!/usr/bin/env bash
# A first-order defect in a CalculiX deck that the tolerance misses and the
# order catches (CTest labels `external;long`, outside the default run): a dt
# family at h = 0.1 m of the CI case with each increment given the load of the
# one before (fem.defect = load_one_step_late), solved by ccx; every run passes
# `verify` and `converge --study` fails the formal order 2 (exit 1;
# docs/external-codes.md, "Verify the order of your code"). Skipped (77)
# without ccx.
set -euo pipefail
tbeam="$1"
src="$(cd "$(dirname "$0")" && pwd)"
case_file="$src/data/ccx_fast.toml"
command -v ccx >/dev/null || { echo "ccx not installed (Debian calculix-ccx): skipped"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
sets=(--set fem.h=0.1 --set 'fem.integrator="newmark"')
"$tbeam" export calculix "$case_file" "$work/fam" --dt 1e-4,5e-5,2.5e-5 --no-section-forces \
  "${sets[@]}" --set 'fem.defect="load_one_step_late"'
for d in "$work"/fam/run_*/; do
  (cd "$d" && ccx -i beam > ccx.log 2>&1) || { tail -20 "$d/ccx.log"; exit 1; }
  "$tbeam" verify "$case_file" "${sets[@]}" --fe-results "$d/beam.frd" \
    || { echo "FAIL: $d does not pass verify on its own"; exit 1; }
done
set +e
"$tbeam" converge "$case_file" "${sets[@]}" --study "$work/fam" --formal-order Phi=2
code=$?
set -e
[ "$code" -eq 1 ] || { echo "FAIL: the order study exits $code, expected 1 (an order lost)"; exit 1; }
