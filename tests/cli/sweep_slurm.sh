#!/usr/bin/env bash
# CTest `sweep_slurm` (label slurm): an emitted sweep run by a real single-node
# Slurm (scripts/slurm-local.sh) and collected gives the same table as the
# same sweep run locally (the timing columns aside).
set -euo pipefail
tbeam="${1:?tbeam executable}"
# slurmd runs jobs as their users, so the test's own Slurm needs root: skipped
# (CTest shows it as not run, never as passed) otherwise.
if [ "$(id -u)" -ne 0 ]; then echo "sweep_slurm: skipped, needs root"; exit 77; fi
work="$(mktemp -d /tmp/tbeam_slurm.XXXXXX)"
trap 'scripts/slurm-local.sh stop "$work/slurm" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
case=(cases/uic60_constant_load.toml --set fem.integrator=newmark --set fem.x1_min=-5
      --set fem.x1_max=5 --grid load.v=100,200,2000 --grid foundation.xi=0.1,0.3)
eval "$(scripts/slurm-local.sh start "$work/slurm")"
"$tbeam" sweep "${case[@]}" --emit "$work/emitted" >/dev/null
sbatch --wait --quiet "$work/emitted/sweep.sbatch"
"$tbeam" collect "$work/emitted" >/dev/null || true   # exit 3: two points are refused
"$tbeam" sweep "${case[@]}" --out "$work/local" >/dev/null 2>&1 || true
drop_wall() { python3 -c "
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
drop = {rows[0].index(c) for c in ('wall_seconds', 'fe_seconds')}
for r in rows: print(','.join(c for i, c in enumerate(r) if i not in drop))" "$1"; }
diff <(drop_wall "$work/local/results.csv") <(drop_wall "$work/emitted/results.csv")
grep -q '^5,bad_input' "$work/emitted/results.csv"
[ "$(grep -c '^[0-3],pass,0,' "$work/emitted/results.csv")" -eq 4 ] || {
  echo "expected points 0-3 to pass under Slurm" >&2; exit 1; }
n=$(ls "$work"/emitted/points/slurm-*.out | wc -l)
[ "$n" -eq 6 ] || { echo "expected 6 Slurm array tasks, found $n" >&2; exit 1; }
echo "sweep_slurm: Slurm and local tables agree"
