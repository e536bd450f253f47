#!/usr/bin/env bash
# The test command: set up, build, run the fuzz targets briefly, the unit
# tests under the sanitizers, then the default CTest suite. Long studies carry
# their own labels and are excluded here (docs/verification.md, "Tests").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/check-format.sh
bash scripts/build.sh
# The fuzz targets (clang, ASan + UBSan), each for a short bounded time from a
# fixed seed; long campaigns: TBEAM_FUZZ_SECONDS=600 bash scripts/fuzz.sh
TBEAM_FUZZ_SECONDS="${TBEAM_FUZZ_SECONDS:-15}" bash scripts/fuzz.sh
# The unit tests (with tbeam's CLI tests) and one bundled case under ASan +
# UBSan, in the instrumented build the fuzz targets were built in
# (build-fuzz/; docs/development.md, "Formatting, sanitizers, fuzzing").
bash scripts/sanitize.sh
ctest --test-dir build -j"$(nproc)" --output-on-failure -LE "long"
