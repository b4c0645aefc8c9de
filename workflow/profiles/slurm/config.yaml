# snakemake --profile workflow/profiles/slurm --configfile config/paper.yaml
#
# Runs every job as a SLURM batch job through Snakemake 7's built-in SLURM executor (--slurm,
# Snakemake >= 7.19; tested with Debian's 7.21 on a one-node SLURM 22.05: tests/workflow/slurm.sh,
# CTest workflow_slurm). Each job is `sbatch --wrap 'snakemake ...'`, which runs the rule's command
# as an `srun` step; a rule's `threads` become --cpus-per-task, `resources` below become
# -p (slurm_partition), -A (slurm_account), --mem (mem_mb) and -t (runtime, minutes).
# Submit from a login node; the working directory (repository root, with build/bin built for the
# compute nodes) and the results must be on a file system the nodes share.
# For your site: set slurm_partition and slurm_account below (docs/workflow.md "SLURM"), or drop
# either line where the site has a default. With slurm_account set the executor checks it with
# `sacctmgr` (needs the accounting database); without it, it guesses one with `sacct`.
# Job status is asked once per 30 s (the executor's rate whenever --max-status-checks-per-second
# is above 1); the test asks every second with --max-status-checks-per-second 1.
# Nothing in the workflow changes between local and cluster runs.
#
# Without the --slurm executor (older Snakemake), the generic form is equivalent:
#   cluster: "sbatch --account=ACCOUNT --partition=PARTITION --cpus-per-task={threads}
#             --mem={resources.mem_mb} --time={resources.runtime} --output=slurm-%j.out"
#   (and remove `slurm: true`).
slurm: true
jobs: 200                 # jobs queued at once
cores: 512                # upper bound of cores used at once across the cluster
latency-wait: 60          # shared file systems can be slow to show new files
rerun-incomplete: true
keep-going: true
printshellcmds: true
show-failed-logs: true
max-jobs-per-second: 5
# A job that fails (or hits its time limit) is submitted once more. compress, shear and relax
# checkpoint every 300 s and on SIGTERM (which SLURM sends at the time limit) and run with
# --resume, so the second attempt continues where the first stopped.
restart-times: 1
rerun-triggers: [mtime, params, input, software-env, code]
default-resources:
  - slurm_account=ACCOUNT
  - slurm_partition=PARTITION
  # Memory: measured only at the smoke size (N = 125: every tool < 25 MB, figure scripts
  # < 160 MB resident; benchmarks.csv, max_rss_MB); the paper's size (N = 9261) is not measured,
  # so these are generous. Lower them from results/<name>/benchmarks.csv after a first run.
  - mem_mb=4000
  # Wall time [minutes] of the rules not named below (measure, gather_*, figures, fit, predict,
  # report: seconds each at every size).
  - runtime=30
set-threads:              # override config threads per rule for the paper size
  - compress_initial=8
  - compress_load=8
  - compress_unload=8
  - shear=8
  - shear_cyclic=8
  - relax=2
  - probe=2
  - probe_moduli=2
  - probe_load_unload=2
# Wall-time limits [minutes] for config/paper.yaml (N = 9261, rate 28.39 1/s): about 3x the
# one-thread estimate from the measured costs (docs/workflow.md "Cost": 19 000 steps/s at
# N = 1000 on one thread, time ~ N x steps, Δt = 4.56 ns), so they hold even where the threads
# gain nothing. Estimates for one job on one thread:
#   compress_initial  1.9e6 steps (gas -> 0.64 at 100 1/s, <= 2e5 relax steps)   ~15 min
#   compress_load     1.9e6 steps (0.64 -> 0.82 at 28.39 1/s)                    ~16 min
#   compress_unload   1.9e6 steps + 25 relaxations (~1 min each)                  ~40 min
#   shear             2.5e6 steps (to eps_dev 0.45)                              ~20 min
#   shear_cyclic      8.7e6 steps (+-0.4 and back)                               ~70 min
#   relax             ~1.4e5 steps                                               ~1 min
#   probe_moduli, probe, probe_load_unload                                       < 1 min
# config/config.yaml's jobs are 5-50x shorter and fit the same limits.
set-resources:
  - compress_initial:runtime=60
  - compress_load:runtime=60
  - compress_unload:runtime=120
  - shear:runtime=90
  - shear_cyclic:runtime=240
  - relax:runtime=15
  - probe_moduli:runtime=30
  - probe_moduli:mem_mb=8000   # linear response: a sparse factorization of the 3N x 3N stiffness
  - probe:runtime=15
  - probe_load_unload:runtime=15
