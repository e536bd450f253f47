#!/usr/bin/env bash
# Builds the libFuzzer targets with clang + ASan/UBSan in build-fuzz/ and runs
# each for SECONDS (default 20) under `ctest -L fuzz`. Extra arguments go to ctest.
# Long campaigns: TBEAM_FUZZ_SECONDS=600 bash scripts/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${TBEAM_FUZZ_SECONDS:-20}"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBEAM_FUZZ=ON \
  -DTBEAM_FUZZ_SECONDS="$seconds" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_case fuzz_fe_results fuzz_calculix fuzz_range fuzz_sweep
ctest --test-dir build-fuzz -L fuzz --output-on-failure "$@"
