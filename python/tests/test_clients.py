"""Real clients through Budget: scipy's differential_evolution and DEAP's eaSimple on the gait,
stopped by the budget at exactly the budget."""

import random

import numpy as np
import pytest
from deap import algorithms, base, creator, tools
from scipy.optimize import differential_evolution

import gaitopt

BUDGET = 40


@pytest.fixture(scope="module")
def gait():
    return gaitopt.GaitProblem()


def test_scipy_differential_evolution_stops_at_exactly_the_budget(gait):
    budget = gaitopt.Budget(gait, BUDGET)
    lower, upper = gait.bounds
    with pytest.raises(gaitopt.BudgetExhausted):
        # popsize 2 x 65 = 130 > BUDGET: the budget ends it during the first generation.
        differential_evolution(budget.cost, list(zip(lower, upper)), popsize=2, maxiter=50,
                               seed=1, polish=False)
    assert budget.used == BUDGET and budget.remaining == 0
    best = budget.best
    assert best is not None and best["x"].shape == (65,)
    assert gait.evaluate(best["x"])["penalized"] == best["penalized"]


def test_deap_easimple_stops_at_exactly_the_budget(gait):
    budget = gaitopt.Budget(gait, BUDGET)
    if not hasattr(creator, "GaitFitness"):
        creator.create("GaitFitness", base.Fitness, weights=(1.0,))
        creator.create("GaitIndividual", list, fitness=creator.GaitFitness)
    random.seed(1)
    toolbox = base.Toolbox()
    toolbox.register("gene", random.uniform, 0.0, 1.0)
    toolbox.register("individual", tools.initRepeat, creator.GaitIndividual, toolbox.gene,
                     gait.dimension)
    toolbox.register("population", tools.initRepeat, list, toolbox.individual)
    toolbox.register("evaluate", lambda ind: (budget.evaluate(ind)["penalized"],))
    toolbox.register("mate", tools.cxSimulatedBinaryBounded, eta=20.0, low=0.0, up=1.0)
    toolbox.register("mutate", tools.mutPolynomialBounded, eta=20.0, low=0.0, up=1.0,
                     indpb=1.0 / gait.dimension)
    toolbox.register("select", tools.selTournament, tournsize=3)
    population = toolbox.population(n=12)
    with pytest.raises(gaitopt.BudgetExhausted):
        algorithms.eaSimple(population, toolbox, cxpb=0.9, mutpb=0.2, ngen=100, verbose=False)
    assert budget.used == BUDGET
    assert budget.best["penalized"] >= max(ind.fitness.values[0]
                                           for ind in population if ind.fitness.valid)
