# Smoke test of a realization ensemble (tests/workflow/smoke.sh): config/tiny.yaml run on two
# independent preparations (seeds 1 and 2), so that the per-realization chains, the means the
# figures draw (mean/) and the pooled fit with its realization scatter are produced. Use over
# config/tiny.yaml:
#   snakemake --configfile config/tiny.yaml config/tiny_ensemble.yaml
# The numbers are not physics; the point is that every file is produced and well formed.
name: tiny_ensemble
realizations: 2
# F4 at the main polydispersity only: the w = 1 chain adds nothing the single-run smoke test
# does not cover
fabric_comparison: {w: [3]}
