#!/usr/bin/python3
"""How well can a global surrogate rank an evolution strategy's samples on the gait?

Model-based optimizers (lq-CMA-ES, Hansen GECCO 2019; TuRBO, Eriksson et al. NeurIPS 2019) save
evaluations only where a model fitted to the evaluated points orders new points correctly.
lq-CMA-ES accepts its model when Kendall's tau between the model's and the true values is at
least 0.85. This measures that tau where xnes samples at the paper's budget: points
N(centre, sigma^2 I) clipped into the box (xnes's clamp, sigma0 0.3, from the manual gait),
for the models of lq-CMA-ES (linear, then linear plus a diagonal quadratic; least squares on
the values' ranks, as the penalized gait values span 100 for an infeasible walk), trained on
`train` points and scored on `test` fresh ones. The same for test functions of the same
dimension, where the models are expected to rank well, is the control.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/surrogate_fidelity.py [--reps 3]
"""

import argparse
import sys

import numpy as np
from scipy.stats import kendalltau, rankdata

import gaitopt


def features(x, kind):
    one = np.ones((len(x), 1))
    return np.hstack([one, x]) if kind == "linear" else np.hstack([one, x, x * x])


def sample(problem, centre, sigma, count, seed, threads):
    """count points N(centre, sigma^2 I) clipped into the box and their values (larger better)."""
    rng = np.random.default_rng(seed)
    x = np.clip(centre + sigma * rng.standard_normal((count, len(centre))), 0.0, 1.0)
    values = np.asarray(problem.evaluate_batch(x, threads=threads)["penalized"], float)
    return x, -values if problem.sense == "minimize" else values


def held_out_tau(x, values, train, kind):
    f = features(x, kind)
    target = rankdata(values[:train]) / train
    coef, *_ = np.linalg.lstsq(f[:train], target, rcond=None)
    return kendalltau(f[train:] @ coef, values[train:])[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--reps", type=int, default=3, help="independent samples per cell")
    parser.add_argument("--sigma", type=float, default=0.3)
    parser.add_argument("--test", type=int, default=100, help="held-out points")
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    gait = gaitopt.GaitProblem()
    n = gait.dimension
    problems = [("gait", gait, np.asarray(gait.manual_genome, float))]
    for name in ("sphere", "rosenbrock", "rastrigin"):
        problems.append((name, gaitopt.TestProblem(name, dim=n), np.full(n, 0.5)))
    print(f"Kendall tau on {args.test} held-out points, samples N(centre, {args.sigma}^2 I) "
          f"clipped, n = {n}; median (min..max) of {args.reps} samples")
    print(f"{'problem':<11}{'model':<12}" + "".join(f"{t:>20}" for t in (100, 200, 400)))
    for name, problem, centre in problems:
        # One sample per (train, rep), shared by both models.
        samples = {(train, rep): sample(problem, centre, args.sigma, train + args.test,
                                        1000 * rep + train, args.threads)
                   for train in (100, 200, 400) for rep in range(args.reps)}
        for kind in ("linear", "diagonal"):
            cells = []
            for train in (100, 200, 400):
                if kind == "diagonal" and train < 2 * n + 1:
                    cells.append(f"{'-':>20}")
                    continue
                taus = [held_out_tau(*samples[(train, rep)], train, kind)
                        for rep in range(args.reps)]
                cells.append(f"{np.median(taus):>8.2f} ({min(taus):.2f}..{max(taus):.2f})")
            print(f"{name:<11}{kind:<12}" + "".join(cells), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
