#!/usr/bin/python3
"""Compares the result folders of two workflow runs of the same config:
compare_runs.py RESULTS_A RESULTS_B (e.g. results/tiny of a local and of a SLURM run).
The tools are deterministic, so the runs must agree exactly:
- both folders hold the same files;
- every text file (CSV, YAML, Markdown, XDMF) is identical once each folder's own path is
  replaced by a placeholder (and Snakemake's temporary copies of the Python scripts by the
  script's name), apart from the `created:` and `parent_sha256:` entries;
- every HDF5 file has the same groups and datasets, every dataset the same dtype, shape and
  values (NaN equal to NaN), every attribute the same value (paths replaced likewise; an
  attribute `*_yaml` holding a YAML text compared as the YAML files are).
Not compared, only required to exist: what records the run rather than its numbers, i.e. logs/,
benchmarks/, benchmarks.csv, report.html (both hold wall times), figures/ (PDFs embed their
creation date; the figures draw the compared files), the HDF5 attributes `created` and
`wall_time_s`, and provenance/ (SHA-256 of input files, which hold the times above).
Exit 0 when they agree, 1 listing the first differences otherwise."""

import os
import re
import sys

import h5py
import numpy as np

SKIPPED_TOP = {"logs", "benchmarks", "figures"}
SKIPPED_FILES = {"benchmarks.csv", "report.html"}
TEXT = (".csv", ".yaml", ".yml", ".md", ".xdmf", ".txt", ".json", ".tsv")
RUN_ATTRIBUTES = {"created", "wall_time_s"}
YAML_RUN_KEYS = ("created:",)
YAML_SKIPPED_BLOCKS = ("parent_sha256:",)


def files_of(root):
    found = set()
    for folder, _, names in os.walk(root):
        for name in names:
            found.add(os.path.relpath(os.path.join(folder, name), root))
    return found


def compared(relative):
    parts = relative.split(os.sep)
    return parts[0] not in SKIPPED_TOP and relative not in SKIPPED_FILES


def yaml_lines(lines):
    """YAML lines without the run-record entries (created:, the parent_sha256: block)."""
    kept, skipping = [], False
    for line in lines:
        if skipping and line.startswith((" ", "-")):
            continue  # an entry of a skipped top-level YAML block
        skipping = line.startswith(YAML_SKIPPED_BLOCKS)
        if skipping or line.startswith(YAML_RUN_KEYS):
            continue
        kept.append(line)
    return kept


def text_of(path, root):
    """The file's lines with ROOT replaced and, in YAML, the run-record entries dropped."""
    with open(path, encoding="utf-8") as f:
        lines = normalized(f.read(), root).splitlines()
    return yaml_lines(lines) if path.endswith((".yaml", ".yml")) else lines


# the command line of a Python script's output names Snakemake's copy of the script, a temporary
# file with a random name in the run's working directory
SCRIPT_COPY = re.compile(r"\S*/\.snakemake/scripts/tmp[^./]*\.")


def normalized(value, root):
    if isinstance(value, bytes):
        value = value.decode("utf-8", "replace")
    if isinstance(value, str):
        return SCRIPT_COPY.sub("<script>.", value.replace(os.path.abspath(root), "<results>"))
    if isinstance(value, np.ndarray) and value.dtype.kind in "OSU":
        return [normalized(v, root) for v in value.tolist()]
    return value


def same_values(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype != b.dtype or a.shape != b.shape:
        return False
    if a.dtype.kind in "fc":
        return bool(np.array_equal(a, b, equal_nan=True))
    if a.dtype.names:  # compound: field by field
        return all(same_values(a[n], b[n]) for n in a.dtype.names)
    return bool(np.array_equal(a, b))


def hdf5_differences(path_a, root_a, path_b, root_b):
    out = []

    def items(h5):
        found = {}

        def keep(name, obj):
            found[name] = obj  # returns None: visititems stops at the first non-None return

        h5.visititems(keep)
        return found

    with h5py.File(path_a, "r") as a, h5py.File(path_b, "r") as b:
        objects_a, objects_b = items(a), items(b)
        names_a = {n for n in objects_a if n.split("/")[0] != "provenance"}
        names_b = {n for n in objects_b if n.split("/")[0] != "provenance"}
        if names_a != names_b:
            out.append(f"objects differ: {sorted(names_a ^ names_b)[:5]}")
        for name in sorted(names_a & names_b | {""}):
            obj_a = a[name] if name else a
            obj_b = b[name] if name else b
            keys_a = set(obj_a.attrs) - RUN_ATTRIBUTES
            keys_b = set(obj_b.attrs) - RUN_ATTRIBUTES
            if keys_a != keys_b:
                out.append(f"/{name}: attributes differ: {sorted(keys_a ^ keys_b)}")
            for key in sorted(keys_a & keys_b):
                value_a = normalized(obj_a.attrs[key], root_a)
                value_b = normalized(obj_b.attrs[key], root_b)
                if key.endswith("_yaml") and isinstance(value_a, str):  # e.g. params.yaml's text
                    value_a = yaml_lines(value_a.splitlines())
                    value_b = yaml_lines(str(value_b).splitlines())
                equal = (value_a == value_b if isinstance(value_a, (str, list))
                         else same_values(value_a, value_b))
                if not equal:
                    out.append(f"/{name}@{key}: {value_a!r} != {value_b!r}")
            if isinstance(obj_a, h5py.Dataset):
                if not isinstance(obj_b, h5py.Dataset):
                    out.append(f"/{name}: a dataset in one run only")
                elif obj_a.dtype.kind in "OSU" or h5py.check_string_dtype(obj_a.dtype):
                    if normalized(obj_a[()], root_a) != normalized(obj_b[()], root_b):
                        out.append(f"/{name}: strings differ")
                elif not same_values(obj_a[()], obj_b[()]):
                    out.append(f"/{name}: values differ (dtype {obj_a.dtype}, shape "
                               f"{obj_a.shape} vs {obj_b.dtype}, {obj_b.shape})")
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    root_a, root_b = sys.argv[1], sys.argv[2]
    files_a, files_b = files_of(root_a), files_of(root_b)
    problems = [f"only in {root_a}: {f}" for f in sorted(files_a - files_b)]
    problems += [f"only in {root_b}: {f}" for f in sorted(files_b - files_a)]
    counts = {"text": 0, "hdf5": 0, "datasets": 0}
    for relative in sorted(files_a & files_b):
        if not compared(relative):
            continue
        path_a, path_b = os.path.join(root_a, relative), os.path.join(root_b, relative)
        if relative.endswith(".h5"):
            counts["hdf5"] += 1
            with h5py.File(path_a, "r") as h5:
                h5.visititems(lambda _, obj: counts.__setitem__(
                    "datasets", counts["datasets"] + isinstance(obj, h5py.Dataset)))
            problems += [f"{relative}: {p}"
                         for p in hdf5_differences(path_a, root_a, path_b, root_b)]
        elif relative.endswith(TEXT):
            counts["text"] += 1
            lines_a, lines_b = text_of(path_a, root_a), text_of(path_b, root_b)
            if lines_a != lines_b:
                first = next((i for i, (x, y) in enumerate(zip(lines_a, lines_b)) if x != y),
                             min(len(lines_a), len(lines_b)))
                problems.append(f"{relative}: line {first + 1} differs")
    if problems:
        print(f"compare_runs: {len(problems)} differences between {root_a} and {root_b}:",
              file=sys.stderr)
        for p in problems[:40]:
            print(f"  {p[:300]}", file=sys.stderr)
        return 1
    print(f"compare_runs: the runs agree: {len(files_a)} files, {counts['text']} text files "
          f"and {counts['hdf5']} HDF5 files ({counts['datasets']} datasets) compared",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
