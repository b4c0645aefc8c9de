# Strain probes of the relaxed states (paper section 4): moduli per state (probe --moduli: DEM
# probes of both signs and linear response), amplitude sweeps (one job per mode, sign and
# amplitude, gathered per state and mode), and load-unload probes.


rule probe_moduli:
    """B, A1, A2, G^oct of one relaxed state (DEM probes +/- and linear response)."""
    input:
        relaxed_state("{real}", "{w}", "{nu}", "{eps}"),
    output:
        moduli_file("{real}", "{w}", "{nu}", "{eps}"),
    params:
        bin=BIN,
        amplitude=cfg("moduli", "amplitude"),
        extra=" ".join(filter(None, (options(("moduli", "options")), NO_LINEAR_RESPONSE))),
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
        relaxed_state("{real}", "{w}", "{nu}", "{eps}"),
    output:
        probe_file("{real}", "{w}", "{nu}", "{eps}", "{mode}", "{sign}", "{amp}"),
    params:
        bin=BIN,
        sign=lambda wc: SIGN_CHAR[wc.sign],
        extra=options(("probe", "options")),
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
        probe_sweep("{real}", "{w}", "{nu}", "{eps}", "{mode}"),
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
        relaxed_state("{real}", "{w}", "{nu}", "{eps}"),
    output:
        table=load_unload_table("{real}", "{w}", "{nu}", "{eps}", "{mode}", "{amp}"),
        series=load_unload_file("{real}", "{w}", "{nu}", "{eps}", "{mode}", "{amp}"),
    params:
        bin=BIN,
        extra=options(("probe", "options"), ("load_unload", "options")),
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
            measure_file(wc.real, wc.w, wc.nu, e, relaxed=False)
            for e in snapshot_strains(wc.w, wc.nu)
        ],
        relaxed=lambda wc: [
            measure_file(wc.real, wc.w, wc.nu, e, relaxed=True)
            for e in snapshot_strains(wc.w, wc.nu)
        ],
        moduli=lambda wc: [moduli_file(wc.real, wc.w, wc.nu, e) for e in snapshot_strains(wc.w, wc.nu)],
    output:
        path_table("{real}", "{w}", "{nu}"),
    params:
        strains=lambda wc: [float(e) for e in snapshot_strains(wc.w, wc.nu)],
        nu=lambda wc: float(wc.nu),
    log:
        log("gather_path", "{real}w{w}_nu{nu}"),
    benchmark:
        bench("gather_path", "{real}w{w}_nu{nu}")
    threads: 1
    script:
        "../scripts/gather_path.py"
