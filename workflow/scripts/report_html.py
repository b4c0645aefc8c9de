"""report_html: one self-contained HTML page (no network needed) with every figure of the run
(PNG embedded), its caption (workflow/report/<id>.rst), Table 1 (fit --table), the fitted
parameters, the per-rule timings (benchmarks.csv) and the configuration. `snakemake --report`
gives Snakemake's own report where the machine can download its JavaScript and licences."""

import base64
import csv
import datetime
import html
import os
import sys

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
