#!/usr/bin/env python3
"""Renders the figures of a gaitopt folder from its plot data: the JSON that the gaitopt library
writes for it (results/plot_data, docs/records.md "Plot data"; `gaitopt plot DIR` writes it and
runs this script on it, Python's gaitopt.plot_data returns it). The script reads no record of its
own: the library reads the folder, merges external runs, ranks the optimizers and knows the kind.

Usage: plot.py PLOT_DATA.json (or - for stdin)

A campaign:

convergence.png  median best-so-far feasible value against evaluations, IQR band per optimizer
                 (the plot data's reference_lines: the gait on the robot its manual gait
                 normalizes draws the manual gait's eq. (2) value, 0.2 at the paper's weights)
final.png        final best feasible value per optimizer: box plot and every run as a point
ecdf.png         COCO-style ECDF: fraction of (run, target) pairs reached against evaluations,
                 over 51 targets (maximized: evenly spaced from the reference line, or without one
                 the worst first feasible value, to the best value of the campaign; minimized:
                 log-spaced from 1e2 down to 1e-8)
fronts.png       a two-objective campaign (gait2): each run's feasible non-dominated front (distance
                 against sway), the hypervolume's reference point, the manual and Table 2 gaits, the
                 eq. (2) weighted sum's optimum on the fronts with its iso-fitness line, and with
                 --weighted DIR the best gaits of the single-objective campaign DIR
transfer.png     after gaitopt transfer (the data's transfer block): each run's best gait on the
                 campaign's robot against its median on the held-out robots, and the feasible
                 share of the held-out walks, per optimizer
A sweep:         sweep.png, final best feasible value against the swept value per
                 optimizer (median with IQR bars), plus each value's campaign figures
A sensitivity:   oat -> sensitivity_heatmap.png (fitness, parameters x values) and
                 sensitivity_ranking.png; morris -> morris.png (mu* against sigma)
A replay:        gait.png (the robot at the end of each of the 16 steps, as the
                 paper's Figure 4), path.png (top view of the body centre's path and the sway per
                 step) and joints.png (target against actual angle of each joint)
A calibration:   calibration_fit.png (each measured quantity's target,
                 with its tolerance band or bound, against the simulated value of the fit) and
                 calibration_loss.png (best-so-far loss against evaluations, log scale)
A landscape:     landscape.png (per feature of the profile, each objective's median over seeds with
                 IQR bars)
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # its siblings, however loaded
from plot_common import np, plt, expand, number, save, series_styles  # noqa: E402
from plot_analysis import (plot_calibration, plot_fronts, plot_landscape, plot_replay,  # noqa: E402
                           plot_sensitivity, plot_transfer)


def stack(curves, budget):
    """Runs x evaluations, padded with each run's last value."""
    matrix = np.full((len(curves), budget), np.nan)
    for i, c in enumerate(curves):
        n = min(len(c), budget)
        matrix[i, :n] = c[:n]
        if 0 < n < budget:
            matrix[i, n:] = c[n - 1]
    return matrix


def outside_legend(ax):
    """The legend to the right of the axes, never over the curves."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize="small")


def plot_campaign(data):
    campaign = data["dir"]
    budget = int(data["budget"])
    maximize = data["maximize"]
    # The library's rank order (the ranked table's): legends and the box plot read in it.
    names = [o["name"] for o in data["optimizers"]]
    runs = {o["name"]: [expand(r["trace"], r["evaluations"]) for r in o["runs"]] for o in data["optimizers"]}
    drawn = "%d of its %d optimizers" % (len(names), data["optimizers_with_runs"]) if data["subset"] else None
    title = "%s (n = %d), budget %d, %d seeds" % (data["objective"], data["dimension"], budget, data["seeds"])
    if drawn:
        title += ", " + drawn
    # The status comes from the run records, not the manifest (whose status a failed summary
    # stage can leave at "running").
    recorded, total = data["runs_recorded"], data["runs_expected"]
    if recorded < total:
        title += " - unfinished: %d of %d runs" % (recorded, total)
        print("%s is unfinished (status %s): %d of %d runs recorded" % (campaign, data["status"], recorded, total))
    elif data["status"] != "complete":
        print("%s: all %d runs are recorded but manifest.json says %s (gaitopt summarize sets it)" %
              (campaign, total, data["status"]))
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
    lines = data.get("reference_lines", [])
    for line in lines:
        ax.axhline(line["value"], color="black", linestyle="--", linewidth=1,
                   label="%s, f = %.3g" % (line["label"], line["value"]))
    if maximize:
        ax.set_ylabel("best feasible value so far (maximized)" if not lines else
                      "best feasible fitness so far (eq. 2, maximized)")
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
    for line in lines:
        ax.axhline(line["value"], color="black", linestyle="--", linewidth=1,
                   label="%s, f = %.3g" % (line["label"], line["value"]))
    if lines:
        ax.legend()
    if maximize:
        ax.set_ylabel("final best feasible value")
    else:
        ax.set_yscale("log")
        ax.set_ylabel("final best value")
    ax.set_title("Final best feasible value per run\n" + title)
    ax.grid(alpha=0.3, axis="y")
    save(fig, campaign, "final.png", 110)

    # ECDF over 51 targets.
    if maximize:
        finite = [c[np.isfinite(c)] for n in names for c in runs[n] if np.any(np.isfinite(c))]
        best = max([np.max(c) for c in finite], default=np.nan)
        if lines:  # from the reference (the manual gait) to the best found
            low, low_what = lines[0]["value"], "%.3g (%s)" % (lines[0]["value"], lines[0]["label"])
        else:  # from the worst first feasible value of a run to the best found
            low = min([c[0] for c in finite], default=np.nan)
            low_what = "%.3g (the worst first feasible value)" % low
        best = max(best, low)
        targets = np.linspace(low, best, 51)
        reached = lambda curve, t: curve >= t  # noqa: E731
        what = "51 targets evenly spaced in [%s, %.3f (best found)]" % (low_what, best)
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
    if data.get("two_objective"):
        plot_fronts(data, names, style)
    if data.get("transfer"):
        return plot_transfer(data)
    return 0


def plot_sweep(data):
    folder = data["dir"]
    values = data["values"]
    numeric = data["numbers"] is not None
    xs = list(data["numbers"]) if numeric else list(range(len(values)))
    fig, ax = plt.subplots(figsize=(8, 5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    series = data["series"]
    for k, line in enumerate(series):
        name = line["optimizer"]
        pts = [(xs[p["index"]], number(p["median"]), number(p["q25"]), number(p["q75"])) for p in line["points"]]
        if not pts:
            continue
        pts.sort()
        x = np.array([p[0] for p in pts])
        med = np.array([p[1] for p in pts])
        lo = med - np.array([p[2] for p in pts])
        hi = np.array([p[3] for p in pts]) - med
        ax.errorbar(x + (k - len(series) / 2) * 0.0, med, yerr=[lo, hi], marker="o", capsize=4,
                    color=colors[k % len(colors)], label=name)
    if numeric and min(xs) > 0 and max(xs) / min(xs) > 20:
        ax.set_xscale("log")
    if not numeric:
        ax.set_xticks(xs)
        ax.set_xticklabels(values)
    # The reference lines every swept campaign shares (a swept weight moves the manual gait's).
    shared = None
    for campaign in data["campaigns"]:
        these = [(line["label"], line["value"]) for line in campaign.get("reference_lines", [])]
        shared = these if shared is None or shared == these else []
    for label, value in shared or []:
        ax.axhline(value, color="black", linestyle="--", linewidth=1, label="%s, f = %.3g" % (label, value))
    if data["maximize"]:
        ax.set_ylabel("final best feasible value (median, IQR bars)")
    else:
        ax.set_yscale("log")
        ax.set_ylabel("final best value (median, IQR bars)")
    ax.set_xlabel(data["param"])
    ax.set_title("Sweep of %s" % data["param"])
    ax.grid(alpha=0.3)
    ax.legend()
    save(fig, folder, "sweep.png", 110)
    for campaign in data["campaigns"]:
        plot_campaign(campaign)
    print("wrote %s/sweep.png" % folder)
    return 0


PLOTS = {"campaign": plot_campaign, "sweep": plot_sweep, "sensitivity": plot_sensitivity,
         "replay": plot_replay, "calibration": plot_calibration, "landscape": plot_landscape}


def main(path):
    if path == "-":
        data = json.load(sys.stdin)
    else:
        with open(path) as f:
            data = json.load(f)
    if data.get("version") != 1 or data.get("kind") not in PLOTS:
        sys.stderr.write("%s is not gaitopt plot data of version 1 (kind %s): expected the JSON that "
                         "gaitopt plot writes\n" % (path, data.get("kind")))
        return 2
    return PLOTS[data["kind"]](data)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.stderr.write("usage: plot.py PLOT_DATA.json (the JSON gaitopt plot writes; - for stdin)\n")
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
