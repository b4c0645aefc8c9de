#!/usr/bin/env bash
# The engine against LAMMPS gran/hooke on one dense packing of the paper scene (N = 9261,
# nu = 0.70, undrained shear at 28.39 1/s), in one run: particle-steps per second on 1 and 2
# threads (engine, bench_engine BM_PaperShear; BM_PaperShearCluster for the cluster layout) and 1
# and 2 MPI ranks (LAMMPS), and the ratios.
# The runs alternate, `repeats` times; the median and the best of each are reported (these
# machines are shared: the best run is the least disturbed one, the median the typical one).
# Usage: bench/engine_vs_lammps.sh [steps (LAMMPS, default 4000)] [repeats (default 2)]
#        [layouts (the engine's --pair-layout, one or more of list, cluster; default "list")]
# Needs: a build (scripts/build.sh bench_engine), lmp and mpirun (Debian lammps).
set -euo pipefail
steps=${1:-4000}
repeats=${2:-2}
read -r -a layouts <<< "${3:-list}"
declare -A benchmark_of=([list]=BM_PaperShear [cluster]=BM_PaperShearCluster)
for layout in "${layouts[@]}"; do
  [[ -n ${benchmark_of[$layout]:-} ]] ||
    { echo "engine_vs_lammps: layout '$layout': expected list or cluster" >&2; exit 2; }
done
top=$(cd "$(dirname "$0")/.." && pwd)
bin=$top/build/bin
for program in lmp mpirun; do
  command -v "$program" >/dev/null ||
    { echo "engine_vs_lammps: needs $program (apt-get install lammps)" >&2; exit 2; }
done
[[ -x $bin/bench_engine ]] ||
  { echo "engine_vs_lammps: $bin/bench_engine is missing (scripts/build.sh bench_engine)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

engine() {  # layout threads -> particle-steps/s of its benchmark
  OMP_NUM_THREADS=$2 "$bin/bench_engine" --benchmark_filter="${benchmark_of[$1]}/$2/" \
    --benchmark_format=json ${3:+"$3"} 2>/dev/null |
    /usr/bin/python3 -c 'import json,sys; print("%.4g" % json.load(sys.stdin)["benchmarks"][0]["particle_steps_per_s"])'
}
lammps() {  # ranks -> particle-steps/s
  (cd "$work" && mpirun --allow-run-as-root --oversubscribe -np "$1" lmp -in "$top/bench/lammps/in.shear_granhooke" \
    -var data dense.data -var steps "$steps" -log none -screen out.txt >/dev/null)
  awk -v n="$particles" -v s="$steps" '/^Loop time of/ {printf "%.4g\n", n * s / $4}' "$work/out.txt"
}

# The engine's dense state, written once as a LAMMPS data file, is the packing both run.
engine list 1 "--write-lammps=$work/dense.data" >/dev/null
particles=$(awk '/ atoms$/ {print $1; exit}' "$work/dense.data")

declare -A values
runs=()
for threads in 1 2; do
  for layout in "${layouts[@]}"; do runs+=("engine $layout $threads"); done
  runs+=("lammps $threads")
done
for ((r = 1; r <= repeats; ++r)); do
  for run in "${runs[@]}"; do
    value=$($run)
    key=${run// /_}
    echo "repeat $r: $run -> $value particle-steps/s" >&2
    values[$key]="${values[$key]:-} $value"
  done
done
arguments=("$particles" "$steps" "${values[lammps_1]}" "${values[lammps_2]}")
for layout in "${layouts[@]}"; do
  arguments+=("$layout" "${benchmark_of[$layout]}" "${values[engine_${layout}_1]}" "${values[engine_${layout}_2]}")
done
/usr/bin/python3 - "${arguments[@]}" <<'PY'
import statistics
import sys
particles, steps, lammps_1, lammps_2, *engines = sys.argv[1:]
lammps = [[float(v) for v in word.split()] for word in (lammps_1, lammps_2)]
layouts = [(engines[k], engines[k + 1], [[float(v) for v in w.split()] for w in engines[k + 2:k + 4]])
           for k in range(0, len(engines), 4)]
print(f"N = {particles}, LAMMPS {steps} steps, {len(lammps[0])} alternating repeats; "
      "particle-steps/s")
for name, pick in (("median", statistics.median), ("best", max)):
    l1, l2 = (pick(r) for r in lammps)
    print(f"\n{name} of the repeats:")
    print("| | 1 thread / rank | 2 threads / ranks | 2 over 1 |")
    print("|---|---|---|---|")
    for layout, benchmark, runs in layouts:
        e1, e2 = (pick(r) for r in runs)
        print(f"| anisogran, {layout} (bench_engine {benchmark}) | {e1:.3g} | {e2:.3g} | "
              f"{e2 / e1:.2f} |")
    print(f"| LAMMPS gran/hooke | {l1:.3g} | {l2:.3g} | {l2 / l1:.2f} |")
    for layout, benchmark, runs in layouts:
        e1, e2 = (pick(r) for r in runs)
        print(f"| anisogran, {layout} / LAMMPS | {e1 / l1:.2f} | {e2 / l2:.2f} | |")
PY
