# snakemake --profile workflow/profiles/slurm --configfile config/paper.yaml
#
# Runs every job as a SLURM batch job through Snakemake 7's built-in SLURM executor (--slurm,
# Snakemake >= 7.19). Each rule's `threads` becomes --cpus-per-task; `resources` below give
# memory and wall time per job. Submit from a login node; the working directory (repo root with
# build/bin built for the compute nodes) must be on a shared file system.
# Edit slurm_account and slurm_partition for your site (or drop them where there is a default).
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
restart-times: 1
rerun-triggers: [mtime, params, input, software-env, code]
default-resources:
  - slurm_account=ACCOUNT
  - slurm_partition=PARTITION
  - mem_mb=4000
  - runtime=240           # minutes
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
set-resources:
  - compress_unload:runtime=1440
  - compress_load:runtime=1440
  - shear:runtime=2880
  - shear_cyclic:runtime=2880
  - probe_moduli:mem_mb=8000
  - fit:runtime=60
