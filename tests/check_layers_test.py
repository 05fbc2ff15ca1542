#!/usr/bin/python3
"""The layer check sees what it is for: a cycle, an upward arrow (written "x", <x> or relative),
a relative include, an upward CMake link and a long unit each fail it; a clean tree passes. Usage: check_layers_test.py (runs tests/check_layers.py on small trees)."""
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
    expect("a long unit fails", {**clean, "objective/long.cpp": "//\n" * 301,
                                 "objective/long.hpp": "//\n" * 300},
           1, ["objective/long: 601 lines in its .hpp and .cpp"]),
    expect("a unit of 600 lines passes", {**clean, "objective/long.cpp": "//\n" * 300,
                                          "objective/long.hpp": "//\n" * 300}, 0, ["0 problems"]),
    expect("an upward arrow in angle brackets fails",
           {**clean, "sim/f.cpp": "#include <objective/b.hpp>\n"},
           1, ["sim/f.cpp:1: sim/ includes objective/b.hpp"]),
    expect("a relative include fails and its arrow counts",
           {**clean, "sim/g.cpp": '#include "../objective/b.hpp"\n'},
           1, ["sim/g.cpp:1: includes ../objective/b.hpp relative to itself",
               "sim/ includes objective/b.hpp"]),
    expect("a system header in angle brackets is no arrow",
           {**clean, "sim/h.cpp": "#include <vector>\n#include <ode/ode.h>\n"}, 0, ["0 problems"]),
    expect("an upward CMake link fails",
           {**clean, "sim/CMakeLists.txt": "add_library(gaitopt_sim STATIC a.cpp)\n"
                                           "target_link_libraries(gaitopt_sim PUBLIC gaitopt::objective)\n",
            "objective/CMakeLists.txt": "add_library(gaitopt_objective STATIC b.cpp)\n"
                                        "target_link_libraries(gaitopt_objective PUBLIC gaitopt::sim)\n"},
           1, ["sim/CMakeLists.txt: gaitopt_sim links gaitopt_objective (objective/ is not below sim/)"]),
    expect("a downward CMake link passes",
           {**clean, "objective/CMakeLists.txt": "add_library(gaitopt_objective STATIC b.cpp)\n"
                                                 "target_link_libraries(gaitopt_objective\n  PUBLIC gaitopt::sim PRIVATE gaitopt_warnings)\n",
            "sim/CMakeLists.txt": "add_library(gaitopt_sim STATIC a.cpp)\n"},
           0, ["0 problems", "2 library links"]),
]
sys.exit(0 if all(results) else 1)
