#!/usr/bin/python3
"""MPI throughput model checked against measurements with the `sleep` test objective.

    /usr/bin/python3 tests/bench/mpi_scaling.py build/gaitopt [--ranks 4] [--seeds 8]

Each evaluation of `--objective sleep` sleeps 20 ms (objective/test_functions.hpp) and uses
almost no CPU, so 1 to 4 ranks oversubscribed on any machine show the scheduling alone. Measured:
t1, the wall time per evaluation of one rank with one thread (20 ms plus gaitopt's own
per-evaluation cost), and s, the CPU time per evaluation of the whole job at the largest rank
count (every rank's messaging, encoding and bookkeeping: an upper bound of rank 0's service time,
since the workers sleep), from the difference of a campaign of budget 100 and one of 300 per run,
so that start-up (mpirun, MPI_Init, building the problem) cancels. The model for R ranks x T threads:

    X(R) = min(R T / t1,  1 / s,  C / t1)

the workers' rate, the rate at which rank 0 can serve points, and the campaign's concurrency
C = runs in flight x batch size (a campaign keeps one run per worker in flight: a steady-state
GA's batch of 10 or CMA-ES's 16 per run, so C >= R T while there are more runs than workers).
Prints the measured and predicted evaluations/s for 1..R ranks and the predictions to 1,024.
"""
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time

SLEEP_S = 0.02


def run(gaitopt, ranks, seeds, budget, work):
    out = os.path.join(work, f"r{ranks}")
    shutil.rmtree(out, ignore_errors=True)
    cmd = [gaitopt, "compare", "--objective", "sleep", "--dim", "4", "--optimizers", "random",
           "--set", "random.batch=4", "--budget", str(budget), "--seeds", str(seeds),
           "--threads", "1", "--out", out, "--quiet"]
    if ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n", str(ranks)] + cmd
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    with open(os.path.join(out, "manifest.json")) as f:
        session = json.load(f)["sessions"][-1]
    evals = session["evaluations"]
    return session["evaluations_per_s"], cpu / evals, wall


def main():
    args = sys.argv[1:]
    if not args:
        sys.exit(__doc__)
    gaitopt = args[0]
    max_ranks = int(args[args.index("--ranks") + 1]) if "--ranks" in args else 4
    seeds = int(args[args.index("--seeds") + 1]) if "--seeds" in args else 8
    budget = 100
    with tempfile.TemporaryDirectory() as work:
        measured = {}
        for ranks in range(1, max_ranks + 1):
            measured[ranks] = run(gaitopt, ranks, seeds, budget, work)
        long_rate, long_cpu, _ = run(gaitopt, max_ranks, seeds, 3 * budget, work)
    t1 = 1 / measured[1][0]
    evals_short, evals_long = seeds * budget, seeds * 3 * budget
    s = (long_cpu * evals_long - measured[max_ranks][1] * evals_short) / (evals_long - evals_short)
    concurrency = seeds * 4  # runs in flight (at most the seeds) x random.batch

    def predict(r):
        return min(r / t1, 1 / s, concurrency / t1)

    print(f"t1 = {1e3 * t1:.2f} ms per evaluation (sleep {1e3 * SLEEP_S:.0f} ms + "
          f"{1e3 * (t1 - SLEEP_S):.2f} ms), s = {1e6 * s:.0f} us CPU per evaluation "
          f"(all ranks, at {max_ranks} ranks), concurrency C = {concurrency}")
    print("| ranks | measured evals/s | predicted evals/s | measured / predicted |")
    print("|---|---|---|---|")
    for r in range(1, max_ranks + 1):
        print(f"| {r} | {measured[r][0]:.1f} | {predict(r):.1f} | {measured[r][0] / predict(r):.2f} |")
    for r in (8, 16, 64, 256, 1024):
        print(f"| {r} | — | {predict(r):.0f} | — |")
    print(f"service limit 1/s = {1 / s:.0f} evals/s: with 25 ms gait evaluations rank 0 feeds "
          f"about {0.025 / s:.0f} workers")


if __name__ == "__main__":
    main()
