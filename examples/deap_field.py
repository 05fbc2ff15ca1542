#!/usr/bin/python3
"""Records DEAP's eaSimple GA into a gaitopt campaign with gaitopt.record_run.

    PYTHONPATH=build/python /usr/bin/python3 examples/deap_field.py CAMPAIGN BUDGET SEEDS

runs seeds 1..SEEDS as the external optimizer "deap_ga" on the default gait problem (the
campaign's: run `gaitopt compare` on CAMPAIGN first), each under exactly BUDGET evaluations,
then `gaitopt summarize CAMPAIGN` ranks it with the built-in runs. The settings are the README's
(population 50, SBX eta 20 with p 0.9, polynomial mutation eta 20 per gene 1/65 with p 0.2,
tournament of 3). A seed already recorded is skipped, so the script resumes.
"""
import os
import random
import sys

import gaitopt
from deap import algorithms, base, creator, tools


def main(campaign, budget, seeds):
    gait = gaitopt.GaitProblem()
    creator.create("FitnessMax", base.Fitness, weights=(1.0,))
    creator.create("Individual", list, fitness=creator.FitnessMax)
    for seed in range(1, seeds + 1):
        if os.path.exists(os.path.join(campaign, "runs", "deap_ga", str(seed), "run.json")):
            continue
        options = {"pop": 50, "cxpb": 0.9, "mutpb": 0.2, "eta": 20}
        with gaitopt.record_run(campaign, "deap_ga", seed, gait, budget, options=options) as run:
            random.seed(seed)
            tb = base.Toolbox()
            tb.register("individual", tools.initRepeat, creator.Individual, random.random,
                        gait.dimension)
            tb.register("population", tools.initRepeat, list, tb.individual)
            tb.register("evaluate", lambda ind: (run.evaluate(ind)["penalized"],))
            tb.register("mate", tools.cxSimulatedBinaryBounded, eta=20.0, low=0.0, up=1.0)
            tb.register("mutate", tools.mutPolynomialBounded, eta=20.0, low=0.0, up=1.0,
                        indpb=1 / gait.dimension)
            tb.register("select", tools.selTournament, tournsize=3)
            algorithms.eaSimple(tb.population(n=50), tb, cxpb=0.9, mutpb=0.2, ngen=10**6,
                                verbose=False)
        print(f"deap_ga seed {seed}: recorded", file=sys.stderr)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: deap_field.py CAMPAIGN BUDGET SEEDS")
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]))
