# written by workflow/scripts/keep_reference.py; checked by tests/workflow/check_reference.py
run: paper_table1_seed3
commit: a3be9490bb1ff20063517963f0b1c4fb10c7061e
commit_date: '2026-12-24T09:18:16+00:00'
configs:
- file: config/config.yaml
  sha256: cf8303290b324e1e219400a36df39fb525a0ccceb2d8fce9d74363b1ef34874c
- file: config/paper_table1.yaml
  sha256: 9380a3edc08dd34c1c40f66468e70057e33447c4b26d7b0a0dc189edd9437a9b
config_overrides:
- seed=3
- name=paper_table1_seed3
command: 'scripts/reproduce.sh --configfile config/paper_table1.yaml --config seed=3
  name=paper_table1_seed3 '
started: '2026-12-24T12:31:14Z'
finished: '2026-12-24T14:41:48Z'
wall_time_s: 7834
machine:
  cpu: AMD EPYC
  cores: 2
  memory_GiB: 23.5
  os: Debian 12.11
  kernel: 6.18.44-fc-v5725
jobs: 254
cpu_time_s: 9914.8
table1:
  paper:
    counted: 17
    agree: 6
  ours:
    counted: 18
    agree: 9
  free:
    counted: 20
    agree: 8
files:
- path: fit/table.md
  bytes: 3646
  sha256: 164442b7528be4f5623c1979b9ec41ca487b2d250e8018716fe63ee6c4979e3c
- path: fit/table.csv
  bytes: 9417
  sha256: f6ff23aa7d46db8fbcfe4a92c69ee66f100b55d68f0a303177fbd1e785df47f0
- path: fit/params.yaml
  bytes: 75227
  sha256: 0582f7466a44b1c709d7feaee55d0776f5a3809d9a20b6d2e71c55c828c33da9
- path: benchmarks.csv
  bytes: 13413
  sha256: a08a61e05d6191d0878f774c58e799a22f20a14e77f22ef5ab4501d9bdb4e3aa
- path: cyclic_comparison.csv
  bytes: 266
  sha256: 136dc9c0bc631b7ba49bedf728c78e3531dddb6a93ce51db61b1dc620c061851
- path: figures/F01_stress.png
  bytes: 148685
  sha256: c40a51d6d388fce0855bab0340d2094116f13cf2f3a9b319ddeaaff1616df18b
- path: figures/F03_fabric.png
  bytes: 182488
  sha256: e225da78173e9644fa67d2d8b4fa7eef7880dbc49a3188aaf75bfb8aaf07912a
- path: figures/F06_long.png
  bytes: 358399
  sha256: 5694be1d248fb467e6a71a23b75603d5389e842246d1b5d99fc60bb3262633e1
- path: figures/F10_bulk.png
  bytes: 115022
  sha256: 6446c092c4cc77ad41a1a7eb27fac97e3bb992fdf5135f575f2a7d7202b05b28
- path: figures/F11_A1.png
  bytes: 109233
  sha256: f4435d868a04c2cb85cd6d394f615081f8c0085db658ec5c0a35477f6f09283c
- path: figures/F12_A2.png
  bytes: 106420
  sha256: 955b3faa3a960e498686bbe3ec5026d02cd07f420f7d3d2629a60d1a68eb2214
- path: figures/F13_shear_all.png
  bytes: 223304
  sha256: 2c4a273d19cb4065a0525f8dd8f998bba8c7e15bbe2c02cf60ef132c046233fd
- path: figures/F14_cyclic.png
  bytes: 272866
  sha256: 2b034e37bd849f2012333c2cbb411e0aa914dc30909abc200aa445d716a85ef5
- path: figures/timings.png
  bytes: 110918
  sha256: 98d21ad142523c411fb981e59070bb2451e9f33d1f2b77266f594864763c3343
