"""cmake --install puts the module and its stub where the interpreter imports them from."""

import os
import subprocess
import sys


def test_installed_module_imports_and_evaluates(tmp_path):
    build = os.environ["GAITOPT_BUILD_DIR"]
    subprocess.run([os.environ["CMAKE_COMMAND"], "--install", build, "--component", "python",
                    "--prefix", str(tmp_path)], check=True, capture_output=True)
    site = tmp_path / os.environ["GAITOPT_PYTHON_INSTALL_DIR"]
    assert (site / "gaitopt.pyi").is_file()
    code = ("import gaitopt; print(gaitopt.__file__); "
            "p = gaitopt.GaitProblem(); print(p.evaluate(p.manual_genome)['fitness'])")
    env = dict(os.environ, PYTHONPATH=str(site))
    out = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path,
                         capture_output=True, text=True, check=True).stdout.split()
    assert out[0].startswith(str(site))
    assert abs(float(out[1]) - 0.2) < 1e-12
