#!/usr/bin/python3
"""The docs follow the two tables they show (no tool or workflow run needed):
- docs/workflow.md's config-key table is what scripts/config_keys.py prints from
  workflow/schemas/config.schema.yaml;
- its figure table has one row `<id> <name>` per entry of workflow/figures.yaml, in order, and
  every entry has its script and its report caption (workflow/report/<id>.rst), and no caption
  is left without a figure.
tests/workflow/check_tables.py; exit 0 pass, 1 fail."""

import glob
import os
import re
import sys

import yaml

TOP = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(TOP, "scripts"))
import config_keys  # noqa: E402

DOC = os.path.join(TOP, "docs", "workflow.md")
BEGIN, END = "<!-- config keys: scripts/config_keys.py -->\n", "<!-- end of config keys -->"
# Captions of the report that belong to no figure: Table 1, the timings, the workflow, the
# accuracy study.
OTHER_CAPTIONS = {"T1", "timings", "workflow", "accuracy_study"}


def main():
    problems = []
    with open(DOC) as f:
        doc = f.read()

    if BEGIN not in doc or END not in doc:
        problems.append(f"{DOC}: no config-key table between {BEGIN.strip()} and {END}")
    elif doc.split(BEGIN, 1)[1].split(END, 1)[0] != config_keys.table():
        problems.append(f"{DOC}: the config-key table differs from the schema; "
                        "paste the output of scripts/config_keys.py over it")

    with open(os.path.join(TOP, "workflow", "figures.yaml")) as f:
        figures = yaml.safe_load(f)
    section = doc.split("## Figures: what each script reads", 1)[-1].split("\n## ", 1)[0]
    rows = re.findall(r"^\| (F\S*) (\S+) \|", section, flags=re.MULTILINE)
    expected = [(fid, entry["name"]) for fid, entry in figures.items()]
    if rows != expected:
        problems.append(f"{DOC}: the figure table's rows {rows} are not workflow/figures.yaml's "
                        f"{expected}")
    for fid, entry in figures.items():
        for path in (os.path.join(TOP, "workflow", "scripts", entry["script"]),
                     os.path.join(TOP, "workflow", "report", f"{fid}.rst")):
            if not os.path.isfile(path):
                problems.append(f"{fid}: {path} is missing")
    captions = {os.path.basename(p)[: -len(".rst")]
                for p in glob.glob(os.path.join(TOP, "workflow", "report", "*.rst"))}
    for caption in sorted(captions - set(figures) - OTHER_CAPTIONS):
        problems.append(f"workflow/report/{caption}.rst: a caption of no figure of "
                        "workflow/figures.yaml")

    for p in problems:
        print("check_tables:", p, file=sys.stderr)
    print(f"check_tables: {len(figures)} figures, {len(problems)} problems", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
