#!/usr/bin/env bash
# The one instrumented build, build-fuzz/: clang, every target with
# AddressSanitizer + UndefinedBehaviorSanitizer (TBEAM_SANITIZE: -O1 on the
# numerics, -O0 on parsing, reports and tests; cmake/warnings.cmake) and
# libFuzzer coverage (TBEAM_FUZZ). scripts/fuzz.sh builds the fuzz targets in
# it, scripts/sanitize.sh the tests, on the same compiled libraries.
# Usage: instrumented-build.sh TARGET... [-- CMAKE_ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
targets=()
while (($#)) && [ "$1" != "--" ]; do targets+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBEAM_FUZZ=ON \
  -DTBEAM_SANITIZE=ON "$@" >/dev/null
cmake --build build-fuzz -j"${TBEAM_JOBS:-$(nproc)}" --target "${targets[@]}"
