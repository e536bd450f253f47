#!/usr/bin/env bash
# A train in CalculiX (CTest label `external`; docs/external-codes.md, "A
# train"): `tbeam export calculix` of a two-axle bogie (each node's amplitude
# the sum over the axles), ccx, `tbeam verify` of the bogie case: exit 0; the
# same deck with its last axle left out (fem.defect = "train_load_dropped")
# judged against the bogie: exit 1; the bogie's deck judged against the single
# load: refused as another case's results (its run information records the
# train), exit 2. ~20 s of ccx each, side by side. Skipped (77) without ccx.
set -euo pipefail
tbeam="$1"
src="$(cd "$(dirname "$0")" && pwd)"
case_file="$src/data/ccx_fast.toml"
command -v ccx >/dev/null || { echo "ccx not installed (Debian calculix-ccx): skipped"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
train=(--set 'load.offsets=[0, -2.5]')
"$tbeam" export calculix "$case_file" "$work/bogie" --no-section-forces "${train[@]}" >/dev/null
"$tbeam" export calculix "$case_file" "$work/dropped" --no-section-forces "${train[@]}" \
  --set fem.defect=train_load_dropped >/dev/null
run_ccx() { (cd "$1" && ccx -i beam > ccx.log 2>&1) || { tail -20 "$1/ccx.log"; exit 1; }; }
run_ccx "$work/bogie" & a=$!
run_ccx "$work/dropped" & b=$!
wait "$a"; wait "$b"
verify() {  # verify DIR EXPECTED_EXIT [--set ...]
  local dir="$1" expected="$2"; shift 2
  set +e
  "$tbeam" verify "$case_file" "$@" --fe-results "$dir/beam.frd" > "$dir/verify.log" 2>&1
  local code=$?
  set -e
  grep "RESULT" "$dir/verify.log" || true
  [ "$code" -eq "$expected" ] || { cat "$dir/verify.log"; echo "FAIL: $dir exit $code, expected $expected"; exit 1; }
}
verify "$work/bogie" 0 "${train[@]}"
grep -q "away = beyond each of the 2 loads" "$work/bogie/verify.log" ||
  { echo "FAIL: the away window is not around both loads"; exit 1; }
verify "$work/dropped" 1 "${train[@]}"
verify "$work/bogie" 2  # the bogie's results against one load: another case's, refused
grep -q "another train" "$work/bogie/verify.log" || { cat "$work/bogie/verify.log"; echo "FAIL: not refused as another train"; exit 1; }
echo "calculix_train: the bogie's deck passes, with an axle dropped it fails, against one load it is refused"
