#!/usr/bin/python3
"""The suite's aggregated ECDF (suite_ecdf.csv) against a recomputation from the written traces.

Independent of the C++ aggregation: it builds two small fields through the CLI (sphere and
rastrigin, archived with `gaitopt reference archive`), places two optimizers on both with
`gaitopt suite --suite FILE`, and then recomputes, from each problem's runs/<optimizer>/<seed>/
trace.csv and the targets, budget and sense suite.json and the manifests state, the fraction of
(problem, target, run) triples whose best feasible value reached the target by each budget
fraction. The two must agree to the last bit of the written numbers, triple counts included.

Usage: suite_ecdf_test.py GAITOPT SCRATCH
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys


def run(*args):
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("failed (%d): %s\n%s%s" % (done.returncode, " ".join(args), done.stdout,
                                             done.stderr))
    return done.stdout


def fractions():
    # The suite's 51 budget fractions: 10^-3 to 1, log-spaced (the last exactly 1).
    f = [10.0 ** (-3.0 + 3.0 * i / 50.0) for i in range(51)]
    f[-1] = 1.0
    return f


def first_hit(run_dir, target, maximize):
    """The first evaluation whose best feasible value reaches target; 0 for never. A run made
    here has its trace.csv; an archived field run its best_so_far.csv (the improvements only)."""
    trace = os.path.join(run_dir, "trace.csv")
    if not os.path.exists(trace):
        trace = os.path.join(run_dir, "best_so_far.csv")
    with open(trace, newline="") as handle:
        for row in csv.DictReader(handle):
            text = row["best_feasible"]
            if text in ("", "nan"):
                continue
            value = float(text)
            if (value >= target) if maximize else (value <= target):
                return int(row["evaluation"])
    return 0


def main():
    gaitopt, scratch = sys.argv[1], sys.argv[2]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    fields = [("sphere", "fa", 40, "1,0.1"), ("rastrigin", "fb", 60, "8,4")]
    problems = []
    for objective, name, budget, targets in fields:
        folder = os.path.join(scratch, name)
        run(gaitopt, "compare", "--objective", objective, "--dim", "4", "--optimizers",
            "cmaes,random", "--budget", str(budget), "--seeds", "3", "--targets", targets,
            "--threads", "2", "--quiet", "--out", folder)
        run(gaitopt, "reference", "archive", folder, "--name", name, "--out", folder + ".json")
        problems.append({"name": objective, "reference": name + ".json", "reason": "test"})
    suite_file = os.path.join(scratch, "tiny.json")
    with open(suite_file, "w") as handle:
        json.dump({"format": "gaitopt-suite-1", "name": "tiny", "problems": problems}, handle)
    out = os.path.join(scratch, "suite")
    run(gaitopt, "suite", "--suite", suite_file, "--optimizers", "xnes,nlopt.LN_NEWUOA_BOUND",
        "--threads", "2", "--quiet", "--out", out)

    record = json.load(open(os.path.join(out, "suite.json")))
    written = {}
    with open(os.path.join(out, "suite_ecdf.csv"), newline="") as handle:
        for row in csv.DictReader(handle):
            written.setdefault(row["optimizer"], []).append(row)
    expected_optimizers = {"cmaes", "random", "xnes", "nlopt.LN_NEWUOA_BOUND"}
    assert set(written) == expected_optimizers, sorted(written)
    checked = 0
    for optimizer, rows in written.items():
        reached = [0] * 51
        triples = 0
        for problem in record["problems"]:
            folder = os.path.join(out, problem["folder"])
            manifest = json.load(open(os.path.join(folder, "manifest.json")))
            maximize = manifest["sense"] == "maximize"
            budget = problem["budget"]
            targets = [float(t) for t in problem["targets"]]
            at = [max(1, math.ceil(f * budget)) for f in fractions()]
            seeds_dir = os.path.join(folder, "runs", optimizer)
            seeds = sorted(os.listdir(seeds_dir), key=int)
            assert len(seeds) == problem["seeds"], (optimizer, problem["name"], seeds)
            for seed in seeds:
                for target in targets:
                    hit = first_hit(os.path.join(seeds_dir, seed), target, maximize)
                    triples += 1
                    for i, limit in enumerate(at):
                        reached[i] += 1 if 0 < hit <= limit else 0
        assert triples == 2 * 3 * 2, triples  # 2 problems x 3 seeds x 2 targets
        assert len(rows) == 51, len(rows)
        for i, row in enumerate(rows):
            assert float(row["fraction"]) == fractions()[i], (row, fractions()[i])
            assert int(row["triples"]) == triples, (optimizer, row)
            mine = reached[i] / triples
            assert float(row["ecdf"]) == mine, (optimizer, row, mine)
            checked += 1
    # Not a vacuous agreement: some triples are reached and some are not along the way.
    finals = [float(rows[-1]["ecdf"]) for rows in written.values()]
    firsts = [float(rows[0]["ecdf"]) for rows in written.values()]
    assert max(finals) > 0 and min(firsts) < 1, (finals, firsts)
    print("suite_ecdf.csv: %d values of %d optimizers agree with the traces" %
          (checked, len(written)))


if __name__ == "__main__":
    main()
