#!/usr/bin/env python3
"""Python-side overhead per evaluation: the module's calls against the same C++ library calls
(tests/bench/problem_call_bench.cpp), measured one after the other in this script. A benchmark,
not a test. Run from the repository after building:

    flock /tmp/gaitopt-cpu.lock env PYTHONPATH=build/python /usr/bin/python3 \
        python/bench/overhead.py build/tests/bench/problem_call_bench

The overhead is measured on the 65-d sphere, whose own cost is ~0.1 us, so that what the module
adds (argument conversion, GIL release, the result dict) is not lost in the noise of a
simulation; it is then set against one gait evaluation.
"""

import json
import statistics
import subprocess
import sys
import time

import numpy as np

import gaitopt

REPEATS = 7


def per_call(fn, calls):
    """Median over REPEATS of the mean wall time per call, s."""
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        times.append((time.perf_counter() - start) / calls)
    return statistics.median(times)


def cpp_medians(bench):
    """Median real time per call of each C++ benchmark, s."""
    out = subprocess.run([bench, f"--benchmark_repetitions={REPEATS}",
                          "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
                         capture_output=True, text=True, check=True).stdout
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    return {b["run_name"].split("/")[0]: b["real_time"] * scale[b["time_unit"]]
            for b in json.loads(out)["benchmarks"] if b.get("aggregate_name") == "median"}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: overhead.py build/tests/bench/problem_call_bench")
    cpp = cpp_medians(sys.argv[1])

    gait = gaitopt.GaitProblem()
    sphere = gaitopt.TestProblem("sphere", dim=65)
    x = np.full(65, 0.5)
    x_list = [0.5] * 65
    budget = gaitopt.Budget(sphere, 1 << 62)
    rows = np.full((1000, 65), 0.5)

    py = {
        "gait evaluate(x)": per_call(lambda: gait.evaluate(x), 20),
        "sphere evaluate(ndarray)": per_call(lambda: sphere.evaluate(x), 20000),
        "sphere evaluate(list)": per_call(lambda: sphere.evaluate(x_list), 20000),
        "sphere Budget.evaluate": per_call(lambda: budget.evaluate(x), 20000),
        "sphere Budget.cost": per_call(lambda: budget.cost(x), 20000),
        "sphere evaluate_batch, per row": per_call(lambda: sphere.evaluate_batch(rows), 20) / 1000,
    }
    gait_cpp = cpp["BM_GaitEvaluateManual"]
    baseline = {
        "gait evaluate(x)": gait_cpp,
        "sphere evaluate(ndarray)": cpp["BM_SphereEvaluate65"],
        "sphere evaluate(list)": cpp["BM_SphereEvaluate65"],
        "sphere Budget.evaluate": cpp["BM_SphereBudgetedEvaluate65"],
        "sphere Budget.cost": cpp["BM_SphereBudgetedEvaluate65"],
        "sphere evaluate_batch, per row": cpp["BM_SphereEvaluate65"],
    }
    print(f"medians of {REPEATS} repetitions; one C++ gait evaluation = {gait_cpp * 1e3:.3f} ms")
    print(f"{'call':34} {'module':>12} {'C++':>12} {'overhead':>12} {'of a gait eval':>15}")
    for name, t in py.items():
        over = t - baseline[name]
        print(f"{name:34} {t * 1e6:10.2f}us {baseline[name] * 1e6:10.2f}us {over * 1e6:10.2f}us "
              f"{100 * over / gait_cpp:14.4f}%")


if __name__ == "__main__":
    main()
