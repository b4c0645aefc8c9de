#!/usr/bin/python3
"""Checks the outputs of one workflow run:
check_outputs.py RESULTS_DIR [--realizations N] [REPORT_HTML ...].
Every figure of workflow/figures.yaml as PNG (magic bytes, non-empty, plausible size) and PDF
(%PDF) and its further outputs, the Table 1 files, params.yaml (a YAML mapping), benchmarks.csv,
and every .h5 under the folder opens with h5py and is a packing state (with its XDMF sidecar,
checked by tests/tools/check_xdmf.py) or a series with at least one row.
With N > 1 realizations (config key `realizations`) also: each realization's own fit
(r<k>/fit/), the pooled fit (fit/pooled/), params.yaml's `realizations` (every number of
`model` with its pooled value, N per-realization values and their standard error), Table 1 with
pooled ± standard error and the per-realization values, and the means the figures read
(mean/...: every column with its standard error, the N realizations' files named)."""

import csv
import glob
import os
import sys

import h5py
import yaml

with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow",
                       "figures.yaml")) as figures_file:
    FIGURE_TABLE = yaml.safe_load(figures_file)
FIGURES = [f"{fid}_{entry['name']}" for fid, entry in FIGURE_TABLE.items()]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from check_xdmf import problems_of as sidecar_problems  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "workflow", "scripts"))
from columns import COL  # noqa: E402


def main():
    res = sys.argv[1]
    arguments = sys.argv[2:]
    count = 1
    if arguments[:1] == ["--realizations"]:
        count, arguments = int(arguments[1]), arguments[2:]
    problems = []

    def need(path, check, what):
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            problems.append(f"{path}: missing or empty ({what})")
            return
        try:
            message = check(path)
        except Exception as e:  # noqa: BLE001 - report every problem, then fail
            message = f"{type(e).__name__}: {e}"
        if message:
            problems.append(f"{path}: {message} ({what})")

    def png(path):
        with open(path, "rb") as f:
            head = f.read(24)
        if head[:8] != b"\x89PNG\r\n\x1a\n":
            return "not a PNG"
        width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
        if width < 300 or height < 200:
            return f"PNG only {width}x{height}"
        return None

    def pdf(path):
        with open(path, "rb") as f:
            return None if f.read(5) == b"%PDF-" else "not a PDF"

    def text(path):
        with open(path) as f:
            return None if f.read().strip() else "empty text"

    def table_csv(path):
        with open(path) as f:
            rows = list(csv.reader(f))
        return None if len(rows) >= 2 else "CSV without data rows"

    def params(path):
        with open(path) as f:
            data = yaml.safe_load(f)
        return None if isinstance(data, dict) and data else "not a non-empty YAML mapping"

    for name in FIGURES:
        need(f"{res}/figures/{name}.png", png, "figure")
        need(f"{res}/figures/{name}.pdf", pdf, "figure")
    for fid, entry in FIGURE_TABLE.items():
        for path in entry.get("output", {}).values():
            need(f"{res}/{path}", text, f"written with {fid}")
    need(f"{res}/figures/timings.png", png, "timings")
    need(f"{res}/fit/table.md", text, "Table 1, Markdown")
    need(f"{res}/fit/table.csv", table_csv, "Table 1, CSV")
    need(f"{res}/fit/params.yaml", params, "fitted parameters")
    need(f"{res}/benchmarks.csv", table_csv, "timings")

    def hdf5(path):
        with h5py.File(path, "r") as f:
            kind = f.attrs.get("format")
            kind = kind.decode() if isinstance(kind, bytes) else kind
            if "series" in f:
                rows = [f["series"][n].shape[0] for n in f["series"]]
                if not rows or min(rows) < 1:
                    return "series without rows"
            elif "particles" in f:
                if f["particles/radius"].shape[0] < 1:
                    return "state without particles"
                sidecar = os.path.splitext(path)[0] + ".xdmf"
                if not os.path.isfile(sidecar):
                    return f"packing state without its XDMF sidecar {sidecar}"
                return "; ".join(sidecar_problems(sidecar, need_fields=True)) or None
            else:
                return f"neither a series nor a packing state (format {kind!r})"
        return None

    states = glob.glob(f"{res}/**/*.h5", recursive=True)
    if len(states) < 20:
        problems.append(f"{res}: only {len(states)} HDF5 files")
    for path in states:
        need(path, hdf5, "HDF5")

    def report(path):
        with open(path, errors="replace") as f:
            html = f.read()
        if "<html" not in html.lower():
            return "not HTML"
        missing = [n for n in FIGURES if n not in html]
        return f"figures missing from the report: {missing}" if missing else None

    for path in arguments:
        need(path, report, "report")
    if count > 1:
        problems.extend(ensemble_problems(res, count, need, params, table_csv))

    for p in problems:
        print("check_outputs:", p, file=sys.stderr)
    print(f"check_outputs: {len(FIGURES)} figures, {len(states)} HDF5 files, "
          f"{len(problems)} problems", file=sys.stderr)
    sys.exit(1 if problems else 0)


def ensemble_problems(res, count, need, params, table_csv):
    """The outputs of a run of `count` realizations beyond those of a single run."""
    problems = []
    for k in range(1, count + 1):
        need(f"{res}/r{k}/fit/params.yaml", params, f"fit of realization {k}")
        need(f"{res}/r{k}/fit/table.csv", table_csv, f"Table 1 of realization {k}")
    need(f"{res}/fit/pooled/params.yaml", params, "pooled fit")

    def scatter(node, where):
        """Every number of `model` as {pooled, standard_error, values (count)}."""
        if isinstance(node, list):
            return [p for i, e in enumerate(node) for p in scatter(e, f"{where}[{i}]")]
        if set(node) == {"pooled", "standard_error", "values"}:
            ok = (len(node["values"]) == count and node["standard_error"] >= 0
                  and all(isinstance(v, float) for v in node["values"]))
            return [] if ok else [f"{where}: {node} is not a pooled value with {count} values"]
        return [p for key, value in node.items() if key != "volume_fraction"
                for p in scatter(value, f"{where}.{key}")]

    def pooled_params(path):
        with open(path) as f:
            data = yaml.safe_load(f)
        entry = data.get("realizations", {})
        if entry.get("count") != count or len(entry.get("seeds", [])) != count:
            return f"realizations: count/seeds {entry.get('count')}, {entry.get('seeds')}"
        model = entry.get("model") or {}
        missing = [k for k in data["model"] if k not in model]
        found = scatter(model, "realizations.model")
        if missing or found:
            return f"no scatter of {missing}; {'; '.join(found[:5])}"
        return None

    def pooled_table(path):
        with open(path) as f:
            rows = list(csv.DictReader(f))
        columns = {"quantity", "calibration", COL.value, COL.standard_error, "fitted", "verdict",
                   "pooled_fit", "realizations", "paper_table", "paper_text"}
        if not rows or not columns <= set(rows[0]):
            return f"columns {sorted(rows[0]) if rows else []}, expected {sorted(columns)}"
        pooled = [r for r in rows if "±" in r["fitted"]]
        if len(pooled) < 10:
            return f"only {len(pooled)} quantities with pooled ± standard error"
        if any(len(r["realizations"].split("; ")) != count for r in pooled):
            return f"a row without {count} per-realization values"
        return None

    need(f"{res}/fit/params.yaml", pooled_params, "pooled fit with realization scatter")
    need(f"{res}/fit/table.csv", pooled_table, "Table 1, pooled with realization scatter")

    def mean_file(path):
        with h5py.File(path, "r") as f:
            g = f["series"]
            names = [n.decode() if isinstance(n, bytes) else n for n in g.attrs["columns"]]
            members = g.attrs.get("realizations", "")
            members = (members.decode() if isinstance(members, bytes) else members).split("\n")
        values = [n for n in names if not n.endswith("_standard_error")]
        unpaired = [n for n in values if n + "_standard_error" not in names]
        if unpaired or len(members) != count:
            return f"columns without a standard error {unpaired[:5]}, {len(members)} realizations"
        return None

    means = glob.glob(f"{res}/mean/**/*.h5", recursive=True)
    for kind in ("compress", "shear", "cyclic", "path", "probe", "loadunload"):
        if not any(f"/mean/{kind}/" in m for m in means):
            problems.append(f"{res}/mean/{kind}: no realization means")
    for path in means:
        need(path, mean_file, "realization mean")
    print(f"check_outputs: {count} realizations, {len(means)} mean files", file=sys.stderr)
    return problems


if __name__ == "__main__":
    main()
