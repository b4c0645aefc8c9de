#!/usr/bin/env python3
"""n_series: every Table-1 quantity against the number of particles N, from finished runs (or
their kept reference folders) of the same preset at several N.

    /usr/bin/python3 workflow/scripts/n_series.py \
        1000=results/reference/n_series/n1000 9261=results/reference/paper_table1 \
        --out results/reference/n_series

Several runs at one N (each one realization, e.g. 9261=results/reference/paper_table1
9261=results/reference/paper_table1_seed2) are pooled into one of that many realizations: each
quantity's mean over them with its standard error, fit's verdict taken again with it.

Each run's fit/table.csv (pooled over its realizations, with the realizations' standard error
where it has several) and benchmarks.csv (its jobs' CPU seconds) are read as presets.py reads
them; the a_I and a_II against the magnitude F_dev (not counted in Table 1) are kept. Writes to
--out:
  n_series.csv   one row per quantity, calibration and N: value, error, the paper's value, fit's
                 verdict, the relative deviation from the paper with its error, the run's CPU time
                 and realizations (from its provenance.yaml where it has one);
  n_series.md    per calibration a table (quantities by N) with the trend verdict, and the cost
                 of each N;
  n_series_<group>.png|pdf  per group of quantities (jamming, anisotropy, shear modulus, shear
                 evolution) one panel per quantity: value against N (log axis), one colour per
                 calibration, the paper's value as a line and its tolerance as a band.
The trend verdict of a quantity and calibration (docs/fidelity.md):
  agrees at the paper's size   fit's verdict at the largest N is "yes";
  converges towards the paper  the distance from the paper falls from the smallest to the largest
                               N by more than twice its combined error;
  converges elsewhere          the two largest N agree within twice their combined error (the
                               value has settled) and differ from the paper;
  not determined               none of these (or a single N).
A run of one realization carries only the fit's own error, which knows nothing of the
packing-to-packing scatter. For the trend rules its error is therefore at least the scatter that
the run with the most realizations shows, scaled to its size as N^-1/2 (self-averaging: the
standard deviation of the realizations' values times sqrt(N_ref / N)); n_series.md shows that
expected scatter in brackets and n_series.csv in expected_scatter. Fit's ✓/✗ verdicts are
unchanged.
"""
import argparse
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import presets  # noqa: E402
import yaml  # noqa: E402

# groups of Table 1 by the leading symbol of the quantity's name (lib/model/parameters.cpp)
GROUPS = [
    ("jamming", r"^(p0|gamma_p|nu_c|F_v at|B\^min|g3|C0|phi_c)"),
    ("anisotropy", r"^(a_I|a_II)"),
    ("shear_modulus", r"^(g_I|\(G/B\)|F_v\^)"),
    ("shear_evolution", r"^(s_dev|F_dev|beta_F)"),
]
AGREES, TOWARDS, ELSEWHERE, UNDETERMINED = ("agrees at the paper's size",
                                            "converges towards the paper",
                                            "converges elsewhere", "not determined")


def group_of(quantity):
    for name, pattern in GROUPS:
        if re.match(pattern, quantity):
            return name
    return "other"


def paper_distance(q):
    """Signed distance of the value from the paper's value (or range), relative to the paper."""
    low, high = q["paper"], q["paper_high"] or q["paper"]
    nearest = high if q["value"] > high else low if q["value"] < low else q["value"]
    return (q["value"] - nearest) / abs(low)


def trend_error(q):
    """The error the trend rules use: the run's own, or at least its expected scatter."""
    return max(q["error"] or 0.0, q.get("scatter") or 0.0)


def add_expected_scatter(runs):
    """Sets q["scatter"] of each one-realization run from the run with the most realizations:
    its realizations' standard deviation scaled by sqrt(N_ref / N)."""
    several = [r for r in runs if (r["realizations"] or 1) >= 2]
    if not several:
        return None
    reference = max(several, key=lambda r: (r["realizations"], -r["particles"]))
    spread = math.sqrt(reference["realizations"])  # standard error -> standard deviation
    for run in runs:
        if (run["realizations"] or 1) >= 2:
            continue
        scale = math.sqrt(reference["particles"] / run["particles"])
        for key, q in run["quantities"].items():
            ref = reference["quantities"].get(key)
            if ref and ref["error"]:
                q["scatter"] = ref["error"] * spread * scale
    return reference


def trend(points):
    """points: [(N, quantity record)] by N; the trend verdict and a short reason."""
    largest = points[-1][1]
    if largest["verdict"] == "yes":
        return AGREES, f"fit's verdict at N = {points[-1][0]}"
    if len(points) < 2:
        return UNDETERMINED, "one N only"
    (n0, first), (n1, last) = points[0], points[-1]
    d0, d1 = abs(paper_distance(first)), abs(paper_distance(last))
    e0 = trend_error(first) / abs(first["paper"])
    e1 = trend_error(last) / abs(last["paper"])
    if d0 - d1 > 2 * math.hypot(e0, e1):
        return TOWARDS, f"|deviation| {100 * d0:.1f} % at N = {n0}, {100 * d1:.1f} % at N = {n1}"
    (n2, second) = points[-2]
    step = abs(last["value"] - second["value"])
    bound = 2 * math.hypot(trend_error(last), trend_error(second))
    if step <= bound:
        return ELSEWHERE, (f"N = {n2} and {n1} within {step:.3g} <= {bound:.3g}; "
                           f"{100 * paper_distance(last):+.1f} % from the paper")
    return UNDETERMINED, f"N = {n2} to {n1} moves {step:.3g} > {bound:.3g}"


def realizations_of(directory):
    path = os.path.join(directory, "provenance.yaml")
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        provenance = yaml.safe_load(f)
    for override in provenance.get("config_overrides") or []:
        key, _, value = override.partition("=")
        if key == "realizations":
            return int(value)
    return 1


def pool_runs(n, runs):
    """Several runs at one N (independent realizations run apart, e.g. with --config seed=2) as
    one run of that many realizations: each quantity's mean over the runs, with the standard
    error of that mean (standard deviation, ddof = 1, over sqrt(runs)) as its error and fit's
    verdict taken again with it (common.paper_verdict, the rule of fit's Table 1). A run's own
    ensemble takes the pooled fit's value instead; the runs' inputs are not kept in their
    reference folders, so their mean stands for it. Only quantities that every run has are kept;
    only runs of one realization each are pooled (a run of several is already a mean)."""
    if len(runs) == 1:
        return runs[0]
    directories = [r["directory"] for r in runs]
    if len(set(map(os.path.realpath, directories))) != len(directories):
        raise common.WorkflowDataError(f"N = {n}: the same run twice: {', '.join(directories)}")
    several = [r["directory"] for r in runs if (r["realizations"] or 0) != 1]
    if several:
        raise common.WorkflowDataError(
            f"N = {n}: {len(runs)} runs at the same N are pooled only if each is one realization; "
            f"{', '.join(several)} is not (or has no provenance.yaml)")
    quantities = {}
    for key in runs[0]["quantities"]:
        records = [r["quantities"].get(key) for r in runs]
        if any(q is None for q in records):
            continue
        values = [q["value"] for q in records]
        mean = sum(values) / len(values)
        error = math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1)
                          / len(values))
        pooled = dict(records[0], value=mean, error=error)
        pooled["verdict"] = common.paper_verdict(mean, error, {
            "paper_value": repr(pooled["paper"]),
            "paper_high": "" if pooled["paper_high"] is None else repr(pooled["paper_high"]),
            "paper_error": "" if pooled["paper_error"] is None else repr(pooled["paper_error"]),
            "paper_approximate": "1" if pooled["approximate"] else "0"})
        quantities[key] = pooled
    return {"name": "+".join(r["name"] for r in runs), "quantities": quantities,
            "cpu_s": sum(r["cpu_s"] for r in runs), "jobs": sum(r["jobs"] for r in runs),
            "particles": n, "realizations": len(runs), "directory": ", ".join(directories)}


def parse_run(text):
    n, separator, directory = text.partition("=")
    if not separator or not n.isdigit() or int(n) <= 0:
        raise common.WorkflowDataError(f"run '{text}': expected N=DIRECTORY with N a positive "
                                       "number of particles, e.g. 1000=results/n1000")
    return int(n), directory


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", metavar="N=DIR", help="a finished run at N particles")
    parser.add_argument("--out", required=True, help="output directory")
    args = parser.parse_args()
    by_size = {}
    for text in args.runs:
        n, directory = parse_run(text)
        run = presets.read_run(directory, counted_only=False)
        run.update(particles=n, realizations=realizations_of(directory), directory=directory)
        by_size.setdefault(n, []).append(run)
    runs = [pool_runs(n, same) for n, same in sorted(by_size.items())]
    sizes = [r["particles"] for r in runs]
    keys = list(dict.fromkeys(k for r in reversed(runs) for k in r["quantities"]))
    if not keys:
        raise common.WorkflowDataError("no Table-1 quantity in any run: " + ", ".join(args.runs))
    calibrations = list(dict.fromkeys(c for _, c in keys))
    scatter_reference = add_expected_scatter(runs)

    lines = ["quantity,calibration,particles,realizations,value,standard_error,expected_scatter,"
             "paper_value,verdict,relative_deviation,relative_deviation_error,cpu_time_s"]
    verdicts = {}
    for key in keys:
        points = [(r["particles"], r["quantities"][key]) for r in runs if key in r["quantities"]]
        verdicts[key] = trend(points)
        for run in runs:
            if key not in run["quantities"]:
                continue
            q = run["quantities"][key]
            deviation, error = presets.relative(q["value"], q["error"], q["paper"], q["paper_error"])
            lines.append(",".join([
                f'"{key[0]}"', key[1], str(run["particles"]), str(run["realizations"] or ""),
                "%.6g" % q["value"], "" if q["error"] is None else "%.3g" % q["error"],
                "%.3g" % q["scatter"] if q.get("scatter") else "", "%.6g" % q["paper"], f'"{q["verdict"]}"', "%.4f" % deviation, "%.4f" % error,
                "%.0f" % run["cpu_s"]]))
    os.makedirs(args.out, exist_ok=True)
    common.write_text(os.path.join(args.out, "n_series.csv"), "\n".join(lines) + "\n")

    text = "Cost of each N (CPU time of its jobs; realizations pooled in Table 1):\n\n"
    text += "| N | realizations | jobs | CPU hours |\n|---|---|---|---|\n"
    for run in runs:
        text += (f"| {run['particles']} | {run['realizations'] or '?'} | {run['jobs']} | "
                 f"{run['cpu_s'] / 3600:.2f} |\n")
    for calibration in calibrations:
        text += (f"\n### Calibration {calibration}\n\n| quantity | paper | "
                 + " | ".join(f"N = {n}" for n in sizes) + " | trend |\n")
        text += "|---|---|" + "---|" * len(sizes) + "---|\n"
        for key in keys:
            if key[1] != calibration:
                continue
            cells = []
            paper = None
            for run in runs:
                q = run["quantities"].get(key)
                if q is None:
                    cells.append("")
                    continue
                paper = q["paper"]
                cell = "%.4g" % q["value"] + (" ± %.2g" % q["error"] if q["error"] else "")
                cell += " [± %.2g]" % q["scatter"] if q.get("scatter") else ""
                cells.append(cell + (" ✓" if q["verdict"] == "yes" else " ✗"))
            verdict, reason = verdicts[key]
            name = key[0] + ("" if runs[-1]["quantities"].get(key, {}).get("counted", True)
                             else " (not counted)")
            text += (f"| {name} | {paper:.4g} | " + " | ".join(cells)
                     + f" | {verdict} ({reason}) |\n")
        counts = []
        for run in runs:
            mine = [q for (name, c), q in run["quantities"].items()
                    if c == calibration and q["counted"]]
            counts.append(f"N = {run['particles']}: {sum(q['verdict'] == 'yes' for q in mine)} "
                          f"of {len(mine)}")
        text += "\nAgreements with the paper (counted quantities): " + "; ".join(counts) + "\n"
    text += ("\n✓/✗: fit's verdict against the paper (within twice the combined standard error, "
             "or 10 % where the paper writes ≈). Trend: workflow/scripts/n_series.py.\n")
    if scatter_reference:
        text += (f"[± s]: a run of one realization, its expected scatter: the N = "
                 f"{scatter_reference['particles']} realizations' standard deviation scaled by "
                 "sqrt(N_ref / N); the trend rules take it where it exceeds the fit's own "
                 "error.\n")
    common.write_text(os.path.join(args.out, "n_series.md"), text)

    common.start(argparse.Namespace(log=None))
    colours = dict(zip(calibrations, common.colours(len(calibrations))))
    for group, _ in GROUPS + [("other", "")]:
        names = list(dict.fromkeys(q for q, _ in keys if group_of(q) == group))
        if not names:
            continue
        columns = min(4, len(names))
        rows = math.ceil(len(names) / columns)
        fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 2.6 * rows),
                                 squeeze=False)
        for ax, name in zip(axes.flat, names):
            shown = [c for c in calibrations if (name, c) in verdicts]
            reference = None
            for k, calibration in enumerate(shown):
                points = [(r["particles"], r["quantities"][(name, calibration)]) for r in runs
                          if (name, calibration) in r["quantities"]]
                reference = points[-1][1]
                shift = 1.0 + 0.04 * (k - (len(shown) - 1) / 2)  # side by side on the log axis
                ax.errorbar([n * shift for n, _ in points], [q["value"] for _, q in points],
                            yerr=[trend_error(q) for _, q in points], fmt="o-", ms=3, lw=0.8,
                            color=colours[calibration], capsize=2, label=calibration)
            low, high = reference["paper"], reference["paper_high"] or reference["paper"]
            tolerance = reference["paper_error"] or 0.0
            band = 0.1 * abs(low) if reference["approximate"] else 2 * tolerance
            ax.axhspan(low - band, high + band, color="0.88", zorder=0)
            ax.axhline(low, color="crimson", lw=0.9, ls=":")
            if high != low:
                ax.axhline(high, color="crimson", lw=0.9, ls=":")
            ax.set_xscale("log")
            ax.set_xticks(sizes, [str(n) for n in sizes], fontsize=6)
            ax.minorticks_off()
            ax.tick_params(axis="y", labelsize=6)
            ax.set_title(name, fontsize=8)
            ax.set_xlabel("N", fontsize=7)
        for ax in list(axes.flat)[len(names):]:
            ax.set_visible(False)
        handles, labels = axes.flat[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="lower center", ncol=len(calibrations), fontsize=7)
        fig.suptitle(f"Table 1 against N: {group.replace('_', ' ')} (dotted: the paper; band: "
                     "its tolerance)", fontsize=9)
        fig.tight_layout(rect=(0, 0.06, 1, 0.95))
        common.save_figure(fig, os.path.join(args.out, f"n_series_{group}"))
        plt.close(fig)
    print("wrote", os.path.join(args.out, "n_series.{csv,md}"), "and the figures of",
          len(sizes), "N:", sizes)


if __name__ == "__main__":
    try:
        main()
    except common.WorkflowDataError as error:
        sys.exit(f"n_series: error: {error}")
