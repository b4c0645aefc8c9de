# Figures F1-F14 (DESIGN.md "Figures and table to reproduce"): one rule and one script each,
# PNG (in the report) and PDF. Scripts read series HDF5 files (h5py) via scripts/common.py; the
# figures that mark the paper's values depend on config/paper_values.yaml (PAPER_VALUES).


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
    "polydispersity": W_MAIN,
    "config_name": NAME,
    "particles": cfg("particles"),
}


rule figure_F01:
    input:
        shear=[shear_series(W_MAIN, nu) for nu in NU_MAIN],
    output:
        png=report(figure("F01", "png"), caption="../report/F01.rst", category="F1 stress along the shear path"),
        pdf=figure("F01", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F01"),
    benchmark:
        bench("figure_F01")
    threads: 1
    script:
        "../scripts/fig_f01_stress.py"

rule figure_F02:
    input:
        paper=PAPER_VALUES,
        shear=[shear_series(W_MAIN, nu) for nu in NU_CHANGE],
        paths=[path_table(W_MAIN, nu) for nu in NU_MAIN],
    output:
        png=report(figure("F02", "png"), caption="../report/F02.rst", category="F2 change with volume fraction"),
        pdf=figure("F02", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F02"),
    benchmark:
        bench("figure_F02")
    threads: 1
    script:
        "../scripts/fig_f02_changewithnu.py"

rule figure_F03:
    input:
        shear=[shear_series(W_MAIN, nu) for nu in NU_MAIN],
    output:
        png=report(figure("F03", "png"), caption="../report/F03.rst", category="F3 fabric along the shear path"),
        pdf=figure("F03", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F03"),
    benchmark:
        bench("figure_F03")
    threads: 1
    script:
        "../scripts/fig_f03_fabric.py"

rule figure_F04:
    input:
        shear=[shear_series(w, FAB_NU) for w in FAB_WS],
    output:
        png=report(figure("F04", "png"), caption="../report/F04.rst", category="F4 fabric definitions"),
        pdf=figure("F04", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F04"),
    benchmark:
        bench("figure_F04")
    threads: 1
    script:
        "../scripts/fig_f04_fabriccomparison.py"

rule figure_F05:
    input:
        shear=shear_series(W_MAIN, NU_SWEEP),
        path=path_table(W_MAIN, NU_SWEEP),
    output:
        png=report(figure("F05", "png"), caption="../report/F05.rst", category="F5 chosen states"),
        pdf=figure("F05", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F05"),
    benchmark:
        bench("figure_F05")
    threads: 1
    script:
        "../scripts/fig_f05_schematic.py"

rule figure_F06:
    input:
        paper=PAPER_VALUES,
        probes=[probe_sweep(W_MAIN, NU_SWEEP, e, m) for m in MODES for e in SWEEP_STRAINS],
        path=path_table(W_MAIN, NU_SWEEP),
        fit=FIT_PARAMS,
    output:
        png=report(figure("F06", "png"), caption="../report/F06.rst", category="F6 probe amplitude sweeps"),
        pdf=figure("F06", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F06"),
    benchmark:
        bench("figure_F06")
    threads: 1
    script:
        "../scripts/fig_f06_long.py"

rule figure_F07:
    input:
        paper=PAPER_VALUES,
        probes=[probe_sweep(W_MAIN, NU_SWEEP, e, m) for m in MODES for e in SWEEP_STRAINS],
    output:
        png=report(figure("F07", "png"), caption="../report/F07.rst", category="F7 coordination change in probes"),
        pdf=figure("F07", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F07"),
    benchmark:
        bench("figure_F07")
    threads: 1
    script:
        "../scripts/fig_f07_coordination.py"

rule figure_F08:
    input:
        paper=PAPER_VALUES,
        probes=[probe_sweep(W_MAIN, NU_SWEEP, e, m) for m in MODES for e in SWEEP_STRAINS],
        path=path_table(W_MAIN, NU_SWEEP),
    output:
        png=report(figure("F08", "png"), caption="../report/F08.rst", category="F8 moduli versus amplitude"),
        pdf=figure("F08", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F08"),
    benchmark:
        bench("figure_F08")
    threads: 1
    script:
        "../scripts/fig_f08_bgampli.py"

rule figure_F09:
    input:
        probes=[load_unload_file(W_MAIN, nu, LU_STRAIN, m, LU_AMPLITUDES[s]) for s in ('small', 'medium', 'large') for nu in LU_NUS for m in MODES],
    output:
        png=report(figure("F09", "png"), caption="../report/F09.rst", category="F9 loading-unloading probes"),
        pdf=figure("F09", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F09"),
    benchmark:
        bench("figure_F09")
    threads: 1
    script:
        "../scripts/fig_f09_elas.py"

rule figure_F10:
    input:
        paper=PAPER_VALUES,
        probes=path_probes('isotropic'),
        paths=[path_table(W_MAIN, nu) for nu in NU_MAIN],
        fit=FIT_PARAMS,
        branch_fit=f"{RES}/model/w{W_MAIN}/unloading_fit.h5",
        branch_paper=f"{RES}/model/w{W_MAIN}/unloading_paper.h5",
    output:
        png=report(figure("F10", "png"), caption="../report/F10.rst", category="F10 bulk modulus"),
        pdf=figure("F10", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F10"),
    benchmark:
        bench("figure_F10")
    threads: 1
    script:
        "../scripts/fig_f10_bulk.py"

rule figure_F11:
    input:
        paper=PAPER_VALUES,
        probes=path_probes('deviatoric'),
        paths=[path_table(W_MAIN, nu) for nu in NU_MAIN],
        fit=FIT_PARAMS,
    output:
        png=report(figure("F11", "png"), caption="../report/F11.rst", category="F11 first anisotropy modulus"),
        pdf=figure("F11", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F11"),
    benchmark:
        bench("figure_F11")
    threads: 1
    script:
        "../scripts/fig_f11_a1.py"

rule figure_F12:
    input:
        paper=PAPER_VALUES,
        probes=path_probes('isotropic'),
        paths=[path_table(W_MAIN, nu) for nu in NU_MAIN],
        fit=FIT_PARAMS,
    output:
        png=report(figure("F12", "png"), caption="../report/F12.rst", category="F12 second anisotropy modulus"),
        pdf=figure("F12", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F12"),
    benchmark:
        bench("figure_F12")
    threads: 1
    script:
        "../scripts/fig_f12_a2.py"

rule figure_F13:
    input:
        paper=PAPER_VALUES,
        probes=path_probes('deviatoric'),
        paths=[path_table(W_MAIN, nu) for nu in NU_MAIN],
        fit=FIT_PARAMS,
        model_states=[f"{RES}/model/w{W_MAIN}/nu{nu}_fit.h5" for nu in NU_MAIN],
        branch_fit=f"{RES}/model/w{W_MAIN}/unloading_fit.h5",
        branch_paper=f"{RES}/model/w{W_MAIN}/unloading_paper.h5",
    output:
        png=report(figure("F13", "png"), caption="../report/F13.rst", category="F13 octahedral shear modulus"),
        pdf=figure("F13", "pdf"),
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F13"),
    benchmark:
        bench("figure_F13")
    threads: 1
    script:
        "../scripts/fig_f13_shear_all.py"

rule figure_F14:
    input:
        paper=PAPER_VALUES,
        dem=CYC_DEM,
        model=CYC_MODEL,
    output:
        png=report(figure("F14", "png"), caption="../report/F14.rst", category="F14 cyclic shear test"),
        pdf=figure("F14", "pdf"),
        comparison=f"{RES}/cyclic_comparison.csv",
    params:
        **PLOT_PARAMS,
    conda:
        "../envs/python.yaml"
    log:
        log("figure_F14"),
    benchmark:
        bench("figure_F14")
    threads: 1
    script:
        "../scripts/fig_f14_cyclic.py"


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
    conda:
        "../envs/python.yaml"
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
    conda:
        "../envs/python.yaml"
    log:
        log("report_html"),
    threads: 1
    script:
        "../scripts/report_html.py"
