"""What the picture tests share: running gaitopt, reporting each assertion, reading and editing
the records. The pixels are read by picture_pixels.py, the text by picture_text.py.

A picture test reads what a figure must show from the records themselves (docs/records.md and the
pages the figures are described in; never from the plot scripts), then looks for it in the
pixels, and edits a copy of the records to see the figure follow."""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

FAILURES = []


def gaitopt(binary, *args, expect=0):
    """Runs gaitopt; while the binary is being relinked (missing or busy), waits up to 3 minutes."""
    deadline = time.time() + 180
    while True:
        try:
            if os.path.exists(binary):
                done = subprocess.run([binary] + [str(a) for a in args], capture_output=True, text=True)
                if done.returncode == expect:
                    return done.stdout
                if not os.path.exists(binary) and time.time() < deadline:
                    continue  # removed while it ran
                raise AssertionError("gaitopt %s exited %d (expected %d):\n%s%s" % (
                    " ".join(map(str, args)), done.returncode, expect, done.stdout, done.stderr))
        except OSError:  # ETXTBSY or ENOENT while the linker writes it
            pass
        if time.time() > deadline:
            raise AssertionError("%s is missing" % binary)
        time.sleep(5)


def scratch(argv):
    """The scratch folder: argv[2] if given (emptied), else a new temporary folder."""
    if len(argv) > 2:
        folder = argv[2]
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        return folder
    return tempfile.mkdtemp(prefix="gaitopt-pictures-")


def copy_folder(src, dst):
    """A copy of a records folder without its PNGs, so that a plot writes them afresh."""
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("*.png", "*.lock"))
    return dst


def check(name, problems):
    """Records one assertion: problems is a list of strings (empty = it holds)."""
    if problems:
        FAILURES.append(name)
        print("FAIL %s" % name)
        for p in problems[:12]:
            print("     - %s" % p)
        if len(problems) > 12:
            print("     ... and %d more" % (len(problems) - 12))
    else:
        print("ok   %s" % name)
    sys.stdout.flush()


def reports(check_function):
    """A content check that returns its problems, an assertion that fails inside it included
    (e.g. no axes frame found): the picture does not show the records."""
    def run(*args, **kw):
        try:
            return check_function(*args, **kw)
        except AssertionError as error:
            return ["%s: %s" % (check_function.__name__, error)]
    run.__name__ = check_function.__name__
    return run


def finish(started):
    print("%d failed; %.1f s" % (len(FAILURES), time.time() - started))
    sys.exit(1 if FAILURES else 0)


# --- records ---------------------------------------------------------------------------------

def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_rows(path, rows):
    with open(path, newline="") as f:
        header = f.readline().strip().split(",")
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def run_folders(campaign, name):
    """The finished runs (run.json) of one optimizer, by seed."""
    folder = os.path.join(campaign, "runs", name.replace(">", "+"))
    seeds = sorted((s for s in os.listdir(folder) if s.isdigit()), key=int) if os.path.isdir(folder) else []
    return [os.path.join(folder, s) for s in seeds if os.path.exists(os.path.join(folder, s, "run.json"))]


def num(cell):
    return float(cell) if cell not in ("", None) else np.nan
