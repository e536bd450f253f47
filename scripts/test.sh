#!/usr/bin/env bash
# The test command: set up, build, and run the default CTest suite.
# Long studies carry their own labels and are excluded here (see README).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build -j"$(nproc)" --output-on-failure -LE "long"
