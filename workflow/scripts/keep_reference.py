#!/usr/bin/env python3
"""keep_reference: the small files of one finished run, with their provenance, for committing
under results/reference/<name>/ (a reader sees a long run's result without rerunning it).

    /usr/bin/python3 workflow/scripts/keep_reference.py results/paper_table1 \
        --checkout . --config config/paper_table1.yaml \
        --started 2026-12-19T17:31:55Z --finished 2026-12-19T19:30:00Z \
        --out results/reference/paper_table1

Copies from the run's folder: fit/table.md, fit/table.csv, fit/params.yaml, benchmarks.csv, every
*comparison.csv (the cyclic tests' rms table) and every figure as PNG (figures/*.png); PDFs,
HDF5 states and logs stay behind. Writes provenance.yaml beside them:
  commit, dirty            the checkout the run was made from (git rev-parse HEAD; a run from a
                           tree with uncommitted changes is refused: its numbers have no commit)
  configs                  the config files (config/config.yaml and each --config FILE, in order)
                           with their sha256, and any --set KEY=VALUE given on the command line
  command                  what was run (--command; default: scripts/reproduce.sh with the configs)
  started, finished, wall_time_s   from --started/--finished (ISO 8601, UTC), measured by the caller
                           around the whole command (setup, build and the workflow)
  machine                  CPU model, cores, memory, OS and kernel of this machine
  jobs, cpu_time_s         from benchmarks.csv
  table1                   per calibration: quantities counted and agreeing with the paper
                           (empty for a run without fit/table.csv)
  note                     --note: what a reader should know of how the run went (optional)
  files                    every copied file with its size and sha256 (tests/workflow/
                           check_reference.py checks them, that they parse, and that the commit is
                           an ancestor of HEAD)
--files PATTERN (repeatable) keeps only those files instead: a run that added a figure over
another reference's run keeps what it added. Every file is written to a temporary and renamed; an existing --out is replaced only as a whole.
"""
import argparse
import csv
import datetime
import glob
import os
import platform
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
import yaml  # noqa: E402

# the run's files kept, relative to its folder (glob patterns); the first four must exist
REQUIRED = ["fit/table.md", "fit/table.csv", "fit/params.yaml", "benchmarks.csv"]
OPTIONAL = ["*comparison.csv", "figures/*.png"]


def git(checkout, *arguments):
    return subprocess.run(["git", "-C", checkout, *arguments], check=True, capture_output=True,
                          text=True).stdout.strip()


def parse_time(text, option):
    try:
        moment = datetime.datetime.fromisoformat(text.replace("Z", "+00:00"))
    except ValueError:
        raise common.WorkflowDataError(f"{option} '{text}': expected an ISO 8601 time such as "
                                       "2026-12-19T17:31:55Z") from None
    if moment.tzinfo is None:
        raise common.WorkflowDataError(f"{option} '{text}': give the time zone (Z for UTC)")
    return moment.astimezone(datetime.timezone.utc)


def machine():
    model = "unknown"
    memory_kib = None
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                memory_kib = int(line.split()[1])
    debian = "unknown"
    if os.path.isfile("/etc/debian_version"):
        with open("/etc/debian_version") as f:
            debian = f.read().strip()
    return {"cpu": model, "cores": os.cpu_count(), "memory_GiB": round(memory_kib / 2**20, 1),
            "os": f"Debian {debian}", "kernel": platform.release()}


def table1_counts(table_csv):
    """Per calibration: quantities with a paper value that are counted, and how many agree."""
    counts = {}
    with open(table_csv, newline="") as f:
        for row in csv.DictReader(f):
            if row["counted"] != "1" or row["held"] == "1" or not row["verdict"]:
                continue
            entry = counts.setdefault(row["calibration"], {"counted": 0, "agree": 0})
            entry["counted"] += 1
            entry["agree"] += row["verdict"] == "yes"
    return counts


def cpu_seconds(benchmarks_csv):
    with open(benchmarks_csv, newline="") as f:
        jobs = list(csv.DictReader(f))
    total = sum(float(j["cpu_time_s"]) for j in jobs if j.get("cpu_time_s") not in ("", "NA", None))
    return len(jobs), round(total, 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", help="the finished run's folder, results/<name>")
    parser.add_argument("--checkout", default=".", help="the git checkout the run was made from")
    parser.add_argument("--config", action="append", default=[],
                        help="a config file given to the run (repeat, in order; relative to "
                             "--checkout); config/config.yaml is always first")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a --config KEY=VALUE the run was given (repeat)")
    parser.add_argument("--command", help="the command that was run (default: reproduce.sh "
                                          "with the configs)")
    parser.add_argument("--started", required=True, help="start of the command, ISO 8601")
    parser.add_argument("--finished", required=True, help="end of the command, ISO 8601")
    parser.add_argument("--out", required=True, help="results/reference/<name>")
    parser.add_argument("--files", action="append", default=[], metavar="PATTERN",
                        help="keep only these files of the run (glob patterns relative to it, "
                             "each matching at least one; repeat), e.g. the figure and table a run "
                             "added over another reference's")
    parser.add_argument("--note", help="what a reader should know of how the run went (a pause "
                                       "and resume, other work on the machine)")
    args = parser.parse_args()

    run = os.path.normpath(args.run)
    if not os.path.isdir(run):
        raise common.WorkflowDataError(f"run folder '{run}': not a folder")
    started = parse_time(args.started, "--started")
    finished = parse_time(args.finished, "--finished")
    if finished <= started:
        raise common.WorkflowDataError(f"--finished {args.finished} is not after --started "
                                       f"{args.started}")
    commit = git(args.checkout, "rev-parse", "HEAD")
    dirty = git(args.checkout, "status", "--porcelain", "--untracked-files=no")
    if dirty:
        raise common.WorkflowDataError(f"--checkout {args.checkout}: uncommitted changes to "
                                       f"tracked files ({dirty.splitlines()[0]} ...): the run's "
                                       "numbers would have no commit")

    sources = []
    for pattern in REQUIRED if not args.files else []:
        path = os.path.join(run, pattern)
        if not os.path.isfile(path):
            raise common.WorkflowDataError(f"{path}: missing (is {run} a finished run?)")
        sources.append(pattern)
    for pattern in args.files or OPTIONAL:
        found = sorted(os.path.relpath(p, run) for p in glob.glob(os.path.join(run, pattern)))
        if args.files and not found:
            raise common.WorkflowDataError(f"--files {pattern}: no such file in {run}")
        sources.extend(found)

    configs = []
    for name in ["config/config.yaml", *args.config]:
        path = os.path.join(args.checkout, name)
        if not os.path.isfile(path):
            raise common.WorkflowDataError(f"--config {name}: no such file in {args.checkout}")
        configs.append({"file": name, "sha256": common.sha256(path)})
    command = args.command or " ".join(
        ["scripts/reproduce.sh"] + [f"--configfile {c}" for c in args.config]
        + ([f"--config {' '.join(args.set)}"] if args.set else []))

    out = os.path.normpath(args.out)
    staging = f"{out}.tmp{os.getpid()}"
    shutil.rmtree(staging, ignore_errors=True)
    files = []
    for relative in sources:
        target = os.path.join(staging, relative)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(run, relative), target)
        files.append({"path": relative, "bytes": os.path.getsize(target),
                      "sha256": common.sha256(target)})
    jobs, cpu = cpu_seconds(os.path.join(run, "benchmarks.csv"))
    provenance = {
        "run": os.path.basename(run),
        "commit": commit,
        "commit_date": git(args.checkout, "show", "-s", "--format=%cI", commit),
        "configs": configs,
        "config_overrides": list(args.set),
        "command": command,
        "started": started.strftime("%Y-%m-%dT%H:%M:%SZ"),
        "finished": finished.strftime("%Y-%m-%dT%H:%M:%SZ"),
        "wall_time_s": int((finished - started).total_seconds()),
        "machine": machine(),
        "jobs": jobs,
        "cpu_time_s": cpu,
        # a run without a Table 1 (a study kept with --files) counts none
        "table1": (table1_counts(os.path.join(run, "fit", "table.csv"))
                   if os.path.isfile(os.path.join(run, "fit", "table.csv")) else {}),
        "files": files,
    }
    if args.note:
        provenance["note"] = args.note
    with open(os.path.join(staging, "provenance.yaml"), "w") as f:
        f.write("# written by workflow/scripts/keep_reference.py; checked by "
                "tests/workflow/check_reference.py\n")
        yaml.safe_dump(provenance, f, sort_keys=False, allow_unicode=True)
    if os.path.exists(out):
        retired = f"{out}.old{os.getpid()}"
        os.replace(out, retired)
        os.replace(staging, out)
        shutil.rmtree(retired)
    else:
        os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
        os.replace(staging, out)
    print(f"wrote {out}/ ({len(files)} files and provenance.yaml; commit {commit[:12]}, "
          f"wall {provenance['wall_time_s']} s, {jobs} jobs)")


if __name__ == "__main__":
    try:
        main()
    except common.WorkflowDataError as error:
        sys.exit(f"keep_reference: error: {error}")
    except subprocess.CalledProcessError as error:
        sys.exit(f"keep_reference: error: {' '.join(error.cmd)}: {error.stderr.strip()}")
