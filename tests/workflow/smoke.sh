#!/usr/bin/env bash
# Workflow smoke test: `snakemake --lint` is clean, the whole DAG runs on config/tiny.yaml into a
# temporary folder, every expected output exists and is well formed (check_outputs.py: figures,
# Table 1, HDF5 files, the workflow's offline report.html), a second dry run has nothing to do,
# and `snakemake --report` writes Snakemake's report (skipped when offline: Snakemake 7.21
# downloads the report's JavaScript and licences).
#
#   tests/workflow/smoke.sh [BUILD_DIR]        (default: build/; CTest passes its binary dir)
#   SMOKE_SCENE=config/scenes/hertz.yaml tests/workflow/smoke.sh   (another scene; default paper)
#
# Exit 0: pass; 1: fail; 77: skipped (a tool is not built yet). KEEP=1 keeps the folder.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$top/build}" && pwd)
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

smk=(snakemake --snakefile "$top/workflow/Snakefile" --directory "$tmp/work"
     --configfile "$top/config/tiny.yaml"
     --config "results_root=$tmp/results" "bin=$bin" "scene=$(cd "$top" && realpath "${SMOKE_SCENE:-config/scenes/paper.yaml}")")

echo "smoke: snakemake --lint" >&2
(cd "$top" && snakemake --lint) > "$tmp/lint.txt" 2>&1 || { cat "$tmp/lint.txt" >&2; echo "smoke: lint FAILED" >&2; exit 1; }

echo "smoke: running the DAG on config/tiny.yaml in $tmp" >&2
start=$(date +%s)
if ! "${smk[@]}" --cores "$cores" --rerun-incomplete --show-failed-logs > "$tmp/run.txt" 2>&1; then
  tail -n 60 "$tmp/run.txt" >&2
  echo "smoke: the workflow FAILED (KEEP=1 to keep $tmp)" >&2
  exit 1
fi
echo "smoke: DAG done in $(( $(date +%s) - start )) s" >&2

echo "smoke: a second dry run must have nothing to do" >&2
"${smk[@]}" -n --quiet > "$tmp/rerun.txt" 2>&1 || { cat "$tmp/rerun.txt" >&2; exit 1; }
if ! grep -q "Nothing to be done" "$tmp/rerun.txt"; then
  cat "$tmp/rerun.txt" >&2
  echo "smoke: a rerun would redo jobs although nothing changed" >&2
  exit 1
fi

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
echo "smoke: the accuracy study on config/accuracy_tiny.yaml" >&2
study=(snakemake --snakefile "$top/workflow/Snakefile" --directory "$tmp/work"
       --configfile "$top/config/tiny.yaml" "$top/config/accuracy.yaml" "$top/config/accuracy_tiny.yaml"
       --config "results_root=$tmp/results" "bin=$bin" "scene=$(cd "$top" && realpath "${SMOKE_SCENE:-config/scenes/paper.yaml}")")
start=$(date +%s)
if ! "${study[@]}" --cores "$cores" --rerun-incomplete --show-failed-logs > "$tmp/study.txt" 2>&1; then
  tail -n 60 "$tmp/study.txt" >&2
  echo "smoke: the accuracy study FAILED (KEEP=1 to keep $tmp)" >&2
  exit 1
fi
echo "smoke: study done in $(( $(date +%s) - start )) s" >&2
/usr/bin/python3 "$top/tests/workflow/check_study.py" "$tmp/results/accuracy_tiny/study" \
  "$top/config/accuracy_tiny.yaml"
echo "smoke: PASS" >&2
