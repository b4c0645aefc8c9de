#!/usr/bin/env bash
# The engine against LAMMPS gran/hooke on one dense packing of the paper scene (N = 9261,
# nu = 0.70, undrained shear at 28.39 1/s), in one run: particle-steps per second on 1 and 2
# threads (engine, bench_engine BM_PaperShear) and 1 and 2 MPI ranks (LAMMPS), and the ratios.
# The runs alternate, `repeats` times; the median and the best of each are reported (these
# machines are shared: the best run is the least disturbed one, the median the typical one).
# Usage: bench/engine_vs_lammps.sh [steps (LAMMPS, default 4000)] [repeats (default 2)]
# Needs: a build (scripts/build.sh bench_engine), lmp and mpirun (Debian lammps).
set -euo pipefail
steps=${1:-4000}
repeats=${2:-2}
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

engine() {  # threads -> particle-steps/s of BM_PaperShear
  OMP_NUM_THREADS=$1 "$bin/bench_engine" --benchmark_filter="BM_PaperShear/$1/" \
    --benchmark_format=json ${2:+"$2"} 2>/dev/null |
    /usr/bin/python3 -c 'import json,sys; print("%.4g" % json.load(sys.stdin)["benchmarks"][0]["particle_steps_per_s"])'
}
lammps() {  # ranks -> particle-steps/s
  (cd "$work" && mpirun --allow-run-as-root --oversubscribe -np "$1" lmp -in "$top/bench/lammps/in.shear_granhooke" \
    -var data dense.data -var steps "$steps" -log none -screen out.txt >/dev/null)
  awk -v n="$particles" -v s="$steps" '/^Loop time of/ {printf "%.4g\n", n * s / $4}' "$work/out.txt"
}

# The engine's dense state, written once as a LAMMPS data file, is the packing both run.
engine 1 "--write-lammps=$work/dense.data" >/dev/null
particles=$(awk '/ atoms$/ {print $1; exit}' "$work/dense.data")

declare -A values
for ((r = 1; r <= repeats; ++r)); do
  for run in "engine 1" "lammps 1" "engine 2" "lammps 2"; do
    value=$($run)
    key=${run// /_}
    echo "repeat $r: $run -> $value particle-steps/s" >&2
    values[$key]="${values[$key]:-} $value"
  done
done
/usr/bin/python3 - "${values[engine_1]}" "${values[engine_2]}" "${values[lammps_1]}" "${values[lammps_2]}" "$particles" "$steps" <<'PY'
import statistics
import sys
runs = [[float(v) for v in word.split()] for word in sys.argv[1:5]]
print(f"N = {sys.argv[5]}, LAMMPS {sys.argv[6]} steps, {len(runs[0])} alternating repeats; "
      "particle-steps/s")
for name, pick in (("median", statistics.median), ("best", max)):
    e1, e2, l1, l2 = (pick(r) for r in runs)
    print(f"\n{name} of the repeats:")
    print("| | 1 thread / rank | 2 threads / ranks | 2 over 1 |")
    print("|---|---|---|---|")
    print(f"| anisogran (bench_engine BM_PaperShear) | {e1:.3g} | {e2:.3g} | {e2 / e1:.2f} |")
    print(f"| LAMMPS gran/hooke | {l1:.3g} | {l2:.3g} | {l2 / l1:.2f} |")
    print(f"| anisogran / LAMMPS | {e1 / l1:.2f} | {e2 / l2:.2f} | |")
PY
