#!/usr/bin/env bash
# The main job: set up, build, and cross-validate the bundled default case:
# the FE model (IDA + KLU) against the closed form, with a pass/fail table, and
# a report (Markdown, CSV, PNG) in out/uic60_paper/. Exit 0 = all quantities pass.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
build/cli/tbeam verify cases/uic60_paper.toml --out out/uic60_paper
