#!/usr/bin/env bash
# tbeam installed and used from outside its trees (cmake/install.cmake):
#   install_and_consume.sh BUILD_DIR SOURCE_DIR
# 1. `cmake --install BUILD_DIR` into a fresh prefix;
# 2. the consumer project (tests/package/consumer) configured with only that
#    prefix, find_package(tbeam REQUIRED), built and run on the installed
#    paper case: its Φ(0) must equal, to the bit, what the installed `tbeam
#    response` writes, and the gate must pass its history;
# 3. from another directory, the installed `tbeam verify` of the paper case with
#    a report: exit 0, report.md and its PNG written (the plot scripts found
#    beside bin/, not in the source tree);
# 4. neither the source nor the build directory's path is in the installed binary.
set -euo pipefail
build=$(realpath "$1"); src=$(realpath "$2")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "install_and_consume: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || fail "cmake --install failed"
cmake -S "$src/tests/package/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "find_package(tbeam) failed"; }
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "the consumer did not build"; }

mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere"
case=$prefix/share/tbeam/cases/uic60_paper.toml
[ -f "$case" ] || fail "the bundled cases are not installed"
out=$("$tmp/consumer/consumer" "$case") || fail "the consumer's gate did not pass: $out"
phi=$(echo "$out" | sed -n 1p); verdict=$(echo "$out" | sed -n 2p)
[ "$verdict" = pass ] || fail "consumer verdict '$verdict'"
row=$("$prefix/bin/tbeam" response "$case" --x1 0:0:1 | sed -n 2p)
[ "$(echo "$row" | cut -d, -f2,3)" = "$phi" ] || fail "Phi(0): consumer $phi, tbeam response $row"

"$prefix/bin/tbeam" verify "$case" --out report >verify.log 2>&1 || { cat verify.log; fail "installed tbeam verify did not pass"; }
[ -s report/report.md ] || fail "no report.md"
ls report/*.png >/dev/null 2>&1 || { cat verify.log; fail "no PNG in the report: the plot scripts were not found"; }

for dir in "$src" "$build"; do
  ! grep -q -a -F "$dir/" "$prefix/bin/tbeam" || fail "the installed tbeam holds the path $dir"
done
echo "install_and_consume: installed, found by find_package, Phi(0) = $phi as tbeam response, gate $verdict, verify from $PWD passed with its plots"
