"""timings: every benchmark file of this run summed per rule -> benchmarks.csv and a bar chart."""
import csv
import glob
import os
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

smk = common.smk_setup()
rows = []
# benchmarks/<rule>/<job>.tsv; a job of one of several realizations is r<k>/<job>
for path in sorted(glob.glob(os.path.join(smk.params.bench_dir, "**", "*.tsv"), recursive=True)):
    rule, job = os.path.relpath(path, smk.params.bench_dir)[: -len(".tsv")].split(os.sep, 1)
    with open(path) as f:
        records = list(csv.DictReader(f, delimiter="\t"))
    for r in records:
        rows.append({"rule": rule, "job": job, "s": float(r["s"]),
                     "max_rss_MB": r.get("max_rss", "NA"), "cpu_time_s": r.get("cpu_time", "NA")})
if not rows:
    raise common.WorkflowDataError(f"no benchmark files under {smk.params.bench_dir}")
os.makedirs(os.path.dirname(smk.output.csv), exist_ok=True)
with open(smk.output.csv, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=["rule", "job", "s", "max_rss_MB", "cpu_time_s"])
    w.writeheader()
    w.writerows(rows)
totals, counts = {}, {}
for r in rows:
    totals[r["rule"]] = totals.get(r["rule"], 0.0) + r["s"]
    counts[r["rule"]] = counts.get(r["rule"], 0) + 1
names = sorted(totals, key=totals.get)
fig, ax = plt.subplots(figsize=(7, 0.25 * len(names) + 1.2))
ax.barh(names, [totals[n] for n in names], color="steelblue")
for i, n in enumerate(names):
    ax.annotate(f"{totals[n]:.1f} s ({counts[n]} jobs)", (totals[n], i), fontsize=6,
                xytext=(3, -2), textcoords="offset points")
ax.set(xlabel="wall-clock time summed over the rule's jobs [s]",
       title=f"config {smk.params.config_name}: total {sum(totals.values()):.0f} s")
fig.tight_layout()
tmp = smk.output.png + ".tmp.png"
fig.savefig(tmp, dpi=130)
os.replace(tmp, smk.output.png)
print(f"{len(rows)} benchmark records, {sum(totals.values()):.1f} s in total")
