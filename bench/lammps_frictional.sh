#!/bin/sh
# Speed of the frictional scene (config/scenes/frictional.yaml) in this engine and in LAMMPS
# pair granular with `tangential linear_history`, in one run on the same machine (these machines
# are noisy: compare only numbers of one run). Both shear the same dense packing (bench_engine's,
# N = 9261, nu = 0.70) at 28.39 s^-1 diag(-1, +1, 0) with the same step, skin 0.15 <r>, 1 thread /
# 1 MPI rank; LAMMPS also runs the frictionless `linear_nohistory 0 0` (the paper's scene) for
# scale. Prints particle-steps/s of each.
#   bench/lammps_frictional.sh [build folder, default build] [steps, default 2000]
set -eu
build=${1:-build}
steps=${2:-2000}
command -v lmp >/dev/null || { echo "lammps_frictional: lmp not on PATH" >&2; exit 77; }
work=$(mktemp -d "${TMPDIR:-/tmp}/anisogran-lammps-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
"$build/bin/bench_engine" --write-lammps="$work/state.data" \
  --benchmark_filter='BM_(FrictionalShear|PaperShear)/1/' \
  2>&1 | grep -E '^BM_' || true
for variant in frictional frictionless; do
  if [ "$variant" = frictional ]; then
    cp "$work/state.data.scene" "$work/scene.in"
  else
    sed 's/tangential linear_history [^ ]* [^ ]* [^ ]*/tangential linear_nohistory 0 0/' \
      "$work/state.data.scene" > "$work/scene.in"
  fi
  cat > "$work/in.bench" <<EOF2
units si
atom_style sphere
boundary p p p
comm_modify vel yes
read_data state.data
include scene.in
neighbor 1.5e-4 bin
neigh_modify delay 0 every 1 check yes
fix integrate all nve/sphere
fix shear all deform 1 x trate 28.39 y trate -28.39 remap x
thermo 1000
run 200
run $steps
EOF2
  (cd "$work" && lmp -in in.bench -log log.$variant -screen none)
  grep "^pair_coeff" "$work/scene.in" | sed "s/^/lammps $variant: /"
  awk -v v="$variant" '/^Loop time of/ {t = $4; n = $9; a = $12}
    END {printf "lammps %s: %d steps, %d atoms, %.3f s: %.4g particle-steps/s\n", v, n, a, t, n * a / t}' \
    "$work/log.$variant"
done
