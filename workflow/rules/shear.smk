# Volume-conserving pure shear (paper section 3) from each unloading state nu_i, the states
# along the path (snapshots at eps_dev) and their relaxation; the cyclic test of section 5.


rule shear:
    """Shear at constant volume from the unloading state nu_i to eps_dev = shear.to; series of
    every measured quantity and (unrelaxed) snapshots at the configured eps_dev."""
    input:
        states_dir("{real}", "{w}"),
    output:
        series=shear_file("{real}", "{w}", "{nu}", "series"),
        state=shear_file("{real}", "{w}", "{nu}", "final"),
        snapshots=directory(snapshots_dir("{real}", "{w}", "{nu}")),
    params:
        bin=BIN,
        state=lambda wc: unloading_state(wc.real, wc.w, wc.nu),
        rate=cfg("shear", "rate"),
        to=SHEAR_TO,
        interval=cfg("shear", "series_interval"),
        extra=options(("shear", "options")),
        snapshots=lambda wc: " ".join(
            f"--snapshot {eps}={snapshot_file(wc.real, wc.w, wc.nu, eps)}"
            for eps in snapshot_strains(wc.w, wc.nu)
        ),
    log:
        log("shear", "{real}w{w}_nu{nu}"),
    benchmark:
        bench("shear", "{real}w{w}_nu{nu}")
    threads: THREADS_SIM
    shell:
        "mkdir -p {output.snapshots} && "
        "{params.bin}/shear --in {params.state} --rate {params.rate} --to {params.to}"
        " --series {output.series} --series-interval {params.interval} {params.snapshots}"
        " {params.extra} --threads {threads} --resume --out {output.state} > {log} 2>&1"


rule shear_cyclic:
    """The DEM cyclic shear test (loading, reversal, reloading) at cyclic.nu (Fig. cyclic), or the
    test beyond the paper at cyclic_independent.nu (F15)."""
    input:
        states_dir("{real}", "{w}"),
    output:
        series=cyclic_file("{real}", "{w}", "{nu}", "series"),
        state=cyclic_file("{real}", "{w}", "{nu}", "final"),
    params:
        bin=BIN,
        state=lambda wc: unloading_state(wc.real, wc.w, wc.nu),
        rate=cfg("cyclic", "rate", default=cfg("shear", "rate")),
        turning=lambda wc: ",".join(fmt(t) for t in cyclic_turning_points(wc.nu)),
        interval=cfg("cyclic", "series_interval", default=cfg("shear", "series_interval")),
        extra=options(("shear", "options")),
    log:
        log("shear_cyclic", "{real}w{w}_nu{nu}"),
    benchmark:
        bench("shear_cyclic", "{real}w{w}_nu{nu}")
    threads: THREADS_SIM
    shell:
        "{params.bin}/shear --in {params.state} --rate {params.rate}"
        " --turning-points {params.turning} --series {output.series}"
        " --series-interval {params.interval} {params.extra} --threads {threads} --resume"
        " --out {output.state} > {log} 2>&1"


rule relax:
    """Relaxation of one state along the shear path (kinetic energy dissipated)."""
    input:
        snapshots_dir("{real}", "{w}", "{nu}"),
    output:
        relaxed_state("{real}", "{w}", "{nu}", "{eps}"),
    params:
        bin=BIN,
        state=lambda wc: snapshot_file(wc.real, wc.w, wc.nu, wc.eps),
        extra=options(("relax",)),
    log:
        log("relax", "{real}w{w}_nu{nu}_eps{eps}"),
    benchmark:
        bench("relax", "{real}w{w}_nu{nu}_eps{eps}")
    threads: THREADS_PROBE
    shell:
        "{params.bin}/relax --in {params.state} {params.extra} --threads {threads} --resume"
        " --out {output} > {log} 2>&1"


rule measure_unrelaxed:
    """Measurement of a state on the shear path as reached (before relaxation)."""
    input:
        snapshots_dir("{real}", "{w}", "{nu}"),
    output:
        measure_file("{real}", "{w}", "{nu}", "{eps}", relaxed=False),
    params:
        bin=BIN,
        state=lambda wc: snapshot_file(wc.real, wc.w, wc.nu, wc.eps),
    log:
        log("measure_unrelaxed", "{real}w{w}_nu{nu}_eps{eps}"),
    benchmark:
        bench("measure_unrelaxed", "{real}w{w}_nu{nu}_eps{eps}")
    threads: 1
    shell:
        "{params.bin}/measure --in {params.state} --out {output} --threads {threads} > {log} 2>&1"


rule measure_relaxed:
    """Measurement of a relaxed state on the shear path."""
    input:
        relaxed_state("{real}", "{w}", "{nu}", "{eps}"),
    output:
        measure_file("{real}", "{w}", "{nu}", "{eps}", relaxed=True),
    params:
        bin=BIN,
    log:
        log("measure_relaxed", "{real}w{w}_nu{nu}_eps{eps}"),
    benchmark:
        bench("measure_relaxed", "{real}w{w}_nu{nu}_eps{eps}")
    threads: 1
    shell:
        "{params.bin}/measure --in {input} --out {output} --threads {threads} > {log} 2>&1"
