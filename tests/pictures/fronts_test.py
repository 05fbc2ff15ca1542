#!/usr/bin/python3
"""fronts.png draws what a two-objective campaign's records say (docs/two-objectives.md, "Plot").

Usage: fronts_test.py GAITOPT [SCRATCH_DIR]

A small gait2 campaign (NSGA-II, 2 seeds of 40 evaluations, short walks) is plotted, and the
picture is read back against the records alone (trace.csv and manifest.json):
  - every run's feasible non-dominated front: a point of the optimizer's colour at each front
    point, and that colour nowhere in the plot area but on the fronts' staircases;
  - the hypervolume's reference point (its two grey lines), the manual and Table 2 gaits (black
    hollow markers) and the weighted sum's optimum (a gold star on the front point of the best
    eq. (2) value) where the manifest and the traces put them;
  - moving one front point in a copy of the records moves it in the picture (the old picture no
    longer matches the new records, and the pixels that change lie in the plot area around
    that point: not the title, the legend or the axes);
  - a front point whose evaluation is marked infeasible disappears (fronts count feasible
    gaits only);
  - the same records give the same pixels.
"""
import os
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from picture_util import (check, copy_folder, finish, gaitopt, num, read_json, read_rows, reports,  # noqa: E402
                          run_folders, scratch, write_rows)
from picture_pixels import (TAB10, Axes, autoscale, colour_mask, coverage, difference_box, find_frames,  # noqa: E402
                            load_png, np, strays, tick_problems)
from picture_text import legend_problems  # noqa: E402

OPTIMIZER = "pagmo.nsga2"
TOL = 3.5  # pixels: a marker is within this of where the data put it
LINE_TOL = 4.5  # pixels: every pixel of a front (line 2.3 px wide, markers 4.6 px) is this close
GREY, GOLD = (0.502, 0.502, 0.502), (1.0, 0.843, 0.0)


def front_of(points):
    """The non-dominated (distance maximized, sway minimized) points, by increasing distance."""
    unique = sorted(set(points))
    return [p for p in unique if not any(q != p and q[0] >= p[0] and q[1] <= p[1] for q in unique)]


def expected(campaign):
    """What fronts.png must show, from the records: each run's front [(d, s)], the value of each
    front point, the reference point, the reference gaits."""
    manifest = read_json(os.path.join(campaign, "manifest.json"))
    fronts, value = [], {}
    for run in run_folders(campaign, OPTIMIZER):
        points = []
        for r in read_rows(os.path.join(run, "trace.csv")):
            if r["feasible"] == "1" and r["distance_m"] and r["sway_m"]:
                p = (float(r["distance_m"]), float(r["sway_m"]))
                points.append(p)
                value[p] = max(value.get(p, -np.inf), num(r["value"]))
        fronts.append(front_of(points))
    gaits = manifest["reference_gaits"]
    return {"fronts": fronts, "value": value, "ref": manifest["reference_point"],
            "gaits": [(gaits[k]["distance_m"], gaits[k]["sway_m"]) for k in ("manual", "paper_table2")]}


def axes_of(image, want):
    frames = find_frames(image)
    assert len(frames) == 1, "expected one axes frame in fronts.png, found %s" % (frames,)
    points = [p for f in want["fronts"] for p in f] + want["gaits"]
    xlim = autoscale([p[0] for p in points] + [want["ref"][0]])
    ylim = autoscale([p[1] for p in points] + [want["ref"][1]])
    return Axes(frames[0], xlim, ylim)


def staircase(front):
    """matplotlib's step(where="pre") through the front: the boundary of what it dominates."""
    xs, ys = [front[0][0]], [front[0][1]]
    for (d0, _), (d1, s1) in zip(front, front[1:]):
        xs += [d0, d1]
        ys += [s1, s1]
    return xs, ys


def segments_of(ax, fronts):
    segs = []
    for front in fronts:
        if front:
            xs, ys = staircase(front)
            pts = ax.pixels(xs, ys)
            segs += [(pts[i], pts[i + 1]) for i in range(len(pts) - 1)] + [(pts[0], pts[0])]
    return segs


def near(mask, at, radius):
    """How many pixels of mask lie within radius of the pixel position at."""
    c, r = at
    rows, cols = np.ogrid[:mask.shape[0], :mask.shape[1]]
    return int(np.count_nonzero(mask & ((cols - c) ** 2 + (rows - r) ** 2 <= radius ** 2)))


def centre_of(mask, at, radius):
    c, r = at
    rows, cols = np.nonzero(mask)
    keep = (cols - c) ** 2 + (rows - r) ** 2 <= radius ** 2
    if not keep.any():
        return None
    return ((cols[keep].min() + cols[keep].max()) / 2, (rows[keep].min() + rows[keep].max()) / 2)


@reports
def problems(image, want):
    """What in the picture disagrees with the records (empty: it shows them)."""
    out = []
    ax = axes_of(image, want)
    out += tick_problems(image, ax, "fronts")
    out += legend_problems(image, "fronts", ax.frame, [(OPTIMIZER, TAB10[0])], 8)
    colour = colour_mask(image, TAB10[0], min_alpha=0.6)
    inside = ax.inside(colour)
    segs = segments_of(ax, want["fronts"])
    front_points = [p for f in want["fronts"] for p in f]
    best = max(front_points, key=lambda p: want["value"][p])
    star = ax.pixels(*best)
    for k, front in enumerate(want["fronts"]):
        for d, s in front:
            at = ax.pixels(d, s)
            if np.hypot(*(at - star)) < 11:
                continue  # under the star (16 pt), checked below
            if near(colour, at, TOL) < 4:
                out.append("run %d: no front point drawn at (%.4f m, %.4f m) = pixel (%.0f, %.0f)"
                           % (k + 1, d, s, at[0], at[1]))
    stray = strays(inside, segs, LINE_TOL)
    if len(stray) > 2:
        out.append("%d pixels of the front colour lie off every front of the records, e.g. at %s"
                   % (len(stray), stray[:3].tolist()))
    covered = coverage(inside, segs, TOL)
    if covered < 0.9:
        out.append("only %.0f %% of the fronts' staircases are drawn" % (100 * covered))
    # The reference point: a solid grey vertical line at its distance, a dotted one at its sway.
    grey = ax.inside(colour_mask(image, GREY, min_alpha=0.3, tol=0.06))  # thin: antialiased
    left, top, right, bottom = ax.frame
    c, r = int(round(ax.col(want["ref"][0]))), int(round(ax.row(want["ref"][1])))
    if not (left < c < right and grey[int(top) + 3:int(bottom) - 2, c - 1:c + 2].any(axis=1).mean() > 0.8):
        out.append("no vertical reference line at distance %.3f m (column %d)" % (want["ref"][0], c))
    if not (top < r < bottom and grey[r - 1:r + 2, int(left) + 3:int(right) - 2].any(axis=0).mean() > 0.3):
        out.append("no dotted reference line at sway %.3f m (row %d)" % (want["ref"][1], r))
    # The manual and Table 2 gaits: black hollow markers centred on their objectives.
    dark = ax.inside(image.max(axis=2) < 0.35, inset=1)
    for name, g in zip(("manual gait", "Table 2 gait"), want["gaits"]):
        at = ax.pixels(*g)
        centre = centre_of(dark, at, 9)
        if centre is None or np.hypot(centre[0] - at[0], centre[1] - at[1]) > 2.5 or near(dark, at, 9) < 20:
            out.append("%s (%.4f m, %.4f m) not marked at pixel (%.0f, %.0f) (dark pixels centred at %s)"
                       % (name, g[0], g[1], at[0], at[1], centre))
    # The weighted sum's optimum: the front point of the best eq. (2) value, a gold star.
    at = star
    gold = colour_mask(image, GOLD, min_alpha=0.9, tol=0.05)
    centre = centre_of(gold, at, 14)
    if centre is None or np.hypot(centre[0] - at[0], centre[1] - at[1]) > 3 or near(gold, at, 14) < 40:
        out.append("no star at the best eq. (2) front point (%.4f m, %.4f m), pixel (%.0f, %.0f); gold centred at %s"
                   % (best[0], best[1], at[0], at[1], centre))
    return out


def move_a_front_point(campaign, want):
    """Moves one interior front point of run 1 (neither the star nor on the limits) to the middle
    of its neighbours: the front keeps its points and the axes their limits. Returns (old, new)."""
    ax_lims = [p for f in want["fronts"] for p in f] + want["gaits"]
    extremes = {min(p[0] for p in ax_lims), max(p[0] for p in ax_lims),
                min(p[1] for p in ax_lims), max(p[1] for p in ax_lims)}
    best = max((p for f in want["fronts"] for p in f), key=lambda p: want["value"][p])
    front = want["fronts"][0]
    candidates = []
    for i in range(1, len(front) - 1):
        p = front[i]
        if p == best or p[0] in extremes or p[1] in extremes:
            continue
        new = ((front[i - 1][0] + p[0]) / 2, (front[i - 1][1] + front[i + 1][1]) / 2)
        span = (max(p[0] for p in ax_lims) - min(p[0] for p in ax_lims),
                max(p[1] for p in ax_lims) - min(p[1] for p in ax_lims))
        candidates.append((np.hypot((new[0] - p[0]) / span[0], (new[1] - p[1]) / span[1]), p, new))
    assert candidates, "run 1's front has no interior point to move: %s" % front
    _, old, new = max(candidates)
    trace = os.path.join(run_folders(campaign, OPTIMIZER)[0], "trace.csv")
    rows = read_rows(trace)
    for r in rows:
        if r["distance_m"] and r["sway_m"] and (float(r["distance_m"]), float(r["sway_m"])) == old:
            r["distance_m"], r["sway_m"] = repr(new[0]), repr(new[1])
    write_rows(trace, rows)
    return old, new


def drop_a_front_point(campaign, want):
    """Marks the evaluations of one interior front point of run 2 infeasible. Returns the point."""
    front = want["fronts"][1]
    best = max((p for f in want["fronts"] for p in f), key=lambda p: want["value"][p])
    inner = [p for p in front[1:-1] if p != best]
    assert inner, "run 2's front has no interior point to drop: %s" % front
    point = inner[len(inner) // 2]
    trace = os.path.join(run_folders(campaign, OPTIMIZER)[1], "trace.csv")
    rows = read_rows(trace)
    for r in rows:
        if r["distance_m"] and (float(r["distance_m"]), float(r["sway_m"])) == point:
            r["feasible"] = "0"
    write_rows(trace, rows)
    return point


def main(argv):
    started = time.time()
    binary, work = argv[1], scratch(argv)
    campaign = os.path.join(work, "gait2")
    gaitopt(binary, "compare", "--objective", "gait2", "--optimizers", OPTIMIZER, "--budget", 40, "--seeds", 2,
            "--set", "sim.step_time=0.1", "--set", "sim.settle_time=0.1", "--threads", 1, "--out", campaign,
            "--quiet")
    moved = copy_folder(campaign, os.path.join(work, "moved"))
    dropped = copy_folder(campaign, os.path.join(work, "dropped"))
    again = copy_folder(campaign, os.path.join(work, "again"))
    want = expected(campaign)
    old, new = move_a_front_point(moved, want)
    gone = drop_a_front_point(dropped, want)
    for folder in (campaign, moved, dropped, again):
        gaitopt(binary, "plot", folder)
    picture = {f: load_png(os.path.join(f, "fronts.png")) for f in (campaign, moved, dropped, again)}
    want_moved, want_dropped = expected(moved), expected(dropped)

    check("the fronts, reference point, reference gaits and star are drawn where the records say",
          problems(picture[campaign], want))
    check("after a front point moves, the picture shows the moved records",
          problems(picture[moved], want_moved))
    check("the picture of the original records does not pass for the moved records",
          [] if problems(picture[campaign], want_moved) else ["no difference found"])
    check("the picture of the moved records does not pass for the original records",
          [] if problems(picture[moved], want) else ["no difference found"])
    ax = axes_of(picture[campaign], want)
    shift = np.hypot(*(ax.pixels(*new) - ax.pixels(*old)))
    assert shift > 3 * LINE_TOL, "the moved point moves only %.1f pixels: too little to see" % shift
    box = difference_box(picture[campaign], picture[moved])
    region = ax.pixels([old[0], new[0]], [old[1], new[1]])
    front = want["fronts"][0]
    i = front.index(old)
    around = ax.pixels([front[i - 1][0], front[i + 1][0]], [front[i - 1][1], front[i + 1][1]])
    lo, hi = np.minimum(region.min(0), around.min(0)) - 8, np.maximum(region.max(0), around.max(0)) + 8
    left, top, right, bottom = ax.frame
    check("moving one front point changes only pixels inside the plot area around it",
          ["the pictures are identical"] if box is None else
          [] if (box[0] > left and box[2] < right and box[1] > top and box[3] < bottom and
                 box[0] >= lo[0] and box[2] <= hi[0] and box[1] >= lo[1] and box[3] <= hi[1])
          else ["changed pixels span %s; the plot area is %s and the moved point's neighbourhood %s"
                % (box, ax.frame, (lo.tolist(), hi.tolist()))])
    check("a front point marked infeasible is not drawn (and the rest still is)",
          problems(picture[dropped], want_dropped) +
          ([] if gone not in [p for f in want_dropped["fronts"] for p in f] else ["still on the front"]) +
          ([] if problems(picture[campaign], want_dropped) else ["the original picture passes too"]))
    box = difference_box(picture[campaign], picture[again])
    check("the same records render to the same pixels",
          [] if box is None else ["the pictures differ in %s" % (box,)])
    finish(started)


if __name__ == "__main__":
    main(sys.argv)
