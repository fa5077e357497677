#!/usr/bin/env bash
# Sets up the dependencies, builds the three flavours (OpenMP, Serial, and sanitize: Serial
# with ASan + UBSan) and runs the whole test suite of each through ctest: OpenMP tests with 2
# threads, MPI tests with 2 ranks. Then the deck fuzzer replays its seed corpus and fuzzes for
# 60 s (fuzz/run_fuzz.sh). This is the project's test command; .ci/run calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMP_PROC_BIND=spread OMP_PLACES=threads
# Elapsed wall time of each phase, so a CI log shows where its time goes (docs/building.md).
phase_start=$SECONDS
phase_done() { echo "=== $1: $((SECONDS - phase_start)) s (total $SECONDS s) ==="; phase_start=$SECONDS; }
bash scripts/setup_deps.sh
phase_done "dependencies"
status=0
for flavour in openmp serial sanitize; do
  echo "=== $flavour flavour: build ==="
  bash scripts/build.sh "$flavour"
  phase_done "$flavour build"
  echo "=== $flavour flavour: tests ==="
  # Under ASan the tests run several times slower (docs/building.md): a longer default limit.
  timeout=600
  [ "$flavour" = sanitize ] && timeout=900
  # OpenMP tests use both cores (2 threads); Serial and sanitize tests are single-threaded,
  # so two run at once. Tests of 2 ranks are marked PROCESSORS 2 and run alone.
  jobs=2
  [ "$flavour" = openmp ] && jobs=1
  (cd "build/$flavour" && ctest --output-on-failure --timeout "$timeout" -j "$jobs") || status=1
  phase_done "$flavour tests"
done
echo "=== deck fuzzer: seed corpus and 60 s of fuzzing ==="
if bash fuzz/run_fuzz.sh 60; then
  echo "=== deck fuzzer: PASS ==="
else
  echo "=== deck fuzzer: FAIL (crash inputs in build/fuzz/crashes/) ==="
  status=1
fi
phase_done "fuzzer"
exit $status
