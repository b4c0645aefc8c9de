#!/usr/bin/env python3
"""engine_statistics: two builds of the engine compared on the same shear paths, statistically.

A change of the engine that changes the order of its sums (a new pair-list layout, SIMD) changes
every trajectory's round-off, and a dense packing amplifies it until two runs of one input are two
realizations. Such a change is judged by statistics, not by bit identity: for each of
--realizations seeds, one gas (made by the first build) is compressed to --nu and sheared at
constant volume to --to by each build, then relaxed and probed for its moduli; at each
--strains point the stress, fabric and coordination of every run are read from its series.
Per build: the mean over the realizations and its standard error; their difference is reported
in units of the combined standard error (|z| > 3 would say the builds differ beyond the
realizations' scatter).

    /usr/bin/python3 bench/engine_statistics.py --bin-a old/bin --bin-b build/bin \\
        --realizations 4 --out results/engine_statistics
    /usr/bin/python3 bench/engine_statistics.py --bin-a build/bin --bin-b build/bin \\
        --options-b "--pair-layout cluster" --realizations 4 --out results/layouts

Writes <out>/runs.csv (every run's values) and <out>/engine_statistics.md (the comparison) as
it goes; finished runs are kept, so a cut study resumes.
"""
import argparse
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "workflow",
                                "scripts"))
import common  # noqa: E402  (write_text: atomic)
from columns import COL  # noqa: E402

TOP = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
PATH_QUANTITIES = [COL.scaled_pressure, COL.scaled_deviatoric_stress, COL.deviatoric_fabric,
                   COL.isotropic_fabric, COL.corrected_coordination_number]
MODULI = [COL.bulk_modulus, COL.first_anisotropy_modulus, COL.second_anisotropy_modulus,
          COL.octahedral_shear_modulus]


def fail(message):
    print(f"engine_statistics: error: {message}", file=sys.stderr)
    sys.exit(2)


def run(command, log):
    with open(log, "w") as out:
        done = subprocess.run(command, stdout=out, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        fail(f"{' '.join(command)} exited with {done.returncode}; see {log}")


def one_realization(args, seed, work):
    """The gas of `seed` (first build), then each build's compression, shear, relaxation and
    moduli; returns {build: {quantity@strain or modulus: value}}."""
    os.makedirs(work, exist_ok=True)
    scene = os.path.join(TOP, "config", "scenes", "paper.yaml")
    gas = os.path.join(work, "gas.h5")
    common_options = ["--quiet", "--threads", "1"]
    if not os.path.exists(gas):
        run([os.path.join(args.bin_a, "generate"), "--n", str(args.particles), "--w", "3",
             "--nu", "0.3", "--seed", str(seed), "--scene", scene, "--out", gas]
            + common_options, gas + ".log")
    values = {}
    for build, binaries in (("a", args.bin_a), ("b", args.bin_b)):
        prefix = os.path.join(work, build)
        simulating = common_options + (args.options_b.split() if build == "b" else [])
        dense, sheared, series = prefix + ".dense.h5", prefix + ".shear.h5", prefix + ".series.h5"
        relaxed, moduli = prefix + ".relaxed.h5", prefix + ".moduli.h5"
        if not os.path.exists(dense):
            run([os.path.join(binaries, "compress"), "--in", gas, "--nu", str(args.nu), "--rate",
                 str(args.compression_rate), "--relax", "--out", dense] + simulating,
                dense + ".log")
        if not os.path.exists(sheared):
            run([os.path.join(binaries, "shear"), "--in", dense, "--to", str(args.to), "--rate",
                 str(args.rate), "--series", series, "--out", sheared] + simulating,
                sheared + ".log")
        if not os.path.exists(moduli):
            run([os.path.join(binaries, "relax"), "--in", sheared, "--out", relaxed]
                + simulating, relaxed + ".log")
            run([os.path.join(binaries, "probe"), "--in", relaxed, "--moduli", "--amplitude",
                 "1e-6", "--out", moduli] + simulating, moduli + ".log")
        row = {}
        path = common.read(series)
        strain = path.col(COL.deviatoric_strain)
        for quantity in PATH_QUANTITIES:
            along = path.col(quantity)
            for at in args.strains:
                row[f"{quantity}@{at:g}"] = float(np.interp(at, strain, along))
        table = common.read(moduli)
        for modulus in MODULI:
            row[modulus] = float(table.col(modulus)[0])
        values[build] = row
    return values


def mean_and_error(values):
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, math.nan
    variance = sum((v - mean) ** 2 for v in values) / (len(values) - 1)
    return mean, math.sqrt(variance / len(values))


def report(rows, args):
    keys = list(rows[0]["a"].keys())
    lines = [f"# Two engine builds on the same paths ({len(rows)} realizations)", "",
             f"N = {args.particles}, w = 3, the paper scene; compress to nu = {args.nu} at "
             f"{args.compression_rate} 1/s and relax; shear at {args.rate} 1/s to eps_dev = "
             f"{args.to}; relax and `probe --moduli --amplitude 1e-6` at the end. Mean ± "
             "standard error over the realizations; z = (b − a) / sqrt(se_a² + se_b²); "
             "spread: the realizations' standard deviation (build a)."
             + (f" Build b's tools ran with `{args.options_b}`." if args.options_b else ""), "",
             "| quantity | a | b | b − a | z | spread |", "|---|---|---|---|---|---|"]
    worst = 0.0
    for key in keys:
        a = [r["a"][key] for r in rows]
        b = [r["b"][key] for r in rows]
        (ma, ea), (mb, eb) = mean_and_error(a), mean_and_error(b)
        combined = math.hypot(ea, eb)
        z = (mb - ma) / combined if combined > 0 else (0.0 if mb == ma else math.inf)
        worst = max(worst, abs(z))
        spread = ea * math.sqrt(len(a))
        lines.append(f"| {key} | {ma:.5g} ± {ea:.2g} | {mb:.5g} ± {eb:.2g} | {mb - ma:.3g} | "
                     f"{z:+.2f} | {spread:.3g} |")
    lines += ["", f"Largest |z|: {worst:.2f} over {len(keys)} quantities."]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bin-a", required=True, help="the reference build's bin folder")
    parser.add_argument("--bin-b", required=True, help="the build compared with it")
    parser.add_argument("--options-b", default="",
                        help="options added to build b's compress, shear, relax and probe, e.g. "
                             "\"--pair-layout cluster\" (one build against itself)")
    parser.add_argument("--realizations", type=int, default=4)
    parser.add_argument("--first-seed", type=int, default=1)
    parser.add_argument("--particles", type=int, default=1000)
    parser.add_argument("--nu", type=float, default=0.70)
    parser.add_argument("--compression-rate", type=float, default=1000.0)
    parser.add_argument("--rate", type=float, default=100.0, help="shear rate, 1/s")
    parser.add_argument("--to", type=float, default=0.1, help="final eps_dev")
    parser.add_argument("--strains", type=float, nargs="+", default=[0.01, 0.05, 0.1])
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    if args.realizations < 2:
        fail("--realizations must be at least 2 (a scatter needs two)")
    if max(args.strains) > args.to:
        fail(f"--strains up to {max(args.strains)} beyond --to {args.to}")
    for folder in (args.bin_a, args.bin_b):
        for tool in ("generate", "compress", "shear", "relax", "probe"):
            if not os.access(os.path.join(folder, tool), os.X_OK):
                fail(f"{folder}: no executable {tool}")
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for k in range(args.realizations):
        seed = args.first_seed + k
        rows.append(one_realization(args, seed, os.path.join(args.out, f"r{seed}")))
        keys = list(rows[0]["a"].keys())
        table = ["realization,build," + ",".join(keys)]
        for j, row in enumerate(rows):
            for build in ("a", "b"):
                table.append(f"{args.first_seed + j},{build}," +
                             ",".join(repr(row[build][key]) for key in keys))
        common.write_text(os.path.join(args.out, "runs.csv"), "\n".join(table) + "\n")
        if len(rows) >= 2:
            common.write_text(os.path.join(args.out, "engine_statistics.md"), report(rows, args))
    print(report(rows, args), end="")


if __name__ == "__main__":
    main()
