#!/usr/bin/env bash
# The configure step with every opt-in part asked for (-DANISOGRAN_WITH_HYPRE=ON) succeeds
# whatever of it this machine has: on a machine whose MPI is half-installed (Debian's lammps
# brings mpicxx without mpi.h) it says which optional part it left out, never fails.
#   tests/setup/configure_optional.sh SOURCE_DIR       # exit 0 pass, 1 fail
set -uo pipefail
source_dir=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake -S "$source_dir" -B "$scratch" -DANISOGRAN_WITH_HYPRE=ON -DANISOGRAN_BUILD_TESTS=OFF \
  >"$scratch/configure.log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then
  tail -n 20 "$scratch/configure.log"
  echo "configure_optional: cmake -DANISOGRAN_WITH_HYPRE=ON failed (rc $rc)"
  exit 1
fi
# Either hypre is whole and used, or the message names what is missing.
if grep -q "bench_moduli with BM_BoomerAmgCG" "$scratch/configure.log"; then
  echo "configure_optional: hypre and MPI found, BM_BoomerAmgCG built"
elif grep -A3 "built without BM_BoomerAmgCG" "$scratch/configure.log" | grep -q "missing"; then
  grep -A3 "built without BM_BoomerAmgCG" "$scratch/configure.log"
  echo "configure_optional: configured, the missing optional parts named"
else
  tail -n 20 "$scratch/configure.log"
  echo "configure_optional: no word on BM_BoomerAmgCG in the configure output"
  exit 1
fi
