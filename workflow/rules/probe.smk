# Strain probes of the relaxed states (paper section 4): moduli per state (probe --moduli: DEM
# probes of both signs and linear response), amplitude sweeps (one job per mode, sign and
# amplitude, gathered per state and mode), and load-unload probes.


rule probe_moduli:
    """B, A1, A2, G^oct of one relaxed state (DEM probes +/- and linear response)."""
    input:
        f"{RES}/{{real}}relaxed/w{{w}}/nu{{nu}}/eps{{eps}}.h5",
    output:
        f"{RES}/{{real}}moduli/w{{w}}/nu{{nu}}/eps{{eps}}.h5",
    params:
        bin=BIN,
        amplitude=cfg("moduli", "amplitude", default=1e-6),
        extra=" ".join(filter(None, (options(("moduli", "options")), NO_LINEAR_RESPONSE))),
    conda:
        "../envs/tools.yaml"
    log:
        log("probe_moduli", "{real}w{w}_nu{nu}_eps{eps}"),
    benchmark:
        bench("probe_moduli", "{real}w{w}_nu{nu}_eps{eps}")
    threads: THREADS_PROBE
    shell:
        "{params.bin}/probe --in {input} --moduli --amplitude {params.amplitude} {params.extra}"
        " --threads {threads} --out {output} > {log} 2>&1"


rule probe:
    """One strain probe (mode, sign, amplitude) of a relaxed state, measured after relaxation."""
    input:
        f"{RES}/{{real}}relaxed/w{{w}}/nu{{nu}}/eps{{eps}}.h5",
    output:
        f"{RES}/{{real}}probe/w{{w}}/nu{{nu}}/eps{{eps}}/{{mode}}/{{sign}}{{amp}}.h5",
    params:
        bin=BIN,
        sign=lambda wc: SIGN_CHAR[wc.sign],
        extra=options(("probe", "options")),
    conda:
        "../envs/tools.yaml"
    log:
        log("probe", "{real}w{w}_nu{nu}_eps{eps}_{mode}_{sign}{amp}"),
    benchmark:
        bench("probe", "{real}w{w}_nu{nu}_eps{eps}_{mode}_{sign}{amp}")
    threads: THREADS_PROBE
    shell:
        "{params.bin}/probe --in {input} --mode {wildcards.mode} --amplitudes {wildcards.amp}"
        " --signs={params.sign} {params.extra} --threads {threads} --out {output} > {log} 2>&1"


rule gather_probes:
    """The probes of one state and mode, one row per (amplitude, sign), in one series file."""
    input:
        lambda wc: [
            probe_file(wc.real, wc.w, wc.nu, wc.eps, wc.mode, sign, amp)
            for amp, sign in probe_amplitudes(wc.nu, wc.eps, wc.mode)
        ],
    output:
        f"{RES}/{{real}}probe/w{{w}}/nu{{nu}}/eps{{eps}}/{{mode}}.h5",
    conda:
        "../envs/python.yaml"
    log:
        log("gather_probes", "{real}w{w}_nu{nu}_eps{eps}_{mode}"),
    benchmark:
        bench("gather_probes", "{real}w{w}_nu{nu}_eps{eps}_{mode}")
    threads: 1
    script:
        "../scripts/gather_probes.py"


rule probe_load_unload:
    """Loading then unloading probe of one amplitude (Fig. elas): the table (response and
    residual) and the series along the probe's path (--series)."""
    input:
        f"{RES}/{{real}}relaxed/w{{w}}/nu{{nu}}/eps{{eps}}.h5",
    output:
        table=f"{RES}/{{real}}loadunload/w{{w}}/nu{{nu}}/eps{{eps}}/{{mode}}/a{{amp}}.h5",
        series=f"{RES}/{{real}}loadunload/w{{w}}/nu{{nu}}/eps{{eps}}/{{mode}}/a{{amp}}.path.h5",
    params:
        bin=BIN,
        extra=options(("probe", "options"), ("load_unload", "options")),
    conda:
        "../envs/tools.yaml"
    log:
        log("probe_load_unload", "{real}w{w}_nu{nu}_eps{eps}_{mode}_a{amp}"),
    benchmark:
        bench("probe_load_unload", "{real}w{w}_nu{nu}_eps{eps}_{mode}_a{amp}")
    threads: THREADS_PROBE
    shell:
        "{params.bin}/probe --in {input} --mode {wildcards.mode} --amplitudes {wildcards.amp}"
        " --signs=+ --load-unload --series {output.series} {params.extra} --threads {threads}"
        " --out {output.table} > {log} 2>&1"


rule gather_path:
    """The states along the shear path of one nu: per eps_dev the unrelaxed and the relaxed
    measurement and the moduli, one row each (columns prefixed unrelaxed_, relaxed_, moduli_)."""
    input:
        unrelaxed=lambda wc: [
            f"{RES}/{wc.real}measure/w{wc.w}/nu{wc.nu}/eps{e}.unrelaxed.h5"
            for e in snapshot_strains(wc.w, wc.nu)
        ],
        relaxed=lambda wc: [
            f"{RES}/{wc.real}measure/w{wc.w}/nu{wc.nu}/eps{e}.relaxed.h5"
            for e in snapshot_strains(wc.w, wc.nu)
        ],
        moduli=lambda wc: [moduli_file(wc.real, wc.w, wc.nu, e) for e in snapshot_strains(wc.w, wc.nu)],
    output:
        f"{RES}/{{real}}path/w{{w}}/nu{{nu}}.h5",
    params:
        strains=lambda wc: [float(e) for e in snapshot_strains(wc.w, wc.nu)],
        nu=lambda wc: float(wc.nu),
    conda:
        "../envs/python.yaml"
    log:
        log("gather_path", "{real}w{w}_nu{nu}"),
    benchmark:
        bench("gather_path", "{real}w{w}_nu{nu}")
    threads: 1
    script:
        "../scripts/gather_path.py"
