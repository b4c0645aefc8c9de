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

STUDY = cfg("study", default={})
SDIR = f"{RES}/study"
STUDY_REF = STUDY.get("reference", {})
STUDY_SEEDS = [int(s) for s in STUDY.get("seeds", [1])]
STUDY_RELAX = STUDY.get("relaxations", {}) or {}
STUDY_SWEEPS = STUDY.get("sweeps", {}) or {}
# knob -> the stage it changes (the gather script reads this through the rule's params)
STUDY_KNOB_STAGE = {
    "particles": "all",
    "compression_rate": "prep",
    "time_step": "shear",
    "shear_rate": "shear",
    "relaxation": "relax",
    "amplitude": "probe",
    "probe_steps": "probe",
}


def _study_check():
    problems = []
    for knob in ("particles", "compression_rate", "time_step", "shear_rate", "relaxation",
                 "amplitude", "probe_steps"):
        if knob not in STUDY_REF:
            problems.append(f"study.reference.{knob} is missing")
    for knob, sweep in STUDY_SWEEPS.items():
        if knob not in STUDY_KNOB_STAGE:
            problems.append(f"study.sweeps.{knob}: unknown knob (known: {', '.join(STUDY_KNOB_STAGE)})")
            continue
        values = [str(v) for v in sweep.get("values", [])]
        if str(sweep.get("most_accurate")) not in values:
            problems.append(f"study.sweeps.{knob}.most_accurate must be one of its values {values}")
        if knob == "relaxation":
            for v in values:
                if v not in STUDY_RELAX:
                    problems.append(f"study.sweeps.relaxation: {v} is not a key of study.relaxations")
    if str(STUDY_REF.get("relaxation")) not in STUDY_RELAX:
        problems.append("study.reference.relaxation is not a key of study.relaxations")
    if problems:
        raise ValueError("config: " + "; ".join(problems))


def study_setting(**changes):
    """The reference setting with some knobs changed (values as wildcard text)."""
    setting = {k: (v if k == "relaxation" else fmt(v)) for k, v in STUDY_REF.items()}
    for k, v in changes.items():
        setting[k] = v if k == "relaxation" else fmt(v)
    return setting


def study_seeds(knob, value):
    per_value = (STUDY_SWEEPS.get(knob, {}) or {}).get("seeds", {}) or {}
    for v, seeds in per_value.items():
        if fmt(v) == fmt(value):
            return [int(s) for s in seeds]
    return STUDY_SEEDS


def study_shear_dir(s, seed):
    return f"{SDIR}/shear/n{s['particles']}/s{seed}/c{s['compression_rate']}/dt{s['time_step']}/r{s['shear_rate']}"


def study_files(s, seed):
    """The outputs of one realization of one setting the gather step reads."""
    shear = study_shear_dir(s, seed)
    tail = shear[len(f"{SDIR}/shear/") :]
    return {
        "prep_state": f"{SDIR}/prep/n{s['particles']}/s{seed}/c{s['compression_rate']}/state.h5",
        "series": f"{shear}/series.h5",
        "relaxed": f"{SDIR}/relax/{tail}/{s['relaxation']}.h5",
        "relaxed_measure": f"{SDIR}/relax/{tail}/{s['relaxation']}.measure.h5",
        "moduli": f"{SDIR}/moduli/{tail}/{s['relaxation']}/a{s['amplitude']}_p{s['probe_steps']}.h5",
    }


def study_benchmarks(s, seed):
    """The benchmark files of the jobs of one realization of one setting, by stage."""
    prep = f"n{s['particles']}_s{seed}_c{s['compression_rate']}"
    shear = f"{prep}_dt{s['time_step']}_r{s['shear_rate']}"
    relax = f"{shear}_{s['relaxation']}"
    return {
        "prep": bench("study_prepare", prep),
        "shear": bench("study_shear", shear),
        "relax": bench("study_relax", relax),
        "probe": bench("study_moduli", f"{relax}_a{s['amplitude']}_p{s['probe_steps']}"),
    }


def study_runs():
    """Every (knob, value, seed, setting) of the study; the reference appears in each sweep."""
    runs = []
    for knob, sweep in STUDY_SWEEPS.items():
        for value in sweep.get("values", []):
            value = value if knob == "relaxation" else fmt(value)
            for seed in study_seeds(knob, value):
                runs.append((knob, value, seed, study_setting(**{knob: value})))
    return runs


def study_targets():
    return [f"{SDIR}/accuracy.csv", f"{SDIR}/accuracy.md"] + [
        f"{SDIR}/figures/{knob}.{ext}" for knob in STUDY_SWEEPS for ext in ("png", "pdf")
    ]


if STUDY:
    _study_check()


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
        f"{SDIR}/scenes/dt{{dt}}_gb{{gb}}.yaml",
    conda:
        "../envs/python.yaml"
    log:
        log("study_scene", "dt{dt}_gb{gb}"),
    threads: 1
    script:
        "../scripts/study_scene.py"


def study_base_damping():
    import yaml

    with open(SCENE) as f:
        return fmt(yaml.safe_load(f).get("background_damping", 0.0))


rule study_prepare:
    """One preparation chain: gas -> nu0 (relaxed) -> nu_max -> study.nu (relaxed)."""
    input:
        scene=SCENE,
    output:
        state=f"{SDIR}/prep/n{{n}}/s{{seed}}/c{{crate}}/state.h5",
        loading=f"{SDIR}/prep/n{{n}}/s{{seed}}/c{{crate}}/loading.h5",
    params:
        bin=BIN,
        folder=lambda wc: f"{SDIR}/prep/n{wc.n}/s{wc.seed}/c{wc.crate}",
        w=W_MAIN,
        gas_nu=cfg("gas", "nu", default=0.3),
        nu0=NU0,
        nu_max=NU_MAX,
        nu=fmt(STUDY.get("nu", 0.706)),
        gas_rate=cfg("compression", "gas_rate", default=1000),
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
        " rm -f $d/gas.h5 $d/initial.h5 $d/loaded.h5 ) > {log} 2>&1"


rule study_shear:
    """Undrained shear of one prepared state to study.strain at one time step and rate."""
    input:
        state=f"{SDIR}/prep/n{{n}}/s{{seed}}/c{{crate}}/state.h5",
        scene=lambda wc: f"{SDIR}/scenes/dt{wc.dt}_gb{study_base_damping()}.yaml",
    output:
        series=f"{SDIR}/shear/n{{n}}/s{{seed}}/c{{crate}}/dt{{dt}}/r{{srate}}/series.h5",
        state=f"{SDIR}/shear/n{{n}}/s{{seed}}/c{{crate}}/dt{{dt}}/r{{srate}}/final.h5",
    params:
        bin=BIN,
        to=fmt(STUDY.get("strain", 0.3)),
    log:
        log("study_shear", "n{n}_s{seed}_c{crate}_dt{dt}_r{srate}"),
    benchmark:
        bench("study_shear", "n{n}_s{seed}_c{crate}_dt{dt}_r{srate}")
    threads: THREADS_SIM
    shell:
        "{params.bin}/shear --in {input.state} --scene {input.scene} --rate {wildcards.srate}"
        " --to {params.to} --series {output.series} --threads {threads} --out {output.state}"
        " > {log} 2>&1"


def study_relax_scene(wc):
    """The scene of a relaxation: the shear's, with the protocol's background damping."""
    gamma_b = (STUDY_RELAX.get(wc.relaxation) or {}).get("background_damping")
    gb = fmt(gamma_b) if gamma_b is not None else study_base_damping()
    return f"{SDIR}/scenes/dt{wc.dt}_gb{gb}.yaml"


rule study_relax:
    """One relaxation protocol applied to one sheared state, and the relaxed state's measurement."""
    input:
        state=f"{SDIR}/shear/n{{n}}/s{{seed}}/c{{crate}}/dt{{dt}}/r{{srate}}/final.h5",
        scene=study_relax_scene,
    output:
        state=f"{SDIR}/relax/n{{n}}/s{{seed}}/c{{crate}}/dt{{dt}}/r{{srate}}/{{relaxation}}.h5",
        measure=f"{SDIR}/relax/n{{n}}/s{{seed}}/c{{crate}}/dt{{dt}}/r{{srate}}/{{relaxation}}.measure.h5",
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
        f"{SDIR}/relax/n{{n}}/s{{seed}}/c{{crate}}/dt{{dt}}/r{{srate}}/{{relaxation}}.h5",
    output:
        f"{SDIR}/moduli/n{{n}}/s{{seed}}/c{{crate}}/dt{{dt}}/r{{srate}}/{{relaxation}}/a{{amp}}_p{{steps}}.h5",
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
        csv=f"{SDIR}/accuracy.csv",
        runs=f"{SDIR}/runs.csv",
        md=f"{SDIR}/accuracy.md",
        figures=[f"{SDIR}/figures/{knob}.{ext}" for knob in STUDY_SWEEPS for ext in ("png", "pdf")],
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
        bench_dir=BENCH,
        steady_from=STUDY.get("steady_from", 0.2),
        reference=study_setting(),
    log:
        log("study_gather"),
    threads: 1
    script:
        "../scripts/study_gather.py"
