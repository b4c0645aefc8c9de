# written by workflow/scripts/keep_reference.py; checked by tests/workflow/check_reference.py
run: unloading_rate
commit: 852e113b33d8ffdff833b05cdf03cce2876dfc20
commit_date: '2026-12-24T05:01:35+00:00'
configs:
- file: config/config.yaml
  sha256: cf8303290b324e1e219400a36df39fb525a0ccceb2d8fce9d74363b1ef34874c
config_overrides: []
command: /usr/bin/python3 bench/unloading_rate.py --bin build/bin --realization results/n1000/r1
  ... --realization results/n1000/r4 --rates 100 28.39 10 3 --from-nu 0.75 --out results/unloading_rate;
  then the same with --realization results/paper_table1 --rates 100 28.39 10
started: '2026-12-24T05:08:17Z'
finished: '2026-12-24T06:15:53Z'
wall_time_s: 4056
machine:
  cpu: AMD EPYC
  cores: 2
  memory_GiB: 23.5
  os: Debian 12.11
  kernel: 6.18.44-fc-v5725
jobs: 19
cpu_time_s: 3277.1
table1: {}
files:
- path: unloading_rate.md
  bytes: 1080
  sha256: 0dc300c92d4904b6a5a304182caf7a7ef8aab0b56a403458ade271bfaac6eea1
- path: runs.csv
  bytes: 2233
  sha256: 50c54a026919e55ba28e2b41e0154b12df865b0d918791c1af22814716ace5ed
- path: benchmarks.csv
  bytes: 913
  sha256: 9b7ab6f9043b8661e8363b028bab63f9199ee2cedaea0ce4548366db0d52a6aa
note: 'Inputs: the relaxed unloading states at nu = 0.75 of the runs kept in results/reference/n_series/n1000
  (commit e471ab7, seeds 1-4) and results/reference/paper_table1 (commit 2379275),
  which their presets remake bit for bit. Ran beside the N = 2000 and 4000 runs, builds
  and tests on the 2 cores: wall times are inflated, the CPU seconds in benchmarks.csv
  are the decompressions'' own.'
