#!/usr/bin/env bash
# CalculiX end to end (CTest label `external`): `tbeam export calculix` writes
# the deck, ccx solves it, `tbeam verify --fe-results run.frd` judges it.
#   1. the CI job of docs/external-codes.md, its script entries run as written
#      (each a whole command; tbeam on PATH, in a copy of the source tree's
#      layout): the exported deck passes the gate (exit 0), and its JUnit
#      report parses (python3's xml.etree) with Phi passed and Psi, M, V
#      skipped; its .dat passes too, with the note that M and V are not read;
#   2. the deck with the foundation 3 % too stiff (fem.defect) fails (exit 1);
#   3. the deck split into two *STEPs at the start of sampling (ccx restarts its
#      integrator, the kick) is refused as not steady (exit 3), its JUnit an
#      error in every test case (none skipped: a run not judged is never fine);
#   4. the good run's .dat with NaN in a column tbeam does not use (vx) is
#      refused naming file:line and the column (exit 2);
#   5. the good run's .frd with one node taken out of every result block (the
#      block counts adjusted: a smaller, self-consistent file) is refused
#      against the deck's output set (exit 2).
# ~30 s of ccx each, the first two side by side. Skipped (77) without ccx.
set -euo pipefail
tbeam="$1"
src="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$src/../.." && pwd)"
case_file="$src/data/ccx_fast.toml"
command -v ccx >/dev/null || { echo "ccx not installed (Debian calculix-ccx): skipped"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The CI job's script entries, from the docs as written (the set-up entries,
# apt-get and cmake --install, left out: tbeam is put on PATH here).
job="$work/job"
mkdir -p "$job/bin"
ln -s "$root/tests" "$job/tests"
printf '#!/bin/sh\nexec "%s" "$@"\n' "$tbeam" > "$job/bin/tbeam"
chmod +x "$job/bin/tbeam"
python3 "$src/ci_job_script.py" "$root/docs/external-codes.md" > "$job/script.sh"
grep -q "tbeam verify" "$job/script.sh" || { cat "$job/script.sh"; echo "FAIL: no verify in the job"; exit 1; }

"$tbeam" export calculix "$case_file" "$work/defect" --no-section-forces \
  --set fem.defect=foundation_stiffness
"$tbeam" export calculix "$case_file" "$work/base" --no-section-forces  # the job's deck
mkdir "$work/restart"
cp "$work/base/beam.tbeam.json" "$work/restart/"
t_min="$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["t_min"])' \
  "$work/base/beam.tbeam.json")"
python3 "$src/calculix_restart.py" "$work/base/beam.inp" "$t_min" > "$work/restart/beam.inp"

run_job() {  # every entry must succeed: the verify entry's exit 0 is the pass
  (cd "$job" && PATH="$job/bin:$PATH" bash -euo pipefail script.sh > job.log 2>&1) ||
    { tail -30 "$job/job.log"; echo "FAIL: the documented CI job failed"; exit 1; }
}
run_ccx() { (cd "$1" && ccx -i beam > ccx.log 2>&1) || { tail -20 "$1/ccx.log"; exit 1; }; }
run_job & good=$!
run_ccx "$work/defect" & defect=$!
wait "$good"; wait "$defect"
ln -s "$job/run" "$work/good"
grep "RESULT" "$job/job.log"
run_ccx "$work/restart"

verify() {  # verify DIR EXPECTED_EXIT
  set +e
  "$tbeam" verify "$case_file" --fe-results "$1/beam.frd" --junit "$1/junit.xml" \
    --json "$1/verify.json" > "$1/verify.txt" 2> "$1/verify.err"
  local code=$?
  set -e
  cat "$1/verify.txt" "$1/verify.err"
  if [ "$code" -ne "$2" ]; then echo "FAIL: $1: exit $code, expected $2"; exit 1; fi
}
verify "$work/defect" 1
verify "$work/restart" 3
grep -q "not steady" "$work/restart/verify.err" || { echo "FAIL: restart not called unsteady"; exit 1; }

# The same run's .dat: U only, said.
"$tbeam" verify "$case_file" --fe-results "$work/good/beam.dat" > "$work/dat.txt"
grep -q "NOTE: M and V not read: a .dat holds U only" "$work/dat.txt" ||
  { cat "$work/dat.txt"; echo "FAIL: the .dat's table does not say M and V are not read"; exit 1; }

refused() {  # refused FILE PATTERN: verify exits 2 with a message matching PATTERN
  set +e
  "$tbeam" verify "$case_file" --fe-results "$1" > /dev/null 2> "$1.err"
  local code=$?
  set -e
  cat "$1.err"
  if [ "$code" -ne 2 ]; then echo "FAIL: $1: exit $code, expected 2"; exit 1; fi
  grep -q "$2" "$1.err" || { echo "FAIL: $1: the refusal does not say '$2'"; exit 1; }
}

mkdir "$work/nan"
cp -p "$work/good/beam.inp" "$work/good/beam.tbeam.json" "$work/nan/"
awk '!done && NF == 4 && $1 ~ /^[0-9]+$/ { $2 = "NaN"; done = 1 } 1' "$work/good/beam.dat" \
  > "$work/nan/beam.dat"
refused "$work/nan/beam.dat" "beam.dat:[0-9]*: column 2: 'NaN' is not a finite number"

mkdir "$work/less"
cp -p "$work/good/beam.inp" "$work/good/beam.tbeam.json" "$work/less/"
python3 - "$work/good/beam.frd" "$work/less/beam.frd" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
out, header, node = [], None, None
for line in lines:
    if line.startswith("  100C"):
        header = len(out)
    elif line.startswith(" -3"):
        header = None
    elif header is not None and line.startswith(" -1"):
        node = node or line[3:13]
        if line[3:13] == node:  # the first result node, out of every block
            h = out[header]
            out[header] = h[:24] + "%12d" % (int(h[24:36]) - 1) + h[36:]
            continue
    out.append(line)
open(sys.argv[2], "w").write("\n".join(out))
PY
refused "$work/less/beam.frd" "the output set of .*beam.inp's \*NODE FILE"

python3 - "$work" <<'PY'
import json, sys, xml.etree.ElementTree as ET
work = sys.argv[1]
def cases(d):
    root = ET.parse(f"{work}/{d}/junit.xml").getroot()
    suite = root.find("testsuite")
    return root, {c.get("name"): c for c in suite.findall("testcase")}
root, good = cases("good")
assert root.get("tests") == "4" and root.get("failures") == "0", root.attrib
assert set(good) == {"Phi", "Psi", "M", "V"}, good.keys()
assert good["Phi"].find("failure") is None and good["Phi"].find("error") is None
for q in ("Psi", "M", "V"):
    assert good[q].find("skipped") is not None, q
root, bad = cases("defect")
assert root.get("failures") == "1" and bad["Phi"].find("failure") is not None
assert "Phi failed the gate" in bad["Phi"].find("failure").get("message")
root, restart = cases("restart")
assert all(restart[q].find("error") is not None for q in restart), restart.keys()
assert root.get("errors") == "4" and root.get("skipped") == "0", root.attrib
v = json.load(open(f"{work}/good/verify.json"))
assert v["verdict"] == "pass" and v["fem"]["format"] == "calculix", v["fem"]
assert v["fem"]["steady"]["drift"]["Phi"] < 1e-3
print("junit and json: ok")
PY
echo "calculix end to end: ok"
