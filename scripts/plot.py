#!/usr/bin/env python3
"""Renders a gaitopt campaign folder's figures from its files alone.

convergence.png  median best-so-far feasible value against evaluations, IQR band per optimizer
                 (the gait: the manual gait's fitness 0.2 as a reference line)
final.png        final best feasible value per optimizer: box plot and every run as a point
ecdf.png         COCO-style ECDF: fraction of (run, target) pairs reached against evaluations,
                 over 51 targets (gait: evenly spaced from the manual gait's 0.2 to the best value
                 of the campaign; test functions: log-spaced from 1e2 down to 1e-8)
"""
import json
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as error:  # gaitopt plot checks first; this is for direct use
    sys.stderr.write("plot.py needs matplotlib and numpy (apt-get install python3-matplotlib): %s\n" % error)
    sys.exit(2)


def load(campaign):
    with open(os.path.join(campaign, "manifest.json")) as f:
        manifest = json.load(f)
    config = manifest["config"]
    runs = {}
    for name in config["optimizers"]:
        folder = os.path.join(campaign, "runs", name.replace(">", "+"))
        curves = []
        if os.path.isdir(folder):
            for seed in sorted(os.listdir(folder), key=lambda s: int(s) if s.isdigit() else 0):
                run_dir = os.path.join(folder, seed)
                if not os.path.exists(os.path.join(run_dir, "run.json")):
                    continue  # unfinished run
                curves.append(read_best_feasible(os.path.join(run_dir, "trace.csv")))
        runs[name] = curves
    return config, runs


def read_best_feasible(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        column = header.index("best_feasible")
        values = []
        for line in f:
            cell = line.rstrip("\n").split(",")[column]
            values.append(float(cell) if cell else np.nan)
    return np.array(values)


def stack(curves, budget):
    """Runs x evaluations, padded with each run's last value."""
    matrix = np.full((len(curves), budget), np.nan)
    for i, c in enumerate(curves):
        n = min(len(c), budget)
        matrix[i, :n] = c[:n]
        if 0 < n < budget:
            matrix[i, n:] = c[n - 1]
    return matrix


def main(campaign):
    config, runs = load(campaign)
    budget = int(config["budget"])
    maximize = config["objective"] == "gait"
    names = [n for n in config["optimizers"] if runs.get(n)]
    if not names:
        sys.stderr.write("no finished runs in %s\n" % campaign)
        return 2
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    title = "%s (n = %d), budget %d, %d seeds" % (config["objective"], config["dimension"], budget,
                                                   config["seeds"])
    x = np.arange(1, budget + 1)

    # Convergence: median and IQR of the best feasible value so far (missing = not yet feasible).
    fig, ax = plt.subplots(figsize=(8, 5))
    for k, name in enumerate(names):
        m = stack(runs[name], budget)
        worst = -np.inf if maximize else np.inf
        filled = np.where(np.isnan(m), worst, m)
        median = np.percentile(filled, 50, axis=0)
        q25 = np.percentile(filled, 25, axis=0)
        q75 = np.percentile(filled, 75, axis=0)
        c = colors[k % len(colors)]
        ax.plot(x, np.where(np.isfinite(median), median, np.nan), color=c, label="%s (%d runs)" % (name, len(runs[name])))
        ax.fill_between(x, np.where(np.isfinite(q25), q25, np.nan), np.where(np.isfinite(q75), q75, np.nan),
                        color=c, alpha=0.2, linewidth=0)
    if maximize:
        ax.axhline(0.2, color="black", linestyle="--", linewidth=1, label="manual gait (Table 1), f = 0.2")
        ax.set_ylabel("best feasible fitness so far (eq. 2, maximized)")
    else:
        ax.set_yscale("log")
        ax.set_ylabel("best value so far (minimized)")
    ax.set_xlabel("evaluations")
    ax.set_title("Convergence: median and IQR band\n" + title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(campaign, "convergence.png"), dpi=110)
    plt.close(fig)

    # Final best feasible values.
    fig, ax = plt.subplots(figsize=(8, 5))
    finals = []
    for name in names:
        values = np.array([c[-1] if len(c) else np.nan for c in runs[name]])
        finals.append(values[np.isfinite(values)])
    ax.boxplot(finals, labels=names, showfliers=False)
    rng = np.random.default_rng(0)  # jitter only, fixed for reproducible figures
    for k, values in enumerate(finals):
        ax.scatter(k + 1 + rng.uniform(-0.12, 0.12, len(values)), values, s=18, color=colors[k % len(colors)],
                   zorder=3)
    if maximize:
        ax.axhline(0.2, color="black", linestyle="--", linewidth=1, label="manual gait, f = 0.2")
        ax.legend()
        ax.set_ylabel("final best feasible fitness")
    else:
        ax.set_yscale("log")
        ax.set_ylabel("final best value")
    ax.set_title("Final best feasible value per run\n" + title)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(os.path.join(campaign, "final.png"), dpi=110)
    plt.close(fig)

    # ECDF over 51 targets.
    if maximize:
        best = np.nanmax([np.nanmax(c) for n in names for c in runs[n] if np.any(np.isfinite(c))] + [0.2])
        targets = np.linspace(0.2, best, 51)
        reached = lambda curve, t: curve >= t  # noqa: E731
        what = "51 targets evenly spaced in [0.2 (manual), %.3f (best found)]" % best
    else:
        targets = np.logspace(2, -8, 51)
        reached = lambda curve, t: curve <= t  # noqa: E731
        what = "51 targets log-spaced in [1e-8, 1e2]"
    fig, ax = plt.subplots(figsize=(8, 5))
    for k, name in enumerate(names):
        m = stack(runs[name], budget)
        hits = np.zeros(budget)
        for curve in m:
            for t in targets:
                ok = reached(np.nan_to_num(curve, nan=-np.inf if maximize else np.inf), t)
                if ok.any():
                    hits[np.argmax(ok):] += 1
        ax.step(x, hits / (len(m) * len(targets)), where="post", color=colors[k % len(colors)], label=name)
    ax.set_xscale("log")
    ax.set_ylim(0, 1)
    ax.set_xlabel("evaluations")
    ax.set_ylabel("fraction of (run, target) pairs reached")
    ax.set_title("ECDF, " + what + "\n" + title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(campaign, "ecdf.png"), dpi=110)
    plt.close(fig)
    print("wrote %s/{convergence,final,ecdf}.png" % campaign)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write("usage: plot.py CAMPAIGN_DIR\n")
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
