#!/usr/bin/python3
"""workflow/scripts/n_series.py on made-up runs at three N with known numbers: one quantity per
trend verdict (agrees at the paper's size, converges towards the paper, converges elsewhere, not
determined), a quantity Table 1 does not count kept and marked, the counts and the cost per N it
writes, the expected scatter of one-realization runs scaled from the N = 1000 run's four
realizations (which turns a "not determined" by the fit's own small errors into "converges
elsewhere"), two one-realization runs at one N pooled (mean, standard error, verdict, cost), and
its errors for one run given twice, a run of several realizations pooled, and a malformed
argument.
tests/workflow/check_n_series.py; exit 0 pass, 1 fail."""

import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_presets import COL, TOP, row, write_run  # noqa: E402

SCRIPT = os.path.join(TOP, "workflow", "scripts", "n_series.py")
# quantity -> paper (value, error), then (value, error, fit's verdict) at N = 1000, 2000, 9261
CASES = {
    "p0 (Eq. (B))": (("0.0425", ""), [("0.05", "0.001", "no (+18 %)"),
                                       ("0.047", "0.001", "no (+11 %)"),
                                       ("0.0426", "0.0005", "yes")]),
    "g_I (Eq. (G))": (("130", "3"), [("100", "2", "no (-23 %)"), ("110", "2", "no (-15 %)"),
                                      ("120", "2", "no (-7.7 %)")]),
    "nu_c (Eq. (B))": (("0.658", ""), [("0.664", "0.0005", "no (+0.91 %)"),
                                        ("0.6645", "0.0005", "no (+0.99 %)"),
                                        ("0.6648", "0.0005", "no (+1 %)")]),
    "beta_F at nu = 0.711": (("40.04", ""), [("45", "1", "no (+12 %)"), ("30", "1", "no (-25 %)"),
                                              ("50", "1", "no (+25 %)")]),
    # 2000 and 9261 differ by 0.0235 > 2 hypot(0.003, 0.003) by the fit's errors, but within
    # twice their expected scatter 0.011 * 2 * sqrt(1000 / N) (0.0156, 0.0072)
    "phi_c (rattlers at jamming)": (("0.13", ""), [("0.118", "0.011", "yes"),
                                                   ("0.125", "0.003", "yes"),
                                                   ("0.1485", "0.003", "no (+14 %)")]),
}
EXPECTED_TREND = {"p0 (Eq. (B))": "agrees at the paper's size",
                  "g_I (Eq. (G))": "converges towards the paper",
                  "nu_c (Eq. (B))": "converges elsewhere",
                  "beta_F at nu = 0.711": "not determined",
                  "phi_c (rattlers at jamming)": "converges elsewhere"}


def main():
    failures = []
    with tempfile.TemporaryDirectory(prefix="anisogran-n-series.") as work:
        arguments = []
        for k, n in enumerate((1000, 2000, 9261)):
            rows = [row(q, *CASES[q][1][k][:2], CASES[q][0][0], CASES[q][0][1],
                        verdict=CASES[q][1][k][2]) for q in CASES]
            magnitude = row("a_I against the magnitude F_dev", "0.8", "0.05", "1.0", "0.01",
                            verdict="no (-20 %)")
            magnitude[6] = "0"  # counted
            rows.append(magnitude)
            directory = os.path.join(work, f"n{n}")
            write_run(directory, rows, [n / 10])
            if n == 1000:  # four realizations, as a kept folder's provenance says
                with open(os.path.join(directory, "provenance.yaml"), "w") as f:
                    f.write("config_overrides: [particles=1000, realizations=4]\n")
            arguments.append(f"{n}={directory}")
        out = os.path.join(work, "out")
        run = subprocess.run([sys.executable, SCRIPT, *reversed(arguments), "--out", out],
                             capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stdout, run.stderr)
            return 1
        with open(os.path.join(out, "n_series.csv"), newline="") as f:
            table = {(r["quantity"], r["particles"]): r for r in csv.DictReader(f)}
        with open(os.path.join(out, "n_series.md")) as f:
            markdown = f.read()
        if len(table) != 3 * (len(CASES) + 1):
            failures.append(f"n_series.csv has {len(table)} rows, expected {3 * (len(CASES) + 1)}")
        got = table.get(("g_I (Eq. (G))", "2000"), {})
        if got.get("value") != "110" or got.get("relative_deviation") != "%.4f" % (-20 / 130):
            failures.append(f"g_I at N = 2000: {got}")
        scatter = table.get(("phi_c (rattlers at jamming)", "9261"), {}).get("expected_scatter")
        if scatter != "%.3g" % (0.011 * 2 * (1000 / 9261) ** 0.5):
            failures.append(f"phi_c's expected scatter at 9261: {scatter!r}")
        if table.get(("phi_c (rattlers at jamming)", "1000"), {}).get("expected_scatter") != "":
            failures.append("a run of four realizations got an expected scatter")
        if table.get(("p0 (Eq. (B))", "9261"), {}).get("cpu_time_s") != "926":
            failures.append(f"cpu time at 9261: {table.get(('p0 (Eq. (B))', '9261'))}")
        for quantity, trend in EXPECTED_TREND.items():
            line = next((l for l in markdown.splitlines() if l.startswith(f"| {quantity} |")), "")
            if f"| {trend} (" not in line:
                failures.append(f"{quantity}: trend line {line!r}, expected {trend!r}")
        for text in ("| a_I against the magnitude F_dev (not counted) |",
                     "N = 1000: 1 of 5; N = 2000: 1 of 5; N = 9261: 1 of 5",
                     "| 9261 | ? | 1 | 0.26 |"):
            if text not in markdown:
                failures.append(f"n_series.md lacks {text!r}")
        for group in ("jamming", "anisotropy", "shear_modulus", "shear_evolution"):
            for ext in ("png", "pdf"):
                path = os.path.join(out, f"n_series_{group}.{ext}")
                if not os.path.isfile(path) or not os.path.getsize(path):
                    failures.append(f"{path} missing or empty")
        # Two one-realization runs at one N pooled: p0 0.0426 and 0.0446 -> mean 0.0436, standard
        # error |a - b| / 2 = 0.001; against the paper's 0.0425 within 2 x 0.001: "yes" although
        # the second run alone says "no"; g_I 120 and 126 -> 123 +- 3. A quantity only one run has
        # (nu_c) is left out. The cost adds up, the count is 2.
        second = os.path.join(work, "n9261_seed2")
        write_run(second, [row("p0 (Eq. (B))", "0.0446", "0.0005", "0.0425", verdict="no (+4.9 %)"),
                           row("g_I (Eq. (G))", "126", "2", "130", "3", verdict="yes")], [50])
        with open(os.path.join(second, "provenance.yaml"), "w") as f:
            f.write("config_overrides: [seed=2]\n")
        with open(os.path.join(work, "n9261", "provenance.yaml"), "w") as f:
            f.write("config_overrides: []\n")
        pooled_out = os.path.join(work, "pooled")
        pooled = subprocess.run([sys.executable, SCRIPT, arguments[0], arguments[2],
                                 f"9261={second}", "--out", pooled_out],
                                capture_output=True, text=True)
        if pooled.returncode != 0:
            failures.append(f"pooling: exit {pooled.returncode}, {pooled.stderr!r}")
        else:
            with open(os.path.join(pooled_out, "n_series.csv"), newline="") as f:
                pooled_table = {(r["quantity"], r["particles"]): r for r in csv.DictReader(f)}
            p0 = pooled_table.get(("p0 (Eq. (B))", "9261"), {})
            expected = {"value": "%.6g" % 0.0436, COL.standard_error: "%.3g" % 0.001,
                        "realizations": "2", "verdict": "yes", "cpu_time_s": "976"}
            if any(p0.get(k) != v for k, v in expected.items()):
                failures.append(f"pooled p0 at 9261: {p0}, expected {expected}")
            g = pooled_table.get(("g_I (Eq. (G))", "9261"), {})
            if g.get("value") != "123" or g.get(COL.standard_error) != "3":
                failures.append(f"pooled g_I at 9261: {g}")
            if ("nu_c (Eq. (B))", "9261") in pooled_table:
                failures.append("a quantity only one of the pooled runs has was kept")
        for bad, message in (([arguments[0], arguments[0]], "the same run twice"),
                             ([arguments[0], f"1000={second}"], "pooled only if each is one"),
                             ([f"many={work}/n1000"], "expected N=DIRECTORY")):
            broken = subprocess.run([sys.executable, SCRIPT, *bad, "--out", out],
                                    capture_output=True, text=True)
            if broken.returncode == 0 or message not in broken.stderr:
                failures.append(f"{bad}: exit {broken.returncode}, {broken.stderr!r}")
    for f in failures:
        print("check_n_series: FAIL", f)
    print(f"check_n_series: {len(EXPECTED_TREND)} trends, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
