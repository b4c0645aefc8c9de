# The paper's size (Kumar, Luding & Magnanimo 2014): N = 9261, rate 28.39 1/s (docs/paper_notes.md, strain rate:
# read as 1/s, not 1/us), forty states at nu = 0.706, amplitudes 1e-7 .. 1e-2. Meant for a
# cluster: snakemake --profile workflow/profiles/slurm --configfile config/paper.yaml
# (docs/workflow.md has the cost estimate). Same keys as config/config.yaml.

name: paper
results_root: results
bin: build/bin
scene: config/scenes/paper.yaml
threads: {simulation: 8, probe: 2}

particles: 9261
polydispersity: 3
radius: 1.0e-3
density: 2000
seed: 1
realizations: 1
gas: {nu: 0.3, velocity: 0.1}

compression:
  nu0: 0.640
  nu_max: 0.82
  gas_rate: 100
  rate: 28.39
  series_interval: 0   # time steps between series rows; 0: the tool's default (~200-400 rows)
  options: {}
  # gas -> nu0 with --relax: nu0 is below jamming, where the relaxation criterion (E_kin/E_el)
  # may never be met; bound it (the state is then as relaxed as max-relax-steps allow)
  initial_options: {max-relax-steps: 200000}
shear:
  rate: 28.39
  to: 0.45
  series_interval: 0
  options: {}
nu_main: [0.691, 0.706, 0.750, 0.781, 0.812]
# F2: ΔP*, ΔF_v versus nu on a finer grid (shear only)
nu_change: [0.66, 0.665, 0.67, 0.675, 0.68, 0.685, 0.69, 0.70, 0.71, 0.72, 0.73, 0.74, 0.755,
            0.76, 0.77, 0.78, 0.79, 0.80, 0.81, 0.82]
states:
  # forty states, including 0.0065 (nearly isotropic) and 0.31 (steady), at every nu_main
  strains: [0.0065, 0.01, 0.015, 0.02, 0.025, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.10,
            0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18, 0.19, 0.20, 0.21, 0.22, 0.23, 0.24,
            0.25, 0.26, 0.27, 0.28, 0.29, 0.30, 0.31, 0.32, 0.34, 0.36, 0.38, 0.40, 0.42]
  initial_up_to: 0.0065
  steady_from: 0.2
# The coarse-step hybrid relaxation: the default's damped state by the accuracy study's same-state
# test at 17x fewer steps (docs/accuracy.md; tested at N = 1000, nu = 0.706, eps_dev = 0.3)
relax: {relax-method: hybrid, switch-kinetic-ratio: 1.0e-4, relax-time-step-fraction: 0.1}
moduli: {amplitude: 1.0e-6, options: {}}
probe: {options: {}}
sweep:
  nu: 0.706
  strains: [0.0065, 0.31]
  # 1e-7 .. 1e-2, log-spaced, 3 per decade
  amplitudes: [1.0e-7, 2.15e-7, 4.64e-7, 1.0e-6, 2.15e-6, 4.64e-6, 1.0e-5, 2.15e-5, 4.64e-5,
               1.0e-4, 2.15e-4, 4.64e-4, 1.0e-3, 2.15e-3, 4.64e-3, 1.0e-2]
  signs: ["+", "-"]
  path_amplitudes: [1.0e-6, 1.0e-5, 5.0e-5, 1.0e-4]
load_unload:
  nu: [0.706, 0.812]
  strain: 0.31
  amplitudes: {small: 2.0e-6, medium: 3.0e-5, large: 1.0e-3}
  options: {probe-steps: 100000}   # slow drawn path (config.yaml, docs/probes.md)
fabric_comparison: {nu: 0.685, w: [1, 2, 3]}
cyclic:
  nu: 0.711
  turning_points: [0.4, -0.4, 0.0]
fit: {options: {}}         # shear_nu: shear series given to fit (default nu_main)
