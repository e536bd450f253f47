#!/usr/bin/env bash
# Builds the libFuzzer targets in the instrumented build (build-fuzz/,
# scripts/instrumented-build.sh) and runs each for SECONDS (default 20) under
# `ctest -L fuzz`. Extra arguments go to ctest.
# Long campaigns: TBEAM_FUZZ_SECONDS=600 bash scripts/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${TBEAM_FUZZ_SECONDS:-20}"
bash scripts/instrumented-build.sh fuzz_case fuzz_fe_results fuzz_calculix fuzz_range fuzz_sweep \
  -- -DTBEAM_FUZZ_SECONDS="$seconds"
ctest --test-dir build-fuzz -L fuzz --output-on-failure "$@"
