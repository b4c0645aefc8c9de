# The figures of Kumar, Luding & Magnanimo (2014) the workflow draws: the one list read by
# rules/common.smk and rules/figures.smk (one rule figure_<id> per entry), by
# tests/workflow/check_outputs.py (the files a run must produce) and by
# tests/workflow/check_tables.py (the docs' figure table and the report captions follow it).
# By id (figures/<id>_<name>.png and .pdf; the config key `figures` picks ids):
#   name     the rest of the file name: the paper's label of the figure
#   script   workflow/scripts/<script> draws it
#   title    its category in Snakemake's report; the caption is workflow/report/<id>.rst
#   input    the script's inputs: input name -> a file set of rules/figures.smk (FIGURE_FILES)
#   output   further outputs besides the PNG and the PDF: output name -> path under results/<name>/
#   params   the script reads these plot parameters (rules/figures.smk PLOT_PARAMS) under other
#            names: name the script reads -> parameter
#   needs    drawn by default only where the config sets this key (a figure beyond the paper)

F01:
  name: stress
  script: fig_f01_stress.py
  title: F1 stress along the shear path
  input: {shear: shear_main}
F02:
  name: changewithnu
  script: fig_f02_changewithnu.py
  title: F2 change with volume fraction
  input: {paper: paper_values, shear: shear_change, paths: path_tables_main}
F03:
  name: fabric
  script: fig_f03_fabric.py
  title: F3 fabric along the shear path
  input: {shear: shear_main}
F04:
  name: fabriccomparison
  script: fig_f04_fabriccomparison.py
  title: F4 fabric definitions
  input: {shear: shear_fabric_comparison}
F05:
  name: schematic
  script: fig_f05_schematic.py
  title: F5 chosen states
  input: {shear: shear_sweep, path: path_table_sweep}
F06:
  name: long
  script: fig_f06_long.py
  title: F6 probe amplitude sweeps
  input: {paper: paper_values, probes: sweep_probes, path: path_table_sweep, fit: fit_params}
F07:
  name: coordination_probes
  script: fig_f07_coordination.py
  title: F7 coordination change in probes
  input: {paper: paper_values, probes: sweep_probes}
F08:
  name: BGampli
  script: fig_f08_bgampli.py
  title: F8 moduli versus amplitude
  input: {paper: paper_values, probes: sweep_probes, path: path_table_sweep}
F09:
  name: elas
  script: fig_f09_elas.py
  title: F9 loading-unloading probes
  input: {probes: load_unload_probes}
F10:
  name: bulk
  script: fig_f10_bulk.py
  title: F10 bulk modulus
  input: {paper: paper_values, probes: path_probes_isotropic, paths: path_tables_main,
          fit: fit_params, branch_fit: unloading_branch_fit, branch_paper: unloading_branch_paper}
F11:
  name: A1
  script: fig_f11_a1.py
  title: F11 first anisotropy modulus
  input: {paper: paper_values, probes: path_probes_deviatoric, paths: path_tables_main,
          fit: fit_params}
F12:
  name: A2
  script: fig_f12_a2.py
  title: F12 second anisotropy modulus
  input: {paper: paper_values, probes: path_probes_isotropic, paths: path_tables_main,
          fit: fit_params}
F13:
  name: shear_all
  script: fig_f13_shear_all.py
  title: F13 octahedral shear modulus
  input: {paper: paper_values, probes: path_probes_deviatoric, paths: path_tables_main,
          fit: fit_params, model_states: model_states_fit, branch_fit: unloading_branch_fit,
          branch_paper: unloading_branch_paper}
F14:
  name: cyclic
  script: fig_f14_cyclic.py
  title: F14 cyclic shear test
  input: {paper: paper_values, dem: cyclic_dem, model: cyclic_model}
  output: {comparison: cyclic_comparison.csv}
F15:
  name: cyclic_independent
  script: fig_f14_cyclic.py
  title: F15 a cyclic test beyond the paper
  input: {dem: independent_cyclic_dem, model: independent_cyclic_model}
  output: {comparison: cyclic_independent_comparison.csv}
  params: {cyclic_nu: independent_cyclic_nu}
  needs: cyclic_independent
