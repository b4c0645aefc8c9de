# Default reproduction (README: scripts/reproduce.sh): every figure F1-F14 and Table 1 at a
# laptop size. Target: <= ~25 minutes on 2 cores. Everything that sets the cost is a key here:
# particles, the strain rates, the number of volume fractions, of states and of probe
# amplitudes. docs/workflow.md has the cost of each step (from results/<name>/benchmarks.csv).
# Differences from the paper (config/paper.yaml): N = 1000 instead of 9261, rates of 100 1/s
# instead of 28.39 (shear and compression), 5 + 8 volume fractions, 8 states per nu, 4 probe
# amplitudes. Measured costs: docs/workflow.md (about 13-15 minutes on 2 cores).
# Every key, its type, unit and range: workflow/schemas/config.schema.yaml (checked when the
# workflow loads; a misspelt key stops it).

name: default              # results/<name>/
results_root: results
bin: build/bin             # the built tools (scripts/build.sh)
scene: config/scenes/paper.yaml   # contact law, damping, time step (stored in every state)
threads:
  # generate/compress/shear. At N = 1000 a second thread gains nothing on this machine
  # (shear --to 0.003 of a dense state: 0.50 s on 1 thread, 0.54 s on 2, 2026-12-15), so the
  # independent chains (w = 1, 2, 3; the shear runs) run side by side instead; results are
  # bit-identical for any thread count. Use 2 or more from N ~ 5000 (N = 9261: x2.08).
  simulation: 1
  probe: 1                 # relax/probe: many small independent jobs

# --- sample ------------------------------------------------------------------------------------
particles: 1000
polydispersity: 3          # w = r_max / r_min of the main runs
radius: 1.0e-3             # <r> [m]
density: 2000              # [kg/m^3]
seed: 1
realizations: 1            # independent preparations (seeds seed, seed + 1, ...): docs/workflow.md
gas: {nu: 0.3, velocity: 0.1}

# --- preparation (section 3) -------------------------------------------------------------------
compression:
  nu0: 0.640
  nu_max: 0.82
  gas_rate: 1000           # true volumetric strain rate of gas -> nu0 [1/s]
  rate: 100                # loading and unloading [1/s] (paper: 28.39)
  series_interval: 0   # time steps between series rows; 0: the tool's default (~200-400 rows)
  options: {}              # further options of every compress, e.g. {relax-method: fire}
  # gas -> nu0 with --relax: nu0 is below jamming, where the relaxation criterion (E_kin/E_el)
  # may never be met; bound it (the state is then as relaxed as max-relax-steps allow)
  initial_options: {max-relax-steps: 200000}

# --- shear tests (section 3) -------------------------------------------------------------------
shear:
  rate: 100                # shear rate [1/s] (paper: 28.39; eps_dev grows at sqrt(2) x rate)
  to: 0.35                 # final eps_dev
  series_interval: 0
  options: {}
nu_main: [0.691, 0.706, 0.750, 0.781, 0.812]           # F1, F3, F10-F13 (the text names 0.706, 0.812)
nu_change: [0.66, 0.67, 0.68, 0.72, 0.735, 0.765, 0.795, 0.80]   # F2 only: shear, no probes

# --- states along the path, relaxed and probed (section 4) --------------------------------------
states:
  strains: [0.0065, 0.02, 0.04, 0.07, 0.11, 0.17, 0.24, 0.31]   # at every nu_main
  initial_up_to: 0.0065    # "initial" (nearly isotropic) states: eps_dev <= this
  steady_from: 0.2         # steady-state averages: eps_dev >= this
relax: {}                  # relax options, e.g. {relax-method: fire, kinetic-tolerance: 1.0e-8}
moduli:
  amplitude: 1.0e-6        # probe --moduli amplitude (3 d eps_v and d eps_dev)
  options: {}
probe:
  options: {}              # e.g. {rate: 1.0e-2} (probe strain rate [1/s])

# Amplitude sweeps (F6-F8) of the nearly isotropic and the steady state at sweep.nu, and the
# probes of every state along the path at sweep.nu (panels (a) of F10-F13).
sweep:
  nu: 0.706
  strains: [0.0065, 0.31]
  amplitudes: [1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3]
  signs: ["+", "-"]
  path_amplitudes: [1.0e-5]

# Load-unload probes (F9): steady state of two nu, small/medium/large amplitude.
load_unload:
  nu: [0.706, 0.812]
  strain: 0.31
  amplitudes: {small: 2.0e-6, medium: 3.0e-5, large: 1.0e-3}
  # The path is drawn, so its strain must be slow: over 1000 steps (probe's default) the lag
  # of dashpot and inertia makes a loop of 45 % of the response at any amplitude; 1e5 steps
  # leave < 0.5 % below the elastic limit (docs/probes.md, "Rate of a drawn path").
  options: {probe-steps: 100000}

fabric_comparison: {nu: 0.685, w: [1, 2, 3]}   # F4

# Cyclic test (F14): DEM (shear --turning-points) and the model (predict).
cyclic:
  nu: 0.711
  turning_points: [0.3, -0.3, 0.0]   # eps_dev: load to +0.3, reverse to -0.3, reload to 0
  # model_path: "dev:+0.3,dev:-0.6,dev:+0.3"   # predict --path; default from turning_points

fit:
  options: {}               # e.g. {g3: 1.22} to fix g3, {initial-strain-limit: 0.0065}
  # shear_nu: [...]         # shear series for fit (default nu_main)
