# Figures F1-F15: one rule figure_<id> and one script each, from the table workflow/figures.yaml
# (FIGURES), PNG (in the report) and PDF; scripts/figure.py runs each rule's script. Scripts read series HDF5 files (h5py) via
# scripts/common.py; the figures that mark the paper's values depend on
# config/paper_values.yaml (PAPER_VALUES).


PLOT_PARAMS = {
    "nu_main": NU_MAIN,
    "nu_sweep": NU_SWEEP,
    "sweep_strains": SWEEP_STRAINS,
    "state_strains": STATE_STRAINS,
    "steady_from": STEADY_FROM,
    "initial_up_to": INITIAL_UP_TO,
    "lu_nus": LU_NUS,
    "lu_amplitudes": LU_AMPLITUDES,
    "fab_nu": FAB_NU,
    "fab_ws": FAB_WS,
    "cyclic_nu": CYC_NU,
    "independent_cyclic_nu": IND_NU or "",
    "polydispersity": W_MAIN,
    "config_name": NAME,
    "particles": cfg("particles"),
    "realizations": REALIZATIONS,
}


# The file sets the figures read, by the names workflow/figures.yaml gives them: the run's own
# files, or with several realizations their means (SUMMARY, rules/ensemble.smk).
FIGURE_FILES = {
    "paper_values": PAPER_VALUES,
    "shear_main": [shear_series(SUMMARY, W_MAIN, nu) for nu in NU_MAIN],
    "shear_change": [shear_series(SUMMARY, W_MAIN, nu) for nu in NU_CHANGE],
    "shear_fabric_comparison": [shear_series(SUMMARY, w, FAB_NU) for w in FAB_WS],
    "shear_sweep": shear_series(SUMMARY, W_MAIN, NU_SWEEP),
    "path_tables_main": [path_table(SUMMARY, W_MAIN, nu) for nu in NU_MAIN],
    "path_table_sweep": path_table(SUMMARY, W_MAIN, NU_SWEEP),
    "sweep_probes": [probe_sweep(SUMMARY, W_MAIN, NU_SWEEP, e, m) for m in MODES for e in SWEEP_STRAINS],
    "load_unload_probes": [
        load_unload_file(SUMMARY, W_MAIN, nu, LU_STRAIN, m, LU_AMPLITUDES[s])
        for s in ("small", "medium", "large")
        for nu in LU_NUS
        for m in MODES
    ],
    "path_probes_isotropic": path_probes("isotropic"),
    "path_probes_deviatoric": path_probes("deviatoric"),
    "fit_params": FIT_PARAMS,
    "unloading_branch_fit": model_file(W_MAIN, "unloading_fit"),
    "unloading_branch_paper": model_file(W_MAIN, "unloading_paper"),
    "model_states_fit": [model_file(W_MAIN, f"nu{nu}_fit") for nu in NU_MAIN],
    "cyclic_dem": CYC_DEM,
    "cyclic_model": CYC_MODEL,
    "independent_cyclic_dem": IND_DEM,
    "independent_cyclic_model": IND_MODEL,
}


for figure_id, entry in FIGURES.items():

    rule:
        name:
            f"figure_{figure_id}"
        input:
            **{key: FIGURE_FILES[files] for key, files in entry["input"].items()},
            # the figure's script (scripts/figure.py runs it): a change to it reruns the figure
            script=os.path.join(workflow.basedir, "scripts", entry["script"]),
        output:
            png=report(
                figure(figure_id, "png"),
                caption=f"../report/{figure_id}.rst",
                category=entry["title"],
            ),
            pdf=figure(figure_id, "pdf"),
            **{key: f"{RES}/{path}" for key, path in entry.get("output", {}).items()},
        params:
            # PLOT_PARAMS, with the entry's renames (F15 reads independent_cyclic_nu as cyclic_nu)
            **{**PLOT_PARAMS, **{k: PLOT_PARAMS[v] for k, v in entry.get("params", {}).items()}},
            figure_id=figure_id,
            script=entry["script"],
        log:
            log(f"figure_{figure_id}"),
        benchmark:
            bench(f"figure_{figure_id}")
        threads: 1
        script:
            "../scripts/figure.py"


rule timings:
    """Per-rule wall-clock totals from every benchmark file of this run (for docs/workflow.md)."""
    input:
        [figure(f, "png") for f in ENABLED] + TABLE_FILES,
    output:
        csv=f"{RES}/benchmarks.csv",
        png=report(figure_timings("png"), caption="../report/timings.rst", category="Timings"),
    params:
        bench_dir=lambda wildcards, output: os.path.join(os.path.dirname(output.csv), "benchmarks"),
        config_name=NAME,
    log:
        log("timings"),
    threads: 1
    script:
        "../scripts/timings.py"


rule report_html:
    """One self-contained HTML page with every figure, caption, Table 1 and the timings
    (works offline; `snakemake --report` needs to download its JavaScript)."""
    input:
        figures=[figure(f, "png") for f in ENABLED],
        captions=[os.path.join(workflow.basedir, "report", f"{f}.rst") for f in ENABLED],
        description=os.path.join(workflow.basedir, "report", "workflow.rst"),
        table=TABLE_FILES[1],
        params=FIT_PARAMS,
        benchmarks=f"{RES}/benchmarks.csv",
        timings=figure_timings("png"),
    output:
        f"{RES}/report.html",
    params:
        config_name=NAME,
        # the run's folder (the report's own): the run records of every HDF5 file under it
        results=lambda wildcards, output: os.path.dirname(output[0]),
    log:
        log("report_html"),
    threads: 1
    script:
        "../scripts/report_html.py"
