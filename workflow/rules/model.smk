# The model (paper sections 4.3 and 5): fit of the moduli relations (Table moduli_param,
# s_dev^max, F_dev^max, beta_F) and the prediction of the cyclic shear test.


rule fit:
    """Fits Eqs. (B), (A_1), (A_2), (iso_GB), (G) and the shear-evolution parameters to the
    unloading branch, the moduli of every probed state and the shear series; Table 1."""
    input:
        compression=f"{RES}/compress/w{W_MAIN}/unloading.h5",
        moduli=[path_table(W_MAIN, nu) for nu in NU_MAIN],
        shear=[shear_series(W_MAIN, nu) for nu in FIT_SHEAR_NUS],
    output:
        params=FIT_PARAMS,
        h5=FIT_H5,
        table=report(
            TABLE_FILES[1],
            caption="../report/T1.rst",
            category="T1 fit parameters",
        ),
        markdown=TABLE_FILES[0],
    params:
        bin=BIN,
        prefix=lambda wildcards, output: output.markdown[: -len(".md")],
        extra=options(("fit", "options")),
    conda:
        "../envs/tools.yaml"
    log:
        log("fit"),
    benchmark:
        bench("fit")
    threads: 1
    shell:
        "{params.bin}/fit --compression {input.compression} --moduli {input.moduli}"
        " --shear {input.shear} {params.extra} --out {output.params} --out-h5 {output.h5}"
        " --table {params.prefix} > {log} 2>&1"


rule predict_cyclic:
    """The incremental model along the DEM cyclic path, from the measured initial state."""
    input:
        params=FIT_PARAMS,
        initial=f"{RES}/cyclic/w{{w}}/nu{{nu}}/initial_measure.h5",
    output:
        f"{RES}/cyclic/w{{w}}/nu{{nu}}/model.h5",
    params:
        bin=BIN,
        path=cfg("cyclic", "model_path")
        or ",".join(
            "dev:%+g" % (b - a) for a, b in zip([0.0] + CYC_TURNING[:-1], CYC_TURNING)
        ),
        extra=options(("cyclic", "predict_options")),
    conda:
        "../envs/tools.yaml"
    log:
        log("predict_cyclic", "w{w}_nu{nu}"),
    benchmark:
        bench("predict_cyclic", "w{w}_nu{nu}")
    threads: 1
    shell:
        "{params.bin}/predict --params {input.params} --in {input.initial} --path '{params.path}'"
        " {params.extra} --out {output} > {log} 2>&1"


rule smooth_unloading_branch:
    """F_v(nu) of the unloading branch smoothed for Eq. (B), which needs d ln F_v / d(-eps_v):
    a cubic in ln(nu) through the rows from 1 % above the fitted nu_c (row-to-row gradients of a
    finite packing are noise)."""
    input:
        compression=f"{RES}/compress/w{{w}}/unloading.h5",
        fit=FIT_PARAMS,
    output:
        f"{RES}/model/w{{w}}/unloading_smoothed.h5",
    conda:
        "../envs/python.yaml"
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
        f"{RES}/model/w{{w}}/{{states}}_{{source}}.h5",
    wildcard_constraints:
        states="unloading|nu[0-9.]+",
        source="fit|paper",
    params:
        bin=BIN,
        parameters=lambda wildcards, input: (
            "--paper-table" if wildcards.source == "paper" else f"--params {input.fit}"
        ),
    conda:
        "../envs/tools.yaml"
    log:
        log("model_moduli", "w{w}_{states}_{source}"),
    benchmark:
        bench("model_moduli", "w{w}_{states}_{source}")
    threads: 1
    shell:
        "{params.bin}/predict {params.parameters} --moduli-at {input.states} --out {output}"
        " > {log} 2>&1"
