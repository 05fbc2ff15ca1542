"""Ctrl-C during gaitopt.compare / gaitopt.optimize stops the library's work (its stop flag, as
the CLI's signal handler sets it): KeyboardInterrupt is raised within a second or so, and a
campaign's manifest says "interrupted" (its finished runs kept, the same call resumes)."""

import json
import os
import signal
import subprocess
import time

PYTHON = "/usr/bin/python3"

# Budgets far beyond what the test waits for: the call only ends early when it is stopped.
COMPARE = """
import gaitopt, sys
gait = gaitopt.GaitProblem()
print("calling", flush=True)
gaitopt.compare(["random", "ssga"], gait, 100000, 2, sys.argv[1])
print("returned", flush=True)
"""

OPTIMIZE = """
import gaitopt
gait = gaitopt.GaitProblem()
print("calling", flush=True)
gaitopt.optimize("random", gait, 10**7)
print("returned", flush=True)
"""


def start(script, *args):
    env = dict(os.environ)
    return subprocess.Popen([PYTHON, "-c", script, *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)


def interrupt(child, started):
    """Sends SIGINT once started() is true during the call; (seconds it took to end, stdout,
    stderr)."""
    assert child.stdout.readline() == "calling\n"
    deadline = time.monotonic() + 60
    while not started():
        assert child.poll() is None, child.communicate()
        if time.monotonic() > deadline:
            child.kill()
            raise AssertionError("the call did not start")
        time.sleep(0.05)
    time.sleep(0.5)
    assert child.poll() is None, child.communicate()
    child.send_signal(signal.SIGINT)
    sent = time.monotonic()
    try:
        out, err = child.communicate(timeout=60)
    finally:
        child.kill()  # a call that ignored the signal would run for hours
    return time.monotonic() - sent, out, err


def test_ctrl_c_stops_compare_raises_keyboard_interrupt_and_marks_the_manifest(tmp_path):
    out = str(tmp_path / "c")
    manifest_path = os.path.join(out, "manifest.json")
    child = start(COMPARE, out)
    # The manifest is written when the runs start.
    took, stdout, stderr = interrupt(child, lambda: os.path.exists(manifest_path))
    assert took < 10, stderr
    assert child.returncode != 0 and "returned" not in stdout
    assert "KeyboardInterrupt: interrupted: " in stderr, stderr
    assert "runs recorded" in stderr
    manifest = json.load(open(manifest_path))
    assert manifest["status"] == "interrupted"
    assert manifest["sessions"][-1]["interrupted"] is True


def test_ctrl_c_stops_optimize_and_raises_keyboard_interrupt():
    child = start(OPTIMIZE)
    took, stdout, stderr = interrupt(child, lambda: True)
    assert took < 10, stderr
    assert child.returncode != 0 and "returned" not in stdout
    assert "KeyboardInterrupt: interrupted: the run was stopped" in stderr, stderr
