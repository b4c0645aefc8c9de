# Definitions of the accuracy-cost study (config/accuracy.yaml; rules in rules/accuracy.smk,
# method in docs/accuracy.md): the study's settings, realizations and the paths of their files.

STUDY = cfg("study", default={})
SDIR = f"{RES}/study"
STUDY_REF = STUDY.get("reference", {})
# the study's keys, read only when the config has a study (config/accuracy.yaml gives them)
STUDY_SEEDS = [int(s) for s in cfg("study", "seeds")] if STUDY else []
STUDY_NU = fmt(cfg("study", "nu")) if STUDY else None
STUDY_STRAIN = fmt(cfg("study", "strain")) if STUDY else None
STUDY_STEADY_FROM = cfg("study", "steady_from") if STUDY else None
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


def _repeats(protocol, of):
    """Whether relaxation `protocol` is `of` run from a perturbed input (nothing else changed)."""
    def without_perturbation(p):
        p = dict(p or {})
        p["options"] = {k: v for k, v in (p.get("options") or {}).items()
                        if k not in ("perturb-velocities", "perturb-seed")}
        return p

    return ((protocol or {}).get("options") or {}).get("perturb-velocities", 0) > 0 and \
        without_perturbation(protocol) == without_perturbation(of)


def _study_check():
    """Relations between the study's keys (each key alone: workflow/schemas/config.schema.yaml)."""
    problems = []
    for knob, sweep in STUDY_SWEEPS.items():
        values = [str(v) for v in sweep["values"]]
        if str(sweep["most_accurate"]) not in values:
            problems.append(f"study.sweeps.{knob}.most_accurate must be one of its values {values}")
        if knob == "relaxation":
            for v in values:
                if v not in STUDY_RELAX:
                    problems.append(f"study.sweeps.relaxation: {v} is not a key of study.relaxations")
        for v in sweep.get("repeats", []) or []:
            if str(v) not in values:
                problems.append(f"study.sweeps.{knob}.repeats: {v} is not one of its values {values}")
            elif knob == "relaxation" and not _repeats(STUDY_RELAX.get(v), STUDY_RELAX.get(sweep["most_accurate"])):
                problems.append(f"study.relaxations.{v} is listed as a repeat of {sweep['most_accurate']} but "
                                "differs from it in more than perturb-velocities and perturb-seed")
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
    if isinstance(per_value, list):  # the same realizations at every value of the sweep
        return [int(s) for s in per_value]
    for v, seeds in per_value.items():
        if fmt(v) == fmt(value):
            return [int(s) for s in seeds]
    return STUDY_SEEDS


# --- the study's paths, each kind once: rules pass wildcard placeholders ("{n}", ...), functions
# of the DAG values (as the main workflow's paths in rules/common.smk)
def study_scene_file(dt, gb):
    return f"{SDIR}/scenes/dt{dt}_gb{gb}.yaml"


def study_prep_dir(n, seed, crate):
    return f"{SDIR}/prep/n{n}/s{seed}/c{crate}"


def study_prep_file(n, seed, crate, name):
    """name: state (the prepared state) or loading (its compression series)."""
    return f"{study_prep_dir(n, seed, crate)}/{name}.h5"


def study_shear_path(n, seed, crate, dt, srate):
    """The part of a shear's, relaxation's and probe's paths that names the setting."""
    return f"n{n}/s{seed}/c{crate}/dt{dt}/r{srate}"


def study_shear_file(n, seed, crate, dt, srate, name):
    """name: series or final."""
    return f"{SDIR}/shear/{study_shear_path(n, seed, crate, dt, srate)}/{name}.h5"


def study_relaxed_file(n, seed, crate, dt, srate, relaxation, measure=False):
    """The relaxed state, or with measure its measurement."""
    tail = ".measure" if measure else ""
    return f"{SDIR}/relax/{study_shear_path(n, seed, crate, dt, srate)}/{relaxation}{tail}.h5"


def study_moduli_file(n, seed, crate, dt, srate, relaxation, amp, steps):
    setting = study_shear_path(n, seed, crate, dt, srate)
    return f"{SDIR}/moduli/{setting}/{relaxation}/a{amp}_p{steps}.h5"


def study_summary_file(name):
    """accuracy.csv, accuracy.md, runs.csv."""
    return f"{SDIR}/{name}"


def study_figure(knob, ext):
    return f"{SDIR}/figures/{knob}.{ext}"


def study_files(s, seed):
    """The outputs of one realization of one setting the gather step reads."""
    at = (s["particles"], seed, s["compression_rate"], s["time_step"], s["shear_rate"])
    return {
        "prep_state": study_prep_file(*at[:3], "state"),
        "series": study_shear_file(*at, "series"),
        "relaxed": study_relaxed_file(*at, s["relaxation"]),
        "relaxed_measure": study_relaxed_file(*at, s["relaxation"], measure=True),
        "moduli": study_moduli_file(*at, s["relaxation"], s["amplitude"], s["probe_steps"]),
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
    return [study_summary_file("accuracy.csv"), study_summary_file("accuracy.md")] + [
        study_figure(knob, ext) for knob in STUDY_SWEEPS for ext in ("png", "pdf")
    ]


def study_base_damping():
    import yaml

    with open(SCENE) as f:
        return fmt(yaml.safe_load(f).get("background_damping", 0.0))


def study_relax_scene(wc):
    """The scene of a relaxation: the shear's, with the protocol's background damping."""
    gamma_b = (STUDY_RELAX.get(wc.relaxation) or {}).get("background_damping")
    gb = fmt(gamma_b) if gamma_b is not None else study_base_damping()
    return study_scene_file(wc.dt, gb)


if STUDY:
    _study_check()
