#!/usr/bin/python3
"""Prints the column table of docs/format.md from lib/core/columns.yaml, the one place each
column name and unit is defined: one row per entry (a family such as delta_<response> stands
for one column per member of its set), a heading row per section of the file.
After a change to the registry: scripts/columns_table.py, and paste the output over the table
(tests/workflow/check_columns.py fails while they differ)."""

import os
import re

import yaml

REGISTRY = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib", "core",
                        "columns.yaml")
BEGIN, END = "<!-- columns: scripts/columns_table.py -->\n", "<!-- end of columns -->"
SECTION = re.compile(r"^# --- (.*?) -*$")


def table():
    rows = ["| column | unit | meaning |", "|---|---|---|"]
    with open(REGISTRY) as f:
        for line in f:
            section = SECTION.match(line)
            if section:
                rows.append(f"| **{section[1]}** | | |")
            elif line.strip() and not line.startswith("#"):
                ((key, entry),) = yaml.safe_load(line).items()
                if "members" in entry:
                    members = ", ".join(f"`{m}`" for m in entry["members"])
                    rows.append(f"| `{key}` | | the set {members} |")
                elif "unit" in entry:
                    rows.append(f"| `{key}` | {entry['unit']} | {entry['description']} |")
                else:
                    rows.append(f"| `{key}` | the member's | one column per member of the set: "
                                f"{entry['description']} |")
    return "\n".join(rows) + "\n"


if __name__ == "__main__":
    print(table(), end="")
