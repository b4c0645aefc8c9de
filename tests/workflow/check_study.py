"""Checks the outputs of the accuracy-cost study (tests/workflow/smoke.sh):
    check_study.py STUDY_DIR CONFIG
every sweep of CONFIG has its figure, one row per (value, quantity) in accuracy.csv and one row
per (value, seed) in runs.csv; every number is finite; the most accurate setting deviates from
itself by exactly 0; costs are positive and the time-step sweep's cost falls with a larger step;
a sweep with repeats has a same-state test (p values in [0, 1]) of every other value and its table."""
import csv
import math
import os
import sys

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow",
                                "scripts"))
import common  # noqa: E402

study_dir, config_path = sys.argv[1], sys.argv[2]
with open(config_path) as f:
    study = yaml.safe_load(f)["study"]
problems = []
SAME_STATE = common.SAME_STATE


def read(name):
    with open(os.path.join(study_dir, name)) as f:
        return list(csv.DictReader(f))


runs, table = read("runs.csv"), read("accuracy.csv")
for knob, sweep in study["sweeps"].items():
    for ext in ("png", "pdf"):
        path = os.path.join(study_dir, "figures", f"{knob}.{ext}")
        if not os.path.exists(path) or os.path.getsize(path) < 1000:
            problems.append(f"missing or empty figure {path}")
    sweep_seeds = sweep.get("seeds") or {}
    seeds_of = {} if isinstance(sweep_seeds, list) else {str(k): v for k, v in sweep_seeds.items()}
    for value in sweep["values"]:
        text = str(value) if knob == "relaxation" else "%.6g" % float(value)
        seeds = sweep_seeds if isinstance(sweep_seeds, list) else seeds_of.get(str(value), study["seeds"])
        mine = [r for r in runs if r["knob"] == knob and r["value"] == text]
        if sorted(int(r["seed"]) for r in mine) != sorted(seeds):
            problems.append(f"runs.csv: {knob} = {text} has seeds {[r['seed'] for r in mine]}, expected {seeds}")
        rows = [r for r in table if r["knob"] == knob and r["value"] == text]
        if not rows:
            problems.append(f"accuracy.csv: no rows for {knob} = {text}")
        for r in rows:
            if sweep.get("repeats") and r["quantity"] in SAME_STATE and \
                    str(value) not in map(str, sweep["repeats"]) and \
                    str(value) != str(sweep["most_accurate"]) and not 0 <= float(r["p_same"] or "nan") <= 1:
                problems.append(f"accuracy.csv: {knob} = {text}: no same-state test of {r['quantity']} ({r['p_same']!r})")
            if float(r["cost_particle_steps"]) <= 0:
                problems.append(f"accuracy.csv: {knob} = {text}: cost {r['cost_particle_steps']}")
            if r["verdict"] == "most accurate" and float(r["deviation"]) != 0.0:
                problems.append(f"accuracy.csv: the most accurate {knob} = {text} deviates by {r['deviation']} in {r['quantity']}")
for r in runs:
    for key, value in r.items():
        if value.lower() in ("nan", "inf", "-inf"):
            problems.append(f"runs.csv: {key} = {value} ({r['knob']} = {r['value']}, seed {r['seed']})")
steps = {r["value"]: float(r["cost_particle_steps"]) for r in table
         if r["knob"] == "time_step" and r["quantity"] == "S_shear"}
if len(steps) >= 2:
    ordered = [steps[k] for k in sorted(steps, key=float)]
    if any(a <= b for a, b in zip(ordered, ordered[1:])):
        problems.append(f"accuracy.csv: the cost does not fall with a larger time step: {steps}")
with open(os.path.join(study_dir, "accuracy.md")) as f:
    text = f.read()
    if "| knob | value |" not in text:
        problems.append("accuracy.md has no table")
    for knob, sweep in study["sweeps"].items():
        if sweep.get("repeats") and f"### {knob}: the same state" not in text:
            problems.append(f"accuracy.md has no same-state table of {knob}")
if problems:
    print("check_study: FAILED\n  " + "\n  ".join(problems), file=sys.stderr)
    sys.exit(1)
print(f"check_study: {len(runs)} realizations, {len(table)} rows: ok")
