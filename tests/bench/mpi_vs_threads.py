#!/usr/bin/python3
"""MPI ranks against threads on the same cores: one gait campaign as `mpirun -n 2 gaitopt compare
--threads 1` and as `gaitopt compare --threads 2`, alternating, in one run.

    /usr/bin/python3 tests/bench/mpi_vs_threads.py build/gaitopt [--reps 3] [--budget 300]
        [--seeds 2] [--optimizers ssga,cmaes,crs2,isres] [--mpirun-args "--bind-to none"]

The campaign is the default one (its four optimizers, default gait settings) at a short budget.
Each repetition runs both forms, in alternating order (threads first in odd repetitions), so
that a change of the machine's load hits both alike. Printed: every run's evaluations/s (the
campaign session's evaluations over its wall time, from manifest.json), the medians and their
ratio, rank 0's busy share (CPU time of its evaluating thread over the session's wall time; the
messenger thread's and rank 1's shares beside it), the load of the other processes during the
runs (cores in use by anything but this benchmark, from /proc/stat), and whether the MPI
campaign's records are identical to the threads' (tests/mpi/same_records.py). Exit 1 when they
differ.
"""
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SAME_RECORDS = os.path.join(HERE, "..", "mpi", "same_records.py")
TICK = os.sysconf("SC_CLK_TCK")


def option(args, name, default):
    return args[args.index(name) + 1] if name in args else default


def busy_jiffies():
    with open("/proc/stat") as f:
        fields = [int(v) for v in f.readline().split()[1:]]
    idle = fields[3] + fields[4]  # idle + iowait
    return sum(fields[:8]) - idle


def rank_of(pid):
    try:
        with open(f"/proc/{pid}/environ", "rb") as f:
            for entry in f.read().split(b"\0"):
                if entry.startswith(b"OMPI_COMM_WORLD_RANK="):
                    return int(entry.split(b"=", 1)[1])
    except OSError:
        pass
    return None


def thread_cpu(pid):
    """{(thread id, name): CPU seconds} of process pid."""
    out = {}
    try:
        tasks = os.listdir(f"/proc/{pid}/task")
    except OSError:
        return out
    for tid in tasks:
        try:
            with open(f"/proc/{pid}/task/{tid}/stat") as f:
                text = f.read()
        except OSError:
            continue
        name = text[text.index("(") + 1:text.rindex(")")]
        rest = text[text.rindex(")") + 2:].split()
        out[(tid, name)] = (int(rest[11]) + int(rest[12])) / TICK
    return out


class Sampler(threading.Thread):
    """Samples the per-thread CPU of the gaitopt processes under `root` until stopped."""

    def __init__(self, root):
        super().__init__(daemon=True)
        # {rank ("launcher" for the process started): {(thread id, name): CPU seconds}}
        self.root, self.stop, self.last = root, threading.Event(), {}

    def run(self):
        while not self.stop.is_set():
            pids = [self.root]
            try:
                pids += [int(p) for p in subprocess.run(
                    ["pgrep", "-P", str(self.root)], capture_output=True, text=True).stdout.split()]
            except (OSError, ValueError):
                pass
            for pid in pids:
                sample = thread_cpu(pid)
                if sample:
                    rank = rank_of(pid)
                    threads = self.last.setdefault("launcher" if rank is None else rank, {})
                    for key, cpu in sample.items():
                        threads[key] = max(cpu, threads.get(key, 0.0))
            self.stop.wait(0.2)

    def by_name(self, rank):
        """{thread name: CPU seconds of every thread of that name} of one rank."""
        out = {}
        for (_, name), cpu in self.last.get(rank, {}).items():
            out[name] = out.get(name, 0.0) + cpu
        return out


def campaign(gaitopt, form, args, folder, mpirun_args):
    """Runs one campaign in `folder` (as folder/c); its evaluations/s, busy shares, others' load."""
    os.makedirs(folder)
    out = os.path.join(folder, "c")
    cmd = [gaitopt, "compare", "--budget", option(args, "--budget", "300"),
           "--seeds", option(args, "--seeds", "2"),
           "--optimizers", option(args, "--optimizers", "ssga,cmaes,crs2,isres"),
           "--out", "c", "--quiet"]
    if form == "mpi":
        cmd = ["mpirun", "--allow-run-as-root", "-n", "2"] + mpirun_args + cmd + ["--threads", "1"]
    else:
        cmd += ["--threads", "2"]
    before_busy, before_self = busy_jiffies(), resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    process = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, cwd=folder)
    sampler = Sampler(process.pid)
    sampler.start()
    if process.wait() != 0:
        sys.exit(f"failed: {' '.join(cmd)}")
    sampler.stop.set()
    sampler.join()
    wall = time.monotonic() - start
    after_self = resource.getrusage(resource.RUSAGE_CHILDREN)
    ours = (after_self.ru_utime - before_self.ru_utime) + (after_self.ru_stime - before_self.ru_stime)
    others = max(0.0, (busy_jiffies() - before_busy) / TICK - ours) / wall
    with open(os.path.join(out, "manifest.json")) as f:
        session = json.load(f)["sessions"][-1]
    rate, session_wall = session["evaluations_per_s"], session["evaluations"] / session["evaluations_per_s"]
    shares = {}
    if form == "mpi":
        r0, r1 = sampler.by_name(0), sampler.by_name(1)
        shares = {"rank 0 evaluator": r0.get("evaluator", 0) / session_wall,
                  "rank 0 messenger": r0.get("messenger", 0) / session_wall,
                  "rank 0 all": sum(r0.values()) / session_wall,
                  "rank 1 all": sum(r1.values()) / session_wall}
    return rate, shares, others


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        sys.exit(__doc__)
    gaitopt = os.path.abspath(args[0])
    reps = int(option(args, "--reps", "3"))
    mpirun_args = option(args, "--mpirun-args", "").split()
    rates = {"mpi": [], "threads": []}
    shares, others = [], []
    with open("/proc/loadavg") as f:
        load_before = f.read().split()[0]
    with tempfile.TemporaryDirectory() as work:
        for rep in range(reps):
            order = ["threads", "mpi"] if rep % 2 == 0 else ["mpi", "threads"]
            for form in order:
                out = os.path.join(work, f"{form}{rep}")
                rate, share, other = campaign(gaitopt, form, args, out, mpirun_args)
                rates[form].append(rate)
                others.append(other)
                if share:
                    shares.append(share)
                print(f"rep {rep + 1} {form:7s}: {rate:7.2f} evaluations/s; other processes used "
                      f"{other:.2f} cores" + ("".join(f"; {k} {v:.2f}" for k, v in share.items())),
                      flush=True)
        # The command lines differ in --threads (and mpirun), nothing else may.
        same = subprocess.run(["/usr/bin/python3", SAME_RECORDS, os.path.join(work, "threads0", "c"),
                               os.path.join(work, "mpi0", "c"), "--ignore", "threads,command"],
                              capture_output=True, text=True)
    with open("/proc/loadavg") as f:
        load_after = f.read().split()[0]
    mpi, threads = statistics.median(rates["mpi"]), statistics.median(rates["threads"])
    print(f"median: mpirun -n 2 x 1 thread {mpi:.2f} evaluations/s, 1 process x 2 threads "
          f"{threads:.2f} evaluations/s, ratio {mpi / threads:.3f}")
    for key in (shares[0] if shares else {}):
        print(f"median {key} busy share: {statistics.median(s[key] for s in shares):.3f}")
    print(f"other processes: median {statistics.median(others):.2f} cores in use "
          f"(load average {load_before} before, {load_after} after)")
    print("records: " + same.stdout.strip().splitlines()[-1])
    return 0 if same.returncode == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
