#!/usr/bin/python3
"""Dry runs of the workflow (`snakemake -n`, no tool is run or needed): every shipped config
loads and plans its jobs, and a broken one (misspelt key at the top or nested, value out of
range, wrong type, on the command line too) stops before any job with a message naming the key
and the value. tests/workflow/dry_run.py; exit 0 pass, 1 fail."""

import glob
import os
import shutil
import subprocess
import sys
import tempfile

TOP = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
CONFIG = os.path.join(TOP, "config")
# The configs a run is given, read over config.yaml as `--configfile` does: each whole one, and
# accuracy_tiny.yaml as the docs give it, over tiny.yaml and accuracy.yaml, tiny_ensemble.yaml
# over tiny.yaml, and paper_independent.yaml and n_series.yaml over paper_table1.yaml.
STUDY_TINY = ["tiny.yaml", "accuracy.yaml", "accuracy_tiny.yaml"]
SHIPPED = [["config.yaml"], ["tiny.yaml"], ["paper.yaml"], ["paper_table1.yaml"],
           ["paper_table1.yaml", "paper_independent.yaml"], ["paper_table1.yaml", "n_series.yaml"],
           ["fidelity.yaml"],
           ["accuracy.yaml"],
           STUDY_TINY, ["tiny.yaml", "tiny_ensemble.yaml"]]
# Not a workflow config: the paper's stated values (read by the tools and figures).
NOT_WORKFLOW_CONFIGS = {"paper_values.yaml"}

# Broken configs over tiny.yaml (or the tiny study): (what, config text, command-line overrides,
# words the message must contain).
BROKEN = [
    ("misspelt top-level key", "sheer: {rate: 100}\n", [], ["sheer"]),
    ("misspelt option of a tool", "relax: {method: fire}\n", [], ["relax", "method"]),
    ("misspelt nested key", "cyclic: {turning_point: [0.1, -0.1]}\n", [],
     ["cyclic", "turning_point"]),
    ("misspelt key of the study", "study: {reference: {shear_rat: 100}}\n", [], ["shear_rat"]),
    ("value out of range", "particles: 0\n", [], ["particles", "0"]),
    ("strain out of range in a list", "states: {strains: [0.0065, 1.5]}\n", [],
     ["states.strains", "1.5"]),
    ("wrong type", "shear: {rate: fast}\n", [], ["shear.rate", "fast"]),
    ("value out of range on the command line", "", ["polydispersity=20"],
     ["polydispersity", "20"]),
    ("unknown figure", "figures: [F01, F99]\n", [], ["figures", "F99"]),
    ("no realization", "realizations: 0\n", [], ["realizations", "0"]),
    ("the second cyclic test at the first's nu",
     "cyclic_independent: {nu: 0.711, turning_points: [0.1, 0.0]}\n", [],
     ["cyclic_independent.nu", "0.711"]),
    # (tiny.yaml has turning points, which a nested key of another file would keep: empty them)
    ("a cyclic test without turning points", "cyclic_independent: {turning_points: []}\n", [],
     ["cyclic_independent", "turning_points"]),
]


def dry_run(work, configfiles, overrides=(), flags=("--quiet",)):
    command = ["snakemake", "-n", *flags, "--snakefile", os.path.join(TOP, "workflow", "Snakefile"),
               "--directory", os.path.join(work, "work"),
               # config.yaml explicitly: with --directory elsewhere the Snakefile's own
               # `configfile:` (relative to the working directory) is not found
               "--configfile", os.path.join(CONFIG, "config.yaml"), *configfiles,
               "--config", f"results_root={work}/results", f"bin={work}/no-tools",
               f"scene={CONFIG}/scenes/paper.yaml", *overrides]
    result = subprocess.run(command, capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def main():
    if shutil.which("snakemake") is None:
        print("dry_run: snakemake not found (scripts/setup.sh)", file=sys.stderr)
        return 1
    failures = []
    shipped = {os.path.basename(p) for p in glob.glob(os.path.join(CONFIG, "*.yaml"))}
    for name in sorted(shipped - NOT_WORKFLOW_CONFIGS - {n for names in SHIPPED for n in names}):
        failures.append(f"config/{name} is not dry-run here: add it to SHIPPED")
    with tempfile.TemporaryDirectory(prefix="anisogran-dry-run.") as work:
        for names in SHIPPED:
            code, text = dry_run(work, [os.path.join(CONFIG, n) for n in names])
            if code != 0 or "Job stats" not in text:
                failures.append(f"shipped {' '.join(names)}: exit {code}\n{text[-3000:]}")
            else:
                print(f"dry_run: {' + '.join(names)}: plans its jobs", file=sys.stderr)
        study = [os.path.join(CONFIG, n) for n in STUDY_TINY]
        for number, (what, text, overrides, words) in enumerate(BROKEN):
            configfiles = study if "study" in text else [os.path.join(CONFIG, "tiny.yaml")]
            if text:
                configfiles = configfiles + [os.path.join(work, f"broken{number}.yaml")]
                with open(configfiles[-1], "w") as f:
                    f.write(text)
            code, output = dry_run(work, configfiles, overrides)
            missing = [w for w in words if w not in output]
            if code == 0 or missing or "Job stats" in output:
                failures.append(f"{what} ({text.strip()} {' '.join(overrides)}): exit {code}, "
                                f"message lacks {missing}\n{output[-3000:]}")
            else:
                message = next((line for line in output.splitlines() if "config" in line
                                and any(w in line for w in words)), "")
                print(f"dry_run: {what}: stopped: {message.strip()}", file=sys.stderr)
        # F15 (the cyclic test beyond the paper) is left out where cyclic_independent is unset,
        # and asked for without it, the run stops naming the key.
        default = [os.path.join(CONFIG, "config.yaml")]
        code, output = dry_run(work, default, (), ("--printshellcmds",))
        if code != 0 or "figure_F15" in output or "figure_F14" not in output:
            failures.append(f"config.yaml: F15 planned without cyclic_independent (exit {code})")
        code, output = dry_run(work, default, ["figures=[F14,F15]"])
        if code == 0 or "F15 needs the config key cyclic_independent" not in output:
            failures.append(f"figures F15 without cyclic_independent: exit {code}\n{output[-2000:]}")
        else:
            print("dry_run: F15 without cyclic_independent: stopped", file=sys.stderr)
        # The scene reaches fit, whose contact law sets the form of P* (docs/model.md).
        hertz = os.path.join(CONFIG, "scenes", "hertz.yaml")
        code, output = dry_run(work, [os.path.join(CONFIG, "tiny.yaml")], [f"scene={hertz}"],
                               ("--printshellcmds",))
        fit = [line for line in output.splitlines() if "/fit --compression" in line]
        if code != 0 or not fit or any(f"--scene {hertz}" not in line for line in fit):
            failures.append(f"fit is not given the scene --scene {hertz}: exit {code}\n"
                            + "\n".join(fit or [output[-3000:]]))
        else:
            print("dry_run: fit is given the run's scene", file=sys.stderr)
        # A frictional scene's linear response is refused (docs/contact_laws.md): probe --moduli
        # runs without it.
        frictional = os.path.join(CONFIG, "scenes", "frictional.yaml")
        code, output = dry_run(work, [os.path.join(CONFIG, "tiny.yaml")], [f"scene={frictional}"],
                               ("--printshellcmds",))
        moduli = [line for line in output.splitlines() if "/probe " in line and "--moduli" in line]
        if code != 0 or not moduli or any("--no-linear-response" not in line for line in moduli):
            failures.append(f"probe --moduli of a frictional scene lacks --no-linear-response: "
                            f"exit {code}\n" + "\n".join(moduli or [output[-3000:]]))
        else:
            print("dry_run: a frictional scene's moduli run without linear response",
                  file=sys.stderr)
    for failure in failures:
        print("dry_run: FAILED", failure, file=sys.stderr)
    print(f"dry_run: {len(SHIPPED)} shipped configs, {len(BROKEN)} broken ones, "
          f"{len(failures)} failures", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
