#!/usr/bin/env bash
# Installs everything pbxshock needs on a fresh Debian 12 machine:
#  - Debian packages (compilers, MPI, HDF5, GoogleTest, Google Benchmark, Python plotting,
#    the Serial-only binary Trilinos used by the "serial" and "sanitize" build flavours, and
#    clang with its libFuzzer runtime for the deck fuzzer, and ParaView's Python module, with
#    which ctest checks that ParaView opens the XDMF sidecars);
#  - an OpenMP+Serial Trilinos subset (Kokkos, KokkosKernels, Teuchos, Tpetra) built from
#    Debian's own bookworm source package into a cache prefix, reused when present.
# Why build from source: Debian's binary Kokkos has only the Serial backend.
# Usage: scripts/setup_deps.sh            (prefix: $PBXSHOCK_DEPS, default /opt/pbxshock-deps)
set -euo pipefail

PREFIX_ROOT=${PBXSHOCK_DEPS:-/opt/pbxshock-deps}
TRILINOS_PREFIX="$PREFIX_ROOT/trilinos-openmp"
STAMP="$TRILINOS_PREFIX/.pbxshock-complete"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

log() { printf '[setup_deps] %s\n' "$*"; }

PKGS=(build-essential cmake dpkg-dev
      libopenmpi-dev openmpi-bin libhdf5-openmpi-dev
      libtrilinos-kokkos-dev libtrilinos-teuchos-dev libtrilinos-tpetra-dev
      libtrilinos-epetra-dev libtrilinos-kokkos-kernels-dev
      libgtest-dev libbenchmark-dev
      clang libclang-rt-14-dev
      python3-numpy python3-matplotlib python3-h5py
      python3-paraview)

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  log "Debian packages already installed"
fi

if [ -f "$STAMP" ]; then
  log "OpenMP Trilinos found in $TRILINOS_PREFIX (cached)"
  exit 0
fi

log "building OpenMP Trilinos into $TRILINOS_PREFIX (about 25 minutes on 2 cores)"
WORK="$PREFIX_ROOT/build"
$SUDO mkdir -p "$WORK" "$TRILINOS_PREFIX"
$SUDO chown "$(id -u):$(id -g)" "$WORK" "$TRILINOS_PREFIX"
cd "$WORK"

if [ ! -d trilinos-13.2.0 ]; then
  # A private sources list so the system's apt configuration is left untouched.
  mirror=$( { sed -n 's/^URIs:[[:space:]]*\([^ ]*\).*/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null;
              sed -n 's/^deb[[:space:]]\+\(\[[^]]*\][[:space:]]\+\)\?\([^ ]*\).*/\2/p' /etc/apt/sources.list 2>/dev/null; } \
            | grep -v security | head -n1 || true)
  [ -n "$mirror" ] || { echo "setup_deps: cannot find the Debian mirror in /etc/apt" >&2; exit 1; }
  mkdir -p apt/lists/partial
  echo "deb-src $mirror bookworm main" > apt/sources.list
  APTOPT=(-o Dir::Etc::SourceList="$WORK/apt/sources.list" -o Dir::Etc::SourceParts=- -o Dir::State::Lists="$WORK/apt/lists")
  apt-get "${APTOPT[@]}" update -qq
  apt-get "${APTOPT[@]}" source --download-only trilinos=13.2.0-4
  dpkg-source --no-check -x trilinos_13.2.0-4.dsc trilinos-13.2.0 >/dev/null
fi

mkdir -p build-openmp && cd build-openmp
cmake ../trilinos-13.2.0 \
  -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON -DCMAKE_INSTALL_PREFIX="$TRILINOS_PREFIX" \
  -DTrilinos_ENABLE_ALL_PACKAGES=OFF -DTrilinos_ENABLE_ALL_OPTIONAL_PACKAGES=OFF \
  -DTrilinos_ENABLE_Kokkos=ON -DTrilinos_ENABLE_Teuchos=ON -DTrilinos_ENABLE_Tpetra=ON \
  -DTrilinos_ENABLE_OpenMP=ON -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=ON \
  -DTPL_ENABLE_MPI=ON -DTrilinos_ENABLE_TESTS=OFF -DTrilinos_ENABLE_EXAMPLES=OFF \
  -DTrilinos_ENABLE_Fortran=OFF -DTrilinos_ENABLE_Epetra=OFF -DTrilinos_ENABLE_TpetraTSQR=OFF \
  -DTpetra_INST_SERIAL=ON -DTpetra_INST_OPENMP=ON \
  -DTpetra_INST_COMPLEX_DOUBLE=OFF -DTpetra_INST_COMPLEX_FLOAT=OFF -DTpetra_INST_FLOAT=OFF \
  -DTpetra_INST_INT_INT=ON -DTpetra_INST_INT_LONG_LONG=OFF > configure.log 2>&1 \
  || { tail -40 configure.log >&2; exit 1; }
make -j"${PBXSHOCK_JOBS:-2}" > make.log 2>&1 || { tail -60 make.log >&2; exit 1; }
make install > install.log 2>&1
touch "$STAMP"
cd "$PREFIX_ROOT" && rm -rf "$WORK"
log "OpenMP Trilinos installed in $TRILINOS_PREFIX"
