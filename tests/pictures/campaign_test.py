#!/usr/bin/python3
"""convergence.png, final.png and ecdf.png draw what a campaign's traces say (docs/records.md,
docs/analysis.md "How to read the statistics").

Usage: campaign_test.py GAITOPT [SCRATCH_DIR]

Two small campaigns of CMA-ES and random search, 3 seeds each: the sphere (n = 3, 60
evaluations; minimized, log axes) and the gait (30 evaluations, short walks; maximized). Each
figure is read back against the runs' trace.csv alone (best_feasible column), the optimizers
ranked by final median, best first, and coloured tab10[0], tab10[1] in that order:
  - convergence: each optimizer's median best-so-far curve in its colour where the traces put it
    (no pixel of that colour elsewhere in the plot area), its IQR band in a light tint of it
    between the 25 and 75 % quantiles, and for the gait the manual gait's line at f = 0.2;
  - final: a dot in the optimizer's colour at every run's final best value, the best-ranked
    optimizer's dots left of the next one's, and one box median line per optimizer at its median;
  - ECDF: each optimizer's fraction of (run, target) pairs reached, over 51 targets, as a step
    curve in its colour;
  - when one run's trace improves (a copy of the records edited), all three figures change, show
    the new traces, and the old figures no longer pass for the new traces;
  - the same records render to the same pixels.
"""
import os
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from picture_util import (check, copy_folder, finish, gaitopt, num, read_json, read_rows, reports,  # noqa: E402
                          run_folders, scratch, write_rows)
from picture_pixels import (TAB10, Axes, autoscale, blobs, colour_mask, curve_segments, difference_box,  # noqa: E402
                            find_frames, line_problems, load_png, major_ticks, np, polyline_distance,
                            tick_problems)
from picture_text import legend_problems, text_problems  # noqa: E402

FIGURES = ("convergence", "final", "ecdf")
LINE_TOL = 3.5  # pixels: a 1.5 pt line, antialiased, within this of the records' curve
LEGEND_SIZE = 10 * 0.833  # "small"


def expected(campaign):
    """What the three figures must show, from manifest.json and the traces alone."""
    manifest = read_json(os.path.join(campaign, "manifest.json"))
    maximize = manifest["sense"] == "maximize"
    budget = int(manifest["config"]["budget"])
    worst = -np.inf if maximize else np.inf
    runs = {}
    for name in manifest["config"]["optimizers"]:
        curves = []
        for run in run_folders(campaign, name):
            c = np.array([num(r["best_feasible"]) for r in read_rows(os.path.join(run, "trace.csv"))])
            c = np.concatenate([c, np.full(budget - len(c), c[-1] if len(c) else np.nan)])[:budget]
            curves.append(np.where(np.isnan(c), worst, c))  # not yet feasible: the worst value
        runs[name] = np.array(curves)
    final_median = {n: np.median(m[:, -1]) for n, m in runs.items()}
    names = sorted(runs, key=lambda n: -final_median[n] if maximize else final_median[n])
    return {"maximize": maximize, "budget": budget, "names": names, "runs": runs}


def series_colours(k, count):
    """The colours a median line of series k shows: its own, and tinted by the IQR bands of the
    series drawn after it (alpha 0.2 each)."""
    out = [np.array(TAB10[k])]
    for j in range(k + 1, count):
        out += [0.8 * c + 0.2 * np.array(TAB10[j]) for c in out]
    return out


def mask_any(image, colours, **kw):
    m = np.zeros(image.shape[:2], dtype=bool)
    for c in colours:
        m |= colour_mask(image, c, **kw)
    return m


def one_frame(image, what):
    frames = find_frames(image)
    assert len(frames) == 1, "%s: expected one axes frame, found %s" % (what, frames)
    return frames[0]


def quantiles(m):
    with np.errstate(invalid="ignore"):
        q = np.percentile(m, [25, 50, 75], axis=0)
    return np.where(np.isfinite(q), q, np.nan)


@reports
def convergence_problems(image, want):
    out = []
    x = np.arange(1, want["budget"] + 1)
    q = {n: quantiles(want["runs"][n]) for n in want["names"]}
    ys = [q[n] for n in want["names"]] + ([0.2] if want["maximize"] else [])
    log = not want["maximize"]
    ax = Axes(one_frame(image, "convergence"), autoscale(x), autoscale(np.concatenate([np.ravel(v) for v in ys]), log),
              ylog=log)
    out += tick_problems(image, ax, "convergence")
    out += legend_problems(image, "convergence", ax.frame, [("%s (%d runs)" % (n, len(want["runs"][n])), TAB10[k])
                                                           for k, n in enumerate(want["names"])], LEGEND_SIZE)
    count = len(want["names"])
    for k, name in enumerate(want["names"]):
        segs = curve_segments(ax, x, q[name][1])
        line = ax.inside(mask_any(image, series_colours(k, count), min_alpha=0.85, tol=0.08))
        out += line_problems("convergence, %s's median" % name, line, segs, LINE_TOL, 0.9 if k % 4 == 0 else 0.5)
        # The band: a light tint of the colour, only between the quartiles (drawn linearly between
        # evaluations, in pixels).
        band = ax.inside(colour_mask(image, TAB10[k], min_alpha=0.12, max_alpha=0.3, tol=0.03))
        rows, cols = np.nonzero(band)
        upper, lower = ax.row(q[name][2]), ax.row(q[name][0])
        px = ax.col(x)
        ok = np.isfinite(upper) & np.isfinite(lower)
        ends = (cols >= px[ok][0] - LINE_TOL) & (cols <= px[ok][-1] + LINE_TOL)
        within = np.zeros(len(cols), dtype=bool)
        for dc in np.arange(-LINE_TOL, LINE_TOL + 0.01, 0.5):  # near a steep edge: a column aside
            hi = np.interp(cols + dc, px[ok], np.fmin(upper, lower)[ok])  # beyond the ends: the end's
            lo = np.interp(cols + dc, px[ok], np.fmax(upper, lower)[ok])
            within |= (rows >= hi - LINE_TOL) & (rows <= lo + LINE_TOL)
        off = ~(within & ends)
        if off.any():  # the median line's own antialiased edges are light tints of it too
            off[off] = polyline_distance(np.stack([cols[off], rows[off]], 1), segs) > LINE_TOL
        if np.count_nonzero(off) > 5:
            out.append("convergence, %s's IQR band: %d pixels of its tint outside the quartiles, e.g. %s"
                       % (name, np.count_nonzero(off), np.stack([cols[off], rows[off]], 1)[:3].tolist()))
        if len(rows) < 100:
            out.append("convergence, %s's IQR band is missing (%d pixels of its tint)" % (name, len(rows)))
    if want["maximize"]:
        r = int(round(ax.row(0.2)))
        dark = ax.inside(image.max(axis=2) < 0.35)
        left, _, right, _ = (int(v) for v in ax.frame)
        if dark[r - 1:r + 2, left + 3:right - 2].any(axis=0).mean() < 0.5:
            out.append("convergence: no dashed line at the manual gait's f = 0.2 (row %d)" % r)
    return out


@reports
def final_problems(image, want):
    out = []
    finals = {n: want["runs"][n][:, -1] for n in want["names"]}
    every = np.concatenate([finals[n] for n in want["names"]] + ([[0.2]] if want["maximize"] else []))
    log = not want["maximize"]
    frame = one_frame(image, "final")
    ax = Axes(frame, (0, 1), autoscale(every, log), ylog=log)  # x: the boxes, found by their ticks
    out += tick_problems(image, ax, "final", sides="y")
    ticks = major_ticks(image, ax, "x")
    if len(ticks) != len(want["names"]):
        return out + ["final: %d boxes expected, %d x ticks found" % (len(want["names"]), len(ticks))]
    ink = image.min(axis=2) < 0.75  # any line (not the light grid)
    previous_right = -np.inf
    for k, (c, name) in enumerate(zip(ticks, want["names"])):
        # The box's label: the optimizers in rank order.
        out += text_problems(image, "final, label of box %d" % (k + 1), (c - 80, frame[3] + 4, c + 80, frame[3] + 30),
                             name, want["names"], 10)
        values = finals[name][np.isfinite(finals[name])]  # a run without a feasible point has no dot
        if not len(values):
            continue
        # The box's median line, across the box (whatever its colour).
        r, c = ax.row(np.median(values)), int(round(c))
        if not any(ink[row, c - 15:c + 16].all() for row in range(int(r) - 2, int(r) + 3)):
            out.append("final: no median line across %s's box at its median %.6g (row %.0f)" % (name, np.median(values), r))
        # A dot of the optimizer's colour at every run's final value, right of the better ones'.
        mask = ax.inside(colour_mask(image, TAB10[k], min_alpha=0.9, tol=0.1))
        lines = np.zeros_like(mask)  # lines of the same colour (a box's median line): not dots
        for row in np.unique(np.nonzero(mask)[0]):
            padded = np.concatenate(([False], mask[row], [False]))
            edges = np.flatnonzero(padded[1:] != padded[:-1])
            for a, b in zip(edges[0::2], edges[1::2]):
                if b - a >= 20:
                    lines[row, a:b] = True
        dots = blobs(mask & ~lines, gap=3)  # a dot on such a line: two halves, one dot
        dots = [d for d in dots if (d[2] - d[0] + 1) * (d[3] - d[1] + 1) >= 9]
        rows = ax.row(values)
        for v, r in zip(values, rows):
            if not any(d[1] - 2 <= r <= d[3] + 2 for d in dots):
                out.append("final: no %s dot at its run's final value %.6g (row %.0f); dots span rows %s"
                           % (name, v, r, [(d[1], d[3]) for d in dots]))
        for d in dots:
            if not any(d[1] - 2 <= r <= d[3] + 2 for r in rows):
                out.append("final: a %s dot at rows %d-%d matches no run's final value" % (name, d[1], d[3]))
        if dots:
            if min(d[0] for d in dots) <= previous_right:
                out.append("final: %s's dots are not right of the better-ranked optimizer's" % name)
            previous_right = max(d[2] for d in dots)
    return out


def ecdf_curve(want, name):
    """The fraction of (run, target) pairs reached after each evaluation, 51 targets (gait: evenly
    spaced from the manual gait's 0.2 to the campaign's best; test functions: log-spaced 1e2 to
    1e-8)."""
    m = want["runs"][name]
    if want["maximize"]:
        best = max(0.2, max(np.max(want["runs"][n][np.isfinite(want["runs"][n])], initial=-np.inf)
                            for n in want["names"]))
        targets = np.linspace(0.2, best, 51)
        hit = m[:, :, None] >= targets
    else:
        targets = np.logspace(2, -8, 51)
        hit = m[:, :, None] <= targets
    reached = np.maximum.accumulate(hit, axis=1)  # best-so-far: once reached, reached
    return reached.sum(axis=(0, 2)) / (m.shape[0] * len(targets))


@reports
def ecdf_problems(image, want):
    out = []
    x = np.arange(1, want["budget"] + 1)
    ax = Axes(one_frame(image, "ecdf"), autoscale(x, log=True), (0, 1), xlog=True)
    out += tick_problems(image, ax, "ecdf")
    out += legend_problems(image, "ecdf", ax.frame, [(n, TAB10[k]) for k, n in enumerate(want["names"])], LEGEND_SIZE)
    count = len(want["names"])
    for k, name in enumerate(want["names"]):
        y = ecdf_curve(want, name)
        xs = np.repeat(x, 2)[1:]  # step(where="post"): along, then up
        ys = np.repeat(y, 2)[:-1]
        line = ax.inside(colour_mask(image, TAB10[k], min_alpha=0.85, tol=0.08), inset=1)
        # Later series' lines are drawn over earlier ones where they coincide.
        out += line_problems("ecdf, %s" % name, line, curve_segments(ax, xs, ys), LINE_TOL,
                             (0.75 if k % 4 == 0 else 0.4) if k == count - 1 else 0.5)
    return out


CHECKS = {"convergence": convergence_problems, "final": final_problems, "ecdf": ecdf_problems}


def improve_runs(campaign, want):
    """Edits the traces of two runs of the worst-ranked optimizer, as a record would say it: from
    the middle of the budget (and 3/4 of it) on, they find points better than any of the
    campaign's, so that its median, its rank and its colour change."""
    name = want["names"][-1]
    every = np.concatenate([want["runs"][n].ravel() for n in want["names"]])
    every = every[np.isfinite(every)]
    for k, run in enumerate(run_folders(campaign, name)[:2]):
        trace = os.path.join(run, "trace.csv")
        rows = read_rows(trace)
        better = every.max() + 0.02 * (k + 1) if want["maximize"] else every.min() / 30 ** (k + 1)
        at = len(rows) // 2 + k * len(rows) // 4
        rows[at]["value"] = rows[at]["penalized"] = repr(better)
        rows[at]["feasible"] = "1"
        for r in rows[at:]:
            r["best"] = r["best_feasible"] = repr(better)
        write_rows(trace, rows)


def test_campaign(binary, work, label, args):
    campaign = os.path.join(work, label)
    gaitopt(binary, "compare", *args, "--optimizers", "cmaes,random", "--seeds", 3, "--threads", 1,
            "--out", campaign, "--quiet")
    changed = copy_folder(campaign, os.path.join(work, label + "-changed"))
    again = copy_folder(campaign, os.path.join(work, label + "-again"))
    want = expected(campaign)
    improve_runs(changed, want)
    want_changed = expected(changed)
    assert want_changed["names"] != want["names"], "the edit should change the ranking"
    for folder in (campaign, changed, again):
        gaitopt(binary, "plot", folder)
    picture = {(f, fig): load_png(os.path.join(f, fig + ".png")) for f in (campaign, changed, again) for fig in FIGURES}
    for fig in FIGURES:
        check("%s: %s.png draws the traces (ranked colours, curves where the records say)" % (label, fig),
              CHECKS[fig](picture[campaign, fig], want))
        check("%s: %s.png of an improved run draws the new traces" % (label, fig),
              CHECKS[fig](picture[changed, fig], want_changed))
        box = difference_box(picture[campaign, fig], picture[changed, fig])
        frame = one_frame(picture[campaign, fig], fig)
        check("%s: %s.png changes inside the plot area when a run's trace changes" % (label, fig),
              ["identical pictures"] if box is None else
              [] if isinstance(box, str) or (box[0] < frame[2] and box[2] > frame[0] and box[1] < frame[3] and
                                             box[3] > frame[1]) else ["only %s changed, outside %s" % (box, frame)])
        check("%s: %s.png of the old traces does not pass for the new ones" % (label, fig),
              [] if CHECKS[fig](picture[campaign, fig], want_changed) else ["no difference found"])
        box = difference_box(picture[campaign, fig], picture[again, fig])
        check("%s: %s.png is the same pixels when re-plotted from identical records" % (label, fig),
              [] if box is None else ["the pictures differ in %s" % (box,)])


def main(argv):
    started = time.time()
    binary, work = argv[1], scratch(argv)
    test_campaign(binary, work, "sphere", ["--objective", "sphere", "--dim", 3, "--budget", 60])
    test_campaign(binary, work, "gait", ["--objective", "gait", "--budget", 30, "--set", "sim.step_time=0.1",
                                         "--set", "sim.settle_time=0.1"])
    finish(started)


if __name__ == "__main__":
    main(sys.argv)
