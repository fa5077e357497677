#!/usr/bin/env bash
# Runs the benchmark suite in every configuration RESULTS.md reports and writes one JSON file
# per configuration under perf/results/: Serial flavour, OpenMP with 1 and 2 threads, and the
# whole pbxshock run of inputs/perf/riemann2d_config3.xml on 2 MPI ranks.
# Medians of --benchmark_repetitions runs; the machine is a shared VM whose speed drifts by up
# to ~25 % between minutes, so configurations are run in alternation, three rounds each.
# usage: perf/run_benchmarks.sh   (after scripts/build.sh openmp and scripts/build.sh serial)
set -euo pipefail
cd "$(dirname "$0")/.."
out=perf/results
mkdir -p "$out"
export OMP_PROC_BIND=spread OMP_PLACES=threads
args=(--benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_min_time=0.3)
for round in 1 2 3; do
  OMP_NUM_THREADS=1 build/serial/perf/pbxshock_bench "${args[@]}" --benchmark_out="$out/serial_round$round.json" > /dev/null
  OMP_NUM_THREADS=1 build/openmp/perf/pbxshock_bench "${args[@]}" --benchmark_out="$out/openmp1_round$round.json" > /dev/null
  OMP_NUM_THREADS=2 build/openmp/perf/pbxshock_bench "${args[@]}" --benchmark_out="$out/openmp2_round$round.json" > /dev/null
done
# Whole runs of the perf deck: 1 rank x 2 threads, and 2 ranks x 1 thread.
run_deck() {
  local tag=$1; shift
  "$@" inputs/perf/riemann2d_config3.xml | tee "$out/run_$tag.log" | grep -E "reached|cells in"
}
OMP_NUM_THREADS=2 run_deck openmp2 build/openmp/pbxshock
OMP_NUM_THREADS=1 run_deck mpi2 mpirun --allow-run-as-root -np 2 -x OMP_NUM_THREADS -x OMP_PROC_BIND=false build/openmp/pbxshock
/usr/bin/python3 perf/summarize.py "$out"
