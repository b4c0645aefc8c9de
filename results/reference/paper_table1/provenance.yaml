# written by workflow/scripts/keep_reference.py; checked by tests/workflow/check_reference.py
run: paper_table1
commit: 23792758346a907f8df12325137691bea73d46ee
commit_date: '2026-12-24T02:27:15+00:00'
configs:
- file: config/config.yaml
  sha256: cf8303290b324e1e219400a36df39fb525a0ccceb2d8fce9d74363b1ef34874c
- file: config/paper_table1.yaml
  sha256: a815642264a3961819d318e0bca9a99742f28446463435537a473c98a0105ed9
config_overrides: []
command: scripts/reproduce.sh --configfile config/paper_table1.yaml
started: '2026-12-24T02:07:23Z'
finished: '2026-12-24T03:27:48Z'
wall_time_s: 4825
machine:
  cpu: AMD EPYC
  cores: 2
  memory_GiB: 23.5
  os: Debian 12.11
  kernel: 6.18.44-fc-v5725
jobs: 254
cpu_time_s: 7761.2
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
- path: fit/table.md
  bytes: 3699
  sha256: 60c04298f80a429bd95178c27945fc6c4cc6bc3788a4ae688841149826289402
- path: fit/table.csv
  bytes: 9457
  sha256: 6e1449fca9e7614498d4e670a4ae9327f3cf0f66f512424354453767171b0738
- path: fit/params.yaml
  bytes: 74920
  sha256: 85ef7c43d293591a7fa6fc3c40f48418b9bf324a1524acdb6dcb825b2c90ac8d
- path: benchmarks.csv
  bytes: 13374
  sha256: b6cb10c737a19f04fcb288469f2d820dddbc4c2f12ff86b26a008680389b858f
- path: cyclic_comparison.csv
  bytes: 263
  sha256: 221d1c7c8bd6a5dd52d2c19d0bfb6a57ef7ddf25cb4e1ecded6d964d8de05a9f
- path: figures/F01_stress.png
  bytes: 145784
  sha256: b93b8ef26d90a58e14e92e4204d8d9e6eb6c57ca49809d423f74cb1000fdcd13
- path: figures/F03_fabric.png
  bytes: 180270
  sha256: b765d3cd8b38c58af1b78579381427f4963d8127d2e8897ce2d654cc9f1f1603
- path: figures/F06_long.png
  bytes: 354181
  sha256: 6a68011da6193f8cb92c4a452a2c5a20e921a3639e30f7239b99bd3e70f5f599
- path: figures/F10_bulk.png
  bytes: 110910
  sha256: b8b89ffa17efc54d23f3e3d59b60603ea030995f645dc2ca9a9e809783535142
- path: figures/F11_A1.png
  bytes: 111899
  sha256: 9551b9b0ff9804cd7aec01b610956d0e5a1c40494ea4c728dd991f10a31f330b
- path: figures/F12_A2.png
  bytes: 110009
  sha256: 50a903bc9fb6b79967260402a5cf24c62fceedbfc439089be2ed576e3e75bdc2
- path: figures/F13_shear_all.png
  bytes: 220768
  sha256: 5ba4170674eb4ea7853a60b6ff134a69ca24d776c3b57f6556ae2f29fa528646
- path: figures/F14_cyclic.png
  bytes: 272903
  sha256: 480800064c3a2cf78ec9a4442fea4b16a3d6556cf8fc9b85d92d94581b526abb
- path: figures/timings.png
  bytes: 108838
  sha256: f78f25acbd81092fa0528212062ab0936a1f352e266ab7c1fe37910d5da3879a
note: 'Started from a fresh clone at 99c4573 (the same tools and rules as 2379275,
  which only drops F15 from this preset): setup, build and the first 4 jobs there;
  snakemake stopped between jobs at 02:35:40 and resumed at 02:35:51 at 2379275 (one
  relax job rerun). Other work (builds and tests at nice 19) ran on the machine meanwhile.'
