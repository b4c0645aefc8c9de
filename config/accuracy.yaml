# The accuracy-cost study (docs/accuracy.md): scripts/reproduce.sh --configfile config/accuracy.yaml
#
# Every knob that trades accuracy for time is swept around the reference setting with the others
# held at it, on several realizations (seeds). One realization is one preparation chain
# (generate -> compress to nu0 -> load to nu_max -> unload to study.nu), one undrained shear to
# study.strain, one relaxation of the sheared state and one probe --moduli of the relaxed state.
# A knob changes its own stage and everything downstream of it; everything upstream is shared
# with the reference. Deviations are paired by seed (setting minus reference of the same
# realization), so that the realization scatter, which is common to both, cancels; what is left
# is the knob's bias and the noise it adds itself. Results go to results/accuracy/study/.

name: accuracy
figures: []                  # the study only: no reproduction figures, no Table 1

study:
  nu: 0.706                  # the volume fraction of the studied shear test (one of the paper's)
  strain: 0.3                # eps_dev of the sheared state that is relaxed and probed
  steady_from: 0.2           # steady-state averages of the shear series: eps_dev >= this
  seeds: [1, 2, 3]           # realizations of every setting (generate --seed)

  # The reference setting = the default run's (config/config.yaml and the tools' defaults).
  reference:
    particles: 1000
    compression_rate: 100    # loading/unloading true volumetric strain rate [1/s]
    time_step: 0.02          # dt / t_c of the smallest pair (scene time_step.fraction_of_contact_duration)
    shear_rate: 100          # [1/s]
    relaxation: damped       # a key of `relaxations`
    amplitude: 1.0e-6        # probe --moduli amplitude
    probe_steps: 1000        # time steps over which a probe strain is applied

  # Relaxation protocols, by name: relax options and scene changes of the relaxation only.
  relaxations:
    damped: {}                                      # relax's defaults: damped, E_kin/E_el < 1e-8
    damped_k1e-6: {options: {kinetic-tolerance: 1.0e-6, force-tolerance: 1.0e-2}}
    damped_k1e-7: {options: {kinetic-tolerance: 1.0e-7, force-tolerance: 1.0e-3}}
    damped_k1e-10: {options: {kinetic-tolerance: 1.0e-10, force-tolerance: 1.0e-5}}
    damped_gb1: {background_damping: 1.0}          # 10x the paper's gamma_b
    damped_gb0.01: {background_damping: 0.01}      # 1/10 of it
    fire: {options: {relax-method: fire}}
    fire_k1e-12: {options: {relax-method: fire, kinetic-tolerance: 1.0e-12, force-tolerance: 1.0e-9}}
    # the scene's dynamics until E_kin/E_el < switch, then FIRE to the default criteria
    hybrid_s1e-2: {options: {relax-method: hybrid, switch-kinetic-ratio: 1.0e-2}}
    hybrid_s3e-3: {options: {relax-method: hybrid, switch-kinetic-ratio: 3.0e-3}}
    hybrid_s1e-3: {options: {relax-method: hybrid, switch-kinetic-ratio: 1.0e-3}}
    hybrid_s1e-4: {options: {relax-method: hybrid, switch-kinetic-ratio: 1.0e-4}}
    hybrid_s1e-5: {options: {relax-method: hybrid, switch-kinetic-ratio: 1.0e-5}}
    # the scene's dynamics at a coarser time step (dt / t_c of the smallest pair) in the damped
    # phase; the shear's step (time_step above) is unchanged
    damped_dt0.05: {options: {relax-time-step-fraction: 0.05}}
    damped_dt0.1: {options: {relax-time-step-fraction: 0.1}}
    hybrid_s1e-3_dt0.1: {options: {relax-method: hybrid, switch-kinetic-ratio: 1.0e-3, relax-time-step-fraction: 0.1}}
    hybrid_s1e-4_dt0.05: {options: {relax-method: hybrid, switch-kinetic-ratio: 1.0e-4, relax-time-step-fraction: 0.05}}
    hybrid_s1e-4_dt0.1: {options: {relax-method: hybrid, switch-kinetic-ratio: 1.0e-4, relax-time-step-fraction: 0.1}}
    # The most accurate protocol again, from the same sheared states with every velocity perturbed
    # by 1e-12 of the rms velocity (seeds 1-3): its own reproducibility (docs/accuracy.md)
    damped_k1e-10_p1: {options: {kinetic-tolerance: 1.0e-10, force-tolerance: 1.0e-5, perturb-velocities: 1.0e-12, perturb-seed: 1}}
    damped_k1e-10_p2: {options: {kinetic-tolerance: 1.0e-10, force-tolerance: 1.0e-5, perturb-velocities: 1.0e-12, perturb-seed: 2}}
    damped_k1e-10_p3: {options: {kinetic-tolerance: 1.0e-10, force-tolerance: 1.0e-5, perturb-velocities: 1.0e-12, perturb-seed: 3}}
    damped_k1e-10_p4: {options: {kinetic-tolerance: 1.0e-10, force-tolerance: 1.0e-5, perturb-velocities: 1.0e-12, perturb-seed: 4}}

  # One sweep per knob: its values (the reference's among them) and the one taken as the most
  # accurate affordable (deviations are measured from it).
  sweeps:
    time_step: {values: [0.1, 0.05, 0.02, 0.01], most_accurate: 0.01}
    shear_rate: {values: [300, 100, 28.39], most_accurate: 28.39}
    compression_rate: {values: [300, 100], most_accurate: 100}
    relaxation:
      values: [damped_k1e-6, damped_k1e-7, damped, damped_k1e-10, damped_gb1, damped_gb0.01, fire,
               fire_k1e-12, hybrid_s1e-2, hybrid_s3e-3, hybrid_s1e-3, hybrid_s1e-4,
               hybrid_s1e-5, damped_dt0.05, damped_dt0.1, hybrid_s1e-3_dt0.1, hybrid_s1e-4_dt0.05,
               hybrid_s1e-4_dt0.1, damped_k1e-10_p1, damped_k1e-10_p2, damped_k1e-10_p3,
               damped_k1e-10_p4]
      most_accurate: damped_k1e-10
      repeats: [damped_k1e-10_p1, damped_k1e-10_p2, damped_k1e-10_p3, damped_k1e-10_p4]
      seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]  # more realizations than the other sweeps: the same-state test
    amplitude: {values: [1.0e-8, 1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3], most_accurate: 1.0e-7}
    probe_steps: {values: [100, 1000, 10000], most_accurate: 10000}
    # One large sample against several small ones: seeds per particle number (the reference's
    # 1000 uses study.seeds). Not paired (different samples): compared by mean and its error.
    particles: {values: [500, 1000, 2000], most_accurate: 2000, seeds: {500: [1, 2, 3, 4, 5, 6], 2000: [1]}}
