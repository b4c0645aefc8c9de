# Smoke test of the whole DAG (tests/workflow/smoke.sh, CTest workflow_smoke): tens to a few
# hundred particles, fast rates, few states, so that every rule runs in a few minutes on 2 cores.
# The numbers are not physics; the point is that every file is produced and well formed.

name: tiny
results_root: results
bin: build/bin
scene: config/scenes/paper.yaml
threads: {simulation: 1, probe: 1}

particles: 125
polydispersity: 3
radius: 1.0e-3
density: 2000
seed: 1
realizations: 1
gas: {nu: 0.3, velocity: 0.1}

compression:
  nu0: 0.640
  nu_max: 0.82
  gas_rate: 5000
  rate: 2000
  series_interval: 0   # time steps between series rows; 0: the tool's default (~200-400 rows)
  options: {}
  # gas -> nu0 with --relax: nu0 is below jamming, where the relaxation criterion (E_kin/E_el)
  # may never be met; bound it (the state is then as relaxed as max-relax-steps allow)
  initial_options: {max-relax-steps: 200000}
shear:
  rate: 20000
  to: 0.2
  series_interval: 0
  options: {}
nu_main: [0.706, 0.75, 0.812]
nu_change: []                 # F2 uses the nu_main shears only
states:
  strains: [0.003, 0.0065, 0.2]   # two initial states per nu: Eq. (iso_GB) has 3 parameters
  initial_up_to: 0.0065
  steady_from: 0.1
relax: {}
moduli: {amplitude: 1.0e-6, options: {}}
probe: {options: {}}
sweep:
  nu: 0.706
  strains: [0.0065, 0.2]
  amplitudes: [1.0e-6, 1.0e-4]
  signs: ["+", "-"]
  path_amplitudes: [1.0e-6]     # the sweep's probes: no extra jobs
load_unload:
  nu: [0.706]
  strain: 0.2
  amplitudes: {small: 2.0e-6, medium: 3.0e-5, large: 1.0e-3}
  options: {probe-steps: 10000}   # slow drawn path (config.yaml, docs/probes.md)
fabric_comparison: {nu: 0.685, w: [1, 3]}
cyclic:
  nu: 0.711
  turning_points: [0.1, -0.1, 0.0]
# F15, the cyclic test beyond the paper: at a nu_main (its state is one the unloading writes
# anyway), two reversals
cyclic_independent:
  nu: 0.75
  turning_points: [0.05, -0.05, 0.0]
fit: {options: {}}         # shear_nu: shear series given to fit (default nu_main)
