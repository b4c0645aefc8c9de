#!/usr/bin/env bash
# Runs one reproduction and keeps its small files with their provenance under results/reference/:
# the way every committed reference result (the paper's size, the N-series) was made.
#
#   scripts/reference_run.sh RUN_DIR REFERENCE_DIR [scripts/reproduce.sh arguments]
#   scripts/reference_run.sh results/paper_table1 results/reference/paper_table1 \
#       --configfile config/paper_table1.yaml
#   scripts/reference_run.sh results/n2000 results/reference/n_series/n2000 \
#       --configfile config/paper_table1.yaml --config particles=2000 realizations=2 name=n2000 \
#       'figures=[F01,F03]'
#
# RUN_DIR is the folder the run writes (results/<name>). The wall time is measured around the
# whole of scripts/reproduce.sh (setup, build, workflow); a run that is cut and started again
# resumes (Snakemake, the tools' checkpoints) and is timed from the last start. Run it from a
# clean checkout: workflow/scripts/keep_reference.py refuses uncommitted changes to tracked files.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: scripts/reference_run.sh RUN_DIR REFERENCE_DIR [reproduce.sh arguments]" >&2; exit 2; }
top=$(cd "$(dirname "$0")/.." && pwd)
run_dir=$1
reference_dir=$2
shift 2
keep=()   # keep_reference.py's --config FILE and --set KEY=VALUE, from the arguments
mode=
for argument in "$@"; do
  case "$argument" in
    --configfile | --configfiles) mode=file ;;
    --config) mode=set ;;
    -*) mode= ;;
    *)
      case "$mode" in
        file) keep+=(--config "$argument") ;;
        set) keep+=(--set "$argument") ;;
      esac
      ;;
  esac
done
cd "$top"
started=$(date -u +%FT%TZ)
scripts/reproduce.sh "$@"
finished=$(date -u +%FT%TZ)
/usr/bin/python3 workflow/scripts/keep_reference.py "$run_dir" --checkout . "${keep[@]}" \
  --command "scripts/reproduce.sh $(printf "%q " "$@")" --started "$started" --finished "$finished" \
  --out "$reference_dir"
