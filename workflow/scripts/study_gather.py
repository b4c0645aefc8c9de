"""study_gather: the accuracy-cost study (rules/accuracy.smk, docs/accuracy.md).

Reads every realization of every setting (shear series, relaxed state and its measurement,
probe --moduli) and the jobs' benchmark files, and writes
  runs.csv       one row per (knob, value, seed): every quantity and the cost of each stage
  accuracy.csv   one row per (knob, value, quantity): mean, deviation from the most accurate
                 setting (paired by seed where the samples are the same), its standard error,
                 bias or noise, the realization scatter, the cost
  accuracy.md    the same as a Markdown table of the main quantities; for a sweep with repeats
                 (the most accurate setting run again from perturbed inputs), a second table:
                 each value's deviations against that setting's own reproducibility
  figures/<knob>.png|pdf   deviation against cost (particle-steps), with error bars, the reference marked
"""
import csv
import math
import os
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

smk = common.smk_setup()
C = common.COLUMNS

# quantity -> (label, stage that produces it)
QUANTITIES = {
    "P_shear": ("steady P* (sheared)", "shear"),
    "S_shear": ("steady σ*_dev (sheared)", "shear"),
    "Fdev_shear": ("steady F_dev (sheared)", "shear"),
    "P_relaxed": ("P* relaxed", "relax"),
    "S_relaxed": ("σ*_dev relaxed", "relax"),
    "Fdev_relaxed": ("F_dev relaxed", "relax"),
    "Cstar_relaxed": ("C* relaxed", "relax"),
    "B": ("B (DEM)", "probe"),
    "A1": ("A₁ (DEM)", "probe"),
    "A2": ("A₂ (DEM)", "probe"),
    "G": ("G^oct (DEM)", "probe"),
    "B_lin": ("B (linear response)", "relax"),
    "A1_lin": ("A₁ (linear response)", "relax"),
    "A2_lin": ("A₂ (linear response)", "relax"),
    "G_lin": ("G^oct (linear response)", "relax"),
    "G_dem_minus_lin": ("G^oct DEM − linear response", "probe"),
    "contacts_changed": ("contacts changed by the probes", "probe"),
    "relax_steps": ("relaxation steps", "relax"),
}
SCALE_OF = {"G_dem_minus_lin": "G_lin"}  # relative deviations of a difference: to this quantity
MAIN = ["S_shear", "Fdev_shear", "S_relaxed", "Fdev_relaxed", "B_lin", "G_lin", "G"]
SAME_STATE = common.SAME_STATE
SAME_STATE_ALPHA = 0.05  # the same-state test's significance level, shared by SAME_STATE (Bonferroni)
STAGES = ["prep", "shear", "relax", "probe"]


def column(path, name):
    with h5py.File(path, "r") as f:
        return np.asarray(f["series"][name][...], dtype=float)


def attribute(path, name):
    with h5py.File(path, "r") as f:
        return float(f.attrs[name])


def bench_seconds(path):
    """CPU seconds of a job (Snakemake's cpu_time; its wall time `s` where that is missing). CPU
    time, because the study's jobs run side by side with others, which inflates wall time."""
    if not os.path.exists(path):
        return math.nan
    with open(path) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    if not rows:
        return math.nan
    for key in ("cpu_time", "s"):
        try:
            return float(rows[-1][key])
        except (KeyError, TypeError, ValueError):
            continue
    return math.nan


def quantities(files):
    q = {}
    series = files["series"]
    eps = column(series, C["eps_dev"])
    for key, name in (("P_shear", "P"), ("S_shear", "S"), ("Fdev_shear", "Fdev")):
        q[key] = common.steady_mean(eps, column(series, C[name]), smk.params.steady_from)
    for key, name in (("P_relaxed", "P"), ("S_relaxed", "S"), ("Fdev_relaxed", "Fdev"),
                      ("Cstar_relaxed", "Cstar")):
        q[key] = float(column(files["relaxed_measure"], C[name])[0])
    for key in ("B", "A1", "A2", "G", "B_lin", "A1_lin", "A2_lin", "G_lin"):
        q[key] = float(column(files["moduli"], C[key])[0])
    q["G_dem_minus_lin"] = q["G"] - q["G_lin"]
    q["contacts_changed"] = float(column(files["moduli"], common.COL.contacts_changed)[0])
    sheared = os.path.join(os.path.dirname(series), "final.h5")
    q["relax_steps"] = attribute(files["relaxed"], "step") - attribute(sheared, "step")
    return q


def stage_steps(files):
    """Time steps of each stage of one realization, from the files' step counters (a state's
    `step` counts every step since the gas; the moduli file's probe_steps those of its probes)."""
    prep_state = files["prep_state"]
    sheared = os.path.join(os.path.dirname(files["series"]), "final.h5")
    return {
        "prep": attribute(prep_state, "step"),
        "shear": attribute(sheared, "step") - attribute(prep_state, "step"),
        "relax": attribute(files["relaxed"], "step") - attribute(sheared, "step"),
        "probe": float(column(files["moduli"], common.COL.probe_steps)[0]),
    }


def particles(path):
    with h5py.File(path, "r") as f:
        return int(f["particles/radius"].shape[0])


def downstream(stage):
    """The stage a knob changes and every stage after it (what a change of the knob reruns)."""
    return STAGES if stage == "all" else STAGES[STAGES.index(stage):]


runs = []
for run in smk.params.runs:
    q = quantities(run["files"])
    stage = smk.params.stages[run["knob"]]
    steps = stage_steps(run["files"])
    n = particles(run["files"]["relaxed"])
    # The cost of a setting: particle-steps (N x time steps) of what the knob reruns, exact and
    # independent of the machine's load; and the CPU seconds the jobs took here.
    q["cost_particle_steps"] = n * sum(steps[s] for s in downstream(stage))
    q["cost_s"] = sum(bench_seconds(run["benchmarks"][s]) for s in downstream(stage))
    for s in STAGES:
        q[f"{s}_steps"] = steps[s]
        q[f"{s}_s"] = bench_seconds(run["benchmarks"][s])
    runs.append({**run, "q": q})

# --- runs.csv ----------------------------------------------------------------------------------
os.makedirs(os.path.dirname(smk.output.runs), exist_ok=True)
fields = ["knob", "value", "seed", "reference", "most_accurate"] + list(QUANTITIES) + [
    "cost_particle_steps", "cost_s"] + [f"{s}_steps" for s in STAGES] + [f"{s}_s" for s in STAGES]


def cell(x):
    return "" if isinstance(x, float) and not math.isfinite(x) else x


with open(smk.output.runs + ".tmp", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields)
    w.writeheader()
    for r in runs:
        w.writerow({"knob": r["knob"], "value": r["value"], "seed": r["seed"],
                    "reference": r["reference"], "most_accurate": r["most_accurate"],
                    **{k: cell(r["q"][k]) for k in fields[5:]}})
os.replace(smk.output.runs + ".tmp", smk.output.runs)


# --- statistics --------------------------------------------------------------------------------
def mean_sem(values):
    values = np.asarray([v for v in values if math.isfinite(v)], dtype=float)
    if len(values) == 0:
        return math.nan, math.nan
    if len(values) == 1:
        return float(values[0]), math.nan
    return float(values.mean()), float(values.std(ddof=1) / math.sqrt(len(values)))


def values_in_order(knob):
    seen = []
    for r in runs:
        if r["knob"] == knob and r["value"] not in seen:
            seen.append(r["value"])
    return seen


def relative_deviations(group, best, key):
    """Paired deviations of a group's runs from the most accurate run of the same seed, relative
    to the most accurate setting's mean of the quantity (of the quantity it is a difference of)."""
    scale = abs(mean_sem([r["q"][SCALE_OF.get(key, key)] for r in best.values()])[0])
    return [(r["q"][key] - best[r["seed"]]["q"][key]) / scale for r in group
            if r["seed"] in best and scale and math.isfinite(r["q"][key] - best[r["seed"]]["q"][key])]


def same_state_test(deviations, repeat_deviations):
    """Is a value's outcome the most accurate setting's, to that setting's own reproducibility?

    repeat_deviations: the most accurate setting run again from perturbed inputs, each paired
    with its unperturbed run. If the value's runs are draws of the same outcome distribution,
    their paired deviations have the repeats' distribution, and the ratio of mean squares
    F = <d^2> / <d_r^2> follows Fisher's F(n, n_r). Returns (rms, F, p): p the probability of an F
    at least this large by chance. A bias and an excess spread both raise F."""
    d, dr = np.asarray(deviations), np.asarray(repeat_deviations)
    if len(d) == 0 or len(dr) == 0:
        return math.nan, math.nan, math.nan
    ms, ms_repeats = float(np.mean(d ** 2)), float(np.mean(dr ** 2))
    if ms_repeats == 0:
        return math.sqrt(ms), (0.0 if ms == 0 else math.inf), (1.0 if ms == 0 else 0.0)
    ratio = ms / ms_repeats
    return math.sqrt(ms), ratio, float(stats.f.sf(ratio, len(d), len(dr)))


rows = []
for knob in dict.fromkeys(r["knob"] for r in runs):  # the sweeps, in the config's order
    knob_runs = [r for r in runs if r["knob"] == knob]
    best = {r["seed"]: r for r in knob_runs if r["most_accurate"]}
    paired = knob != "particles"  # the same realizations at every value of the knob
    # The most accurate setting's repeats (paired sweeps only) and their deviations, per quantity.
    repeats = smk.params.repeats.get(knob, []) if paired else []
    repeat_runs = [r for r in knob_runs if r["value"] in repeats]
    repeat_deviations = {key: relative_deviations(repeat_runs, best, key) for key in QUANTITIES}
    # the most accurate setting's reproducibility: its repeats' rms deviation (NaN without)
    reproducibility = {key: math.sqrt(np.mean(np.square(d))) if d else math.nan
                       for key, d in repeat_deviations.items()}
    for value in values_in_order(knob):
        group = [r for r in knob_runs if r["value"] == value]
        cost_mean, _ = mean_sem([r["q"]["cost_s"] for r in group])
        work_mean, _ = mean_sem([r["q"]["cost_particle_steps"] for r in group])
        for key in QUANTITIES:
            mean, sem = mean_sem([r["q"][key] for r in group])
            best_mean, best_sem = mean_sem([r["q"][key] for r in best.values()])
            if paired:
                deviation, dev_sem = mean_sem(
                    [r["q"][key] - best[r["seed"]]["q"][key] for r in group if r["seed"] in best])
            else:
                deviation = mean - best_mean
                dev_sem = math.hypot(sem, best_sem) if math.isfinite(best_sem) else sem
            scatter = float(np.std([r["q"][key] for r in group], ddof=1)) if len(group) > 1 else math.nan
            # a difference is scaled by the quantity it is the difference of
            scale_key = SCALE_OF.get(key, key)
            scale_mean, _ = mean_sem([r["q"][scale_key] for r in best.values()])
            scale = abs(scale_mean) if scale_mean else math.nan
            bias = math.isfinite(dev_sem) and abs(deviation) > 2 * dev_sem
            # with repeats: rms paired deviation, its F ratio to the repeats' and the p value
            # (all NaN without repeats)
            rms, f_ratio, p_same = same_state_test(relative_deviations(group, best, key),
                                                   repeat_deviations[key])
            rows.append({
                "knob": knob, "value": value, "realizations": len(group),
                "reference": group[0]["reference"], "most_accurate": group[0]["most_accurate"],
                "quantity": key, "mean": mean, "sem": sem, "deviation": deviation,
                "deviation_sem": dev_sem,
                "relative_deviation": deviation / scale if scale else math.nan,
                "relative_deviation_sem": dev_sem / scale if scale else math.nan,
                "scatter": scatter,
                "relative_rms_deviation": rms,
                "reproducibility": reproducibility[key],
                "f_ratio": f_ratio,
                "p_same": p_same,
                "verdict": "most accurate" if group[0]["most_accurate"] else (
                    "bias" if bias else ("within noise" if math.isfinite(dev_sem) else "one realization")),
                "cost_particle_steps": work_mean,
                "cost_s": cost_mean,
            })

with open(smk.output.csv + ".tmp", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    for r in rows:
        w.writerow({k: cell(v) for k, v in r.items()})
os.replace(smk.output.csv + ".tmp", smk.output.csv)


# --- accuracy.md -------------------------------------------------------------------------------
def percent(r):
    if r["most_accurate"]:
        return "(most accurate)"
    d, s = 100 * r["relative_deviation"], 100 * r["relative_deviation_sem"]
    if not math.isfinite(d):
        return ""
    text = f"{d:+.2g} ± {s:.2g} %" if math.isfinite(s) else f"{d:+.2g} % (1 real.)"
    return f"**{text}**" if r["verdict"] == "bias" else text


lines = [
    "Relative deviation from the most accurate setting of each sweep, mean ± standard error over",
    "realizations (paired by seed except for `particles`); **bold**: a bias (more than twice its",
    "standard error). Cost per realization of the stage the knob changes and everything",
    "downstream of it: particle-steps (N x time steps, exact) and the CPU seconds its jobs took",
    "here (2 cores shared with other work). `ref` marks the reference (default) setting.",
    "",
    "| knob | value | n | cost [1e9 particle-steps] | CPU [s] | " + " | ".join(QUANTITIES[k][0] for k in MAIN) + " |",
    "|---|---|---|---|---|" + "---|" * len(MAIN),
]
by_key = {(r["knob"], r["value"], r["quantity"]): r for r in rows}
STUDY_KNOBS = list(dict.fromkeys(r["knob"] for r in rows))
for knob in STUDY_KNOBS:
    for value in values_in_order(knob):
        first = by_key[(knob, value, MAIN[0])]
        mark = " ref" if first["reference"] else ""
        lines.append(f"| {knob} | {value}{mark} | {first['realizations']} | "
                     f"{first['cost_particle_steps'] / 1e9:.3g} | {first['cost_s']:.0f} | "
                     + " | ".join(percent(by_key[(knob, value, k)]) for k in MAIN) + " |")
lines += ["", "Realization scatter at the reference setting (standard deviation over seeds, relative):", ""]
ref_rows = [r for r in rows if r["reference"] and r["knob"] == STUDY_KNOBS[0]]
for r in ref_rows:
    if r["quantity"] in MAIN and r["mean"]:
        lines.append(f"- {QUANTITIES[r['quantity']][0]}: {r['mean']:.5g}, scatter "
                     f"{100 * r['scatter'] / abs(r['mean']):.2g} %")

# The same-state test of the sweeps with repeats.
alpha = SAME_STATE_ALPHA / len(SAME_STATE)
for knob in STUDY_KNOBS:
    repeats = smk.params.repeats.get(knob, [])
    if not repeats:
        continue
    steps_of = {v: mean_sem([r["q"]["relax_steps"] for r in runs if r["knob"] == knob and r["value"] == v])[0]
                for v in values_in_order(knob)}
    ref_value = [v for v in values_in_order(knob) if by_key[(knob, v, MAIN[0])]["reference"]][0]
    best_value = [v for v in values_in_order(knob) if by_key[(knob, v, MAIN[0])]["most_accurate"]][0]
    n_repeats = by_key[(knob, repeats[0], SAME_STATE[0])]["realizations"] * len(repeats)
    lines += [
        "", f"### {knob}: the same state, to the reproducibility of {best_value}", "",
        f"Each cell: rms paired deviation from {best_value} (relative) and, in brackets, its mean square",
        f"over that of the {n_repeats} repeats of {best_value} from perturbed inputs ({', '.join(repeats)}),",
        "an F ratio. A value gives the same state when no quantity's F is significant at",
        f"{SAME_STATE_ALPHA} / {len(SAME_STATE)} = {alpha:.3g} (Fisher's F, Bonferroni). Steps: mean relaxation steps;",
        f"fewer: those of the reference ({ref_value}) over the value's.",
        "",
        "| value | n | steps | fewer | " + " | ".join(QUANTITIES[k][0] for k in SAME_STATE) + " | same state |",
        "|---|---|---|---|" + "---|" * len(SAME_STATE) + "---|",
    ]
    first = by_key[(knob, repeats[0], SAME_STATE[0])]
    lines.append("| reproducibility (repeats) | " + str(n_repeats) + " | | | " + " | ".join(
        f"{100 * by_key[(knob, repeats[0], k)]['reproducibility']:.2g} %" for k in SAME_STATE) + " | |")
    for value in values_in_order(knob):
        if value in repeats or value == best_value:
            continue
        cells = [by_key[(knob, value, k)] for k in SAME_STATE]
        same = all(math.isfinite(c["p_same"]) and c["p_same"] >= alpha for c in cells)
        lines.append(
            f"| {value} | {cells[0]['realizations']} | {steps_of[value]:.0f} | "
            f"{steps_of[ref_value] / steps_of[value]:.3g}× | "
            + " | ".join(f"{100 * c['relative_rms_deviation']:.2g} % ({c['f_ratio']:.2g})"
                         + ("" if c["p_same"] >= alpha else " **✗**") for c in cells)
            + f" | {'yes' if same else 'no'} |")
with open(smk.output.md + ".tmp", "w") as f:
    f.write("\n".join(lines) + "\n")
os.replace(smk.output.md + ".tmp", smk.output.md)


# --- figures -----------------------------------------------------------------------------------
class Out:
    def __init__(self, png, pdf):
        self.png, self.pdf = png, pdf


class Target:
    def __init__(self, png, pdf):
        self.output = Out(png, pdf)


for knob in STUDY_KNOBS:
    stage = smk.params.stages[knob]
    first = 0 if stage == "all" else STAGES.index(stage)
    shown = [k for k in QUANTITIES if k not in ("relax_steps", "contacts_changed")
             and (stage == "all" or STAGES.index(QUANTITIES[k][1]) >= first)]
    ncol = 4
    nrow = math.ceil(len(shown) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(11, 2.3 * nrow), squeeze=False)
    for ax, key in zip(axes.flat, shown):
        for value in values_in_order(knob):
            r = by_key[(knob, value, key)]
            y, e = 100 * r["relative_deviation"], 100 * r["relative_deviation_sem"]
            if not math.isfinite(y):
                continue
            x = r["cost_particle_steps"]
            ax.errorbar(x, y, yerr=e if math.isfinite(e) else None, fmt="o",
                        color="black" if r["reference"] else "steelblue", capsize=2,
                        mfc="gold" if r["reference"] else "steelblue")
            ax.annotate(str(value), (x, y), fontsize=6, xytext=(3, 3),
                        textcoords="offset points")
        ax.axhline(0, color="grey", lw=0.8)
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())  # minor labels overlap on short ranges
        ax.set_title(QUANTITIES[key][0], fontsize=8)
        ax.set_xlabel("cost per realization [particle-steps]", fontsize=7)
        ax.set_ylabel("deviation [%]", fontsize=7)
    for ax in list(axes.flat)[len(shown):]:
        ax.axis("off")
    png = [p for p in smk.output.figures if p.endswith(f"/{knob}.png")][0]
    common.save(fig, Target(png, png[:-4] + ".pdf"),
                title=f"accuracy study: {knob} (gold: reference; deviation from {knob} = "
                      f"{[v for v in values_in_order(knob) if by_key[(knob, v, MAIN[0])]['most_accurate']][0]})")
print(f"{len(runs)} realizations, {len(rows)} rows")
