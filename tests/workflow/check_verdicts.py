#!/usr/bin/python3
"""The verdicts of Table 1 have one rule in two languages: fit writes them (lib/model/parameters.cpp,
paper_verdict) with its own standard errors, and fit_ensemble recomputes them with the
realizations' (workflow/scripts/common.py, paper_verdict). This check recomputes every verdict of
a table.csv that fit wrote and fails on any difference.

    tests/workflow/check_verdicts.py TABLE.csv     # exit 0 pass, 1 fail"""

import csv
import os
import sys

TOP = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(TOP, "workflow", "scripts"))
import common  # noqa: E402


def main(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    problems, checked = [], 0
    for row in rows:
        value, error = row[common.COL.value], row[common.COL.standard_error]
        if row["verdict"] in ("", "input") or not value or not row["paper_value"]:
            continue
        ours = common.paper_verdict(float(value), float(error) if error else 0.0, row)
        checked += 1
        if ours != row["verdict"]:
            problems.append(f"{row['quantity']} ({row['calibration']}): fit says "
                            f"{row['verdict']!r}, common.paper_verdict {ours!r}")
    for p in problems:
        print("check_verdicts:", p, file=sys.stderr)
    print(f"check_verdicts: {checked} verdicts, {len(problems)} differ", file=sys.stderr)
    return 1 if problems or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
