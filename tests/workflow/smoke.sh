#!/usr/bin/env bash
# Workflow smoke test: `snakemake --lint` is clean (tests/workflow/lint.py), the whole DAG runs on config/tiny.yaml into a
# temporary folder, every expected output exists and is well formed (check_outputs.py: figures,
# Table 1, HDF5 files, the workflow's offline report.html), a second dry run has nothing to do,
# and `snakemake --report` writes Snakemake's report (skipped when offline: Snakemake 7.21
# downloads the report's JavaScript and licences).
#
#   tests/workflow/smoke.sh [BUILD_DIR] [--ensemble]   (default: build/; CTest passes its binary dir)
#
# --ensemble (CTest workflow_ensemble) runs instead the DAG of two realizations
# (config/tiny_ensemble.yaml over tiny.yaml): each realization's chain and fit, the means the
# figures draw and the pooled fit with its realization scatter (check_outputs.py --realizations 2),
# and a second dry run with nothing to do.
#   SMOKE_SCENE=config/scenes/hertz.yaml tests/workflow/smoke.sh   (another scene; default paper)
#
# Exit 0: pass; 1: fail; 77: skipped (a tool is not built yet). KEEP=1 keeps the folder.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$top/build}" && pwd)
ensemble=${2:-}
bin="$build/bin"
cores=${SMOKE_CORES:-2}

for tool in generate compress relax shear probe measure fit predict; do
  if [ ! -x "$bin/$tool" ]; then
    echo "smoke: $bin/$tool is not built; skipping the workflow smoke test" >&2
    exit 77
  fi
done
command -v snakemake >/dev/null || { echo "smoke: snakemake not found (scripts/setup.sh)" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/anisogran-smoke.XXXXXX")
cleanup() { if [ "${KEEP:-0}" = 1 ]; then echo "smoke: kept $tmp" >&2; else rm -rf "$tmp"; fi; }
trap cleanup EXIT
mkdir -p "$tmp/work"

# run_dag WHAT COMMAND...: runs the workflow, prints its time; on failure the log's tail
run_dag() {
  local what=$1 start output
  shift
  output="$tmp/${what//[^A-Za-z0-9]/_}.txt"
  echo "smoke: running $what in $tmp" >&2
  start=$(date +%s)
  if ! "$@" --cores "$cores" --rerun-incomplete --show-failed-logs > "$output" 2>&1; then
    tail -n 60 "$output" >&2
    echo "smoke: $what FAILED (KEEP=1 to keep $tmp)" >&2
    exit 1
  fi
  echo "smoke: $what done in $(( $(date +%s) - start )) s" >&2
}

# nothing_to_do COMMAND...: a second dry run must plan no job
nothing_to_do() {
  echo "smoke: a second dry run must have nothing to do" >&2
  "$@" -n --quiet > "$tmp/rerun.txt" 2>&1 || { cat "$tmp/rerun.txt" >&2; exit 1; }
  if ! grep -q "Nothing to be done" "$tmp/rerun.txt"; then
    cat "$tmp/rerun.txt" >&2
    echo "smoke: a rerun would redo jobs although nothing changed" >&2
    exit 1
  fi
}

workflow=(snakemake --snakefile "$top/workflow/Snakefile" --directory "$tmp/work")
settings=(--config "results_root=$tmp/results" "bin=$bin"
          "scene=$(cd "$top" && realpath "${SMOKE_SCENE:-config/scenes/paper.yaml}")")

if [ "$ensemble" = --ensemble ]; then
  smk=("${workflow[@]}" --configfile "$top/config/config.yaml" "$top/config/tiny.yaml" "$top/config/tiny_ensemble.yaml"
       "${settings[@]}")
  run_dag "the DAG of two realizations (config/tiny_ensemble.yaml)" "${smk[@]}"
  nothing_to_do "${smk[@]}"
  /usr/bin/python3 "$top/tests/workflow/check_outputs.py" "$tmp/results/tiny_ensemble" \
    --realizations 2 "$tmp/results/tiny_ensemble/report.html"
  echo "smoke: PASS" >&2
  exit 0
fi

smk=("${workflow[@]}" --configfile "$top/config/config.yaml" "$top/config/tiny.yaml" "${settings[@]}")

echo "smoke: snakemake --lint (tests/workflow/lint.py)" >&2
"$top/tests/workflow/lint.py" "$top" > "$tmp/lint.txt" 2>&1 || { cat "$tmp/lint.txt" >&2; echo "smoke: lint FAILED" >&2; exit 1; }
cat "$tmp/lint.txt" >&2

run_dag "the DAG on config/tiny.yaml" "${smk[@]}"
nothing_to_do "${smk[@]}"

echo "smoke: snakemake --report" >&2
snakemake_report=""
if "${smk[@]}" --report "$tmp/snakemake-report.html" > "$tmp/report.txt" 2>&1; then
  snakemake_report="$tmp/snakemake-report.html"
elif grep -q -E "ConnectionError|Failed to download|Name or service not known|Max retries" "$tmp/report.txt"; then
  echo "smoke: snakemake --report needs the network (not available): skipped" >&2
else
  tail -n 30 "$tmp/report.txt" >&2
  echo "smoke: snakemake --report FAILED" >&2
  exit 1
fi

/usr/bin/python3 "$top/tests/workflow/check_outputs.py" "$tmp/results/tiny" \
  "$tmp/results/tiny/report.html" $snakemake_report

# The accuracy-cost study (config/accuracy.yaml) at smoke-test size: every rule of
# rules/accuracy.smk runs, and its table, runs and figures are well formed.
study=("${workflow[@]}" --configfile "$top/config/config.yaml" "$top/config/tiny.yaml" "$top/config/accuracy.yaml"
       "$top/config/accuracy_tiny.yaml" "${settings[@]}")
run_dag "the accuracy study on config/accuracy_tiny.yaml" "${study[@]}"
/usr/bin/python3 "$top/tests/workflow/check_study.py" "$tmp/results/accuracy_tiny/study" \
  "$top/config/accuracy_tiny.yaml"
echo "smoke: PASS" >&2
