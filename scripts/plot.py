#!/usr/bin/env python3
"""Renders the figures of a gaitopt folder from its files alone.

A campaign folder (manifest.json):

convergence.png  median best-so-far feasible value against evaluations, IQR band per optimizer
                 (the gait: the manual gait's fitness 0.2 as a reference line)
final.png        final best feasible value per optimizer: box plot and every run as a point
ecdf.png         COCO-style ECDF: fraction of (run, target) pairs reached against evaluations,
                 over 51 targets (gait: evenly spaced from the manual gait's 0.2 to the best value
                 of the campaign; test functions: log-spaced from 1e2 down to 1e-8)
fronts.png       a two-objective campaign (gait2): each run's feasible non-dominated front (distance
                 against sway), the hypervolume's reference point, the manual and Table 2 gaits, the
                 eq. (2) weighted sum's optimum on the fronts with its iso-fitness line, and with
                 --weighted DIR the best gaits of the single-objective campaign DIR
transfer.png     when transfer.csv is present (gaitopt transfer): each run's best gait on the
                 campaign's robot against its median on the held-out robots, and the feasible
                 share of the held-out walks, per optimizer
A sweep folder (sweep.json): sweep.png, final best feasible value against the swept value per
                 optimizer (median with IQR bars), plus each value's campaign figures
A sensitivity folder (sensitivity.json): oat -> sensitivity_heatmap.png (fitness, parameters x
                 values) and sensitivity_ranking.png; morris -> morris.png (mu* against sigma)
A replay folder (replay.json): gait.png (the robot at the end of each of the 16 steps, as the
                 paper's Figure 4), path.png (top view of the body centre's path and the sway per
                 step) and joints.png (target against actual angle of each joint)
A calibration folder (calibration.json): calibration_fit.png (each measured quantity's target,
                 with its tolerance band or bound, against the simulated value of the fit) and
                 calibration_loss.png (best-so-far loss against evaluations, log scale)
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # its siblings, however loaded
from plot_common import np, plt, number, read_csv, save, series_styles  # noqa: E402
from plot_analysis import (plot_calibration, plot_fronts, plot_replay,  # noqa: E402
                           plot_sensitivity, plot_transfer)


def reported(manifest):
    """The campaign's optimizers, then its external ones (gaitopt.record_run), each once."""
    names = list(manifest["config"]["optimizers"])
    names += [n for n in manifest.get("external", []) if n not in names]
    return names


def load(campaign):
    with open(os.path.join(campaign, "manifest.json")) as f:
        manifest = json.load(f)
    runs = {}
    for name in reported(manifest):
        folder = os.path.join(campaign, "runs", name.replace(">", "+"))
        curves = []
        if os.path.isdir(folder):
            for seed in sorted(os.listdir(folder), key=lambda s: int(s) if s.isdigit() else 0):
                run_dir = os.path.join(folder, seed)
                if not os.path.exists(os.path.join(run_dir, "run.json")):
                    continue  # unfinished run
                curves.append(read_best_feasible(os.path.join(run_dir, "trace.csv")))
        runs[name] = curves
    return manifest, runs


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


def final_median(curves, maximize):
    values = np.array([c[-1] if len(c) else np.nan for c in curves], dtype=float)
    values = np.where(np.isfinite(values), values, -np.inf if maximize else np.inf)
    return float(np.median(values)) if len(values) else (-np.inf if maximize else np.inf)


def ranked(names, runs, maximize):
    """The names ordered by final median, best first (ties keep the campaign's order)."""
    key = {n: final_median(runs[n], maximize) for n in names}
    return sorted(names, key=lambda n: -key[n] if maximize else key[n])


def outside_legend(ax):
    """The legend to the right of the axes, never over the curves."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize="small")


def plot_campaign(campaign, weighted=None, only=None):
    manifest, runs = load(campaign)
    config = manifest["config"]
    budget = int(config["budget"])
    if manifest.get("sense") not in ("maximize", "minimize"):
        sys.stderr.write("%s/manifest.json records no sense (maximize or minimize): it was written by an "
                         "older gaitopt; rerun the same command to resume it and record it\n" % campaign)
        return 2
    maximize = manifest["sense"] == "maximize"
    names = [n for n in reported(manifest) if runs.get(n)]
    if not names:
        sys.stderr.write("no finished runs in %s\n" % campaign)
        return 2
    if only is not None:
        unknown = [n for n in only if n not in names]
        if unknown:
            sys.stderr.write("--optimizers: %s has no finished runs in %s (expected some of %s)\n"
                             % (", ".join(unknown), campaign, ", ".join(names)))
            return 2
        drawn = "%d of its %d optimizers" % (len(only), len(names))
        names = list(only)
    else:
        drawn = None
    title = "%s (n = %d), budget %d, %d seeds" % (config["objective"], config["dimension"], budget,
                                                   config["seeds"])
    if drawn:
        title += ", " + drawn
    # The status comes from the run records, not the manifest (whose status a failed summary
    # stage can leave at "running").
    recorded = sum(len(runs.get(n, [])) for n in config["optimizers"])
    total = len(config["optimizers"]) * int(config["seeds"])
    if recorded < total:
        title += " - unfinished: %d of %d runs" % (recorded, total)
        print("%s is unfinished (status %s): %d of %d runs recorded" %
              (campaign, manifest.get("status", "unknown"), recorded, total))
    elif manifest.get("status") != "complete":
        print("%s: all %d runs are recorded but manifest.json says %s (gaitopt summarize sets it)" %
              (campaign, total, manifest.get("status", "unknown")))
    # Best final median first: legends and the box plot read in rank order.
    names = ranked(names, runs, maximize)
    style = dict(zip(names, series_styles(len(names))))
    x = np.arange(1, budget + 1)

    # Convergence: median and IQR of the best feasible value so far (missing = not yet feasible).
    fig, ax = plt.subplots(figsize=(8, 5))
    for k, name in enumerate(names):
        m = stack(runs[name], budget)
        worst = -np.inf if maximize else np.inf
        filled = np.where(np.isnan(m), worst, m)
        with np.errstate(invalid="ignore"):  # -inf (no feasible point yet) interpolates to nan
            median = np.percentile(filled, 50, axis=0)
            q25 = np.percentile(filled, 25, axis=0)
            q75 = np.percentile(filled, 75, axis=0)
        c, line = style[name]
        ax.plot(x, np.where(np.isfinite(median), median, np.nan), color=c, linestyle=line,
                label="%s (%d runs)" % (name, len(runs[name])))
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
    outside_legend(ax)
    save(fig, campaign, "convergence.png", 110)

    # Final best feasible values.
    fig, ax = plt.subplots(figsize=(8, 5))
    finals = []
    for name in names:
        values = np.array([c[-1] if len(c) else np.nan for c in runs[name]])
        finals.append(values[np.isfinite(values)])
    # Black medians: the default orange (C1) is the second-ranked optimizer's colour.
    ax.boxplot(finals, labels=names, showfliers=False, medianprops={"color": "black"})
    if len(names) > 5:
        plt.setp(ax.get_xticklabels(), rotation=30, ha="right")
    rng = np.random.default_rng(0)  # jitter only, fixed for reproducible figures
    for k, values in enumerate(finals):
        ax.scatter(k + 1 + rng.uniform(-0.12, 0.12, len(values)), values, s=18, color=style[names[k]][0],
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
    save(fig, campaign, "final.png", 110)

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
        ax.step(x, hits / (len(m) * len(targets)), where="post", color=style[name][0], linestyle=style[name][1],
                label=name)
    ax.set_xscale("log")
    ax.set_ylim(0, 1)
    ax.set_xlabel("evaluations")
    ax.set_ylabel("fraction of (run, target) pairs reached")
    ax.set_title("ECDF, " + what + "\n" + title)
    ax.grid(alpha=0.3)
    outside_legend(ax)
    save(fig, campaign, "ecdf.png", 110)
    print("wrote %s/{convergence,final,ecdf}.png" % campaign)
    if drawn:
        print("drawn: %s (%s)" % (", ".join(names), drawn))
    if manifest.get("objectives"):
        plot_fronts(campaign, manifest, names, style, weighted)
    if os.path.exists(os.path.join(campaign, "transfer.csv")):
        return plot_transfer(campaign)
    return 0


def plot_sweep(folder):
    with open(os.path.join(folder, "sweep.json")) as f:
        sweep = json.load(f)
    header, rows = read_csv(os.path.join(folder, "sweep.csv"))
    col = {h: i for i, h in enumerate(header)}
    values = sweep["values"]
    try:
        xs = [float(v) for v in values]
        numeric = True
    except ValueError:
        xs = list(range(len(values)))
        numeric = False
    fig, ax = plt.subplots(figsize=(8, 5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, name in enumerate(sweep["optimizers"]):
        pts = [(xs[values.index(r[col["value"]])], number(r[col["median"]]), number(r[col["q25"]]), number(r[col["q75"]]))
               for r in rows if r[col["optimizer"]] == name]
        if not pts:
            continue
        pts.sort()
        x = np.array([p[0] for p in pts])
        med = np.array([p[1] for p in pts])
        lo = med - np.array([p[2] for p in pts])
        hi = np.array([p[3] for p in pts]) - med
        ax.errorbar(x + (k - len(sweep["optimizers"]) / 2) * 0.0, med, yerr=[lo, hi], marker="o", capsize=4,
                    color=colors[k % len(colors)], label=name)
    if numeric and min(xs) > 0 and max(xs) / min(xs) > 20:
        ax.set_xscale("log")
    if not numeric:
        ax.set_xticks(xs)
        ax.set_xticklabels(values)
    if sweep["objective"] == "gait":
        ax.axhline(0.2, color="black", linestyle="--", linewidth=1, label="manual gait, f = 0.2")
        ax.set_ylabel("final best feasible fitness (median, IQR bars)")
    else:
        ax.set_yscale("log")
        ax.set_ylabel("final best value (median, IQR bars)")
    ax.set_xlabel(sweep["param"])
    ax.set_title("Sweep of %s" % sweep["param"])
    ax.grid(alpha=0.3)
    ax.legend()
    save(fig, folder, "sweep.png", 110)
    for entry in sorted(os.listdir(folder)):
        sub = os.path.join(folder, entry)
        if os.path.exists(os.path.join(sub, "manifest.json")):
            plot_campaign(sub)
    print("wrote %s/sweep.png" % folder)
    return 0


def main(folder, weighted=None, only=None):
    if os.path.exists(os.path.join(folder, "manifest.json")):
        return plot_campaign(folder, weighted, only)
    if only is not None:
        sys.stderr.write("--optimizers applies to a campaign folder (manifest.json), not %s\n" % folder)
        return 2
    if os.path.exists(os.path.join(folder, "sweep.json")):
        return plot_sweep(folder)
    if os.path.exists(os.path.join(folder, "sensitivity.json")):
        return plot_sensitivity(folder)
    if os.path.exists(os.path.join(folder, "replay.json")):
        return plot_replay(folder)
    if os.path.exists(os.path.join(folder, "calibration.json")):
        return plot_calibration(folder)
    sys.stderr.write("%s is not a gaitopt campaign, sweep, sensitivity, replay or calibration folder\n" % folder)
    return 2


if __name__ == "__main__":
    args = sys.argv[1:]
    options = {}
    while len(args) >= 3 and args[-2] in ("--weighted", "--only"):
        options[args[-2]] = args[-1]
        args = args[:-2]
    if len(args) != 1:
        sys.stderr.write("usage: plot.py FOLDER [--weighted SINGLE_OBJECTIVE_CAMPAIGN] [--only A,B,...]\n")
        sys.exit(2)
    only = options["--only"].split(",") if "--only" in options else None
    sys.exit(main(args[0], options.get("--weighted"), only))
