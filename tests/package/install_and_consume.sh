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
# 4. neither the source nor the build directory's path is in the installed binary;
# 5. with PYTHON given (the module was built), the installed package imported
#    from PREFIX/<the interpreter's site-packages> by that interpreter, from
#    another directory: its Φ(0) is the installed `tbeam response`'s, to the bit.
#   install_and_consume.sh BUILD_DIR SOURCE_DIR [PYTHON]
set -euo pipefail
build=$(realpath "$1"); src=$(realpath "$2"); python=${3:-}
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
if [ -n "$python" ]; then
  site=$(ls -d "$prefix"/lib/python3*/site-packages 2>/dev/null | head -1)
  [ -f "$site/tbeam/__init__.py" ] || fail "the Python package is not installed under $prefix/lib/python3*/site-packages"
  py=$(PYTHONPATH=$site "$python" -c "
import sys, tbeam
assert tbeam.__file__.startswith(sys.argv[2]), tbeam.__file__
p = tbeam.response(tbeam.load_case(sys.argv[1]), [0.0])['Phi'][0]
print(f'{p.real!r},{p.imag!r}')" "$case" "$site") || fail "the installed Python package did not import or run"
  [ "$py" = "$phi" ] || fail "Phi(0): installed Python package $py, tbeam response $phi"
  phi="$phi (and the installed Python package's)"
fi
echo "install_and_consume: installed, found by find_package, Phi(0) = $phi as tbeam response, gate $verdict, verify from $PWD passed with its plots"
