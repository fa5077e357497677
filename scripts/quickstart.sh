#!/usr/bin/env bash
# From a fresh machine to a finished run: installs the dependencies (the first time builds the
# OpenMP Trilinos, about 25 minutes), builds the OpenMP flavour, runs the default deck and
# plots its final density field.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMP_PROC_BIND=spread OMP_PLACES=threads OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
bash scripts/setup_deps.sh
bash scripts/build.sh openmp
./build/openmp/pbxshock inputs/default.xml
last=$(ls output/default/fields_*.h5 | tail -n 1)
/usr/bin/python3 scripts/plot_fields.py "$last" --field density
/usr/bin/python3 scripts/plot_fields.py "$last" --schlieren
