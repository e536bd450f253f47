#!/usr/bin/env bash
# Writes what tbeam prints and writes for every bundled case into DIR, with the
# wall-clock figures (the only fields that differ run to run) blanked, so that
# two builds can be compared with `diff -r`:
#   scripts/outputs-snapshot.sh DIR [TBEAM]      (TBEAM defaults to build/cli/tbeam)
# Per case: summary, response, `fem` (CSV + JSON), `verify` (table, JSON, the
# report's Markdown and CSV) and the CalculiX deck with its run information;
# once: `keys --markdown`, `figures` (CSV) and a three-run `converge` (run and --emit). A refactor that claims identical outputs shows
# `diff -r` of two snapshots empty.
set -uo pipefail
# The off-terminal progress line appears after 10 s of a run: timing, not output.
export TBEAM_PROGRESS=0
out=${1:?usage: outputs-snapshot.sh DIR [TBEAM]}
root="$(cd "$(dirname "$0")/.." && pwd)"
tbeam=$(realpath "${2:-$root/build/cli/tbeam}")
mkdir -p "$out"
out=$(realpath "$out")
cd "$root"
# Wall times are the run-to-run fields.
blank() { sed -E -e 's/("wall_seconds": *)[-0-9.eE+]+/\1T/g' \
                 -e 's/, [0-9.e+-]+ s(\)|$)/, T\1/g' "$@"; }
"$tbeam" keys --markdown >"$out/keys.md" 2>&1; echo "rc=$?" >>"$out/keys.md"
"$tbeam" figures --out "$out/figures" --no-plots >"$out/figures.txt" 2>&1; echo "rc=$?" >>"$out/figures.txt"
"$tbeam" converge cases/uic60_exact.toml --h 0.32,0.16,0.08 --json "$out/converge.raw.json" \
  --csv "$out/converge.csv" >"$out/converge.txt" 2>&1; echo "rc=$?" >>"$out/converge.txt"
"$tbeam" converge cases/uic60_exact.toml --h 0.32,0.16,0.08 --emit "$out/emit" >"$out/emit.txt" 2>&1
echo "rc=$?" >>"$out/emit.txt"
blank "$out/converge.raw.json" >"$out/converge.json" && rm "$out/converge.raw.json"
# converge's last column is the run's wall time
awk '$1 ~ /^[0-9.]+$/ && (NF == 7 || NF == 12) { $NF = "T" } { print }' "$out/converge.txt" >"$out/c.tmp" &&
  mv "$out/c.tmp" "$out/converge.txt"
sed -E -i '2,$ s/,[0-9.e+-]+$/,T/' "$out/converge.csv"
for c in ${CASES:-cases/*.toml}; do
  n=$(basename "$c" .toml); d="$out/$n"; mkdir -p "$d"
  "$tbeam" summary "$c" >"$d/summary.txt" 2>&1; echo "rc=$?" >>"$d/summary.txt"
  "$tbeam" response "$c" >"$d/response.csv" 2>&1; echo "rc=$?" >>"$d/response.csv"
  "$tbeam" fem "$c" --csv "$d/fem.csv" --json "$d/fem.raw.json" >"$d/fem.txt" 2>&1; echo "rc=$?" >>"$d/fem.txt"
  "$tbeam" verify "$c" --json "$d/verify.raw.json" --out "$d/report" >"$d/verify.raw.txt" 2>&1; echo "rc=$?" >>"$d/verify.raw.txt"
  "$tbeam" export calculix "$c" "$d/ccx" >"$d/export.txt" 2>&1; echo "rc=$?" >>"$d/export.txt"
  for f in "$d"/*.raw.*; do [ -f "$f" ] && blank "$f" >"${f/.raw/}" && rm "$f"; done
  blank -i "$d/fem.txt"
  rm -f "$d"/report/*.png
  for f in "$d"/report/*; do [ -f "$f" ] && blank -i "$f"; done
done
