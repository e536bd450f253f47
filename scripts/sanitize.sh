#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer: builds
# tbeam and the `unit` test executables in the instrumented build
# (build-fuzz/, scripts/instrumented-build.sh: the libraries scripts/fuzz.sh
# compiled are reused) and runs `ctest -L unit` (the CLI tests spawn that
# build's tbeam: TBEAM_BINARY is the target's path) and one bundled case,
# `tbeam verify cases/uic60_paper.toml`.
# Every sanitizer report, also one from a tbeam that a test spawned and whose
# exit code the test accepted, is written under build-fuzz/sanitizer-logs/;
# any file there fails the run. Extra arguments go to both ctest calls.
# docs/development.md ("Formatting, sanitizers, fuzzing") gives scope and time.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${TBEAM_JOBS:-$(nproc)}"
bash scripts/instrumented-build.sh tbeam_unit_tests
# Left out, to bound the run: the unit tests that repeat whole FE
# verifications (each >= 30 s under the sanitizers; the shorter tests kept run
# the same code paths).
slow='GateIntegrity\.ThePrintedFormulationAsReferenceIsGatedAgainst'
slow+='|GateIntegrity\.ExternalHistoriesMustBeSteadyAtOmega|GateIntegrity\.ExternalHistoriesStrictAndBounded'
slow+='|GateIntegrity\.TheV600CaseSeparatesTheFormulationsAtARealisticShearCoefficient'
slow+='|GateIntegrity\.TheIndependentCheckIsBounded|Ida\.ConservesEnergyToItsTolerance'
slow+='|Sweep\.AnInterruptedSweepKeepsItsFinishedPointsAndResumes|Sweep\.GnuParallelRunsTheEmittedJobsToTheSameTable'
slow+='|Cli\.ThePlanLineNamesIntegratorBeamAndWhy'
logs="$PWD/build-fuzz/sanitizer-logs"
rm -rf "$logs" && mkdir -p "$logs"
# log_path is shared by both sanitizers (the last one set wins): one prefix.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:log_path=$logs/report"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$logs/report"
status=0
ctest --test-dir build-fuzz -j"$jobs" --output-on-failure -L unit -E "^($slow)\$" "$@" || status=1
ctest --test-dir build-fuzz --output-on-failure -R '^verify_uic60_paper$' "$@" || status=1
if compgen -G "$logs/*" >/dev/null; then
  echo "sanitize.sh: sanitizer reports:" >&2
  for f in "$logs"/*; do
    echo "== $f" >&2
    cat "$f" >&2
  done
  status=1
fi
exit "$status"
