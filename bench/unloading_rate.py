#!/usr/bin/env python3
"""unloading_rate: does the decompression's rate near jamming set nu_c, C0 and phi_c?

The preparation's unloading branch (rule compress_unload) is a continuous decompression from
nu_max to nu0 at compression.rate; its last rows near nu_c are far from equilibrium. This study
takes the relaxed state each realization wrote on that branch at --from-nu (just above jamming),
decompresses it again to --to-nu at each --rates value, and fits the compression branch alone
(`fit --compression ... --calibrations ours`): nu_c, C0 = C* at jamming, phi_c and g3 of each
rate, against the same segment at the preparation's rate. Every rate starts from the same relaxed
state, so a difference is the rate's alone.

    /usr/bin/python3 bench/unloading_rate.py --bin build/bin \
        --realization results/n1000/r1 --realization results/n1000/r2 ... \
        --rates 100 28.39 10 3 --out results/unloading_rate

Writes, as it goes (a cut run resumes where it stopped: finished decompressions are kept):
  <out>/runs.csv          one row per realization and rate: N, rate, nu_c, C0, phi_c, g3, rows
                          fitted and left out, wall and CPU seconds of the decompression
  <out>/unloading_rate.md mean and standard error over the realizations, per N and rate
  <out>/benchmarks.csv    every decompression's wall and CPU time (keep_reference.py reads it)
"""
import argparse
import csv
import math
import os
import re
import resource
import subprocess
import sys
import time

import h5py
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "workflow",
                                "scripts"))
import common  # noqa: E402  (write_text: atomic)

COLUMNS = ["realization", "particles", "rate", "nu_c", "C0", "phi_c", "g3", "rows_fitted",
           "rows_not_in_equilibrium", "wall_s", "cpu_s"]
QUANTITIES = ["nu_c", "C0", "phi_c", "g3"]
PAPER = {"nu_c": "0.658 (0.658-0.6646 in the text)", "C0": "6", "phi_c": "0.13", "g3": "1.22"}


def fail(message):
    print(f"unloading_rate: error: {message}", file=sys.stderr)
    sys.exit(2)


def run(command, log):
    """Runs a tool; returns (wall s, CPU s of the child). A failure stops the study, naming it."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    with open(log, "w") as out:
        done = subprocess.run(command, stdout=out, stderr=subprocess.STDOUT)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        fail(f"{' '.join(command)} exited with {done.returncode}; see {log}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def particles_of(state):
    with h5py.File(state, "r") as f:
        if "particles/id" not in f:
            fail(f"{state}: no /particles/id (is it a packing state?)")
        return f["particles/id"].shape[0]


def label(realization):
    """results/n1000/r2 -> n1000/r2, results/paper_table1 -> paper_table1: no machine path."""
    parts = os.path.normpath(realization).split(os.sep)
    return "/".join(parts[-2:]) if re.fullmatch(r"r\d+", parts[-1]) else parts[-1]


def one(args, realization, rate, work):
    """Decompresses one realization at one rate and fits its branch; returns a runs.csv row."""
    state = os.path.join(realization, "compress", f"w{args.w:g}", "states",
                         f"nu{args.from_nu:g}.h5")
    if not os.path.isfile(state):
        fail(f"--realization {realization}: no relaxed unloading state {state} "
             f"(--from-nu {args.from_nu:g} must be one of the run's unloading states)")
    name = f"{label(realization).replace('/', '_')}_rate{rate:g}"
    series = os.path.join(work, f"{name}.h5")
    wall, cpu = run([os.path.join(args.bin, "compress"), "--in", state, "--nu", f"{args.to_nu:g}",
                     "--rate", f"{rate:g}", "--series", series, "--threads", str(args.threads),
                     "--out", os.path.join(work, f"{name}_end.h5")],
                    os.path.join(work, f"{name}.compress.log"))
    params = os.path.join(work, f"{name}.params.yaml")
    log = os.path.join(work, f"{name}.fit.log")
    run([os.path.join(args.bin, "fit"), "--compression", series, "--calibrations", "ours",
         "--threads", "1", "--out", params], log)
    with open(params) as f:
        compression = yaml.safe_load(f)["model"]["compression"]
    with open(log) as f:
        text = f.read()
    used = re.search(r"(\d+) rows used", text)
    unbalanced = re.search(r"(\d+) left out \(not in equilibrium", text)
    return {"realization": label(realization), "particles": particles_of(state), "rate": f"{rate:g}",
            **{q: repr(float(compression[q])) for q in QUANTITIES},
            "rows_fitted": used.group(1) if used else "",
            "rows_not_in_equilibrium": unbalanced.group(1) if unbalanced else "0",
            "wall_s": f"{wall:.2f}", "cpu_s": f"{cpu:.2f}"}


def mean_and_error(values):
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, None
    variance = sum((v - mean) ** 2 for v in values) / (len(values) - 1)
    return mean, math.sqrt(variance / len(values))


def summary(rows, args):
    lines = [f"# Unloading rate near jamming: nu {args.from_nu:g} -> {args.to_nu:g}, relaxed start",
             "",
             "Mean ± standard error over the realizations (one realization: no error); CPU: one "
             "decompression. Written by bench/unloading_rate.py.", "",
             "| N | rate [1/s] | realizations | " + " | ".join(QUANTITIES)
             + " | rows fitted | rows left out (E_kin/E_el > 1e-2) | CPU [s] |",
             "|---|---|---|" + "---|" * (len(QUANTITIES) + 3)]
    groups = {}
    for row in rows:
        groups.setdefault((int(row["particles"]), float(row["rate"])), []).append(row)
    for (particles, rate), group in sorted(groups.items(), key=lambda g: (g[0][0], -g[0][1])):
        cells = []
        for q in QUANTITIES:
            mean, error = mean_and_error([float(r[q]) for r in group])
            digits = 5 if q == "nu_c" else 4
            cells.append(f"{mean:.{digits}g}" + (f" ± {error:.2g}" if error is not None else ""))
        fitted = mean_and_error([float(r["rows_fitted"]) for r in group])[0]
        left = mean_and_error([float(r["rows_not_in_equilibrium"]) for r in group])[0]
        cpu = mean_and_error([float(r["cpu_s"]) for r in group])[0]
        lines.append(f"| {particles} | {rate:g} | {len(group)} | " + " | ".join(cells)
                     + f" | {fitted:.0f} | {left:.0f} | {cpu:.0f} |")
    lines += ["", "The paper: " + "; ".join(f"{q} {v}" for q, v in PAPER.items()) + "."]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bin", required=True, help="folder of the built tools (build/bin)")
    parser.add_argument("--realization", action="append", required=True,
                        help="a finished realization's folder, results/<name>/r<k> (repeat)")
    parser.add_argument("--rates", type=float, nargs="+", default=[100, 28.39, 10, 3],
                        help="true volumetric decompression rates [1/s]")
    # 0.75, not the lowest state 0.685: from 0.685 the branch above jamming is too short for
    # C* = C0 + C1 (nu/nu_c - 1)^alpha at slow rates (fit refuses: J^T J's condition ~1e15)
    parser.add_argument("--from-nu", type=float, default=0.75,
                        help="the relaxed unloading state each decompression starts from")
    parser.add_argument("--to-nu", type=float, default=0.64, help="where it ends (below jamming)")
    parser.add_argument("--w", type=float, default=3, help="polydispersity of the states")
    parser.add_argument("--threads", type=int, default=1, help="threads of each decompression")
    parser.add_argument("--out", required=True, help="the study's folder")
    args = parser.parse_args()
    if not all(r > 0 and math.isfinite(r) for r in args.rates):
        fail(f"--rates {args.rates}: expected positive rates")
    if not args.to_nu < args.from_nu:
        fail(f"--to-nu {args.to_nu:g}: expected below --from-nu {args.from_nu:g}")
    work = os.path.join(args.out, "runs")
    os.makedirs(work, exist_ok=True)
    runs_csv = os.path.join(args.out, "runs.csv")
    rows = []
    if os.path.isfile(runs_csv):
        with open(runs_csv, newline="") as f:
            rows = list(csv.DictReader(f))
    done = {(r["realization"], float(r["rate"])) for r in rows}
    # cheap rates first, so a cut run has every realization at them
    for rate in sorted(args.rates, reverse=True):
        for realization in args.realization:
            if (label(realization), rate) in done:
                continue
            rows.append(one(args, realization, rate, work))
            print(f"{label(realization)} rate {rate:g}: nu_c {float(rows[-1]['nu_c']):.5f}, "
                  f"C0 {float(rows[-1]['C0']):.4f}, {rows[-1]['cpu_s']} CPU s", flush=True)
            table = [",".join(COLUMNS)] + [",".join(str(r[c]) for c in COLUMNS) for r in rows]
            common.write_text(runs_csv, "\n".join(table) + "\n")
            bench = ["rule,job,s,max_rss_MB,cpu_time_s"] + [
                f"unloading_rate,{r['realization']}/rate{r['rate']},{r['wall_s']},,{r['cpu_s']}"
                for r in rows]
            common.write_text(os.path.join(args.out, "benchmarks.csv"), "\n".join(bench) + "\n")
            common.write_text(os.path.join(args.out, "unloading_rate.md"), summary(rows, args))


if __name__ == "__main__":
    main()
