#!/usr/bin/python3
"""Column names come from one source, lib/core/columns.yaml (the C++ constants
anisogran::column::<name> and workflow/scripts/columns.py are made from it):
- no string literal of the C++ sources (lib, tools, tests, bench) or of the Python and Snakemake
  files (workflow, tests, scripts; docstrings aside) is a registry name or a family's prefix or
  suffix (delta_, _plus, ...), and no C++ literal holds a registry name that has an underscore
  as a word (e.g. in a message), except the literals of ALLOWED: names of other things (a
  state's HDF5 attributes, keys of the parameters file or of the configuration, ...) that
  coincide with a column's, each with the reason;
- docs/format.md's column table is the registry's (scripts/columns_table.py prints it).
tests/workflow/check_columns.py; exit 0 pass, 1 fail."""

import io
import os
import re
import sys
import tokenize

TOP = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(TOP, "workflow", "scripts"))
sys.path.insert(0, os.path.join(TOP, "scripts"))
import columns  # noqa: E402
import columns_table  # noqa: E402

CPP_DIRS = ("lib", "tools", "tests", "bench")
PYTHON_DIRS = ("workflow", "tests", "scripts")
# file -> (its literals that equal or hold a column's name, why they name another thing).
_STATE = "the state's attributes step and time (docs/format.md), not series columns"
_PARAMETERS = "keys of the parameters file (anisogran-model-parameters), not columns"
_CONFIG = "keys of the workflow's configuration or of its rules' file lists, not columns"
ALLOWED = {
    "lib/core/state_io.cpp": ({"step", "time"}, _STATE),
    "lib/engine/simulation.hpp": ({"step", "time"}, "the checkpoint's engine attributes (the "
                                                    "engine state's list of members)"),
    "lib/interchange/lammps.cpp": ({"step", "time"}, _STATE),
    "lib/interchange/xdmf.cpp": ({"contacts"}, "the per-particle dataset /particles/contacts"),
    "lib/engine/relax.cpp": ({"relax_steps"}, "the /run attribute relax_steps"),
    "lib/protocols/shear.cpp": ({"strain_rate"}, "a series attribute"),
    "lib/probes/probe_table.cpp": ({"strain_rate"}, "a series attribute (the column is "
                                                    "column::strain_rate)"),
    "lib/model/parameters.cpp": ({"g3", "bulk_modulus", "volume_fraction", "condition_number",
                                  "value", "standard_error", "n_points", "dof", "r_squared",
                                  "reduced_chi2", "flag", "model.bulk_modulus"}, _PARAMETERS),
    "lib/model/paper_values.cpp": ({"value"}, "the key of config/paper_values.yaml"),
    "lib/model/calibration.cpp": ({"g3"}, "the fitted parameter g3 (" + _PARAMETERS + ")"),
    "lib/model/moduli_at_states.cpp": ({"g3"}, "a name of config/paper_values.yaml"),
    "bench/bench_measure.cpp": ({"particles", "contacts"}, "benchmark counters"),
    "bench/bench_moduli.cpp": ({"particles", "contacts", "contacts_changed"}, "benchmark counters"),
    "tests/lib/core/test_state_io.cpp": ({"step", "time", "relax_steps", "half"},
                                         _STATE + "; the /run attribute relax_steps; file text"),
    "tests/lib/protocols/test_checkpoint_file.cpp": ({"step", "time"},
                                                     "the checkpoint's engine attributes"),
    "tests/lib/core/test_columns.cpp": ({"delta_"}, "checks the family rule itself"),
    "tests/lib/model/test_least_squares.cpp": ({"amplitude"}, "a fitted parameter's name"),
    "tests/lib/model/test_calibration.cpp": ({"g3"}, "the fitted parameter g3"),
    "tests/lib/model/test_paper_values.cpp": ({"g3"}, "a name of config/paper_values.yaml"),
    "tests/lib/model/test_parameters.cpp": (
        {"format: anisogran-model-parameters\\nformat_version: 1\\nmodel:\\n  bulk_modulus: "
         "{p0: ", "model.bulk_modulus.gamma_p"}, _PARAMETERS),
    "tests/tools/test_fit.cpp": ({"bulk_modulus", "standard_error", "n_points", "dof", "flag",
                                  "r_squared", "reduced_chi2"}, _PARAMETERS),
    "tests/tools/check_xdmf.py": ({"contacts"}, "the per-particle dataset /particles/contacts"),
    "tests/tools/paraview_open.py": ({"contacts"}, "the per-particle array contacts"),
    "tests/workflow/check_outputs.py": ({"particles", "standard_error", "volume_fraction"},
                                        _CONFIG + "; keys of the pooled fit's YAML"),
    "tests/workflow/check_study.py": ({"value"}, _CONFIG),
    "tests/workflow/dry_run.py": ({"particles"}, _CONFIG),
    "workflow/scripts/common.py": ({"value"}, "the key of config/paper_values.yaml and of "
                                              "the parameters file"),
    "workflow/scripts/fig_f05_schematic.py": ({"relaxed"}, "a gathered table's prefix"),
    "workflow/scripts/gather_path.py": ({"relaxed", "volume_fraction"},
                                        "the gathered groups; a series attribute"),
    "workflow/scripts/gather_probes.py": ({"volume_fraction"}, "a series attribute"),
    "workflow/scripts/fig_f10_bulk.py": ({"g3"}, "the fitted parameter g3"),
    "workflow/scripts/relations.py": ({"g3"}, _PARAMETERS),
    "workflow/scripts/fit_ensemble.py": ({"standard_error", "volume_fraction"}, _PARAMETERS),
    "workflow/scripts/presets.py": ({"value"}, "the key of config/paper_values.yaml"),
    "workflow/scripts/n_series.py": ({"value", "particles"},
                                     "the quantity records of presets.read_run; the config key "
                                     "particles"),
    "tests/workflow/check_n_series.py": ({"value", "particles"},
                                         "the columns of n_series.csv (quantity records, the "
                                         "config key particles)"),
    "workflow/scripts/report_html.py": ({"relax_steps", "max_relative_overlap"},
                                        "/run attributes"),
    "workflow/scripts/study_gather.py": ({"contacts_changed", "relax_steps", "relaxed", "step",
                                         "value", "particles"},
                                        "the study's quantity keys, file keys and knobs; a "
                                        "state's attribute step"),
    "workflow/rules/accuracy.smk": ({"value"}, _CONFIG),
    "workflow/rules/figures.smk": ({"particles"}, _CONFIG),
    "workflow/rules/prepare.smk": ({"particles"}, _CONFIG),
    "workflow/rules/probe.smk": ({"amplitude"}, _CONFIG),
    "workflow/rules/study_common.smk": ({"particles", "amplitude", "probe_steps", "relaxed"},
                                        _CONFIG),
}

WORD = re.compile(r"[A-Za-z0-9_]+")


def cpp_literals(text):
    """(line, content) of each string literal of C++ source, comments and character literals
    skipped; raw strings R"d(...)d" included."""
    i, line, n = 0, 1, len(text)
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif text.startswith("//", i):
            i = text.find("\n", i)
            i = n if i < 0 else i
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            line += text.count("\n", i, end)
            i = end
        elif c == "R" and i + 1 < n and text[i + 1] == '"' and not (i and text[i - 1].isalnum()):
            open_paren = text.index("(", i)
            delimiter = text[i + 2:open_paren]
            end = text.index(")" + delimiter + '"', open_paren)
            yield line, text[open_paren + 1:end]
            line += text.count("\n", i, end)
            i = end + len(delimiter) + 2
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            if c == '"':
                yield line, text[i + 1:j]
            elif j - i > 8:  # a digit separator (1'000) rather than a character literal
                j = i
            i = j + 1
        else:
            i += 1


def python_literals(text):
    """(line, content) of each string literal of Python source (f-strings whole), docstrings
    and other triple-quoted text left out."""
    for token in tokenize.generate_tokens(io.StringIO(text).readline):
        if token.type == tokenize.STRING:
            body = token.string.lstrip("rbfuRBFU")
            if body[:3] in (3 * '"', 3 * "'"):
                continue
            yield token.start[0], body[1:-1]


def sources():
    for top, kinds in ((CPP_DIRS, "cpp"), (PYTHON_DIRS, "python")):
        for folder in top:
            for root, dirs, files in os.walk(os.path.join(TOP, folder)):
                dirs[:] = [d for d in dirs if d not in ("__pycache__", ".snakemake")]
                for name in sorted(files):
                    path = os.path.join(root, name)
                    if kinds == "cpp" and name.endswith((".cpp", ".hpp", ".cpp.in", ".hpp.in")):
                        yield path, "cpp"
                    elif kinds == "python" and (name.endswith((".py", ".smk"))
                                                or name == "Snakefile"):
                        yield path, "python"


def main():
    names = set(columns.COLUMN)
    affixes = columns.family_affixes()
    compound = {n for n in names if "_" in n}
    problems, scanned, seen = [], 0, set()
    for path, kind in sources():
        if path in seen or path == os.path.abspath(__file__):  # its ALLOWED names the literals
            continue
        seen.add(path)
        scanned += 1
        relative = os.path.relpath(path, TOP)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        literals = cpp_literals(text) if kind == "cpp" else python_literals(text)
        allowed = ALLOWED.get(relative, (set(), ""))[0]
        for line, literal in literals:
            if literal in allowed:
                continue
            if literal in names or literal in affixes:
                problems.append(f"{relative}:{line}: \"{literal}\": a column name (or a family's "
                                "affix) typed: use anisogran::column / columns.COL")
            elif kind == "cpp":
                held = sorted(set(WORD.findall(literal)) & compound)
                if held:
                    problems.append(f"{relative}:{line}: \"{literal[:60]}\" holds the column "
                                    f"name(s) {', '.join(held)}: compose it from the registry")

    doc = os.path.join(TOP, "docs", "format.md")
    with open(doc) as f:
        text = f.read()
    begin, end = columns_table.BEGIN, columns_table.END
    if begin not in text or end not in text:
        problems.append(f"{doc}: no column table between {begin.strip()} and {end}")
    elif text.split(begin, 1)[1].split(end, 1)[0] != columns_table.table():
        problems.append(f"{doc}: the column table differs from lib/core/columns.yaml; paste the "
                        "output of scripts/columns_table.py over it")

    for p in problems:
        print("check_columns:", p, file=sys.stderr)
    print(f"check_columns: {len(names)} columns, {scanned} files, {len(problems)} problems",
          file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
