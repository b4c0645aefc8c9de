# The model (paper sections 4.3 and 5): fit of the moduli relations (Table moduli_param,
# s_dev^max, F_dev^max, beta_F) and the prediction of the cyclic shear test.


rule fit:
    """Fits Eqs. (B), (A_1), (A_2), (iso_GB), (G) and the shear-evolution parameters to the
    unloading branch, the moduli of every probed state and the shear series of one realization;
    Table 1. With one realization this is the run's fit (fit/params.yaml)."""
    input:
        unpack(lambda wc: fit_inputs(wc.real)),
    output:
        params=fit_file("{real}", "params.yaml"),
        h5=fit_file("{real}", "params.h5"),
        table=report(
            fit_file("{real}", "table.csv"),
            caption="../report/T1.rst",
            category="T1 fit parameters",
        ),
        markdown=fit_file("{real}", "table.md"),
    params:
        bin=BIN,
        prefix=lambda wildcards, output: output.markdown[: -len(".md")],
        scene=FIT_SCENE,
        extra=options(("fit", "options")),
    log:
        log("fit", "{real}main"),
    benchmark:
        bench("fit", "{real}main")
    threads: 1
    shell:
        FIT_SHELL


rule predict_cyclic:
    """The incremental model along the DEM cyclic path, from the measured initial state of one
    realization (with the run's fit: the pooled one with several realizations)."""
    input:
        params=FIT_PARAMS,
        initial=cyclic_file("{real}", "{w}", "{nu}", "initial_measure"),
    output:
        cyclic_file("{real}", "{w}", "{nu}", "model"),
    params:
        bin=BIN,
        path=lambda wc: cyclic_model_path(wc.nu),
        extra=options(("cyclic", "predict_options")),
    log:
        log("predict_cyclic", "{real}w{w}_nu{nu}"),
    benchmark:
        bench("predict_cyclic", "{real}w{w}_nu{nu}")
    threads: 1
    shell:
        "{params.bin}/predict --params {input.params} --in {input.initial} --path '{params.path}'"
        " {params.extra} --out {output} > {log} 2>&1"


rule smooth_unloading_branch:
    """F_v(nu) of the unloading branch smoothed for Eq. (B), which needs d ln F_v / d(-eps_v):
    a cubic in ln(nu) through the rows from 1 % above the fitted nu_c (row-to-row gradients of a
    finite packing are noise). With several realizations: their mean branch (realization_mean)."""
    input:
        compression=compress_file(SUMMARY, "{w}", "unloading"),
        fit=FIT_PARAMS,
    output:
        model_file("{w}", "unloading_smoothed"),
    log:
        log("smooth_unloading_branch", "w{w}"),
    benchmark:
        bench("smooth_unloading_branch", "w{w}")
    threads: 1
    script:
        "../scripts/smooth_branch.py"


rule model_moduli:
    """The moduli relations (Eqs. B, A_1/B, A_2/B, iso_GB, G/B) with our fit or the paper's
    Table 1, evaluated by predict at measured states: the lines of F10 and F13."""
    input:
        states=moduli_states,
        fit=FIT_PARAMS,
    output:
        model_file("{w}", "{states}_{source}"),
    wildcard_constraints:
        states="unloading|nu[0-9.]+",
        source="fit|paper",
    params:
        bin=BIN,
        parameters=lambda wildcards, input: (
            "--paper-table" if wildcards.source == "paper" else f"--params {input.fit}"
        ),
    log:
        log("model_moduli", "w{w}_{states}_{source}"),
    benchmark:
        bench("model_moduli", "w{w}_{states}_{source}")
    threads: 1
    shell:
        "{params.bin}/predict {params.parameters} --moduli-at {input.states} --out {output}"
        " > {log} 2>&1"
