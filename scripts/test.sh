#!/usr/bin/env bash
# Sets up the dependencies, builds both flavours (OpenMP and Serial) and runs the whole test
# suite of each through ctest: OpenMP tests with 2 threads, MPI tests with 2 ranks.
# This is the project's test command; .ci/run calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMP_PROC_BIND=spread OMP_PLACES=threads
bash scripts/setup_deps.sh
status=0
for flavour in openmp serial; do
  echo "=== $flavour flavour: build ==="
  bash scripts/build.sh "$flavour"
  echo "=== $flavour flavour: tests ==="
  (cd "build/$flavour" && ctest --output-on-failure --timeout 600) || status=1
done
exit $status
