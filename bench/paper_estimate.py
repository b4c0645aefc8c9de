#!/usr/bin/env python3
"""paper_estimate: the wall time of a preset, estimated from the measured jobs of a kept run.

A kept reference run (results/reference/<run>/benchmarks.csv: every job's wall and CPU seconds)
ran some of the target preset's rules at the same size; this scales each job of the target's plan
(`snakemake -n`, its rules and wildcards) from the measured jobs of its rule:

  shear            seconds per unit of eps_dev of the measured shears (same w, rate and N),
                   times the job's eps_dev (shear.to), times the time-step ratio of its w
  shear_cyclic     seconds per unit of path length (the turning points' sum of |legs|)
  compress_*       the measured job of its rule at w = 3, times the ratio of the rates (the
                   gas's, compression.gas_rate, for compress_initial; compression.rate for the
                   loading and unloading: a slower rate takes proportionally more steps), times
                   the time-step ratio of its w; compress_unload also adds, for every relaxed
                   state it writes beyond the measured job's, --assume unloading_stop=SECONDS
  other rules      the measured mean CPU seconds of the rule (single-thread jobs); a rule the
                   run did not have is listed as unmeasured, with --assume seconds if given

The time-step ratio: dt ~ t_c of the smallest pair ~ r_min^1.5 at fixed mean radius, so a w = 1
or 2 packing needs 1/2.83 or 1/1.54 of the steps of w = 3 (docs/performance.md). Simulations run
on two threads one at a time (their wall time adds up); single-thread jobs run two side by side
(their CPU time adds up, halved).

    /usr/bin/python3 bench/paper_estimate.py results/reference/paper_table1 \
        --configfile config/paper.yaml --assume probe_load_unload=140

Prints one markdown table: rule, jobs, wall seconds each (half the CPU seconds of a
single-thread job), hours in all; and the rules it had no measurement for.
"""
import argparse
import collections
import csv
import os
import re
import subprocess
import sys

import yaml

TOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
# Steps of a w = 3 packing over a w packing's, at the same mean radius: (r_min ratio)^1.5.
STEP_RATIO = {1: 2.83, 2: 1.54, 3: 1.0}


def merged_config(files, overrides=()):
    config = {}
    for name in files:
        with open(os.path.join(TOP, name)) as f:
            config.update(yaml.safe_load(f) or {})
    for word in overrides:
        key, value = word.split("=", 1)
        config[key] = yaml.safe_load(value)
    return config


def planned_jobs(configfiles, overrides=()):
    """(rule, wildcards dict, shell command) of every job `snakemake -n` plans for a preset from
    scratch (--forceall: also where its results exist)."""
    command = ["snakemake", "-n", "-p", "--forceall", "--configfile", *configfiles]
    if overrides:
        command += ["--config", *overrides]
    out = subprocess.run(command, cwd=TOP, check=True, capture_output=True, text=True).stdout
    jobs, rule, in_shell = [], None, False
    for line in out.splitlines():
        start = re.match(r"^(?:local)?rule (\w+):", line)
        if start:
            rule, in_shell = start.group(1), False
            jobs.append([rule, {}, ""])
        elif rule and line.strip().startswith("wildcards:"):
            for pair in line.split(":", 1)[1].split(","):
                key, _, value = pair.strip().partition("=")
                jobs[-1][1][key] = value
        elif rule and not line.strip():
            in_shell = bool(jobs[-1][2]) and in_shell
        elif rule and (in_shell or line.startswith("mkdir ") or "build/bin/" in line):
            jobs[-1][2] += line
            in_shell = True
    return jobs


def unloading_stops(jobs, w="3"):
    """The relaxed states the unloading of polydispersity w writes (its --snapshot options)."""
    for rule, wildcards, shell in jobs:
        if rule == "compress_unload" and wildcards.get("w") == w:
            return shell.count("--snapshot ")
    return 0


def path_length(turning_points):
    length, at = 0.0, 0.0
    for point in turning_points:
        length += abs(point - at)
        at = point
    return length


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("reference", help="a kept run: its benchmarks.csv and provenance.yaml")
    parser.add_argument("--configfile", required=True, help="the preset to estimate")
    parser.add_argument("--assume", action="append", default=[],
                        help="RULE=SECONDS for a rule the reference did not run")
    args = parser.parse_args()

    with open(os.path.join(args.reference, "provenance.yaml")) as f:
        provenance = yaml.safe_load(f)
    measured_files = [c["file"] for c in provenance["configs"]]
    measured_overrides = provenance.get("config_overrides") or []
    measured_config = merged_config(measured_files, measured_overrides)
    target = merged_config(["config/config.yaml", args.configfile])
    for key in ("particles", "polydispersity"):
        if measured_config.get(key) != target.get(key):
            sys.exit(f"paper_estimate: {key} differs: {measured_config.get(key)} measured, "
                     f"{target.get(key)} in {args.configfile}")
    if measured_config["shear"]["rate"] != target["shear"]["rate"]:
        sys.exit("paper_estimate: the shear rates differ")

    by_rule = collections.defaultdict(list)
    with open(os.path.join(args.reference, "benchmarks.csv")) as f:
        for row in csv.DictReader(f):
            by_rule[row["rule"]].append(row)
    wall = {r: sum(float(x["s"]) for x in rows) / len(rows) for r, rows in by_rule.items()}
    cpu = {r: sum(float(x["cpu_time_s"]) for x in rows) / len(rows) for r, rows in by_rule.items()}
    assumed = {k: float(v) for k, v in (word.split("=", 1) for word in args.assume)}

    shear_per_strain = wall["shear"] / measured_config["shear"]["to"]
    cyclic_per_length = wall["shear_cyclic"] / path_length(
        measured_config["cyclic"]["turning_points"])

    compression, measured_compression = target["compression"], measured_config["compression"]
    rate_ratio = {"compress_initial": measured_compression["gas_rate"] / compression["gas_rate"],
                  "compress_load": measured_compression["rate"] / compression["rate"],
                  "compress_unload": measured_compression["rate"] / compression["rate"]}
    jobs = planned_jobs(["config/config.yaml", args.configfile])
    extra_stops = unloading_stops(jobs) - unloading_stops(
        planned_jobs(measured_files, measured_overrides))
    if extra_stops > 0 and "unloading_stop" not in assumed:
        sys.exit(f"paper_estimate: the unloading writes {extra_stops} more relaxed states than "
                 "the measured one; give --assume unloading_stop=SECONDS (one relaxation)")

    seconds = collections.defaultdict(float)
    counts = collections.Counter()
    unmeasured = set()
    for rule, wildcards, _ in jobs:
        if rule == "all":  # the target rule: no work
            continue
        counts[rule] += 1
        ratio = 1.0 / STEP_RATIO[int(wildcards.get("w", 3))]
        if rule == "shear":
            each = shear_per_strain * target["shear"]["to"] * ratio
        elif rule == "shear_cyclic":
            each = cyclic_per_length * path_length(target["cyclic"]["turning_points"]) * ratio
        elif rule.startswith("compress_"):
            each = wall[rule] * rate_ratio[rule] * ratio
            if rule == "compress_unload" and wildcards.get("w") == "3":
                each += max(extra_stops, 0) * assumed.get("unloading_stop", 0.0)
        elif rule in cpu:
            each = cpu[rule] / 2  # two side by side
        else:
            unmeasured.add(rule)
            each = assumed.get(rule, 0.0) / 2
        seconds[rule] += each

    print("| rule | jobs | each, wall [s] | total [h] |\n|---|---|---|---|")
    shown = [r for r in seconds if seconds[r] >= 1 or r in assumed]
    for rule in sorted(shown, key=lambda r: -seconds[r]):
        note = " (not measured: assumed)" if rule in unmeasured else ""
        print(f"| {rule}{note} | {counts[rule]} | {seconds[rule] / counts[rule]:.1f} | "
              f"{seconds[rule] / 3600:.2f} |")
    rest = [r for r in seconds if r not in shown]
    print(f"| {len(rest)} other rules ({sum(counts[r] for r in rest)} jobs) | | | "
          f"{sum(seconds[r] for r in rest) / 3600:.2f} |")
    print(f"| **all** | {sum(counts.values())} | | **{sum(seconds.values()) / 3600:.2f}** |")
    missing = sorted(unmeasured - set(assumed))
    if missing:
        print(f"\nnot measured, counted as 0 s: {', '.join(missing)}")
    print(f"\nmeasured: {args.reference} (commit {provenance['commit'][:7]}, "
          f"{provenance['finished']}); simulations' wall time added, single-thread jobs' CPU "
          f"time halved")


if __name__ == "__main__":
    main()
