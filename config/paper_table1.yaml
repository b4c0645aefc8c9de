# Table 1 and the cyclic comparison (F14) at the paper's size:
# N = 9261, w = 3, the paper's shear rate 28.39 1/s and time step, only the jobs that Table 1 and F14
# need (the compression branch, the five shears of nu_main with their relaxed and probed states, the
# cyclic test) and the figures built from them. Use over config/config.yaml:
#   scripts/reproduce.sh --configfile config/paper_table1.yaml        # -> results/paper_table1/
# Every other knob at the setting the accuracy study (docs/accuracy.md) found within noise of its
# most accurate one: time step 0.02 t_c, relaxation E_kin/E_el < 1e-8 (the coarse-step hybrid,
# the damped state at 17x fewer steps), probe amplitude 1e-6 with 1000 steps per probe,
# compression at 100 1/s (the study's reference). Run on 2026-12-24 from a fresh clone on this
# 2-core machine: 4825 s (1.34 h), 254 jobs, 7761 CPU seconds, beside builds and tests at nice 19
# (results/reference/paper_table1/, its provenance.yaml and benchmarks.csv): the five shears
# 318-910 s each (2 650 s in all), the cyclic shear 1 170 s, the preparation 700 s, 40 relaxations
# and 84 probes 370 s.
name: paper_table1
particles: 9261
threads: {simulation: 2, probe: 1}
shear:
  rate: 28.39
  to: 0.35
nu_change: []
# eight states per nu as in the default (two nearly isotropic for Eq. (iso_GB), the rest along the
# rise and the steady state); the paper's forty would cost five times the relaxations and probes
states:
  strains: [0.003, 0.0065, 0.02, 0.05, 0.1, 0.15, 0.25, 0.31]
relax: {relax-method: hybrid, switch-kinetic-ratio: 1.0e-4, relax-time-step-fraction: 0.1}
# F15, the independent cyclic test beyond the paper (config key cyclic_independent), is added by
# config/paper_independent.yaml given after this file, in the same results folder.
figures: [F01, F03, F06, F10, F11, F12, F13, F14]
