#!/usr/bin/env bash
# Installs, with apt-get, every Debian package anisogran needs that is missing.
# Idempotent: a second run installs nothing and takes a second.
#
#   scripts/setup.sh [--slurm] [--viewer]
#
# --slurm: also slurm-wlm and munge (about 13 MB installed), for the opt-in SLURM test
# (tests/workflow/slurm.sh, CTest workflow_slurm, label slurm: skipped where they are missing).
# Installing them starts no daemon; the test starts its own and stops them.
# --viewer: also python3-paraview (ParaView 5.11 with pvpython, about 0.5 GB), for the opt-in
# headless ParaView test (CTest xdmf_paraview, label viewer: skipped where pvpython is missing).
set -euo pipefail
slurm=0
viewer=0
for argument in "$@"; do
  case "$argument" in
    --slurm) slurm=1 ;;
    --viewer) viewer=1 ;;
    *) echo "usage: scripts/setup.sh [--slurm] [--viewer]" >&2; exit 2 ;;
  esac
done
packages=(
  build-essential cmake g++ pkg-config
  libeigen3-dev libhdf5-dev libcli11-dev libyaml-cpp-dev
  libsuitesparse-dev  # CHOLMOD: linear response's sparse Cholesky (lib/probes)
  # An optimised BLAS for CHOLMOD's dense supernodal blocks: with Debian's default reference BLAS
  # linear response at N = 9261 takes 7 times the CPU time (docs/performance.md). The serial build,
  # so that it starts no threads of its own beside the engine's OpenMP threads.
  libopenblas0-serial
  libgtest-dev libgmock-dev libbenchmark-dev
  snakemake python3-h5py python3-numpy python3-matplotlib python3-yaml hdf5-tools
  python3-scipy  # the accuracy study's same-state test (Fisher's F, workflow/scripts/study_gather.py)
  lammps  # tests/tools/test_convert.cpp (label lammps): LAMMPS reads exported states, run 0
)
[ "$slurm" = 1 ] && packages+=(slurm-wlm munge)
[ "$viewer" = 1 ] && packages+=(python3-paraview)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
