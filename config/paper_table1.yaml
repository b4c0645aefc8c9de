# Table 1 and the cyclic comparison (F14) at the paper's size:
# N = 9261, w = 3, the paper's shear rate 28.39 1/s and time step, only the jobs that Table 1 and F14
# need (the compression branch, the five shears of nu_main with their relaxed and probed states, the
# cyclic test) and the figures built from them. Use over config/config.yaml:
#   scripts/reproduce.sh --configfile config/paper_table1.yaml        # -> results/paper_table1/
# Every other knob at the setting the accuracy study (docs/accuracy.md) found within noise of its
# most accurate one: time step 0.02 t_c, relaxation E_kin/E_el < 1e-8 (the coarse-step hybrid,
# the damped state at 17x fewer steps), probe amplitude 1e-6 with 1000 steps per probe,
# compression at 100 1/s (the study's reference). Not yet run: 257 jobs, estimated 1.9 hours on a
# 2-core machine from the measured N = 9261 jobs of docs/performance.md ("The paper's size"): the
# five shears 0.76 h, the cyclic shear 0.69 h, the preparation about 0.25 h, 40 relaxations and
# probes 0.15 h, the rest 0.1 h.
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
# F15, the independent cyclic test beyond the paper (config key cyclic_independent), is not part
# of this preset: measured on 2026-12-24 the shears ran at 2 250 steps/s (not the 3 510 of the
# estimate above), so the preset alone takes about 2.4 hours here, and F15 would add 0.4.
figures: [F01, F03, F06, F10, F11, F12, F13, F14]
