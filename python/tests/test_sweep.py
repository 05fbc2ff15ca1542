"""gaitopt.sweep: the sweep command as a call (same folders and sweep.csv as the CLI), and the
sweep values parser it shares with the CLI."""

import csv
import io
import json
import os
import subprocess

import pytest

import gaitopt
from conftest import gaitopt_binary


def test_sweep_writes_the_records_the_cli_writes(tmp_path):
    sphere = gaitopt.TestProblem("sphere", dim=3)
    out = str(tmp_path / "py")
    result = gaitopt.sweep("ssga.population", ["ssga", "cmaes"], sphere, 30, 2, out,
                           values="6, 10")
    assert result["out"] == out and result["values"] == ["6", "10"]
    assert sorted(os.listdir(out)) == ["1_6", "2_10", "sweep.csv", "sweep.json"]
    rows = list(csv.DictReader(io.StringIO(result["csv"])))
    assert [(r["value"], r["optimizer"], r["runs"]) for r in rows] == [
        ("6", "ssga", "2"), ("6", "cmaes", "2"), ("10", "ssga", "2"), ("10", "cmaes", "2")]
    assert open(os.path.join(out, "sweep.csv")).read() == result["csv"]
    # Each value's campaign ran with the value: the run's options record it.
    for folder, value in (("1_6", "6"), ("2_10", "10")):
        run = json.load(open(os.path.join(out, folder, "runs", "ssga", "1", "run.json")))
        assert run["options"]["ssga.population"] == value
        manifest = json.load(open(os.path.join(out, folder, "manifest.json")))
        assert manifest["status"] == "complete"
    cli = str(tmp_path / "cli")
    subprocess.run([gaitopt_binary(), "sweep", "--param", "ssga.population", "--values", "6,10",
                    "--optimizers", "ssga,cmaes", "--objective", "sphere", "--dim", "3",
                    "--budget", "30", "--seeds", "2", "--threads", "1", "--quiet", "--out", cli],
                   check=True, capture_output=True)
    assert open(os.path.join(cli, "sweep.csv")).read() == result["csv"]
    # The same call again resumes: nothing new to run, the same sweep.csv.
    again = gaitopt.sweep("ssga.population", ["ssga", "cmaes"], sphere, 30, 2, out,
                          values=[6, 10])
    assert again["csv"] == result["csv"]


def test_sweep_takes_a_range_and_a_setting_of_the_gait(tmp_path):
    gait = gaitopt.GaitProblem()
    out = str(tmp_path / "s")
    result = gaitopt.sweep("sim.friction", ["random"], gait, 2, 1, out, range="0.6:1:2")
    assert result["values"] == ["0.6", "1"]
    rows = list(csv.DictReader(io.StringIO(result["csv"])))
    assert [(r["value"], r["runs"]) for r in rows] == [("0.6", "1"), ("1", "1")]
    manifest = json.load(open(os.path.join(out, "1_0.6", "manifest.json")))
    assert dict(manifest["config"]["objective_settings"])["sim.friction"] == "0.6"
    log = gaitopt.sweep("ssga.pmutation", ["ssga"], gaitopt.TestProblem("sphere", dim=2), 12,
                        1, str(tmp_path / "log"), range="0.001:0.1:3", log=True,
                        **{"ssga.population": 6})
    assert [float(v) for v in log["values"]] == pytest.approx([0.001, 0.01, 0.1], rel=1e-12)


@pytest.mark.parametrize("kwargs,message", [
    ({"values": "0.1,0.1"}, "lists '0.1' twice"),
    ({"values": "0.1,,0.2"}, "empty item"),
    ({"values": " , 0.2"}, "empty item"),
    ({"range": "0.1:0.2"}, "expected a:b:n"),
    ({"range": "0.1:x:3"}, "integer n in 2..1000"),
    ({"values": "0.1", "range": "0.1:0.2:2"}, "exactly one of"),
    ({}, "exactly one of"),
])
def test_bad_sweep_values_are_refused_before_anything_is_written(tmp_path, kwargs, message):
    out = str(tmp_path / "bad")
    with pytest.raises(ValueError, match=message):
        gaitopt.sweep("ssga.pmutation", ["ssga"], gaitopt.TestProblem("sphere", dim=2), 12, 1,
                      out, **kwargs)
    assert not os.path.exists(out)
