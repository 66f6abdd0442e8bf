#!/usr/bin/env bash
# Install every Debian 12 package HyGear needs to build, test and post-process.
# Idempotent: packages already present are left alone. Run as root (or with sudo).
#   HYGEAR_WITH_PETSC=0 scripts/install-deps.sh   skips PETSc, SLEPc and OpenMPI (the
#                                                 build then uses SuiteSparse only)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  ninja-build            # build tool: overlaps the libraries' compiles (scripts/build.sh)
  libeigen3-dev          # dense and sparse linear algebra
  libsuitesparse-dev     # CHOLMOD, UMFPACK, KLU
  libspectra-dev         # sparse shift-invert eigen solver (header-only)
  libvtk9-dev            # VTK XML output for ParaView
  libyaml-cpp-dev        # case files
  libcli11-dev           # command line
  nlohmann-json3-dev     # summary.json
  catch2                 # unit tests (Catch2 v2)
  clang-format           # style check in scripts/test.sh
  clang libclang-rt-14-dev   # libFuzzer harness of the case reader (scripts/fuzz.sh)
  python3 python3-numpy python3-matplotlib   # postprocess/ figures
  python3-yaml           # postprocess/ring_study.py (writes case variants as YAML)
  python3-scipy          # tests/benchmarks/scipy_peer.py (HyGear against solve_ivp)
  python3-gmsh           # meshes/make_ring_mesh.py (solid ring meshes; tested)
  calculix-ccx           # tests/benchmarks/bench_calculix_ring.py (peer FE code)
  python3-vtk9           # postprocess/plot_rim_stress.py (reads the rim's .vtu)
  time                   # tests/benchmarks/bench_plane_stress_rim.sh (peak memory)
  xvfb                   # X server for the unpacked pvpython (scripts/get-paraview.sh)
)
if [[ "${HYGEAR_WITH_PETSC:-1}" != "0" ]]; then
  packages+=(
    libpetsc-real3.18-dev  # --solver petsc: MUMPS, GAMG/hypre, MPIAIJ (PETSc 3.18.5)
    libslepc-real3.18-dev  # hygear modal --solver petsc: SLEPc shift-invert
    openmpi-bin            # mpirun for distributed runs and sweep --mpi
  )
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
