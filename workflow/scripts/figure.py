"""figure: runs the script of one rule figure_<id> (params.script, from workflow/figures.yaml).
A `script:` path in the loop of rules/figures.smk would be evaluated when the job runs, after
the loop has ended, so that every figure rule ran the last figure's script; a parameter is
evaluated as the rule is defined, so the rule names its script there and this one runs it."""
import os
import runpy

runpy.run_path(os.path.join(snakemake.scriptdir, snakemake.params.script),  # noqa: F821
               init_globals={"snakemake": snakemake}, run_name="__main__")  # noqa: F821
