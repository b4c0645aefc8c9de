#!/usr/bin/env python3
"""presets: Table 1 of several finished runs (presets) against their cost.

    /usr/bin/python3 workflow/scripts/presets.py results/default results/fidelity \
        --out results/presets

Reads each run's fit/table.csv (one row per quantity and calibration: value, standard_error, the
paper's reference and fit's verdict; with several realizations the pooled value ± the
realizations' standard error) and its benchmarks.csv (the jobs' CPU seconds), and writes to --out:
  presets.csv   every Table-1 quantity of every run and calibration: value, error, the paper's
                value, the verdict, the relative deviation from the paper and from the costliest
                run, with errors;
  presets.md    per calibration a table (one column per run, ✓/✗ the verdict against the paper)
                and the count of agreements of every run and calibration;
  presets.png|pdf  small multiples: one panel per Table-1 quantity, its value in every run (by
                cost) and calibration with its error bar, the paper's value as a line and its
                tolerance (± or 10 % where it writes ≈) as a band.
The costliest run is the reference of "converged": a cheaper run's value is within its
uncertainty of it when |value - reference| <= 2 sqrt(error^2 + error_reference^2).
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def number(text):
    return float(text) if text not in ("", None) else None


def read_run(directory, counted_only=True):
    """A finished run's (or a reference folder's) Table 1 and cost: its quantities with a paper
    value, by (quantity, calibration), leaving out held ones and, with counted_only, those the
    count leaves out (a_I and a_II against the magnitude F_dev)."""
    table_path = os.path.join(directory, "fit", "table.csv")
    bench_path = os.path.join(directory, "benchmarks.csv")
    for path in (table_path, bench_path):
        if not os.path.isfile(path):
            raise common.WorkflowDataError(f"{path}: missing (is {directory} a finished run?)")
    with open(table_path, newline="") as f:
        rows = list(csv.DictReader(f))
    with open(bench_path, newline="") as f:
        jobs = list(csv.DictReader(f))
    needed = {"quantity", "calibration", common.COL.value, common.COL.standard_error, "held", "counted",
              "paper_value", "paper_error", "paper_approximate", "paper_high", "verdict"}
    if rows and not needed <= set(rows[0]):
        raise common.WorkflowDataError(f"{table_path}: columns {sorted(rows[0])} lack "
                                       f"{sorted(needed - set(rows[0]))} (an older fit's table)")

    def seconds(job):
        cpu = job.get("cpu_time_s", "NA")
        return float(cpu) if cpu not in ("", "NA") else float(job["s"])

    quantities = {}
    for row in rows:
        value = number(row[common.COL.value])
        if (value is None or not math.isfinite(value) or row["held"] == "1"
                or (counted_only and row["counted"] != "1") or not row["paper_value"]):
            continue
        quantities[(row["quantity"], row["calibration"])] = {
            "value": value, "error": number(row[common.COL.standard_error]),
            "paper": number(row["paper_value"]), "paper_error": number(row["paper_error"]),
            "paper_high": number(row["paper_high"]),
            "approximate": row["paper_approximate"] == "1", "verdict": row["verdict"],
            "counted": row["counted"] == "1"}
    return {"name": os.path.basename(os.path.normpath(directory)), "quantities": quantities,
            "cpu_s": sum(seconds(j) for j in jobs), "jobs": len(jobs)}


def relative(value, error, reference, reference_error):
    """(value - reference) / |reference| and its error (errors combined in quadrature)."""
    deviation = (value - reference) / abs(reference)
    variance = sum((e or 0.0) ** 2 for e in (error, reference_error))
    return deviation, math.sqrt(variance) / abs(reference)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="results/<name> directories of finished runs")
    parser.add_argument("--out", required=True, help="output directory")
    args = parser.parse_args()
    runs = sorted((read_run(d) for d in args.runs), key=lambda r: r["cpu_s"])
    reference = runs[-1]
    keys = [k for k in reference["quantities"] if all(k in r["quantities"] for r in runs)]
    if not keys:
        raise common.WorkflowDataError("no Table-1 quantity is fitted in every run: "
                                       + ", ".join(args.runs))
    quantities = list(dict.fromkeys(q for q, _ in keys))
    calibrations = list(dict.fromkeys(c for _, c in keys))
    records = []
    for run in runs:
        for key in keys:
            q = run["quantities"][key]
            ref = reference["quantities"][key]
            from_paper = relative(q["value"], q["error"], q["paper"], q["paper_error"])
            from_reference = relative(q["value"], q["error"], ref["value"], ref["error"])
            converged = abs(q["value"] - ref["value"]) <= 2 * math.hypot(q["error"] or 0.0,
                                                                      ref["error"] or 0.0)
            records.append({"run": run["name"], "cpu_s": "%.0f" % run["cpu_s"],
                            "quantity": key[0], "calibration": key[1],
                            "value": "%.6g" % q["value"],
                            "error": "" if q["error"] is None else "%.3g" % q["error"],
                            "paper": "%.6g" % q["paper"], "agrees_with_paper": q["verdict"],
                            "deviation_from_paper": "%.4f" % from_paper[0],
                            "deviation_from_paper_error": "%.4f" % from_paper[1],
                            "deviation_from_reference": "%.4f" % from_reference[0],
                            "deviation_from_reference_error": "%.4f" % from_reference[1],
                            "within_uncertainty_of_reference": "yes" if converged else "no"})
    os.makedirs(args.out, exist_ok=True)
    lines = [",".join(records[0])] + [",".join(f'"{v}"' for v in r.values()) for r in records]
    common.write_text(os.path.join(args.out, "presets.csv"), "\n".join(lines) + "\n")

    by = {(r["run"], r["quantity"], r["calibration"]): r for r in records}
    text = ""
    for calibration in calibrations:
        text += (f"### Calibration {calibration}\n\n| quantity | paper | " + " | ".join(
            f"{r['name']} ({r['cpu_s'] / 3600:.2f} CPU h)" for r in runs) + " |\n")
        text += "|---|---|" + "---|" * len(runs) + "\n"
        for name in quantities:
            if (name, calibration) not in keys:
                continue
            cells = []
            for run in runs:
                r = by[(run["name"], name, calibration)]
                cell = r["value"] + (f" ± {r['error']}" if r["error"] else "")
                cell += " ✓" if r["agrees_with_paper"] == "yes" else " ✗"
                if run is not reference:
                    cell += " (≈ ref)" if r["within_uncertainty_of_reference"] == "yes" else ""
                cells.append(cell)
            paper = by[(reference["name"], name, calibration)]["paper"]
            text += f"| {name} | {paper} | " + " | ".join(cells) + " |\n"
        text += "\n"
    text += ("✓/✗: agrees with the paper or not (fit's verdict: within twice the combined standard "
             "error, or 10 % where the paper writes ≈); (≈ ref): within twice the combined "
             f"uncertainty of the costliest run ({reference['name']}).\n\n"
             "Agreements with the paper (quantities fitted in every run):\n\n")
    for run in runs:
        counts = []
        for calibration in calibrations:
            mine = [by[(run["name"], q, c)] for q, c in keys if c == calibration]
            agree = sum(r["agrees_with_paper"] == "yes" for r in mine)
            counts.append(f"{calibration} {agree} of {len(mine)}")
        text += f"- {run['name']}: " + "; ".join(counts) + "\n"
    common.write_text(os.path.join(args.out, "presets.md"), text)

    common.start(argparse.Namespace(log=None))
    columns = 4
    rows_of_panels = math.ceil(len(quantities) / columns)
    fig, axes = plt.subplots(rows_of_panels, columns, figsize=(12, 2.3 * rows_of_panels),
                             squeeze=False)
    x = np.arange(len(runs))
    colours = dict(zip(calibrations, common.colours(len(calibrations))))
    for ax, name in zip(axes.flat, quantities):
        shown = [c for c in calibrations if (name, c) in keys]
        for k, calibration in enumerate(shown):
            q = [runs[i]["quantities"][(name, calibration)] for i in x]
            ax.errorbar(x + 0.12 * (k - (len(shown) - 1) / 2), [v["value"] for v in q],
                        yerr=[v["error"] or 0.0 for v in q], fmt="o", color=colours[calibration],
                        capsize=2, label=calibration)
        ref = reference["quantities"][(name, shown[0])]
        low, high = ref["paper"], ref["paper_high"] or ref["paper"]
        tolerance = ref["paper_error"] or (0.1 * abs(low) if ref["approximate"] else 0.0)
        ax.axhspan(low - 2 * tolerance if not ref["approximate"] else low - tolerance,
                   high + 2 * tolerance if not ref["approximate"] else high + tolerance,
                   color="0.85", zorder=0)
        ax.axhline(low, color="k", lw=0.8)
        if high != low:
            ax.axhline(high, color="k", lw=0.8)
        ax.set_title(name, fontsize=8)
        ax.set_xticks(x, [f"{r['name']}\n{r['cpu_s'] / 3600:.1f} h" for r in runs], fontsize=6)
        ax.tick_params(axis="y", labelsize=6)
    for ax in list(axes.flat)[len(quantities):]:
        ax.set_visible(False)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(calibrations), fontsize=8)
    fig.suptitle("Table 1 by preset (cost in CPU hours) and calibration; line: the paper, "
                 "band: its tolerance", fontsize=9)
    fig.tight_layout(rect=(0, 0.03, 1, 0.97))
    common.save_figure(fig, os.path.join(args.out, "presets"))
    print("wrote", os.path.join(args.out, "presets.{csv,md,png,pdf}"))


if __name__ == "__main__":
    try:
        main()
    except common.WorkflowDataError as error:
        sys.exit(f"presets: error: {error}")
