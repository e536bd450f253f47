#!/usr/bin/env bash
# The main job: set up, build, and run tbeam on the bundled default case.
# Prints a readable summary and writes CSVs and the paper's figures to out/uic60_paper/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
build/cli/tbeam summary cases/uic60_paper.toml --out out/uic60_paper
