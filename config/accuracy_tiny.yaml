# The accuracy-cost study at smoke-test size (tests/workflow/smoke.sh): every rule of
# rules/accuracy.smk runs in about a minute on 2 cores. Use with config/tiny.yaml first:
#   snakemake --configfile config/tiny.yaml config/accuracy.yaml config/accuracy_tiny.yaml
# The numbers are not physics; the point is that every file is produced and well formed.
name: accuracy_tiny
study:
  seeds: [1, 2]
  strain: 0.1
  steady_from: 0.05
  reference:
    particles: 125
    compression_rate: 2000
    time_step: 0.02
    shear_rate: 20000
    relaxation: damped
    amplitude: 1.0e-6
    probe_steps: 1000
  sweeps:
    time_step: {values: [0.04, 0.02], most_accurate: 0.02}
    shear_rate: {values: [20000, 10000], most_accurate: 10000}
    compression_rate: {values: [2000], most_accurate: 2000}
    relaxation:
      values: [damped, fire, hybrid_s1e-4, hybrid_s1e-4_dt0.1, damped_k1e-10, damped_k1e-10_p1]
      most_accurate: damped_k1e-10
      repeats: [damped_k1e-10_p1]
      seeds: [1, 2]  # (config/accuracy.yaml has more)
    amplitude: {values: [1.0e-6, 1.0e-5], most_accurate: 1.0e-6}
    probe_steps: {values: [1000], most_accurate: 1000}
    particles: {values: [125, 64], most_accurate: 125, seeds: {64: [1, 2, 3]}}
