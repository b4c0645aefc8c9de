# Run-time libraries of the anisogran tools (build/bin, built by scripts/build.sh against the
# Debian packages of scripts/setup.sh). The workflow runs without conda; this file documents the
# libraries the executables load, for `snakemake --use-conda` on machines that provide them.
channels: [conda-forge]
dependencies:
  - hdf5 >=1.10
  - yaml-cpp >=0.7
  - libgomp
