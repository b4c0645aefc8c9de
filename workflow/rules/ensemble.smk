# Several realizations (config key `realizations`): the realizations' means that the figures
# read, and the pooled fit with the realization-to-realization scatter of every parameter. With
# one realization nothing here is defined: the figures read the run's own files.

if ENSEMBLE:
    # The means, in two jobs: the unloading branch that the pooled fit reads, and the files the
    # enabled figures read (FIGURE_FILES; the model's cyclic test among them needs the fit).
    MEAN_GROUPS = {
        "unloading": [mean_of(compress_file(SUMMARY, W_MAIN, "unloading"))],
        "figures": [
            mean_of(path)
            for path in sorted(
                {
                    path
                    for fid in ENABLED
                    for files in FIGURES[fid]["input"].values()
                    for path in (
                        [FIGURE_FILES[files]]
                        if isinstance(FIGURE_FILES[files], str)
                        else FIGURE_FILES[files]
                    )
                    if path.startswith(f"{RES}/{SUMMARY}")
                }
            )
        ],
    }

    for group, means in MEAN_GROUPS.items():

        rule:
            """The realizations' mean of each file of the group, with the standard error of
            each column (<column>_standard_error) and the realizations' files named
            (docs/workflow.md); one job per group, not per file (each would start Python)."""
            name:
                f"realization_mean_{group}"
            input:
                [f for _, files, _ in means for f in files],
            output:
                [mean for mean, _, _ in means],
            params:
                means=means,
            log:
                log(f"realization_mean_{group}"),
            benchmark:
                bench(f"realization_mean_{group}")
            threads: 1
            script:
                "../scripts/realization_mean.py"

    rule fit_pooled:
        """The same fit on every realization's data at once (the pooled fit): all path tables
        and shear series; the unloading branch as the realizations' mean at equal nu (fit reads
        one compression series; the realizations share the path in nu, so least squares on the
        mean is least squares on the pooled rows)."""
        input:
            compression=compress_file(SUMMARY, W_MAIN, "unloading"),
            moduli=[f for real in REALS for f in fit_inputs(real)["moduli"]],
            shear=[f for real in REALS for f in fit_inputs(real)["shear"]],
            scene=[SCENE] if SCENE else [],
        output:
            params=fit_file("", "pooled/params.yaml"),
            h5=fit_file("", "pooled/params.h5"),
            table=fit_file("", "pooled/table.csv"),
            markdown=fit_file("", "pooled/table.md"),
        params:
            bin=BIN,
            prefix=lambda wildcards, output: output.markdown[: -len(".md")],
            scene=FIT_SCENE,
            extra=options(("fit", "options")),
        log:
            log("fit_pooled"),
        benchmark:
            bench("fit_pooled")
        threads: 1
        shell:
            FIT_SHELL

    rule fit_ensemble:
        """Each parameter and Table-1 quantity of the pooled fit with the standard error of the
        per-realization values (their realization-to-realization scatter): fit/params.yaml (the
        pooled fit's, plus `realizations`) and Table 1 (fit/table.md, .csv)."""
        input:
            pooled=rules.fit_pooled.output.params,
            pooled_table=rules.fit_pooled.output.table,
            realizations=[fit_file(real, "params.yaml") for real in REALS],
            realization_tables=[fit_file(real, "table.csv") for real in REALS],
        output:
            params=FIT_PARAMS,
            table=report(TABLE_FILES[1], caption="../report/T1.rst", category="T1 fit parameters"),
            markdown=TABLE_FILES[0],
        params:
            seeds=[realization_seed(real) for real in REALS],
        log:
            log("fit_ensemble"),
        benchmark:
            bench("fit_ensemble")
        threads: 1
        script:
            "../scripts/fit_ensemble.py"
