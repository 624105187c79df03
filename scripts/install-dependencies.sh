#!/usr/bin/env bash
# Installs the Debian 12 packages meshblend needs, skipping those already present.
# Idempotent: a second run installs nothing. Must run as root (or with sudo).
set -euo pipefail

packages=(
  cmake g++ make
  libdeal.ii-dev          # deal.II 9.4.1 with Trilinos, MPI, p4est, gmsh API
  libeigen3-dev           # small dense moment-matrix algebra
  libopenblas0-serial     # an optimised BLAS for MUMPS (Debian's default is the
                          # reference BLAS: 3.5x slower factorisations); serial,
                          # so that MPI ranks and ctest -j2 do not oversubscribe
  gmsh libgmsh-dev        # .geo -> .msh during the build
  libgtest-dev            # unit tests
  gnuplot-nox             # PNG plots written by the examples
  openmpi-bin             # mpirun for the mpi tests
  valgrind                # callgrind instruction counts (benchmark-smoke)
  clang-format-14         # the unit.format test and scripts/indent.sh
  python3                 # the reference-output comparison (tests/reference)
  time                    # GNU time: peak memory per rank (benchmark-smoke)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "meshblend: all required packages are installed."
  exit 0
fi

echo "meshblend: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
