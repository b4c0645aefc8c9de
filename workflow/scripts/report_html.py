"""report_html: one self-contained HTML page (no network needed) with every figure of the run
(PNG embedded), its caption (workflow/report/<id>.rst), Table 1 (fit --table), the fitted
parameters, the per-rule timings (benchmarks.csv) and the configuration. `snakemake --report`
gives Snakemake's own report where the machine can download its JavaScript and licences.
The run records (group /run of every HDF5 file the run wrote: docs/format.md) are summarised
per kind of file: the accuracy and cost each step reports of itself."""

import base64
import csv
import datetime
import glob
import html
import os
import sys

import h5py  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import yaml  # noqa: E402

smk = common.smk_setup()


def img(path):
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode()
    return f'<img src="data:image/png;base64,{data}" style="max-width:100%">'


def table(rows, header=True):
    out = ["<table>"]
    for i, r in enumerate(rows):
        tag = "th" if header and i == 0 else "td"
        out.append("<tr>" + "".join(f"<{tag}>{html.escape(str(c))}</{tag}>" for c in r) + "</tr>")
    return "\n".join(out + ["</table>"])


parts = [f"<h1>anisogran: Kumar, Luding &amp; Magnanimo (2014) — config "
         f"{html.escape(smk.params.config_name)}</h1>",
         f"<p>Generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M UTC}. "
         "Paper values are drawn in red (dotted) beside ours.</p>"]
with open(smk.input.description) as f:
    parts.append(f"<p>{html.escape(f.read())}</p>")
parts.append("<h2>Figures</h2>")
for png, caption in zip(smk.input.figures, smk.input.captions):
    with open(caption) as f:
        text = f.read().strip()
    name = os.path.basename(png)[: -len(".png")]
    parts.append(f'<h3 id="{name}">{html.escape(name)}</h3>{img(png)}<p>{html.escape(text)}</p>')
parts.append("<h2>T1: fitted parameters beside the paper's (fit --table)</h2>")
with open(smk.input.table) as f:
    parts.append(table(list(csv.reader(f))))
with open(smk.input.params) as f:
    params = yaml.safe_load(f)
model = params.get("model", params) if isinstance(params, dict) else params
parts.append("<details><summary>params.yaml: model</summary><pre>"
             + html.escape(yaml.safe_dump(model, sort_keys=False)) + "</pre></details>")
if isinstance(params, dict) and "realizations" in params:
    parts.append("<details><summary>params.yaml: realizations (pooled value, per-realization "
                 "values, standard error)</summary><pre>"
                 + html.escape(yaml.safe_dump(params["realizations"], sort_keys=False))
                 + "</pre></details>")
notes = params.get("notes") if isinstance(params, dict) else None
if notes:
    parts.append("<p>Notes of fit:</p><ul>" + "".join(f"<li>{html.escape(str(n))}</li>"
                                                       for n in notes) + "</ul>")


def kind(path):
    """The step a file comes from: its folder under the results, without realization (r<k>/),
    polydispersity, volume fraction and strain folders (e.g. "relaxed", "probe/deviatoric")."""
    parts = os.path.relpath(os.path.dirname(path), smk.params.results).split(os.sep)
    keep = [p for p in parts if not (p[:1] in "rwn" and p[1:2].isdigit() or p.startswith("nu0")
                                     or p.startswith("eps") or p == ".")]
    return "/".join(keep) or "."


# One row per kind of file a tool wrote: how many, and the worst (largest) value of each entry of their
# run records; relax_equilibrium is counted (files whose relaxation hit its step limit).
# contacts_changed (probe series) is summed over rows: contacts that opened or closed.
records = {}
for path in sorted(glob.glob(os.path.join(smk.params.results, "**", "*.h5"), recursive=True)):
    if path.endswith(".checkpoint.h5"):
        continue
    with h5py.File(path, "r") as f:
        if "run" not in f:
            continue  # not a tool's output (the workflow's gathered tables and means)
        entry = dict(f["run"].attrs)
        changed = f"series/{common.COL.contacts_changed}"
        if changed in f:
            entry[common.COL.contacts_changed] = float(np.sum(f[changed][()]))
    records.setdefault(kind(path), []).append(entry)
rows = [["files", "count", "wall time, total [s]", "largest overlap / <r>", "volume drift, max",
         "relax steps, median (max)", "E_kin/E_el, max", "max|f|/<|f|>, max",
         "contacts changed in probes", "relaxations stopped by the step limit"]]
for name, entries in sorted(records.items()):
    def values(key):
        return [float(e[key]) for e in entries if key in e]

    def largest(key, fmt="%.3g"):
        v = values(key)
        return fmt % max(v) if v else ""

    steps = values("relax_steps")
    changed = values(common.COL.contacts_changed)
    unrelaxed = sum(1 for e in entries if "relax_equilibrium" in e and e["relax_equilibrium"] < 1)
    rows.append([name, len(entries), "%.1f" % sum(values("wall_time_s")),
                 largest("max_relative_overlap"), largest("volume_drift"),
                 "%.0f (%.0f)" % (np.median(steps), max(steps)) if steps else "",
                 largest("relax_kinetic_ratio"), largest("relax_force_ratio"),
                 "%.0f in %d of %d files" % (sum(changed), sum(1 for c in changed if c > 0),
                                             len(changed)) if changed else "",
                 str(unrelaxed) if steps else ""])
parts.append("<h2>Run records: the accuracy and cost each step reports</h2>")
parts.append("<p>From the group /run of every HDF5 file of the run (docs/format.md), per kind "
             "of file; the worst value over the files. Volume drift is the applied volume "
             "change on a compression and round-off on an isochoric shear.</p>")
parts.append(table(rows))
parts.append("<h2>Timings</h2>")
with open(smk.input.benchmarks) as f:
    rows = list(csv.DictReader(f))
totals = {}
for r in rows:
    t = totals.setdefault(r["rule"], [0, 0.0, 0.0])
    t[0] += 1
    t[1] += float(r["s"])
    t[2] = max(t[2], float(r["s"]))
ranked = sorted(totals.items(), key=lambda kv: -kv[1][1])
parts.append(table([["rule", "jobs", "total [s]", "longest job [s]"]]
                   + [[k, v[0], f"{v[1]:.1f}", f"{v[2]:.1f}"] for k, v in ranked]))
parts.append(f"<p>All jobs: {sum(v[1] for v in totals.values()):.0f} s of wall-clock time "
             "(per job: results/&lt;name&gt;/benchmarks.csv).</p>")
parts.append(img(smk.input.timings))
parts.append("<h2>Configuration</h2><pre>" + html.escape(yaml.safe_dump(dict(smk.config),
                                                                         sort_keys=False)) + "</pre>")
style = ("body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
         "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 6px}"
         "img{border:1px solid #eee}")
doc = (f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>anisogran "
       f"{html.escape(smk.params.config_name)}</title><style>{style}</style></head><body>"
       + "\n".join(parts) + "</body></html>\n")
tmp = smk.output[0] + ".tmp"
with open(tmp, "w") as f:
    f.write(doc)
os.replace(tmp, smk.output[0])
print("wrote", smk.output[0])
