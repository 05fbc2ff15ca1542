"""Named variants from Python: compare([('small', 'cmaes', {'sigma0': 0.05}), 'cmaes'], ...) runs
cmaes under the name small with its options, beside cmaes, as 'small=cmaes' does on the command
line."""

import json
import os

import pytest

import gaitopt

SPHERE = gaitopt.TestProblem('sphere', dim=3)


def manifest_config(out):
    with open(os.path.join(out, "manifest.json")) as f:
        return json.load(f)["config"]


def best_values(out, optimizer):
    values = []
    for seed in (1, 2):
        with open(os.path.join(out, "runs", optimizer, str(seed), "run.json")) as f:
            values.append(json.load(f)["best_value"])
    return values


def test_a_triple_and_its_text_form_give_the_same_records(tmp_path):
    triple = str(tmp_path / "triple")
    text = str(tmp_path / "text")
    c = gaitopt.compare([('small', 'cmaes', {'sigma0': 0.05}), 'cmaes'], SPHERE, 30, 2, triple)
    assert c['runs_executed'] == 4
    gaitopt.compare(['small=cmaes', 'cmaes'], SPHERE, 30, 2, text, **{'small.sigma0': 0.05})
    config = manifest_config(triple)
    assert config["variants"] == {"small": "cmaes"}
    assert config["optimizer_options"]["small"]["small.sigma0"] == "0.05"
    assert best_values(triple, "small") == best_values(text, "small")
    assert best_values(triple, "small") != best_values(triple, "cmaes")
    # The variant equals cmaes configured so, bit for bit.
    alone = str(tmp_path / "alone")
    gaitopt.compare(['cmaes'], SPHERE, 30, 2, alone, **{'cmaes.sigma0': 0.05})
    assert best_values(triple, "small") == best_values(alone, "cmaes")


def test_a_changed_option_on_resume_and_a_bad_variant_are_value_errors(tmp_path):
    out = str(tmp_path / "c")
    gaitopt.compare([('small', 'cmaes', {'sigma0': 0.05})], SPHERE, 20, 2, out)
    with pytest.raises(ValueError, match="small.sigma0"):
        gaitopt.compare([('small', 'cmaes', {'sigma0': 0.2})], SPHERE, 20, 2, out)
    with pytest.raises(ValueError, match="cmaes=xnes"):
        gaitopt.compare(['cmaes=xnes'], SPHERE, 20, 2, str(tmp_path / "d"))
    with pytest.raises(ValueError, match="small.nope"):
        gaitopt.compare([('small', 'cmaes', {'nope': 1})], SPHERE, 20, 2, str(tmp_path / "e"))
