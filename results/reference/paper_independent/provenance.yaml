# written by workflow/scripts/keep_reference.py; checked by tests/workflow/check_reference.py
run: paper_table1
commit: 10cd0a2cfa21c14793806271e0337d0c58d657e1
commit_date: '2026-12-24T02:46:52+00:00'
configs:
- file: config/config.yaml
  sha256: cf8303290b324e1e219400a36df39fb525a0ccceb2d8fce9d74363b1ef34874c
- file: config/paper_table1.yaml
  sha256: a815642264a3961819d318e0bca9a99742f28446463435537a473c98a0105ed9
- file: config/paper_independent.yaml
  sha256: 23945a5f4578d3694310f0efb62dd88cd41febc20ddb834f046502ce2f6f4a00
config_overrides: []
command: scripts/reproduce.sh --configfile config/paper_table1.yaml config/paper_independent.yaml
started: '2026-12-24T03:30:58Z'
finished: '2026-12-24T04:11:47Z'
wall_time_s: 2449
machine:
  cpu: AMD EPYC
  cores: 2
  memory_GiB: 23.5
  os: Debian 12.11
  kernel: 6.18.44-fc-v5725
jobs: 258
cpu_time_s: 10597.6
table1:
  paper:
    counted: 17
    agree: 4
  ours:
    counted: 18
    agree: 5
  free:
    counted: 20
    agree: 7
files:
- path: figures/F15_cyclic_independent.png
  bytes: 318397
  sha256: 431f23875790f2732aecb92590539ec8c0097429bae3298265f3f9328637e1db
- path: cyclic_independent_comparison.csv
  bytes: 267
  sha256: 0d358d4756e7e9dd395da4370ad081cca97f5c03d47f86a64da33f0833256ce6
- path: benchmarks.csv
  bytes: 13556
  sha256: 06e03c6ca328531863f332ece1732300b5cc43a50ec1df2a7c4a9e2a7fcff941
note: 'Added over the finished paper_table1 run (results/reference/paper_table1) in
  its results folder at 10cd0a2 (the same tools and rules as that run''s 2379275):
  15 jobs, the one cyclic DEM shear at nu = 0.75 (from that run''s compression branch),
  its prediction by predict with that run''s calibration (fit/params.yaml), and the
  figures redrawn. The wall time is long because a bare-machine build and test and
  the N = 1000 series ran beside it; its shear_cyclic row in benchmarks.csv gives
  the job''s own time.'
