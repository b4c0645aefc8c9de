#!/usr/bin/env python3
"""presets: Table 1 of several finished runs (presets) against their cost.

    /usr/bin/python3 workflow/scripts/presets.py results/default results/fidelity \
        --out results/presets

Reads each run's fit/table.csv (the column `fitted`: value ± standard error; with several
realizations the pooled value ± the realizations' standard error) and its benchmarks.csv (the
jobs' CPU seconds), and writes to --out:
  presets.csv   every Table-1 quantity of every run: value, error, the paper's value, the
                relative deviation from the paper and from the costliest run, with errors;
  presets.md    the same as a table, one column per run;
  presets.png|pdf  (a) each quantity's deviation from the paper against cost, (b) the median
                |deviation| over the quantities from the paper and from the costliest run.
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

def read_run(directory):
    table_path = os.path.join(directory, "fit", "table.csv")
    bench_path = os.path.join(directory, "benchmarks.csv")
    for path in (table_path, bench_path):
        if not os.path.isfile(path):
            raise common.WorkflowDataError(f"{path}: missing (is {directory} a finished run?)")
    with open(table_path, newline="") as f:
        rows = list(csv.DictReader(f))
    with open(bench_path, newline="") as f:
        jobs = list(csv.DictReader(f))

    def seconds(job):
        cpu = job.get("cpu_time_s", "NA")
        return float(cpu) if cpu not in ("", "NA") else float(job["s"])

    quantities = {}
    for row in rows:
        value, error = common.table_cell(row["fitted"])
        paper, paper_error = common.table_cell(row["paper_table"])
        if paper is None:
            paper, paper_error = common.table_cell(row["paper_text"])
        if value is None or paper is None or not math.isfinite(value):
            continue
        quantities[row["quantity"]] = {"value": value, "error": error, "paper": paper,
                                       "paper_error": paper_error}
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
    names = [q for q in reference["quantities"] if all(q in r["quantities"] for r in runs)]
    if not names:
        raise common.WorkflowDataError("no Table-1 quantity is fitted in every run: "
                                       + ", ".join(args.runs))
    records = []
    for run in runs:
        for name in names:
            q = run["quantities"][name]
            ref = reference["quantities"][name]
            from_paper = relative(q["value"], q["error"], q["paper"], q["paper_error"])
            from_reference = relative(q["value"], q["error"], ref["value"], ref["error"])
            converged = abs(q["value"] - ref["value"]) <= 2 * math.hypot(q["error"] or 0.0,
                                                                      ref["error"] or 0.0)
            records.append({"run": run["name"], "cpu_s": "%.0f" % run["cpu_s"], "quantity": name,
                            "value": "%.6g" % q["value"],
                            "error": "" if q["error"] is None else "%.3g" % q["error"],
                            "paper": "%.6g" % q["paper"],
                            "deviation_from_paper": "%.4f" % from_paper[0],
                            "deviation_from_paper_error": "%.4f" % from_paper[1],
                            "deviation_from_reference": "%.4f" % from_reference[0],
                            "deviation_from_reference_error": "%.4f" % from_reference[1],
                            "within_uncertainty_of_reference": "yes" if converged else "no"})
    os.makedirs(args.out, exist_ok=True)

    def write(path, text):
        temporary = f"{path}.tmp{os.getpid()}"
        with open(temporary, "w", newline="") as f:
            f.write(text)
        os.replace(temporary, path)

    lines = [",".join(records[0])] + [",".join(f'"{v}"' for v in r.values()) for r in records]
    write(os.path.join(args.out, "presets.csv"), "\n".join(lines) + "\n")

    by = {(r["run"], r["quantity"]): r for r in records}
    header = ("| quantity | paper | " + " | ".join(
        f"{r['name']} ({r['cpu_s'] / 3600:.2f} CPU h)" for r in runs) + " |\n")
    header += "|---|---|" + "---|" * len(runs) + "\n"
    body = ""
    for name in names:
        cells = []
        for run in runs:
            r = by[(run["name"], name)]
            cell = r["value"] + (f" ± {r['error']}" if r["error"] else "")
            mark = "" if run is reference else (
                " ✓" if r["within_uncertainty_of_reference"] == "yes" else " ✗")
            cells.append(cell + mark)
        body += f"| {name} | {by[(reference['name'], name)]['paper']} | " + " | ".join(cells) + " |\n"
    note = (f"\n✓: within twice the combined uncertainty of the costliest run ({reference['name']});"
            " ✗: not.\n")
    write(os.path.join(args.out, "presets.md"), header + body + note)

    common.start(argparse.Namespace(log=None))
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
    cost = np.array([r["cpu_s"] / 3600 for r in runs])
    for i, (name, colour) in enumerate(zip(names, common.colours(len(names)))):
        y = [float(by[(r["name"], name)]["deviation_from_paper"]) for r in runs]
        e = [float(by[(r["name"], name)]["deviation_from_paper_error"]) for r in runs]
        left.errorbar(cost * (1 + 0.01 * (i - len(names) / 2)), y, yerr=e, fmt="o-",
                      color=colour, label=name, capsize=2)
    left.axhline(0, color="k", lw=0.8)
    left.set(xscale="log", xlabel="cost [CPU hours of the run's jobs]",
             ylabel="(fitted − paper) / |paper|", title="(a) each Table-1 value against the paper")
    left.set_ylim(-2, 2)
    for key, label in (("deviation_from_paper", "from the paper"),
                       ("deviation_from_reference", f"from {reference['name']}")):
        median = [np.median([abs(float(by[(r["name"], n)][key])) for n in names]) for r in runs]
        right.plot(cost, median, "o-", label=label)
    for run, x in zip(runs, cost):
        right.annotate(run["name"], (x, 0), xytext=(0, 4), textcoords="offset points",
                       fontsize=7, rotation=90)
    right.set(xscale="log", xlabel="cost [CPU hours of the run's jobs]",
              ylabel="median |relative deviation|", title="(b) median over the Table-1 values")
    right.legend()
    fig.legend(*left.get_legend_handles_labels(), loc="lower center", ncol=4, fontsize=6)
    fig.tight_layout(rect=(0, 0.22, 1, 1))
    for key in ("png", "pdf"):
        path = os.path.join(args.out, f"presets.{key}")
        temporary = f"{path}.tmp{os.getpid()}.{key}"
        fig.savefig(temporary)
        os.replace(temporary, path)
    print("wrote", os.path.join(args.out, "presets.{csv,md,png,pdf}"))


if __name__ == "__main__":
    try:
        main()
    except common.WorkflowDataError as error:
        sys.exit(f"presets: error: {error}")
