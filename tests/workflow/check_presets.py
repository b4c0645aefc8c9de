#!/usr/bin/python3
"""workflow/scripts/presets.py on two made-up finished runs with known numbers: the table
cells it parses, the deviations from the paper and from the costliest run, the "within its
uncertainty" marks, the cost it reads, and its error for a run that is not finished.
tests/workflow/check_presets.py; exit 0 pass, 1 fail."""

import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "workflow", "scripts"))
from columns import COL  # noqa: E402

TOP = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCRIPT = os.path.join(TOP, "workflow", "scripts", "presets.py")
HEADER = ["quantity", "calibration", COL.value, COL.standard_error, "fitted", "held", "counted",
          "paper_table", "paper_text", "paper_value", "paper_error", "paper_approximate",
          "paper_high", "verdict"]


def row(quantity, value, error, paper, paper_error="", approximate="0", verdict="yes",
        calibration="ours", held="0"):
    return [quantity, calibration, value, error, f"{value} ± {error}", held, "1", "", "", paper,
            paper_error, approximate, "", verdict]


def write_run(directory, rows, cpu_seconds):
    os.makedirs(os.path.join(directory, "fit"))
    with open(os.path.join(directory, "fit", "table.csv"), "w", newline="") as f:
        w = csv.writer(f, quoting=csv.QUOTE_ALL)
        w.writerow(HEADER)
        w.writerows(rows)
    with open(os.path.join(directory, "benchmarks.csv"), "w") as f:
        f.write("rule,job,s,max_rss_MB,cpu_time_s\n")
        for i, s in enumerate(cpu_seconds):
            f.write(f"shear,j{i},{2 * s},10,{s}\n")  # wall 2x CPU: the CPU column is read


def main():
    failures = []
    with tempfile.TemporaryDirectory(prefix="anisogran-presets.") as work:
        cheap, costly = os.path.join(work, "cheap"), os.path.join(work, "costly")
        # p0: cheap 0.05 +- 0.001 vs costly 0.045 +- 0.001: 5e-3 > 2 sqrt(2) 1e-3 -> not within;
        # g_I: 100 +- 20 vs 130 +- 10 (paper 130 +- 3): within; rows without a value (not fitted)
        # and held inputs are left out; the verdicts are fit's, counted per calibration.
        write_run(cheap, [row("p0", "0.05", "0.001", "0.0425", verdict="no (+18 %)"),
                          row("g_I", "100", "20", "130", "3"),
                          row("F_v^alpha", "1.4", "0.1", "1.9", approximate="1",
                              verdict="no (-26 %)"),
                          row("beta_F", "", "", "40.04"),
                          row("nu_c", "0.658", "", "0.658", held="1", verdict="input")],
                  [100, 200])
        write_run(costly, [row("p0", "0.045", "0.001", "0.0425", verdict="no (+5.9 %)"),
                           row("g_I", "130", "10", "130", "3"),
                           row("F_v^alpha", "1.9", "0.2", "1.9", approximate="1"),
                           row("beta_F", "41", "2", "40.04"),
                           row("nu_c", "0.658", "", "0.658", held="1", verdict="input")],
                  [3600])
        out = os.path.join(work, "out")
        run = subprocess.run([sys.executable, SCRIPT, costly, cheap, "--out", out],
                             capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stdout, run.stderr)
            return 1
        with open(os.path.join(out, "presets.csv"), newline="") as f:
            rows = {(r["run"], r["quantity"]): r for r in csv.DictReader(f)}
        with open(os.path.join(out, "presets.md")) as f:
            markdown = f.read()
        for line in ("- cheap: ours 1 of 3", "- costly: ours 2 of 3", "### Calibration ours"):
            if line not in markdown:
                failures.append(f"presets.md lacks {line!r}")
        expect = {
            ("cheap", "p0"): {"cpu_s": "300", "deviation_from_paper": "%.4f" % (0.0075 / 0.0425),
                              "deviation_from_reference": "%.4f" % (0.005 / 0.045),
                              "within_uncertainty_of_reference": "no"},
            ("cheap", "g_I"): {"deviation_from_paper": "%.4f" % (-30 / 130),
                               "deviation_from_paper_error": "%.4f" % ((400 + 9) ** 0.5 / 130),
                               "within_uncertainty_of_reference": "yes"},
            ("cheap", "F_v^alpha"): {"paper": "1.9", "within_uncertainty_of_reference": "no",
                                     "agrees_with_paper": "no (-26 %)"},
            ("costly", "p0"): {"cpu_s": "3600", "deviation_from_reference": "0.0000"},
        }
        for key, fields in expect.items():
            for field, value in fields.items():
                got = rows.get(key, {}).get(field)
                if got != value:
                    failures.append(f"{key} {field}: {got}, expected {value}")
        if any(q == "beta_F" for _, q in rows):
            failures.append("beta_F is not fitted in one run but is in presets.csv")
        if any(q == "nu_c" for _, q in rows):
            failures.append("nu_c is a held input but is in presets.csv")
        for name in ("presets.md", "presets.png", "presets.pdf"):
            if not os.path.getsize(os.path.join(out, name)):
                failures.append(f"{name} is empty")
        broken = subprocess.run([sys.executable, SCRIPT, cheap, os.path.join(work, "none"),
                                 "--out", out], capture_output=True, text=True)
        if broken.returncode == 0 or "none/fit/table.csv: missing" not in broken.stderr:
            failures.append(f"unfinished run: exit {broken.returncode}, {broken.stderr!r}")
    for f in failures:
        print("check_presets: FAIL", f)
    print(f"check_presets: {len(expect)} cases, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
