# Preparation (paper section 3): granular gas -> nu0 (relaxed) -> loading to nu_max ->
# unloading back to nu0, writing a relaxed state at each nu_i the shear tests start from.


rule generate:
    """A granular gas of N polydisperse spheres (radii uniform, w = r_max/r_min)."""
    input:
        scene=[SCENE] if SCENE else [],
    output:
        gas_file("{real}", "{w}"),
    params:
        bin=BIN,
        n=cfg("particles"),
        nu=cfg("gas", "nu"),
        radius=cfg("radius"),
        density=cfg("density"),
        velocity=cfg("gas", "velocity"),
        seed=lambda wc: realization_seed(wc.real),
        scene=f"--scene {SCENE}" if SCENE else "",
    log:
        log("generate", "{real}w{w}"),
    benchmark:
        bench("generate", "{real}w{w}")
    threads: 1
    shell:
        "{params.bin}/generate --n {params.n} --w {wildcards.w} --nu {params.nu}"
        " --radius {params.radius} --density {params.density} --velocity {params.velocity}"
        " --seed {params.seed} {params.scene} --threads {threads} --out {output} > {log} 2>&1"


rule compress_initial:
    """Isotropic compression of the gas to nu0 (below jamming), then relaxation."""
    input:
        gas_file("{real}", "{w}"),
    output:
        state=compress_file("{real}", "{w}", "initial"),
        series=compress_file("{real}", "{w}", "gas_compression"),
    params:
        bin=BIN,
        nu=NU0,
        rate=cfg("compression", "gas_rate"),
        interval=cfg("compression", "series_interval"),
        extra=options(("compression", "initial_options")),
    log:
        log("compress_initial", "{real}w{w}"),
    benchmark:
        bench("compress_initial", "{real}w{w}")
    threads: THREADS_SIM
    shell:
        "{params.bin}/compress --in {input} --nu {params.nu} --rate {params.rate} --relax"
        " --series {output.series} --series-interval {params.interval} {params.extra}"
        " --threads {threads} --resume --out {output.state} > {log} 2>&1"


rule compress_load:
    """Loading branch: isotropic compression from nu0 to nu_max (series: C*, phi_r, P*, F_v)."""
    input:
        compress_file("{real}", "{w}", "initial"),
    output:
        state=compress_file("{real}", "{w}", "loaded"),
        series=compress_file("{real}", "{w}", "loading"),
    params:
        bin=BIN,
        nu=NU_MAX,
        rate=cfg("compression", "rate"),
        interval=cfg("compression", "series_interval"),
        extra=options(("compression", "options")),
    log:
        log("compress_load", "{real}w{w}"),
    benchmark:
        bench("compress_load", "{real}w{w}")
    threads: THREADS_SIM
    shell:
        "{params.bin}/compress --in {input} --nu {params.nu} --rate {params.rate}"
        " --series {output.series} --series-interval {params.interval} {params.extra}"
        " --threads {threads} --resume --out {output.state} > {log} 2>&1"


rule compress_unload:
    """Unloading branch from nu_max back to nu0; the relaxed state at each nu_i goes to
    states/nu<nu_i>.h5 (the starting points of the shear tests)."""
    input:
        compress_file("{real}", "{w}", "loaded"),
    output:
        state=compress_file("{real}", "{w}", "unloaded"),
        series=compress_file("{real}", "{w}", "unloading"),
        states=directory(states_dir("{real}", "{w}")),
    params:
        bin=BIN,
        nu=NU0,
        rate=cfg("compression", "rate"),
        interval=cfg("compression", "series_interval"),
        extra=options(("compression", "options")),
        snapshots=lambda wc: " ".join(
            f"--snapshot {nu}={unloading_state(wc.real, wc.w, nu)}" for nu in unloading_nus(wc.w)
        ),
    log:
        log("compress_unload", "{real}w{w}"),
    benchmark:
        bench("compress_unload", "{real}w{w}")
    threads: THREADS_SIM
    shell:
        "mkdir -p {output.states} && "
        "{params.bin}/compress --in {input} --nu {params.nu} --rate {params.rate}"
        " --series {output.series} --series-interval {params.interval} {params.snapshots}"
        " {params.extra} --threads {threads} --resume --out {output.state} > {log} 2>&1"


rule measure_unloading_state:
    """The measurement of one unloading state (the initial state of the model prediction)."""
    input:
        states_dir("{real}", "{w}"),
    output:
        cyclic_file("{real}", "{w}", "{nu}", "initial_measure"),
    params:
        bin=BIN,
        state=lambda wc: unloading_state(wc.real, wc.w, wc.nu),
    log:
        log("measure_unloading_state", "{real}w{w}_nu{nu}"),
    benchmark:
        bench("measure_unloading_state", "{real}w{w}_nu{nu}")
    threads: 1
    shell:
        "{params.bin}/measure --in {params.state} --out {output} --threads {threads} > {log} 2>&1"
