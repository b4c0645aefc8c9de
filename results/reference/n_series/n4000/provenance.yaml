# written by workflow/scripts/keep_reference.py; checked by tests/workflow/check_reference.py
run: n4000
commit: 4b61e7219ee8203bf316405c98f7a733220afefe
commit_date: '2026-12-24T04:59:20+00:00'
configs:
- file: config/config.yaml
  sha256: cf8303290b324e1e219400a36df39fb525a0ccceb2d8fce9d74363b1ef34874c
- file: config/paper_table1.yaml
  sha256: 9380a3edc08dd34c1c40f66468e70057e33447c4b26d7b0a0dc189edd9437a9b
- file: config/n_series.yaml
  sha256: 843eebc9183906ea1280a57cbb1f413c8ad744e8c11e9d905c0e4222351ffd47
config_overrides:
- particles=4000
- realizations=1
- name=n4000
command: 'scripts/reproduce.sh --configfile config/paper_table1.yaml config/n_series.yaml
  --config particles=4000 realizations=1 name=n4000 '
started: '2026-12-24T05:26:20Z'
finished: '2026-12-24T05:57:06Z'
wall_time_s: 1846
machine:
  cpu: AMD EPYC
  cores: 2
  memory_GiB: 23.5
  os: Debian 12.11
  kernel: 6.18.44-fc-v5725
jobs: 177
cpu_time_s: 1424.7
table1:
  paper:
    counted: 17
    agree: 6
  ours:
    counted: 18
    agree: 7
  free:
    counted: 20
    agree: 6
files:
- path: fit/table.md
  bytes: 3670
  sha256: 413a2beb965b8ca51bedf979d038b328b4dd26e47ff33bb36b4368d511a590a5
- path: fit/table.csv
  bytes: 9441
  sha256: d191f5fc5946531386502360ceef6d1495e19b629c03c88907bacdfd904811a4
- path: fit/params.yaml
  bytes: 74207
  sha256: 548b76fc18858123f8f27ea5e482cf634f02f024b92c13d2c78314097b360f4d
- path: benchmarks.csv
  bytes: 8797
  sha256: c9e7e4d9c129cc9daa3dd7bbeb9cba5597662e0b84cf660e14baf14b343085a2
- path: figures/F01_stress.png
  bytes: 161261
  sha256: 1b077a17476fa4c92fb12f10eaec4e790c921c2c32feb8ff43a23a511736a59b
- path: figures/F03_fabric.png
  bytes: 209805
  sha256: 3ffb10709c9ea371c19bdf36851c41a7a3369dcbb460c534c2b00b6d738f8cae
- path: figures/timings.png
  bytes: 61248
  sha256: e96824e78bf072ca76a36d96a7a96b27e5bce99bd0833074c57e4a2ce47e4a35
