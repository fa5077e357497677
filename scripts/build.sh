#!/usr/bin/env bash
# Configures and builds one flavour into build/<flavour>: openmp (default), serial, or
# sanitize (the Serial flavour with ASan + UBSan at -O1 -g, no benchmarks; docs/building.md).
# usage: scripts/build.sh [openmp|serial|sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
flavour=${1:-openmp}
extra=()
case "$flavour" in
  openmp) backend=OpenMP ;;
  serial) backend=Serial ;;
  sanitize) backend=Serial; extra=(-DPBX_SANITIZE=ON -DPBX_BUILD_PERF=OFF) ;;
  *) echo "build.sh: flavour must be openmp, serial or sanitize, not '$flavour'" >&2; exit 2 ;;
esac
mkdir -p build
prefix=${PBXSHOCK_DEPS:-/opt/pbxshock-deps}/trilinos-openmp
cmake -S . -B "build/$flavour" -DPBX_BACKEND="$backend" -DPBX_TRILINOS_PREFIX="$prefix" \
      -DCMAKE_BUILD_TYPE="${PBX_BUILD_TYPE:-Release}" "${extra[@]}" > "build/configure-$flavour.log" 2>&1 \
  || { cat "build/configure-$flavour.log" >&2; exit 1; }
cmake --build "build/$flavour" -j"${PBXSHOCK_JOBS:-2}"
