#!/usr/bin/env bash
# Installs, with apt-get, every Debian package anisogran needs that is missing.
# Idempotent: a second run installs nothing and takes a second.
set -euo pipefail
packages=(
  build-essential cmake g++ pkg-config
  libeigen3-dev libhdf5-dev libcli11-dev libyaml-cpp-dev
  libsuitesparse-dev  # CHOLMOD: linear response's sparse Cholesky (lib/probes)
  libgtest-dev libgmock-dev libbenchmark-dev
  snakemake python3-h5py python3-numpy python3-matplotlib python3-yaml hdf5-tools
  lammps  # tests/tools/test_convert.cpp (label lammps): LAMMPS reads exported states, run 0
)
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
