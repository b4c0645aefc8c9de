# written by workflow/scripts/keep_reference.py; checked by tests/workflow/check_reference.py
run: n2000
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
- particles=2000
- realizations=2
- name=n2000
command: 'scripts/reproduce.sh --configfile config/paper_table1.yaml config/n_series.yaml
  --config particles=2000 realizations=2 name=n2000 '
started: '2026-12-24T04:59:28Z'
finished: '2026-12-24T05:26:19Z'
wall_time_s: 1611
machine:
  cpu: AMD EPYC
  cores: 2
  memory_GiB: 23.5
  os: Debian 12.11
  kernel: 6.18.44-fc-v5725
jobs: 356
cpu_time_s: 1181.7
table1:
  paper:
    counted: 17
    agree: 7
  ours:
    counted: 18
    agree: 8
  free:
    counted: 20
    agree: 8
files:
- path: fit/table.md
  bytes: 8369
  sha256: a7c6c2312b6809dab10fc543c88ce00d28af8b4416f36e31950901bac7375c2f
- path: fit/table.csv
  bytes: 13129
  sha256: 11e05d20c393cee70a85f9045ebd60f44ccac62a46592b2ead3fbff1bd496f43
- path: fit/params.yaml
  bytes: 93268
  sha256: 79d9da29a155b9e455ed50fbcf39292a89f9794e78074a2577da17a1c2e825cf
- path: benchmarks.csv
  bytes: 18646
  sha256: 6a2e1b7ba3129d331d7de7338ed10d94792bf5a1968649b2455d4507307464ba
- path: figures/F01_stress.png
  bytes: 200635
  sha256: caddbc3f1d364117fecb78962557705ad5adb0bf2f9e308648624354eb12f519
- path: figures/F03_fabric.png
  bytes: 244187
  sha256: 60100e50db504b54056004aba70cd6bb06c9479d064119e5a751e4965cc98d2b
- path: figures/timings.png
  bytes: 78492
  sha256: 4cc73455d56ab1bc18c3ee5acec950b40aacd9c13141865c19f547baff42389b
