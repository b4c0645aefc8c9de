#!/usr/bin/env bash
# Inputs shared by the DEM hard cases (CTest fixture hard_inputs): made once per ctest run by
# the built tools, into the folder $2. Usage: make_inputs.sh BIN_DIR OUT_DIR
set -euo pipefail
bin=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
# N = 150, w = 3 gas, compressed to nu = 0.70 and FIRE-relaxed (jammed; nu_c ~ 0.65).
"$bin/generate" --n 150 --w 3 --nu 0.3 --seed 3 --out "$out/gas.h5" --quiet
"$bin/compress" --in "$out/gas.h5" --nu 0.70 --rate 1000 --relax --relax-method fire \
  --out "$out/jammed.h5" --quiet
