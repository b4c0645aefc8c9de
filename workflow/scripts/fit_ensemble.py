"""fit_ensemble: the pooled fit (rule fit_pooled: every realization's data in one fit) with the
realization-to-realization scatter of each value (rule fit of each realization alone).

fit/params.yaml: the pooled fit's file (predict and the figures read its `model`) plus
`realizations`: count, seeds, and for every number of `model` (the entries of
model.shear_evolution matched by volume_fraction) the pooled value, the per-realization values
and the standard error of their mean (standard deviation, ddof = 1, over sqrt(n)).
fit/table.csv and .md (Table 1): each quantity of each calibration as pooled ± that standard
error, beside the pooled fit's own line (value ± its fit error), the per-realization values and
the paper's, with the verdict of that standard error (common.paper_verdict) and the count of
agreements. Calibration free fits each shear series alone, so its per-series values (s_dev^max,
F_dev^max, beta_F at 0.711) have no pooled fit: their value is the realizations' mean."""

import csv
import io
import os
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

smk = common.smk_setup()
COL = common.COL


def write(path, text):
    """Atomically: a temporary file, then rename."""
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


pooled = common.load_params(smk.input.pooled)
members = [common.load_params(p) for p in smk.input.realizations]
seeds = list(smk.params.seeds)


def spread(pooled_value, values):
    values = [float(v) for v in values]
    return {"pooled": float(pooled_value), "standard_error": float(common.standard_error(values)),
            "values": values}


def scatter(pooled_node, member_nodes):
    """The `realizations` entry of one node of `model`: numbers, mappings, the shear_evolution
    list (one entry per volume fraction)."""
    if isinstance(pooled_node, (int, float)):
        return spread(pooled_node, member_nodes)
    if isinstance(pooled_node, dict):
        return {key: scatter(value, [m[key] for m in member_nodes])
                for key, value in pooled_node.items() if all(key in m for m in member_nodes)}
    out = []
    for entry in member_nodes[0]:
        nu = entry["volume_fraction"]
        same = [[e for e in m if abs(e["volume_fraction"] - nu) < 5e-4] for m in member_nodes]
        if not all(len(s) == 1 for s in same):
            continue  # not every realization has this series
        at_nu = [e for e in pooled_node if abs(e["volume_fraction"] - nu) < 5e-4]
        out.append({"volume_fraction": nu, **{
            key: spread(np.mean([e[key] for e in at_nu]), [s[0][key] for s in same])
            for key in entry if key != "volume_fraction"}})
    return out


pooled["realizations"] = {"count": len(members), "seeds": seeds,
                          "files": list(smk.input.realizations),
                          "model": scatter(pooled["model"], [m["model"] for m in members])}
write(smk.output.params, yaml.safe_dump(pooled, sort_keys=False, allow_unicode=True))

def read_table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text not in ("", None) else None


table = read_table(smk.input.pooled_table)
member_tables = [read_table(p) for p in smk.input.realization_tables]
rows = []
for i, row in enumerate(table):
    others = [t[i] for t in member_tables]
    if any((o["quantity"], o["calibration"]) != (row["quantity"], row["calibration"])
           for o in others):
        raise common.WorkflowDataError(f"{smk.input.realization_tables}: rows differ from "
                                       f"{smk.input.pooled_table} at {row['quantity']}")
    values = [number(o[COL.value]) for o in others]
    pooled_value = number(row[COL.value])
    # Calibration free fits each series alone: the pooled fit's value at a volume fraction is
    # one realization's, so the realizations' mean stands for it.
    if row["calibration"] == "free" and "(series at" in row["fitted"] and None not in values:
        pooled_value = float(np.mean(values))
    error = None
    if pooled_value is None or None in values or row["held"] == "1":
        fitted = row["fitted"]  # not fitted (in some realization), or held: as the pooled fit says
    else:
        error = float(common.standard_error(values))
        fitted = "%.4g ± %.2g" % (pooled_value, error)
    verdict = row["verdict"]
    if error is not None and row["paper_value"] and row["verdict"] not in ("", "input"):
        verdict = common.paper_verdict(pooled_value, error, row)
    shown = ["%.4g" % v if v is not None else o["fitted"] for v, o in zip(values, others)]
    rows.append({**row, COL.value: "" if pooled_value is None else repr(pooled_value),
                 COL.standard_error: "" if error is None else repr(error), "fitted": fitted,
                 "pooled_fit": row["fitted"], "realizations": "; ".join(shown),
                 "verdict": verdict})
text = io.StringIO()
writer = csv.DictWriter(text, fieldnames=list(rows[0]), quoting=csv.QUOTE_ALL)
writer.writeheader()
writer.writerows(rows)
write(smk.output.table, text.getvalue())

# Markdown: one line per quantity and calibration (the pooled value ± the realizations'
# standard error, the pooled fit's own line, each realization's), the count of agreements below.
header = (f"| quantity | calibration | pooled ± standard error of {len(members)} realizations | "
          "agrees | pooled fit (± fit error) | per realization (seeds "
          + ", ".join(map(str, seeds)) + ") | paper, Table moduli_param | paper, text |\n"
          "|---|---|---|---|---|---|---|---|\n")
lines = "".join("| " + " | ".join(r[k] for k in ("quantity", "calibration", "fitted", "verdict",
                                                 "pooled_fit", "realizations", "paper_table",
                                                 "paper_text")) + " |\n" for r in rows)
count = {}
for r in rows:
    if r["counted"] == "1" and r["held"] != "1" and r[COL.value] and r["paper_value"]:
        agree, compared = count.get(r["calibration"], (0, 0))
        count[r["calibration"]] = (agree + (r["verdict"] == "yes"), compared + 1)
summary = ("\nAgree with the paper (within twice the combined standard error, or 10 % where the "
           "paper writes ≈; inputs not counted): "
           + "; ".join(f"{name} {a} of {n}" for name, (a, n) in count.items()) + ".\n")
write(smk.output.markdown, header + lines + summary)
print(f"pooled fit with the scatter of {len(members)} realizations: {smk.output.params}")
