# written by workflow/scripts/keep_reference.py; checked by tests/workflow/check_reference.py
run: n1000
commit: e471ab7f7e070da8175067cd0878e0dd7b98bae3
commit_date: '2026-12-24T03:20:48+00:00'
configs:
- file: config/config.yaml
  sha256: cf8303290b324e1e219400a36df39fb525a0ccceb2d8fce9d74363b1ef34874c
- file: config/paper_table1.yaml
  sha256: 1a14bc9359be9d9fb01a92afd4394cded183c9c862ce76fe961374921345dda2
- file: config/n_series.yaml
  sha256: 843eebc9183906ea1280a57cbb1f413c8ad744e8c11e9d905c0e4222351ffd47
config_overrides:
- particles=1000
- realizations=4
- name=n1000
command: scripts/reproduce.sh --configfile config/paper_table1.yaml --configfile config/n_series.yaml
  --config particles=1000 realizations=4 name=n1000
started: '2026-12-24T03:30:23Z'
finished: '2026-12-24T04:11:46Z'
wall_time_s: 2483
machine:
  cpu: AMD EPYC
  cores: 2
  memory_GiB: 23.5
  os: Debian 12.11
  kernel: 6.18.44-fc-v5725
jobs: 706
cpu_time_s: 1042.1
table1:
  paper:
    counted: 17
    agree: 11
  ours:
    counted: 18
    agree: 13
  free:
    counted: 20
    agree: 10
files:
- path: fit/table.md
  bytes: 9311
  sha256: da8f4e7d2055a167a4d1ccd580d99714d9f9bc03ba9593212d4de8aee4d58028
- path: fit/table.csv
  bytes: 14075
  sha256: 5f53547bcfda85a6bc68435e905c9cb5b79c44a3f2258983f953b88c12848a69
- path: fit/params.yaml
  bytes: 126945
  sha256: 0bc5650f3716fa36bf6926b2b5f1e3585e835b461a516eb8d5d88dea0f053c1c
- path: benchmarks.csv
  bytes: 36826
  sha256: ff1f56efb2b052456e4bd7e9de4eb82e97ee75d505be7d33b574c52b98054e98
- path: figures/F01_stress.png
  bytes: 199953
  sha256: 75b74088e9bda51d30b1328acc74c13b4837a5f2ae93fa7d3d6698cc41559fbc
- path: figures/F03_fabric.png
  bytes: 237062
  sha256: 91520c50aa6f31dc8c33951992afcb74efa40dd056d8c6823f01efba21cd5ffa
- path: figures/timings.png
  bytes: 78029
  sha256: b1704571c18bc2aff94768c4075047bd589ebf8d2cb7c7f28cee182627462d40
note: 'From a fresh clone at e471ab7 (its tools built from ccache). Paused (SIGSTOP)
  from about 03:33:40 to 03:53:36 so that the F15 run and a bare-machine test could
  go first, and run beside them otherwise: the wall time holds that pause; cpu_time_s
  is the jobs'' own cost.'
