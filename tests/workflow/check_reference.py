#!/usr/bin/python3
"""The committed reference results (results/reference/<name>/, written by
workflow/scripts/keep_reference.py) are complete and parse, and their commit is an ancestor of HEAD.

For every folder with a provenance.yaml: the provenance has every key; every file it lists is
there with its size and sha256, and nothing else is; CSVs have a header and rows of its width,
YAMLs load, PNGs have the PNG signature; a Table 1 (fit/table.csv) holds the paper's and our
calibration, and every quantity with a paper reference has a finite value in one of them; the commit is an ancestor of HEAD (checked where the checkout has the
history: a shallow clone or a tree without .git says so and skips that part).

First, the checker itself on a made-up run kept by keep_reference.py in a scratch git repository:
it must pass, and fail for a changed byte, a missing file, an extra file and a commit that is not
an ancestor.
tests/workflow/check_reference.py [REFERENCE_DIR]; exit 0 pass, 1 fail."""

import csv
import os
import shutil
import subprocess
import sys
import tempfile

import yaml

TOP = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(TOP, "workflow", "scripts"))
import common  # noqa: E402

KEEP = os.path.join(TOP, "workflow", "scripts", "keep_reference.py")
KEYS = ["run", "commit", "configs", "command", "started", "finished", "wall_time_s", "machine",
        "jobs", "cpu_time_s", "table1", "files"]
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def git(directory, *arguments, check=True):
    return subprocess.run(["git", "-C", directory, *arguments], capture_output=True, text=True,
                          check=check)


def check_file(path):
    """Problems of one kept file, by its kind."""
    if path.endswith(".csv"):
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        if len(rows) < 2:
            return [f"{path}: no rows below the header"]
        return [f"{path}: row {i + 1} has {len(r)} cells, the header {len(rows[0])}"
                for i, r in enumerate(rows) if len(r) != len(rows[0])][:1]
    if path.endswith(".yaml"):
        try:
            with open(path) as f:
                yaml.safe_load(f)
        except yaml.YAMLError as error:
            return [f"{path}: not YAML ({error})"]
    if path.endswith(".png"):
        with open(path, "rb") as f:
            if f.read(8) != PNG_SIGNATURE:
                return [f"{path}: not a PNG"]
    return []


def check_table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    problems = []
    values = {}  # quantity -> calibration -> value cell
    for row in rows:
        values.setdefault(row["quantity"], {})[row["calibration"]] = row[common.COL.value]
        if row[common.COL.value]:
            try:
                float(row[common.COL.value])
            except ValueError:
                problems.append(f"{path}: {row['quantity']} ({row['calibration']}): value "
                                f"'{row[common.COL.value]}' is not a number")
    calibrations = {c for by in values.values() for c in by}
    for calibration in ("paper", "ours"):
        if calibration not in calibrations:
            problems.append(f"{path}: no rows of calibration '{calibration}'")
    referenced = {row["quantity"] for row in rows if row["paper_table"] or row["paper_text"]}
    for quantity in sorted(referenced):
        if not any(values[quantity].get(c) for c in ("paper", "ours")):
            problems.append(f"{path}: {quantity} has no value in the paper's or our calibration")
    if not referenced:
        problems.append(f"{path}: no quantity with a paper reference")
    return problems


def check_folder(folder, checkout):
    """(problems, notes) of one reference folder."""
    problems, notes = [], []
    provenance_path = os.path.join(folder, "provenance.yaml")
    with open(provenance_path) as f:
        provenance = yaml.safe_load(f)
    missing = [k for k in KEYS if k not in (provenance or {})]
    if missing:
        return [f"{provenance_path}: lacks {', '.join(missing)}"], notes
    listed = {entry["path"]: entry for entry in provenance["files"]}
    present = set()
    for root, _, names in os.walk(folder):
        for name in names:
            present.add(os.path.relpath(os.path.join(root, name), folder))
    present.discard("provenance.yaml")
    for extra in sorted(present - set(listed)):
        problems.append(f"{folder}/{extra}: not listed in provenance.yaml")
    for relative, entry in sorted(listed.items()):
        path = os.path.join(folder, relative)
        if not os.path.isfile(path):
            problems.append(f"{path}: listed in provenance.yaml, missing")
            continue
        if os.path.getsize(path) != entry["bytes"] or common.sha256(path) != entry["sha256"]:
            problems.append(f"{path}: differs from provenance.yaml's size or sha256")
            continue
        problems.extend(check_file(path))
    if "fit/table.csv" in listed and os.path.isfile(os.path.join(folder, "fit/table.csv")):
        problems.extend(check_table(os.path.join(folder, "fit/table.csv")))
    if not isinstance(provenance["wall_time_s"], int) or provenance["wall_time_s"] <= 0:
        problems.append(f"{provenance_path}: wall_time_s {provenance['wall_time_s']!r}")
    inside = git(checkout, "rev-parse", "--is-inside-work-tree", check=False)
    if inside.returncode != 0:
        notes.append(f"{folder}: commit not checked (SKIPPED: {checkout} is not a git checkout)")
    elif git(checkout, "cat-file", "-e", f"{provenance['commit']}^{{commit}}", check=False).returncode:
        shallow = git(checkout, "rev-parse", "--is-shallow-repository").stdout.strip() == "true"
        if shallow:
            notes.append(f"{folder}: commit {provenance['commit'][:12]} not checked (SKIPPED: "
                         "a shallow clone lacks it)")
        else:
            problems.append(f"{provenance_path}: commit {provenance['commit']} is not in this "
                            "repository")
    elif git(checkout, "merge-base", "--is-ancestor", provenance["commit"], "HEAD",
             check=False).returncode:
        problems.append(f"{provenance_path}: commit {provenance['commit'][:12]} is not an "
                        "ancestor of HEAD")
    return problems, notes


def check_all(reference, checkout):
    problems, notes, folders = [], [], 0
    if not os.path.isdir(reference):
        return problems, [f"{reference}: no reference results"], 0
    # Every folder with a provenance.yaml, at any depth (the N-series keeps one per N).
    for folder, subfolders, names in sorted(os.walk(reference)):
        subfolders.sort()
        if "provenance.yaml" in names:
            folders += 1
            p, n = check_folder(folder, checkout)
            problems += p
            notes += n
    return problems, notes, folders


def self_test():
    """The checker on a made-up run; returns a list of failures of the checker."""
    failures = []
    scratch = tempfile.mkdtemp(prefix="check_reference.")
    try:
        repo = os.path.join(scratch, "repo")
        os.makedirs(os.path.join(repo, "config"))
        with open(os.path.join(repo, "config", "config.yaml"), "w") as f:
            f.write("name: made_up\n")
        git(repo, "init", "-q")
        git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "add", ".")
        git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "one")
        run = os.path.join(scratch, "run")
        os.makedirs(os.path.join(run, "fit"))
        os.makedirs(os.path.join(run, "figures"))
        wanted = ["p0 (Eq. (B))", "nu_c (Eq. (B))", "g3 (Eq. (Fveqn))"]
        with open(os.path.join(run, "fit", "table.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["quantity", "calibration", common.COL.value, "held", "counted",
                        "paper_table", "paper_text", "verdict"])
            for q in wanted:
                w.writerow([q, "paper", "1.0", "0", "1", "1.0", "", "yes"])
                w.writerow([q, "ours", "1.0", "0", "1", "1.0", "", "no"])
        for name, text in (("fit/table.md", "| q |\n"), ("fit/params.yaml", "g3: 1.2\n"),
                           ("benchmarks.csv", "rule,job,s,max_rss_MB,cpu_time_s\nshear,a,2,1,1.5\n"),
                           ("cyclic_comparison.csv", "quantity,rms\nP,0.1\n"),
                           ("figures/F14_cyclic.pdf", "not kept\n")):
            with open(os.path.join(run, name), "w") as f:
                f.write(text)
        with open(os.path.join(run, "figures", "F14_cyclic.png"), "wb") as f:
            f.write(PNG_SIGNATURE + b"rest")
        reference = os.path.join(repo, "results", "reference")
        kept = subprocess.run([sys.executable, KEEP, run, "--checkout", repo, "--started",
                               "2026-12-19T10:00:00Z", "--finished", "2026-12-19T11:00:05Z",
                               "--out", os.path.join(reference, "made_up")],
                              capture_output=True, text=True)
        if kept.returncode:
            return [f"keep_reference.py failed: {kept.stderr.strip()}"]
        folder = os.path.join(reference, "made_up")
        with open(os.path.join(folder, "provenance.yaml")) as f:
            provenance = yaml.safe_load(f)
        if provenance["wall_time_s"] != 3605 or provenance["jobs"] != 1:
            failures.append(f"provenance wall {provenance['wall_time_s']} jobs {provenance['jobs']}")
        if provenance["table1"] != {"paper": {"counted": len(wanted), "agree": len(wanted)},
                                    "ours": {"counted": len(wanted), "agree": 0}}:
            failures.append(f"provenance table1 {provenance['table1']}")
        if os.path.exists(os.path.join(folder, "figures", "F14_cyclic.pdf")):
            failures.append("the PDF was kept")
        problems, _, _ = check_all(reference, repo)
        if problems:
            failures.append(f"a good folder fails: {problems}")

        def rewrite(path, old, new):
            # changes the file and its provenance entry alike: only the content check may fail
            with open(path) as f:
                text = f.read().replace(old, new)
            with open(path, "w") as f:
                f.write(text)
            provenance_path = os.path.join(folder, "provenance.yaml")
            with open(provenance_path) as f:
                kept = yaml.safe_load(f)
            for entry in kept["files"]:
                if os.path.join(folder, entry["path"]) == path:
                    entry["bytes"], entry["sha256"] = os.path.getsize(path), common.sha256(path)
            with open(provenance_path, "w") as f:
                yaml.safe_dump(kept, f, sort_keys=False)

        def expect_failure(what, change, undo):
            change()
            problems, _, _ = check_all(reference, repo)
            if not problems:
                failures.append(f"{what}: passed")
            undo()

        png = os.path.join(folder, "figures", "F14_cyclic.png")
        original = open(png, "rb").read()
        expect_failure("a changed byte",
                       lambda: open(png, "wb").write(original[:-1] + b"X"),
                       lambda: open(png, "wb").write(original))
        expect_failure("a missing file", lambda: os.rename(png, png + ".away"),
                       lambda: os.rename(png + ".away", png))
        extra = os.path.join(folder, "extra.txt")
        expect_failure("an extra file", lambda: open(extra, "w").write("x"),
                       lambda: os.remove(extra))
        # a commit on another branch: not an ancestor of HEAD
        def other_branch():
            git(repo, "checkout", "-q", "--orphan", "other")
            git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q",
                "--allow-empty", "-m", "other")
        branch = git(repo, "rev-parse", "--abbrev-ref", "HEAD").stdout.strip()
        expect_failure("a commit not an ancestor of HEAD", other_branch,
                       lambda: git(repo, "checkout", "-q", "-f", branch))
        table = os.path.join(folder, "fit", "table.csv")
        expect_failure("a quantity without a value",
                       lambda: rewrite(table, ",1.0,0,1,", ",,0,1,"),
                       lambda: rewrite(table, ",,0,1,", ",1.0,0,1,"))
        backwards = subprocess.run([sys.executable, KEEP, run, "--checkout", repo, "--started",
                                "2026-12-19T10:00:00Z", "--finished", "2026-12-19T09:00:00Z",
                                "--out", os.path.join(scratch, "x")], capture_output=True, text=True)
        if backwards.returncode == 0 or "--finished" not in backwards.stderr:
            failures.append(f"--finished before --started: rc {backwards.returncode} "
                            f"{backwards.stderr}")
        # --files: only what a run added (here its figure and comparison), with a note
        only = os.path.join(reference, "only_f14")
        kept = subprocess.run([sys.executable, KEEP, run, "--checkout", repo, "--started",
                               "2026-12-19T10:00:00Z", "--finished", "2026-12-19T10:20:00Z",
                               "--files", "figures/F14*.png", "--files", "*comparison.csv",
                               "--note", "added over made_up", "--out", only],
                              capture_output=True, text=True)
        if kept.returncode:
            failures.append(f"keep_reference.py --files failed: {kept.stderr.strip()}")
        else:
            with open(os.path.join(only, "provenance.yaml")) as f:
                provenance = yaml.safe_load(f)
            paths = sorted(entry["path"] for entry in provenance["files"])
            if paths != ["cyclic_comparison.csv", "figures/F14_cyclic.png"]:
                failures.append(f"--files kept {paths}")
            if provenance.get("note") != "added over made_up":
                failures.append(f"--note: {provenance.get('note')!r}")
            problems, _, folders = check_all(reference, repo)
            if problems or folders != 2:
                failures.append(f"a --files folder fails: {problems} ({folders} folders)")
        # a study without a Table 1 (bench/unloading_rate.py): kept with --files, table1 empty
        study = os.path.join(scratch, "study")
        os.makedirs(study)
        for name, text in (("runs.csv", "rate,nu_c\n10,0.66\n"),
                           ("benchmarks.csv", "rule,job,s,max_rss_MB,cpu_time_s\nu,a,2,,1.5\n")):
            with open(os.path.join(study, name), "w") as f:
                f.write(text)
        kept = subprocess.run([sys.executable, KEEP, study, "--checkout", repo, "--started",
                               "2026-12-19T10:00:00Z", "--finished", "2026-12-19T10:20:00Z",
                               "--files", "runs.csv", "--files", "benchmarks.csv", "--out",
                               os.path.join(reference, "study")], capture_output=True, text=True)
        if kept.returncode:
            failures.append(f"keep_reference.py on a study failed: {kept.stderr.strip()}")
        else:
            with open(os.path.join(reference, "study", "provenance.yaml")) as f:
                provenance = yaml.safe_load(f)
            if provenance["table1"] != {} or provenance["jobs"] != 1:
                failures.append(f"a study's table1 {provenance['table1']}, jobs "
                                f"{provenance['jobs']}")
            problems, _, folders = check_all(reference, repo)
            if problems or folders != 3:
                failures.append(f"a study's folder fails: {problems} ({folders} folders)")
        nothing = subprocess.run([sys.executable, KEEP, run, "--checkout", repo, "--started",
                                  "2026-12-19T10:00:00Z", "--finished", "2026-12-19T10:20:00Z",
                                  "--files", "figures/F99*.png", "--out",
                                  os.path.join(scratch, "y")], capture_output=True, text=True)
        if nothing.returncode == 0 or "--files figures/F99*.png" not in nothing.stderr:
            failures.append(f"--files matching nothing: rc {nothing.returncode} {nothing.stderr}")
    finally:
        shutil.rmtree(scratch)
    return failures


def main():
    failures = self_test()
    for failure in failures:
        print("FAIL (checker):", failure)
    reference = sys.argv[1] if len(sys.argv) > 1 else os.path.join(TOP, "results", "reference")
    problems, notes, folders = check_all(reference, TOP)
    for note in notes:
        print(note)
    for problem in problems:
        print("FAIL:", problem)
    print(f"{folders} reference folder(s) under {reference}")
    return 1 if failures or problems else 0


if __name__ == "__main__":
    sys.exit(main())
