# written by workflow/scripts/keep_reference.py; checked by tests/workflow/check_reference.py
run: paper_table1_seed2
commit: 852e113b33d8ffdff833b05cdf03cce2876dfc20
commit_date: '2026-12-24T05:01:35+00:00'
configs:
- file: config/config.yaml
  sha256: cf8303290b324e1e219400a36df39fb525a0ccceb2d8fce9d74363b1ef34874c
- file: config/paper_table1.yaml
  sha256: 9380a3edc08dd34c1c40f66468e70057e33447c4b26d7b0a0dc189edd9437a9b
config_overrides:
- seed=2
- name=paper_table1_seed2
command: 'scripts/reproduce.sh --configfile config/paper_table1.yaml --config seed=2
  name=paper_table1_seed2 '
started: '2026-12-24T07:29:30Z'
finished: '2026-12-24T09:15:12Z'
wall_time_s: 6342
machine:
  cpu: AMD EPYC
  cores: 2
  memory_GiB: 23.5
  os: Debian 12.11
  kernel: 6.18.44-fc-v5725
jobs: 254
cpu_time_s: 7875.1
table1:
  paper:
    counted: 17
    agree: 6
  ours:
    counted: 18
    agree: 9
  free:
    counted: 20
    agree: 9
files:
- path: fit/table.md
  bytes: 3625
  sha256: cba5dda3072fd23fb7d4b2aa63f8f15c448fea12819d9a1492abbbc85e5cd1bf
- path: fit/table.csv
  bytes: 9393
  sha256: d36c33a3f254b1555b8e092fd56806cd7ccb3bc695892833316d098d76a41512
- path: fit/params.yaml
  bytes: 75046
  sha256: 7f46ca57a38af6c17ab6371e8bee345c1eeedccc46ea891234a15e1159496779
- path: benchmarks.csv
  bytes: 13408
  sha256: 1ce7646b0324289f32e85751a6c49b526641c9e1b38ff46a133f1bfd0396d854
- path: cyclic_comparison.csv
  bytes: 268
  sha256: 0550fb520219c8bf50149f4c46bb3f2ed5e8abab44e4829b4dd6e259b6015f64
- path: figures/F01_stress.png
  bytes: 150514
  sha256: c5236e61d3e072ad6238575ef1febc6d1405f8eaf5a1ff4c55d7c42b925d74fb
- path: figures/F03_fabric.png
  bytes: 192576
  sha256: e0d43d8fb84e4d2cee90550e5d0b78a103dc8b4d6fddfb8b9cab3d94aad5e78b
- path: figures/F06_long.png
  bytes: 353842
  sha256: ca17e841bcc679c63420eafdc815951301323950f0228dfb45766d0e87048b5b
- path: figures/F10_bulk.png
  bytes: 116889
  sha256: 0d87c6181b2d33b0fa435e4f4e6f10c18c4d52165fbf6eabbb42f36120aeb0d2
- path: figures/F11_A1.png
  bytes: 111856
  sha256: a7c47fc9c2bcc08b4e6712b08a574473d938e7ccd05611ef90dfec30f5fd20af
- path: figures/F12_A2.png
  bytes: 111958
  sha256: e389a823d93a21d502de44cd534e0209a7b78db928528f396a7fd1d1481d5068
- path: figures/F13_shear_all.png
  bytes: 233278
  sha256: 5434912810b0bf8489dfde916281f1d4e8ecdfe64f63f680d3ad514d5cda723d
- path: figures/F14_cyclic.png
  bytes: 270979
  sha256: 2850cec691bffbb8d5d99d164ede48bbff73bed0370f5fa57e4824b0fe627b42
- path: figures/timings.png
  bytes: 111504
  sha256: cac4ac3f81c5a99bfe928d9b1680941e578d5346f564d7e08fc585cc35b6b6f3
