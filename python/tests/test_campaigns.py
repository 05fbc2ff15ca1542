"""Campaigns from Python: an external optimizer recorded with record_run beside built-in runs
(summary.csv, stats.csv, gaitopt summarize and plot), and optimize / compare."""

import csv
import json
import os
import random
import subprocess

import numpy as np
import pytest

import gaitopt
from conftest import gaitopt_binary

BUDGET = 60


def cli(*args, check=True):
    return subprocess.run([gaitopt_binary(), *args], capture_output=True, text=True, check=check)


def random_search(budget, seed):
    """A hand-written external optimizer: uniform random points until the budget ends it."""
    rng = random.Random(seed)
    while True:
        budget.cost([rng.random() for _ in range(budget.problem.dimension)])


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("campaign") / "c")
    cli("compare", "--objective", "sphere", "--dim", "5", "--optimizers", "ssga,cmaes",
        "--budget", str(BUDGET), "--seeds", "2", "--out", out)
    return out


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_record_run_writes_the_run_folder_and_the_refresh_reports_it(campaign):
    sphere = gaitopt.TestProblem("sphere", dim=5)
    for seed in (1, 2):
        with gaitopt.record_run(campaign, "randsearch", seed, sphere, BUDGET,
                                options={"sampler": "uniform"}) as run:
            random_search(run, seed)
        assert run.recorded and run.used == BUDGET
        folder = os.path.join(campaign, "runs", "randsearch", str(seed))
        assert run.folder == folder
        for name in ("trace.csv", "best.json", "run.json"):
            assert os.path.exists(os.path.join(folder, name)), name
        record = json.load(open(os.path.join(folder, "run.json")))
        assert record["optimizer"] == "randsearch" and record["seed"] == seed
        assert record["evaluations"] == BUDGET and record["termination"] == "budget_exhausted"
        assert record["options"] == {"sampler": "uniform"}
        trace = read_csv(os.path.join(folder, "trace.csv"))
        assert len(trace) == BUDGET
        # The trace's last best equals the run's best, as for built-in runs.
        assert float(trace[-1]["best_feasible"]) == run.best_feasible["fitness"]
        assert record["best_feasible_value"] == run.best_feasible["fitness"]
    manifest = json.load(open(os.path.join(campaign, "manifest.json")))
    assert manifest["external"] == ["randsearch"]
    assert manifest["config"]["optimizers"] == ["ssga", "cmaes"]

    # Not yet refreshed: summary.csv still has the two built-in optimizers only.
    assert [r["optimizer"] for r in read_csv(os.path.join(campaign, "summary.csv"))] == \
        ["ssga", "cmaes"]
    result = cli("summarize", campaign)
    assert "randsearch" in result.stdout
    summary = {r["optimizer"]: r for r in read_csv(os.path.join(campaign, "summary.csv"))}
    assert set(summary) == {"ssga", "cmaes", "randsearch"}
    assert int(summary["randsearch"]["runs"]) == 2
    pairs = {(r["optimizer_a"], r["optimizer_b"]) for r in read_csv(os.path.join(campaign, "stats.csv"))}
    assert ("ssga", "randsearch") in pairs and ("cmaes", "randsearch") in pairs

    # The library call gives the same records; the external runs come after the built-in ones.
    refreshed = gaitopt.summarize(campaign)
    assert refreshed["optimizers"] == ["ssga", "cmaes", "randsearch"]
    finals = sorted(r["final_best_feasible"] for r in refreshed["runs"]
                    if r["optimizer"] == "randsearch")
    assert len(finals) == 2 and all(np.isfinite(finals))


def test_resume_and_plot_keep_working_with_external_runs(campaign):
    # The same compare command resumes (identity unchanged) and its summary keeps randsearch.
    result = cli("compare", "--objective", "sphere", "--dim", "5", "--optimizers", "ssga,cmaes",
                 "--budget", str(BUDGET), "--seeds", "2", "--out", campaign)
    assert "randsearch" in result.stdout
    summary = [r["optimizer"] for r in read_csv(os.path.join(campaign, "summary.csv"))]
    assert "randsearch" in summary
    # Another configuration is still refused, naming the difference.
    refused = cli("compare", "--objective", "sphere", "--dim", "5", "--optimizers", "ssga,cmaes",
                  "--budget", str(BUDGET + 1), "--seeds", "2", "--out", campaign, check=False)
    assert refused.returncode == 2 and "budget was 60, now 61" in refused.stderr
    plotted = cli("plot", campaign, check=False)
    if plotted.returncode != 0 and "matplotlib" in plotted.stderr:
        pytest.skip("no matplotlib")
    assert plotted.returncode == 0, plotted.stderr
    # The plot data (what the plot script draws) holds every reported optimizer's runs, the
    # external ones included and marked.
    data = gaitopt.plot_data(campaign)
    runs = {o["name"]: o for o in data["optimizers"]}
    assert len(runs["randsearch"]["runs"]) == 2 and len(runs["ssga"]["runs"]) == 2
    assert runs["randsearch"]["external"] and not runs["ssga"]["external"]
    assert gaitopt.folder_kind(campaign) == "campaign"
    assert os.path.getsize(os.path.join(campaign, "convergence.png")) > 0


def test_record_run_refuses_what_would_break_the_campaign(campaign):
    sphere = gaitopt.TestProblem("sphere", dim=5)
    with pytest.raises(ValueError, match="budget 61 differs"):
        gaitopt.record_run(campaign, "other", 1, sphere, BUDGET + 1)
    with pytest.raises(ValueError, match="dimension 6"):
        gaitopt.record_run(campaign, "other", 1, gaitopt.TestProblem("sphere", dim=6), BUDGET)
    with pytest.raises(ValueError, match="built-in optimizers"):
        gaitopt.record_run(campaign, "cmaes", 5, sphere, BUDGET)
    with pytest.raises(ValueError, match="built-in gaitopt optimizer"):
        gaitopt.record_run(campaign, "isres", 5, sphere, BUDGET)
    with pytest.raises(ValueError, match="invalid"):
        gaitopt.record_run(campaign, "a/b", 5, sphere, BUDGET)
    with pytest.raises(ValueError, match="already holds a run record"):
        gaitopt.record_run(campaign, "randsearch", 1, sphere, BUDGET)
    # Another exception inside the block records nothing.
    with pytest.raises(KeyError):
        with gaitopt.record_run(campaign, "broken", 1, sphere, BUDGET) as run:
            run.cost([0.5] * 5)
            raise KeyError("optimizer bug")
    assert not os.path.exists(os.path.join(campaign, "runs", "broken", "1", "run.json"))


def test_optimize_returns_the_records_the_cli_writes(tmp_path):
    sphere = gaitopt.TestProblem("sphere", dim=5)
    out = str(tmp_path / "run")
    result = gaitopt.optimize("cmaes", sphere, 50, 3, out=out)
    cli("optimize", "--optimizer", "cmaes", "--objective", "sphere", "--dim", "5",
        "--budget", "50", "--seed", "3", "--out", str(tmp_path / "cli"))
    assert result["evaluations"] == 50 and result["trace"]["value"].shape == (50,)
    trace = read_csv(os.path.join(out, "trace.csv"))
    cli_trace = read_csv(str(tmp_path / "cli" / "trace.csv"))
    assert [r["value"] for r in trace] == [r["value"] for r in cli_trace]
    assert [float(r["value"]) for r in trace] == list(result["trace"]["value"])
    best = json.load(open(os.path.join(out, "best.json")))
    assert best["x"] == list(result["best_feasible"]["x"])
    assert result["best_feasible"]["fitness"] == result["trace"]["best_feasible"][-1]
    # Without out nothing is written, and the numbers are the same.
    again = gaitopt.optimize("cmaes", sphere, 50, 3)
    assert again["out"] is None
    assert np.array_equal(again["trace"]["value"], result["trace"]["value"])


def test_optimize_passes_options_and_refuses_bad_ones(tmp_path):
    sphere = gaitopt.TestProblem("sphere", dim=5)
    result = gaitopt.optimize("ssga", sphere, 40, 1, out=str(tmp_path / "r"), population=10)
    assert result["evaluations"] == 40
    record = json.load(open(str(tmp_path / "r" / "run.json")))
    assert record["options"]["ssga.population"] == "10"
    with pytest.raises(ValueError, match="nosuch"):
        gaitopt.optimize("ssga", sphere, 40, 1, nosuch=3)
    # The library's words, naming the argument (the CLI says "--budget 0 ...").
    with pytest.raises(ValueError, match="^budget 0 is invalid: expected >= 1$"):
        gaitopt.optimize("ssga", sphere, 0, 1)
    with pytest.raises(ValueError, match="^threads 0 is out of range: expected 1..256$"):
        gaitopt.optimize("ssga", sphere, 40, 1, threads=0)


def test_compare_runs_a_campaign_and_returns_its_records(tmp_path):
    sphere = gaitopt.TestProblem("sphere", dim=5)
    out = str(tmp_path / "c")
    result = gaitopt.compare(["ssga", "cmaes"], sphere, 40, 2, out)
    assert result["runs_executed"] == 4 and not result["resumed"]
    assert sorted((r["optimizer"], r["seed"]) for r in result["runs"]) == \
        [("cmaes", 1), ("cmaes", 2), ("ssga", 1), ("ssga", 2)]
    assert all(r["best_feasible"].shape == (40,) for r in result["runs"])
    assert "ssga" in result["table"]
    # The same campaign from the CLI is a resume: nothing to run, the same summary.
    first = open(os.path.join(out, "summary.csv")).read()
    cli("compare", "--objective", "sphere", "--dim", "5", "--optimizers", "ssga,cmaes",
        "--budget", "40", "--seeds", "2", "--out", out)
    manifest = json.load(open(os.path.join(out, "manifest.json")))
    assert manifest["sessions"][-1]["runs_executed"] == 0
    assert open(os.path.join(out, "summary.csv")).read() == first


def test_compare_extend_adds_optimizers_and_keeps_the_external_runs(tmp_path):
    sphere = gaitopt.TestProblem("sphere", dim=5)
    out = str(tmp_path / "c")
    gaitopt.compare(["ssga"], sphere, 40, 2, out)
    for seed in (1, 2):
        with gaitopt.record_run(out, "randsearch", seed, sphere, 40) as run:
            random_search(run, seed)
    trace = open(os.path.join(out, "runs", "ssga", "1", "trace.csv")).read()
    with pytest.raises(ValueError, match="without cmaes .*extend"):
        gaitopt.compare(["ssga", "cmaes"], sphere, 40, 2, out)
    result = gaitopt.compare(["ssga", "cmaes"], sphere, 40, 2, out, extend=True)
    assert result["resumed"] and result["extended_with"] == ["cmaes"]
    assert result["runs_executed"] == 2  # cmaes' two runs; ssga's are kept
    assert result["optimizers"] == ["ssga", "cmaes", "randsearch"]
    assert open(os.path.join(out, "runs", "ssga", "1", "trace.csv")).read() == trace
    pairs = {(r["optimizer_a"], r["optimizer_b"]) for r in read_csv(os.path.join(out, "stats.csv"))}
    assert ("cmaes", "randsearch") in pairs


def test_summarize_control_tests_one_optimizer_against_each_other(tmp_path):
    sphere = gaitopt.TestProblem("sphere", dim=3)
    out = str(tmp_path / "c")
    gaitopt.compare(["random", "cmaes", "xnes"], sphere, 40, 3, out)
    with pytest.raises(ValueError, match="control 'nope' has no runs"):
        gaitopt.summarize(out, control="nope")
    result = gaitopt.summarize(out, control="cmaes")
    assert [c["optimizer"] for c in result["control"]] == ["random", "xnes"]
    rows = read_csv(os.path.join(out, "stats_vs_cmaes.csv"))
    assert [(r["optimizer_a"], r["optimizer_b"]) for r in rows] == [("cmaes", "random"),
                                                                    ("cmaes", "xnes")]
    for c, r in zip(result["control"], rows):
        assert c["p_holm"] == pytest.approx(float(r["p_holm"]), rel=1e-12)
    assert "Holm over 2 pairs" in result["control_table"]
    assert "control" not in gaitopt.summarize(out)


def test_compare_against_a_reference_field_runs_only_the_new_optimizer(tmp_path):
    sphere = gaitopt.TestProblem('sphere', dim=3)
    field = str(tmp_path / "field")
    gaitopt.compare(['cmaes', 'random'], sphere, 30, 2, field, threads=2)
    archive = str(tmp_path / "field.json")
    cli("reference", "archive", field, "--name", "tiny", "--out", archive)
    mine = str(tmp_path / "mine")
    c = gaitopt.compare(['xnes'], sphere, 30, 2, mine, threads=2, reference=archive)
    assert c['runs_executed'] == 2
    assert sorted({r['optimizer'] for r in c['runs']}) == ['cmaes', 'random', 'xnes']
    alone = gaitopt.compare(['xnes'], sphere, 30, 2, str(tmp_path / "alone"), threads=2)
    mine_xnes = {r['seed']: list(r['best_feasible']) for r in c['runs'] if r['optimizer'] == 'xnes'}
    assert mine_xnes == {r['seed']: list(r['best_feasible']) for r in alone['runs']}
    # Another budget than the field's is refused, naming it.
    with pytest.raises(ValueError, match="budget 40 differs from reference 'tiny'"):
        gaitopt.compare(['xnes'], sphere, 40, 2, str(tmp_path / "other"), reference=archive)
    assert not os.path.exists(tmp_path / "other")
