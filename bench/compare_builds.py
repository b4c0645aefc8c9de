#!/usr/bin/env python3
"""BM_PaperShear of several bench_engine binaries (two builds of the engine, say), alternated.

Usage: bench/compare_builds.py ROUNDS BINARY...

Each round runs every binary on 1 and then 2 threads, one process each, so that the builds see
the same machine state as nearly as a shared machine allows. Prints, per binary and thread count,
the best and the median particle-steps per second over the rounds and every value, then the
ratio of 2 threads to 1. The best is the least disturbed run; on a busy machine about one in four
two-thread runs comes out ~30 % slow (docs/performance.md), so compare bests, and medians only
where the rounds agree.
"""
import json
import os
import statistics
import subprocess
import sys


def particle_steps_per_second(binary, threads):
    environment = dict(os.environ, OMP_NUM_THREADS=str(threads))
    result = subprocess.run(
        [binary, f"--benchmark_filter=BM_PaperShear/{threads}/", "--benchmark_format=json"],
        capture_output=True, text=True, env=environment, check=True)
    return json.loads(result.stdout)["benchmarks"][0]["particle_steps_per_s"]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    rounds, binaries = int(sys.argv[1]), sys.argv[2:]
    rates = {}
    for round_number in range(1, rounds + 1):
        for binary in binaries:
            for threads in (1, 2):
                rate = particle_steps_per_second(binary, threads)
                rates.setdefault((binary, threads), []).append(rate)
                print(f"round {round_number}: {binary} on {threads}: {rate:.4g}", file=sys.stderr)
    for (binary, threads), values in rates.items():
        print(f"{binary} threads {threads}: best {max(values):.4g} "
              f"median {statistics.median(values):.4g} all "
              + " ".join(f"{value:.3g}" for value in values))
    for binary in binaries:
        one, two = rates[(binary, 1)], rates[(binary, 2)]
        print(f"{binary} 2 over 1: best {max(two) / max(one):.2f} "
              f"median {statistics.median(two) / statistics.median(one):.2f}")


if __name__ == "__main__":
    main()
