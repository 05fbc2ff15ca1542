"""The module's conversions against the CLI and the C++ contracts: bit-identical evaluations,
thread-count independence, the budget, settings, decoding and bad input."""

import json
import re
import subprocess
import sys

import numpy as np
import pytest

import gaitopt
from conftest import assert_matches_cli, cli_evaluate, gaitopt_binary, same_bits

# QuickStep draws from ODE's dRand (the thread-local replacement); at dt = 6.25 ms it is unstable.
QUICKSTEP = {"sim.solver": "quickstep", "sim.dt": 0.003125}


@pytest.fixture(scope="module")
def gait():
    return gaitopt.GaitProblem()


@pytest.fixture(scope="module")
def quickstep_gait():
    return gaitopt.GaitProblem(**QUICKSTEP)


def random_genomes(k, seed=1, low=0.2, high=0.8):
    return np.random.default_rng(seed).uniform(low, high, size=(k, 65))


def test_gait_problem_describes_the_black_box(gait):
    assert gait.name == "gait"
    assert gait.dimension == 65
    assert gait.sense == "maximize"
    lower, upper = gait.bounds
    assert lower.shape == (65,) and upper.shape == (65,)
    assert (lower == 0).all() and (upper == 1).all()
    assert gait.constraint_names == ["violation_m"]
    assert gait.metric_names == ["f_d", "f_s", "distance_m", "sway_m", "min_height_m", "ks", "kd"]


def test_manual_genome_evaluates_to_the_manual_fitness_of_0_2(gait):
    assert (gait.manual_genome == 0.5).all()
    e = gait.evaluate(gait.manual_genome)
    assert abs(e["fitness"] - 0.2) < 1e-12
    assert e["feasible"] is True
    assert e["ks"] == 10.0 and e["kd"] == 0.8


@pytest.mark.parametrize("which", ["manual", "paper", "random"])
def test_evaluate_equals_cli_json_bit_for_bit(gait, which):
    x = {
        "manual": gait.manual_genome,
        "paper": gait.paper_optimized_genome,
        "random": random_genomes(1, seed=7)[0],
    }[which]
    assert_matches_cli(gait.evaluate(x), cli_evaluate(x))


def flipping_genome():
    # Under objective.angle_range = 2 rad this genome flips the robot.
    return np.random.default_rng(1).uniform(0, 1, 65)


def test_infeasible_evaluation_equals_cli_bit_for_bit_with_its_reason():
    wide = gaitopt.GaitProblem(objective_angle_range=2.0)
    answer = wide.evaluate(flipping_genome())
    assert answer["feasible"] is False and answer["infeasible_reason"].startswith("flipped")
    assert answer["penalized"] < answer["fitness"]
    assert_matches_cli(answer, cli_evaluate(flipping_genome(), [("objective.angle_range", 2.0)]))


def test_evaluate_equals_cli_bit_for_bit_under_quickstep_on_two_threads(quickstep_gait):
    xs = random_genomes(4, seed=3)
    settings = list(QUICKSTEP.items())
    for x in xs:
        assert_matches_cli(quickstep_gait.evaluate(x), cli_evaluate(x, settings, ["--threads", "2"]))


def test_evaluate_batch_on_two_threads_equals_serial_and_single_evaluations(quickstep_gait):
    xs = random_genomes(6, seed=5)
    serial = quickstep_gait.evaluate_batch(xs, threads=1)
    parallel = quickstep_gait.evaluate_batch(xs, threads=2)
    assert set(serial) == set(parallel)
    for key in serial:
        assert serial[key].shape == (6,)
        assert serial[key].tobytes() == parallel[key].tobytes() or (
            serial[key].dtype.kind == "U" and list(serial[key]) == list(parallel[key])), key
    for i, x in enumerate(xs):
        one = quickstep_gait.evaluate(x)
        for key in quickstep_gait.field_names:
            assert same_bits(one[key], serial[key][i].item()), key


def test_evaluate_batch_gives_numpy_arrays_per_field():
    wide = gaitopt.GaitProblem(objective_angle_range=2.0)
    columns = wide.evaluate_batch(np.vstack([wide.manual_genome, flipping_genome()]))
    assert columns["fitness"].dtype == np.float64
    assert columns["feasible"].dtype == np.bool_
    assert list(columns["feasible"]) == [True, False]
    assert columns["infeasible_reason"][0] == "" and columns["infeasible_reason"][1] != ""


def test_bad_points_are_refused_naming_the_value(gait):
    with pytest.raises(ValueError, match="64 values: expected 65"):
        gait.evaluate(np.full(64, 0.5))
    bad = np.full(65, 0.5)
    bad[3] = 1.5
    with pytest.raises(ValueError, match=r"x\[3\] = 1.5 is invalid"):
        gait.evaluate(bad)
    bad[3] = np.nan
    with pytest.raises(ValueError, match=r"x\[3\] = nan"):
        gait.evaluate(bad)
    with pytest.raises(ValueError, match=r"row 1: x\[3\]"):
        gait.evaluate_batch(np.vstack([np.full(65, 0.5), bad]))
    with pytest.raises(ValueError, match="threads 0 is out of range: expected 1..256"):
        gait.evaluate_batch(np.full((1, 65), 0.5), threads=0)


def test_settings_take_every_key_dotted_or_underscored():
    dotted = gaitopt.GaitProblem(**{"sim.friction": 0.8, "objective.angle_range": 0.2})
    underscored = gaitopt.GaitProblem(sim_friction=0.8, objective_angle_range=0.2)
    assert dotted.settings["sim.friction"] == "0.8"
    assert dotted.settings == underscored.settings
    x = random_genomes(1, seed=11)[0]
    assert dotted.evaluate(x) == underscored.evaluate(x)
    cli = cli_evaluate(x, [("sim.friction", 0.8), ("objective.angle_range", 0.2)])
    assert_matches_cli(dotted.evaluate(x), cli)
    assert len(gaitopt.GaitProblem().settings) > 40


def test_bad_settings_are_refused_naming_them():
    with pytest.raises(ValueError, match="sim.frobnicate"):
        gaitopt.GaitProblem(sim_frobnicate=1)
    with pytest.raises(ValueError, match="friction = '-1'"):
        gaitopt.GaitProblem(**{"sim.friction": -1})
    with pytest.raises(ValueError, match="'abc'"):
        gaitopt.GaitProblem(**{"sim.dt": "abc"})


def test_decode_gives_the_16_by_9_table_and_gains_of_the_cli(gait):
    x = random_genomes(1, seed=13)[0]
    d = gait.decode(x)
    assert d["angles"].shape == (16, 9)
    cli = cli_evaluate(x, extra=["--print-gait"])["gait"]
    assert d["ks"] == cli["ks"] and d["kd"] == cli["kd"]
    assert (d["angles"].T == np.array(cli["angles_rad_joint_by_step"])).all()
    manual = gait.decode(gait.manual_genome)
    assert manual["ks"] == 10.0 and manual["kd"] == 0.8
    # Table 1, joint 2: -0.51, -1.04, 0.53 in steps 1-3.
    assert list(manual["angles"][:3, 1]) == pytest.approx([-0.51, -1.04, 0.53], abs=1e-12)


def test_paper_genome_is_the_cli_paper_optimized_gait(gait):
    cli = json.loads(subprocess.run([gaitopt_binary(), "evaluate", "--paper-optimized", "--json"],
                                    capture_output=True, text=True, check=True).stdout)
    assert_matches_cli(gait.evaluate(gait.paper_optimized_genome), cli)


def test_test_functions_have_their_known_optimum():
    for name in ["sphere", "ellipsoid", "rosenbrock", "rastrigin"]:
        p = gaitopt.TestProblem(name, dim=4)
        assert p.dimension == 4 and p.sense == "minimize"
        assert p.evaluate(np.full(4, 0.75))["fitness"] == 0.0
        assert p.field_names == ["fitness", "penalized", "feasible"]
    assert gaitopt.TestProblem("sphere", 2).evaluate([0.5, 0.5])["fitness"] == 2.0
    with pytest.raises(ValueError, match="'cube' is unknown"):
        gaitopt.TestProblem("cube")
    with pytest.raises(ValueError, match="dim 1 is out of range"):
        gaitopt.TestProblem("rosenbrock", dim=1)


def test_budget_counts_exactly_and_raises_past_it():
    sphere = gaitopt.TestProblem("sphere", dim=3)
    b = gaitopt.Budget(sphere, 5)
    assert b.cost([0.75, 0.75, 0.75]) == 0.0
    with pytest.raises(ValueError):
        b.evaluate([0.5, 0.5])  # refused, not counted
    assert b.used == 1
    columns = b.evaluate_batch(np.full((10, 3), 0.5))
    assert columns["fitness"].shape == (4,)  # only what was left
    assert b.used == 5 and b.remaining == 0
    with pytest.raises(gaitopt.BudgetExhausted):
        b.evaluate([0.5, 0.5, 0.5])
    with pytest.raises(gaitopt.BudgetExhausted):
        b.evaluate_batch(np.full((1, 3), 0.5))
    assert b.used == 5
    assert b.best["fitness"] == 0.0 and list(b.best["x"]) == [0.75] * 3
    assert issubclass(gaitopt.BudgetExhausted, RuntimeError)
    with pytest.raises(ValueError, match="budget = 0"):
        gaitopt.Budget(sphere, 0)


def test_budget_cost_folds_the_sense_of_the_gait(gait):
    b = gaitopt.Budget(gait, 2, threads=2)
    cost = b.cost(gait.manual_genome)
    assert cost == -gait.evaluate(gait.manual_genome)["penalized"]
    assert b.best_feasible["fitness"] == -cost
    assert b.problem.name == "gait"


def test_import_fails_clearly_when_libode_was_loaded_first():
    code = ("import ctypes, ctypes.util, os\n"
            "ctypes.CDLL('libode.so.8', mode=os.RTLD_NOW | os.RTLD_GLOBAL)\n"
            "import gaitopt\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode != 0
    assert "ImportError" in r.stderr and "thread-local" in r.stderr, r.stderr


def test_budget_batch_on_two_threads_equals_serial(quickstep_gait):
    xs = random_genomes(5, seed=17)
    serial, parallel = gaitopt.Budget(quickstep_gait, 5), gaitopt.Budget(quickstep_gait, 5, threads=2)
    a, b = serial.evaluate_batch(xs), parallel.evaluate_batch(xs)
    for key in quickstep_gait.field_names:
        assert a[key].tobytes() == b[key].tobytes(), key
    assert serial.best["x"].tobytes() == parallel.best["x"].tobytes()
    assert serial.used == parallel.used == 5


def test_type_stub_names_exactly_what_the_module_has():
    import ast
    import pathlib
    stub = ast.parse((pathlib.Path(gaitopt.__file__).parent / "gaitopt.pyi").read_text())
    classes = {n.name: n for n in stub.body if isinstance(n, ast.ClassDef)}
    public = {name for name in dir(gaitopt) if not name.startswith("_")}
    functions = {n.name for n in stub.body if isinstance(n, ast.FunctionDef)}
    assert set(classes) | functions | {"ode_version"} == public
    for name, node in classes.items():
        stub_members = {m.name for m in node.body if isinstance(m, ast.FunctionDef)
                        and not m.name.startswith("_")}
        members = {m for m in vars(getattr(gaitopt, name)) if not m.startswith("_")}
        assert stub_members == members, name


FAST = {"sim.step_time": 0.1, "sim.settle_time": 0.1}


def test_an_instance_evaluates_to_the_cli_bits_and_instance_0_to_the_nominal_ones():
    x = random_genomes(1, seed=11)[0]
    three = gaitopt.GaitProblem(instance=3, **FAST)
    assert three.settings["objective.instance"] == "3"
    assert_matches_cli(three.evaluate(x), cli_evaluate(x, [("objective.instance", 3)] + list(FAST.items())))
    nominal, zero = gaitopt.GaitProblem(**FAST), gaitopt.GaitProblem(objective_instance=0, **FAST)
    assert_matches_cli(zero.evaluate(x), cli_evaluate(x, list(FAST.items())))
    assert nominal.evaluate(x)["fitness"].hex() == zero.evaluate(x)["fitness"].hex()
    assert three.evaluate(x)["fitness"] != nominal.evaluate(x)["fitness"]


def test_a_robust_problem_walks_k_robots_the_same_on_two_threads_as_the_cli():
    robust = gaitopt.GaitProblem(robust="cvar:0.5", instances=3, **FAST)
    assert robust.simulations_per_evaluation == 3
    assert robust.metric_names[-1] == "feasible_share"
    xs = random_genomes(3, seed=5)
    one, two = robust.evaluate_batch(xs, threads=1), robust.evaluate_batch(xs, threads=2)
    for key in ("fitness", "penalized", "violation_m"):
        assert [v.hex() for v in one[key]] == [v.hex() for v in two[key]]
    cli = cli_evaluate(xs[0], [("objective.robust", "cvar:0.5"), ("objective.instances", 3)] + list(FAST.items()))
    assert_matches_cli(robust.evaluate(xs[0]), cli)


def test_bad_suite_settings_are_value_errors_naming_the_key():
    for kwargs, text in [({"robust": "median"}, "objective.robust = 'median' is unknown"),
                         ({"robust": "cvar:1.5"}, "objective.robust = 'cvar:1.5'"),
                         ({"robust": "mean", "instances": 0}, "objective.instances = '0'"),
                         ({"objective_instance_mass_spread": 2}, "non-physical")]:
        with pytest.raises(ValueError, match=re.escape(text)):
            gaitopt.GaitProblem(**kwargs)


def test_gait2_problem_evaluates_the_objective_vector_distance_and_sway():
    fast = {"sim.step_time": 0.1, "sim.settle_time": 0.1}
    two, one = gaitopt.Gait2Problem(**fast), gaitopt.GaitProblem(**fast)
    assert (two.name, two.num_objectives, two.objective_names) == ("gait2", 2, ["distance_m", "sway_m"])
    assert (one.num_objectives, one.objective_names) == (1, [])
    e, f = two.evaluate(two.manual_genome), one.evaluate(one.manual_genome)
    assert same_bits(e["fitness"], f["fitness"])  # the eq. (2) fitness is unchanged
    assert e["objectives"].tolist() == [e["distance_m"], e["sway_m"]]
    assert e["penalized_objectives"].tolist() == e["objectives"].tolist()  # feasible
    assert "objectives" not in f
    assert two.reference_point.tolist() == [0.0, 2.0 * e["sway_m"]]  # (0 m, k_su s_m)
    with pytest.raises(ValueError, match=r"RobustGait2Problem\(robust=\.\.\., instances=K\)"):
        gaitopt.Gait2Problem(robust="mean", instances=2)


def test_robust_gait2_folds_each_objective_over_the_instances():
    fast = {"sim.step_time": 0.1, "sim.settle_time": 0.1}
    worst = gaitopt.RobustGait2Problem(robust="worst", instances=3, **fast)
    assert (worst.name, worst.objective_names) == ("gait2", ["robust_distance_m", "robust_sway_m"])
    x = worst.manual_genome
    e = worst.evaluate(x)
    walks = [gaitopt.GaitProblem(instance=k, **fast).evaluate(x) for k in (1, 2, 3)]
    assert e["objectives"].tolist() == [min(w["distance_m"] for w in walks),
                                        max(w["sway_m"] for w in walks)]
    mean = gaitopt.RobustGait2Problem(robust="mean", instances=3, **fast).evaluate(x)
    assert mean["objectives"][0] == pytest.approx(np.mean([w["distance_m"] for w in walks]),
                                                  rel=1e-12)
    with pytest.raises(ValueError, match="needs robust = 'mean', 'cvar:ALPHA' or 'worst'"):
        gaitopt.RobustGait2Problem(**fast)


def test_a_shipped_preset_builds_the_problem_the_cli_config_builds():
    assert "robust-gait" in gaitopt.presets()
    settings = gaitopt.preset("robust-gait")
    assert settings["objective.robust"] != "off"
    robust = gaitopt.GaitProblem(**settings)
    x = gaitopt.GaitProblem().manual_genome
    answer = robust.evaluate(x)
    assert_matches_cli(answer, cli_evaluate(x, extra=["--config", "robust-gait"]))
    assert answer["fitness"] != gaitopt.GaitProblem().evaluate(x)["fitness"]
    with pytest.raises(ValueError, match="one of the presets robust-gait"):
        gaitopt.preset("robust-gai")


def test_make_problem_builds_every_registered_objective_as_its_own_class_builds_it():
    names = [o["name"] for o in gaitopt.objectives()]
    assert names[:2] == ["gait", "gait2"] and "rastrigin" in names and "calibration" not in names
    gait = next(o for o in gaitopt.objectives() if o["name"] == "gait")
    assert gait["dimension"] == 65 and gait["walks"] and gait["instances"] and gait["robust"]
    manual = gaitopt.GaitProblem(instance=3).manual_genome
    by_name = gaitopt.make_problem("gait", instance=3)
    assert isinstance(by_name, gaitopt.GaitProblem)
    assert same_bits(by_name.evaluate(manual), gaitopt.GaitProblem(instance=3).evaluate(manual))
    rastrigin = gaitopt.make_problem("rastrigin", dim=4)
    assert (rastrigin.name, rastrigin.dimension) == ("rastrigin", 4)
    assert rastrigin.evaluate([0.3] * 4) == gaitopt.TestProblem("rastrigin", dim=4).evaluate([0.3] * 4)
    assert len(gaitopt.make_problem("gait2").objective_names) == 2


def test_make_problem_refuses_an_unknown_objective_or_setting_naming_it():
    with pytest.raises(ValueError, match="'nosuch' is unknown: expected gait, gait2"):
        gaitopt.make_problem("nosuch")
    with pytest.raises(ValueError, match="sim.nosuch"):
        gaitopt.make_problem("gait", **{"sim.nosuch": 1})
    with pytest.raises(ValueError, match="sim.friction"):
        gaitopt.make_problem("sphere", dim=2, **{"sim.friction": 0.4})
