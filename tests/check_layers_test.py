#!/usr/bin/python3
"""The layer check sees what it is for: a cycle, an upward arrow and a long file each fail it;
a clean tree passes. Usage: check_layers_test.py (runs tests/check_layers.py on small trees)."""
import os
import subprocess
import sys
import tempfile

CHECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_layers.py")


def run(files):
    with tempfile.TemporaryDirectory() as root:
        for path, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w") as f:
                f.write(text)
        p = subprocess.run([sys.executable, CHECK, root], capture_output=True, text=True)
        return p.returncode, p.stdout


def expect(name, files, code, words):
    got, out = run(files)
    ok = got == code and all(w in out for w in words)
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else f": exit {got}, output:\n{out}"))
    return ok


clean = {"sim/a.hpp": "#pragma once\n", "objective/b.hpp": '#include "sim/a.hpp"\n',
         "objective/b.cpp": '#include "objective/b.hpp"\n#include <vector>\n'}
results = [
    expect("a clean tree passes", clean, 0, ["0 problems"]),
    expect("a cycle fails", {**clean, "sim/a.cpp": '#include "sim/c.hpp"\n',
                             "sim/c.hpp": '#include "sim/a.hpp"\n'},
           1, ["include cycle: sim/a -> sim/c"]),
    expect("an upward arrow fails", {**clean, "sim/d.cpp": '#include "objective/b.hpp"\n'},
           1, ["sim/d.cpp:1: sim/ includes objective/b.hpp"]),
    expect("results reaching into sim fails", {**clean, "results/e.cpp": '#include "sim/a.hpp"\n'},
           1, ["results/ includes sim/a.hpp"]),
    expect("a long file fails", {**clean, "objective/long.cpp": "//\n" * 451},
           1, ["objective/long.cpp: 451 lines"]),
]
sys.exit(0 if all(results) else 1)
