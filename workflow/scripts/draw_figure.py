"""Draws one figure of workflow/figures.yaml: runs the script named by the rule's input
`figure_script` (rules/figures.smk) as if Snakemake had run it directly."""
import runpy

runpy.run_path(snakemake.input.figure_script, init_globals={"snakemake": snakemake},  # noqa: F821
               run_name="__main__")
