#!/usr/bin/python3
"""Compares two gaitopt output folders file by file, ignoring only wall times, dates, host and
session entries (what may differ between a single-process run and an MPI run).
Usage: same_records.py DIR_A DIR_B [--ignore KEY,...]; exit 0 when the records are identical, 1
otherwise. --ignore drops more JSON keys (e.g. threads,command to compare 2 ranks x 1 thread with
1 process x 2 threads)."""
import csv
import io
import json
import os
import sys

# Keys whose values are clock readings or describe the session, not the results.
VOLATILE_KEYS = {"date", "host", "wall_time_s", "evaluation_time_s", "start_time", "end_time",
                 "sessions", "time_outside_evaluations_share", "evaluations_per_s"}


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if k not in VOLATILE_KEYS}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


def canonical(path):
    with open(path, "rb") as f:
        data = f.read()
    if path.endswith(".json"):
        return json.dumps(strip(json.loads(data)), sort_keys=True)
    if path.endswith(".csv"):
        rows = list(csv.reader(io.StringIO(data.decode())))
        if not rows:
            return ""
        keep = [i for i, name in enumerate(rows[0]) if "wall_time" not in name]
        return "\n".join(",".join(r[i] for i in keep if i < len(r)) for r in rows)
    return data


def files(root):
    out = set()
    for folder, _, names in os.walk(root):
        for name in names:
            out.add(os.path.relpath(os.path.join(folder, name), root))
    return out


def main():
    a, b = sys.argv[1], sys.argv[2]
    if "--ignore" in sys.argv:
        VOLATILE_KEYS.update(sys.argv[sys.argv.index("--ignore") + 1].split(","))
    fa, fb = files(a), files(b)
    if not fa:
        print(f"{a} holds no files")
        return 1
    if fa != fb:
        print("different files:", sorted(fa ^ fb))
        return 1
    bad = [f for f in sorted(fa) if canonical(os.path.join(a, f)) != canonical(os.path.join(b, f))]
    for f in bad:
        print("differs:", f)
    print(f"{len(fa)} files compared, {len(bad)} differ")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
