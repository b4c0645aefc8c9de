#!/usr/bin/python3
"""`snakemake --lint` of the workflow, clean but for one lint we decline on purpose.

Snakemake asks every rule for a conda environment or container. This workflow's shell rules run
the project's own tools from build/bin and its script rules Debian's Python packages, both
installed by scripts/setup.sh: a conda environment could provide neither the tools nor the
build, so a `conda:` directive would be decoration (docs/workflow.md, "Running"). Every other
lint fails the check. tests/workflow/lint.py [WORKFLOW_ROOT]; exit 0 clean, 1 otherwise."""
import json
import os
import subprocess
import sys

TOP = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DECLINED = {"Specify a conda environment or container for each rule."}


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else TOP
    run = subprocess.run(["snakemake", "--lint", "json"], cwd=root, capture_output=True, text=True)
    try:
        report = json.loads(run.stdout)
    except json.JSONDecodeError:
        print(run.stdout + run.stderr, file=sys.stderr)
        print("lint: snakemake --lint json gave no report", file=sys.stderr)
        return 1
    declined = 0
    problems = []
    for entry in report.get("snakefiles", []) + report.get("rules", []):
        where = entry.get("for", {})
        for lint in entry.get("lints", []):
            if lint["title"] in DECLINED:
                declined += 1
                continue
            problems.append(f"{where.get('snakefile', '?')}:{where.get('line', '?')} "
                            f"rule {where.get('rule', '-')}: {lint['title']} {lint['body']}")
    for problem in problems:
        print("lint:", problem, file=sys.stderr)
    print(f"lint: {len(problems)} lint(s); declined on purpose: {declined} x "
          f"'{next(iter(DECLINED))}' (the rules run build/bin and Debian's Python)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
