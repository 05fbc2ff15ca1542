"""A Python function as an optimizer of a campaign: compare([("mine", f), "xnes"], ...) runs f
over every seed as a built-in runs, with the same records, resume, threads and reports, and
against a reference field."""

import json
import os
import subprocess

import numpy as np
import pytest

import gaitopt
from conftest import gaitopt_binary

SPHERE = gaitopt.TestProblem('sphere', dim=3)
BUDGET = 30


def batch_search(budget, seed):
    """Random search in batches of 8 (the last batch is cut to what is left)."""
    rng = np.random.default_rng(seed)
    while budget.remaining:
        budget.evaluate_batch(rng.random((8, budget.problem.dimension)))


def one_by_one(budget, seed):
    """Random search point by point until the budget ends it (BudgetExhausted escapes)."""
    rng = np.random.default_rng(seed)
    while True:
        budget.cost(rng.random(budget.problem.dimension))


def trace_texts(out, optimizers=None):
    """Every run's (or those of `optimizers`) trace.csv and best.json, by run folder."""
    texts = {}
    for optimizer in optimizers or sorted(os.listdir(os.path.join(out, "runs"))):
        for seed in sorted(os.listdir(os.path.join(out, "runs", optimizer))):
            folder = os.path.join(out, "runs", optimizer, seed)
            for name in ("trace.csv", "best.json"):
                with open(os.path.join(folder, name)) as f:
                    texts[(optimizer, seed, name)] = f.read()
    return texts


def test_a_function_runs_every_seed_under_the_exact_budget_as_a_built_in_does(tmp_path):
    out = str(tmp_path / "c")
    c = gaitopt.compare([("mine", batch_search), "cmaes", ("byone", one_by_one)], SPHERE,
                        BUDGET, 3, out, threads=2)
    assert c['runs_executed'] == 9
    assert sorted(c['optimizers']) == ['byone', 'cmaes', 'mine']
    mine = [r for r in c['runs'] if r['optimizer'] == 'mine']
    assert [(r['seed'], r['evaluations'], r['termination']) for r in mine] == \
        [(s, BUDGET, 'budget_exhausted') for s in (1, 2, 3)]
    # Each seed is f's own draw: the first batch of seed 1 is rng(1)'s first 8 points.
    with open(os.path.join(out, "runs", "mine", "1", "trace.csv")) as f:
        rows = f.read().splitlines()
    assert len(rows) == BUDGET + 1
    first = np.random.default_rng(1).random((8, 3))
    expected = SPHERE.evaluate(first[0])['fitness']
    assert float(rows[1].split(",")[1]) == pytest.approx(expected, rel=1e-12)
    with open(os.path.join(out, "manifest.json")) as f:
        manifest = json.load(f)
    assert manifest['config']['optimizer_options']['mine'] == \
        {'mine.function': 'test_callables.batch_search'}
    # The same numbers on one thread, and the report ranks the function among the built-ins.
    one = gaitopt.compare([("mine", batch_search), "cmaes", ("byone", one_by_one)], SPHERE,
                          BUDGET, 3, str(tmp_path / "one"), threads=1)
    assert trace_texts(str(tmp_path / "one")) == trace_texts(out)
    assert "mine" in c['table'] and "byone" in c['table']


def test_a_function_that_fails_on_one_seed_is_resumed_with_identical_records(tmp_path):
    out = str(tmp_path / "c")
    calls = []

    def flaky(budget, seed):
        calls.append(seed)
        if seed == 2 and calls.count(2) == 1:
            budget.evaluate_batch(np.full((4, 3), 0.5))
            raise ValueError("a failure in the middle of seed 2")
        batch_search(budget, seed)

    with pytest.raises(RuntimeError, match=r"optimizer 'mine' \(.*flaky\) raised ValueError: "
                                           r"a failure in the middle of seed 2"):
        gaitopt.compare([("mine", flaky), "cmaes"], SPHERE, BUDGET, 3, out)
    with open(os.path.join(out, "manifest.json")) as f:
        assert json.load(f)['status'] != "complete"
    resumed = gaitopt.compare([("mine", flaky), "cmaes"], SPHERE, BUDGET, 3, out)
    assert resumed['resumed'] and 0 < resumed['runs_executed'] < 6
    straight = str(tmp_path / "straight")

    def flaky(budget, seed):  # the same function name and module: the records name it
        batch_search(budget, seed)

    gaitopt.compare([("mine", flaky), "cmaes"], SPHERE, BUDGET, 3, straight)
    assert trace_texts(out) == trace_texts(straight)


def test_ctrl_c_in_a_function_campaign_leaves_it_resumable_with_identical_records(tmp_path):
    out = str(tmp_path / "c")
    script = (
        "import sys, time, numpy as np, gaitopt\n"
        "def slow(budget, seed):\n"
        "    rng = np.random.default_rng(seed)\n"
        "    while budget.remaining:\n"
        "        budget.evaluate_batch(rng.random((4, 3)))\n"
        "        time.sleep(0.02)\n"
        "sphere = gaitopt.TestProblem('sphere', dim=3)\n"
        "c = gaitopt.compare([('slow', slow), 'cmaes'], sphere, 40, 4, sys.argv[1])\n"
        "print(c['resumed'], c['runs_executed'])\n")
    import signal
    import time
    env = dict(os.environ)
    child = subprocess.Popen(["/usr/bin/python3", "-c", script, out], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not os.path.exists(os.path.join(out, "runs", "slow", "1", "run.json")):
        assert time.monotonic() < deadline, "the first run never finished"
        time.sleep(0.05)
    child.send_signal(signal.SIGINT)
    _, stderr = child.communicate(timeout=60)
    assert child.returncode != 0 and "KeyboardInterrupt" in stderr, stderr
    with open(os.path.join(out, "manifest.json")) as f:
        assert json.load(f)['status'] == "interrupted"
    again = subprocess.run(["/usr/bin/python3", "-c", script, out], env=env, capture_output=True,
                           text=True, check=True)
    resumed, executed = again.stdout.split()
    assert resumed == "True" and 0 < int(executed) < 8
    straight = str(tmp_path / "straight")
    subprocess.run(["/usr/bin/python3", "-c", script, straight], env=env, check=True,
                   capture_output=True)
    assert trace_texts(out) == trace_texts(straight)


def test_a_function_joins_a_reference_field_and_runs_only_itself(tmp_path):
    field = str(tmp_path / "field")
    gaitopt.compare(['cmaes', 'random'], SPHERE, BUDGET, 3, field, threads=2)
    archive = str(tmp_path / "field.json")
    subprocess.run([gaitopt_binary(), "reference", "archive", field, "--name", "tiny", "--out",
                    archive], check=True, capture_output=True)
    mine = str(tmp_path / "mine")
    c = gaitopt.compare([("mine", batch_search)], SPHERE, BUDGET, 3, mine, threads=2,
                        reference=archive)
    assert c['runs_executed'] == 3
    assert sorted({r['optimizer'] for r in c['runs']}) == ['cmaes', 'mine', 'random']
    alone = gaitopt.compare([("mine", batch_search)], SPHERE, BUDGET, 3, str(tmp_path / "alone"))
    assert trace_texts(str(tmp_path / "alone")) == trace_texts(mine, ['mine'])
    # The archived runs are there as run folders (run.json and the best-so-far trace).
    assert sorted(os.listdir(os.path.join(mine, "runs", "cmaes", "1"))) == \
        ['best.json', 'best_so_far.csv', 'run.json']


def test_bad_items_and_bad_functions_are_refused_naming_them(tmp_path):
    with pytest.raises(TypeError, match=r"optimizers item 3: expected a name \(str\) or a "
                                        r"\(name, f\) pair"):
        gaitopt.compare([3], SPHERE, BUDGET, 1, str(tmp_path / "a"))
    with pytest.raises(TypeError, match="optimizer 'mine2': 5 is not callable"):
        gaitopt.compare([("mine2", 5)], SPHERE, BUDGET, 1, str(tmp_path / "b"))
    with pytest.raises(ValueError, match="optimizer name 'cmaes' is taken"):
        gaitopt.compare([("cmaes", batch_search)], SPHERE, BUDGET, 1, str(tmp_path / "c"))
    assert not any(os.path.exists(tmp_path / d) for d in "abc")
    kept = []

    def keeps(budget, seed):
        kept.append(budget)
        budget.cost([0.5, 0.5, 0.5])

    c = gaitopt.compare([("early", keeps)], SPHERE, BUDGET, 1, str(tmp_path / "d"))
    assert c['runs'][0]['evaluations'] == 1 and c['runs'][0]['termination'] == 'stalled'
    with pytest.raises(RuntimeError, match="belonged to the run of early seed 1, which has "
                                           "ended"):
        kept[0].cost([0.5, 0.5, 0.5])
