# Software of the Python (script:) rules. The workflow runs without conda, on the Debian
# packages of scripts/setup.sh (python3-numpy, python3-h5py, python3-matplotlib, python3-yaml,
# python3-scipy);
# this file documents the same set for `snakemake --use-conda` elsewhere.
channels: [conda-forge]
dependencies:
  - python >=3.11
  - numpy >=1.24
  - h5py >=3.7
  - matplotlib >=3.6
  - pyyaml >=6
  - scipy >=1.10
