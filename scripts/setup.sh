#!/usr/bin/env bash
# Installs, with apt-get, every Debian package anisogran needs that is missing: the packages of
# scripts/packages.txt (one list, with what uses each; CTest setup_packages checks it against the
# build, the tests and the workflow). Idempotent: a second run installs nothing and takes a second.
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
# scripts/packages.txt: "PACKAGE [--OPTION] USER... [# why]"; a line with an option only when asked.
packages=()
while read -r package option _; do
  case "$package" in '' | '#'*) continue ;; esac
  case "$option" in
    --slurm) [ "$slurm" = 1 ] || continue ;;
    --viewer) [ "$viewer" = 1 ] || continue ;;
  esac
  packages+=("$package")
done < "$(dirname "$0")/packages.txt"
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
