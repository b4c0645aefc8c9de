# The accuracy-cost study (config/accuracy.yaml, docs/accuracy.md): every knob that trades
# accuracy for time, swept around the reference setting on several realizations.
#
# One realization of one setting is a chain of jobs whose paths carry the knob values of their
# stage and of every stage upstream, so that settings share what they have in common:
#   prep   study/prep/n{n}/s{seed}/c{crate}/state.h5            generate, compress x3
#   shear  study/shear/n{n}/s{seed}/c{crate}/dt{dt}/r{srate}/   series.h5, final.h5
#   relax  study/relax/<shear>/{relaxation}.h5 (+ .measure.h5)
#   probe  study/moduli/<shear>/{relaxation}/a{amp}_p{steps}.h5
# The gather step pairs every setting with the reference of the same seed.

wildcard_constraints:
    n="[0-9]+",
    seed="[0-9]+",
    crate="[0-9.e+-]+",
    dt="[0-9.e+-]+",
    srate="[0-9.e+-]+",
    relaxation="[A-Za-z0-9_.+-]+",
    steps="[0-9]+",


rule study_scene:
    """The base scene with the time-step fraction and background damping of one setting."""
    input:
        SCENE,
    output:
        study_scene_file("{dt}", "{gb}"),
    log:
        log("study_scene", "dt{dt}_gb{gb}"),
    threads: 1
    script:
        "../scripts/study_scene.py"


rule study_prepare:
    """One preparation chain: gas -> nu0 (relaxed) -> nu_max -> study.nu (relaxed)."""
    input:
        scene=SCENE,
    output:
        state=study_prep_file("{n}", "{seed}", "{crate}", "state"),
        loading=study_prep_file("{n}", "{seed}", "{crate}", "loading"),
    params:
        bin=BIN,
        folder=lambda wc: study_prep_dir(wc.n, wc.seed, wc.crate),
        w=W_MAIN,
        gas_nu=cfg("gas", "nu"),
        nu0=NU0,
        nu_max=NU_MAX,
        nu=STUDY_NU,
        gas_rate=cfg("compression", "gas_rate"),
        initial=options(("compression", "initial_options")),
    log:
        log("study_prepare", "n{n}_s{seed}_c{crate}"),
    benchmark:
        bench("study_prepare", "n{n}_s{seed}_c{crate}")
    threads: THREADS_SIM
    shell:
        "d={params.folder}; mkdir -p $d && ("
        " {params.bin}/generate --n {wildcards.n} --w {params.w} --nu {params.gas_nu}"
        "  --seed {wildcards.seed} --scene {input.scene} --out $d/gas.h5 &&"
        " {params.bin}/compress --in $d/gas.h5 --nu {params.nu0} --rate {params.gas_rate} --relax"
        "  {params.initial} --threads {threads} --out $d/initial.h5 &&"
        " {params.bin}/compress --in $d/initial.h5 --nu {params.nu_max} --rate {wildcards.crate}"
        "  --series {output.loading} --threads {threads} --out $d/loaded.h5 &&"
        " {params.bin}/compress --in $d/loaded.h5 --nu {params.nu} --rate {wildcards.crate} --relax"
        "  --threads {threads} --out {output.state} &&"
        " rm -f $d/gas.h5 $d/initial.h5 $d/loaded.h5 $d/gas.xdmf $d/initial.xdmf $d/loaded.xdmf"
        " ) > {log} 2>&1"


rule study_shear:
    """Undrained shear of one prepared state to study.strain at one time step and rate."""
    input:
        state=study_prep_file("{n}", "{seed}", "{crate}", "state"),
        scene=lambda wc: study_scene_file(wc.dt, study_base_damping()),
    output:
        series=study_shear_file("{n}", "{seed}", "{crate}", "{dt}", "{srate}", "series"),
        state=study_shear_file("{n}", "{seed}", "{crate}", "{dt}", "{srate}", "final"),
    params:
        bin=BIN,
        to=STUDY_STRAIN,
    log:
        log("study_shear", "n{n}_s{seed}_c{crate}_dt{dt}_r{srate}"),
    benchmark:
        bench("study_shear", "n{n}_s{seed}_c{crate}_dt{dt}_r{srate}")
    threads: THREADS_SIM
    shell:
        "{params.bin}/shear --in {input.state} --scene {input.scene} --rate {wildcards.srate}"
        " --to {params.to} --series {output.series} --threads {threads} --out {output.state}"
        " > {log} 2>&1"


rule study_relax:
    """One relaxation protocol applied to one sheared state, and the relaxed state's measurement."""
    input:
        state=study_shear_file("{n}", "{seed}", "{crate}", "{dt}", "{srate}", "final"),
        scene=study_relax_scene,
    output:
        state=study_relaxed_file("{n}", "{seed}", "{crate}", "{dt}", "{srate}", "{relaxation}"),
        measure=study_relaxed_file("{n}", "{seed}", "{crate}", "{dt}", "{srate}", "{relaxation}", measure=True),
    params:
        bin=BIN,
        extra=lambda wc: options(("study", "relaxations", wc.relaxation, "options")),
    log:
        log("study_relax", "n{n}_s{seed}_c{crate}_dt{dt}_r{srate}_{relaxation}"),
    benchmark:
        bench("study_relax", "n{n}_s{seed}_c{crate}_dt{dt}_r{srate}_{relaxation}")
    threads: THREADS_PROBE
    shell:
        "( {params.bin}/relax --in {input.state} --scene {input.scene} {params.extra}"
        " --threads {threads} --out {output.state} &&"
        " {params.bin}/measure --in {output.state} --out {output.measure} ) > {log} 2>&1"


rule study_moduli:
    """probe --moduli (DEM probes and linear response) of one relaxed state."""
    input:
        study_relaxed_file("{n}", "{seed}", "{crate}", "{dt}", "{srate}", "{relaxation}"),
    output:
        study_moduli_file("{n}", "{seed}", "{crate}", "{dt}", "{srate}", "{relaxation}", "{amp}", "{steps}"),
    params:
        bin=BIN,
    log:
        log("study_moduli", "n{n}_s{seed}_c{crate}_dt{dt}_r{srate}_{relaxation}_a{amp}_p{steps}"),
    benchmark:
        bench("study_moduli", "n{n}_s{seed}_c{crate}_dt{dt}_r{srate}_{relaxation}_a{amp}_p{steps}")
    threads: THREADS_PROBE
    shell:
        "{params.bin}/probe --in {input} --moduli --amplitude {wildcards.amp}"
        " --probe-steps {wildcards.steps} --threads {threads} --out {output} > {log} 2>&1"


rule study_gather:
    """Every realization of every setting: the quantities, paired deviations from the most
    accurate setting, costs; one figure per sweep and the table of docs/accuracy.md."""
    input:
        lambda wc: sorted({f for _, _, seed, s in study_runs() for f in study_files(s, seed).values()}),
    output:
        csv=study_summary_file("accuracy.csv"),
        runs=study_summary_file("runs.csv"),
        md=study_summary_file("accuracy.md"),
        figures=[
            report(path, caption="../report/accuracy_study.rst", category="Accuracy study")
            if path.endswith(".png") else path
            for path in (study_figure(knob, ext) for knob in STUDY_SWEEPS for ext in ("png", "pdf"))
        ],
    params:
        runs=lambda wc: [
            {"knob": k, "value": v, "seed": seed, "files": study_files(s, seed),
             "benchmarks": study_benchmarks(s, seed),
             "setting": s, "most_accurate": (v if k == "relaxation" else fmt(v)) ==
             (STUDY_SWEEPS[k]["most_accurate"] if k == "relaxation" else fmt(STUDY_SWEEPS[k]["most_accurate"])),
             "reference": s == study_setting()}
            for k, v, seed, s in study_runs()
        ],
        stages=STUDY_KNOB_STAGE,
        repeats={k: [str(v) for v in sweep.get("repeats", []) or []] for k, sweep in STUDY_SWEEPS.items()},
        bench_dir=BENCH,
        steady_from=STUDY_STEADY_FROM,
        reference=study_setting(),
    log:
        log("study_gather"),
    threads: 1
    script:
        "../scripts/study_gather.py"
