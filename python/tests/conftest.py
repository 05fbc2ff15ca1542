"""Shared pieces of the module's tests: the gaitopt binary and JSON-to-dict comparison."""

import json
import math
import os
import subprocess

import pytest


def gaitopt_binary():
    path = os.environ.get("GAITOPT_BINARY")
    if not path:
        pytest.fail("GAITOPT_BINARY is not set (CTest sets it to build/gaitopt)")
    return path


def cli_evaluate(x, settings=(), extra=()):
    """`gaitopt evaluate --stdin` on one genome: its JSON answer as a dict."""
    args = [gaitopt_binary(), "evaluate", "--stdin"] + list(extra)
    for key, value in settings:
        args += ["--set", f"{key}={value}"]
    line = " ".join(repr(float(v)) for v in x) + "\n"
    out = subprocess.run(args, input=line, capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def same_bits(a, b):
    """Equal floats to the last bit (NaN equals NaN); other values by ==."""
    if isinstance(a, float) and isinstance(b, float):
        if math.isnan(a) and math.isnan(b):
            return True
        return a.hex() == b.hex()
    return type(a) is type(b) and a == b


def assert_matches_cli(answer, cli):
    """`answer` (module dict) equals `cli` (JSON; null where the module has NaN) bit for bit."""
    assert set(answer) == set(cli)
    for key, value in cli.items():
        expected = float("nan") if value is None else value
        if isinstance(expected, int) and not isinstance(expected, bool):
            expected = float(expected)
        assert same_bits(answer[key], expected), (key, answer[key], expected)
