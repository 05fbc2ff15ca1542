#!/usr/bin/python3
"""transfer.png draws what transfer.csv says (docs/instances.md, "Transfer").

Usage: transfer_test.py GAITOPT [SCRATCH_DIR]

A small gait campaign (CMA-ES and random search, 3 seeds of 20 evaluations, short walks) is
walked on 3 held-out robots (gaitopt transfer), plotted, and transfer.png is read back against
transfer.csv alone, optimizers in the file's order, coloured tab10[0], tab10[1]:
  - left: a dot in the optimizer's colour at each run's fitness on the campaign's robot
    (instance 0), left of its tick; right of it a box in a light tint of the colour spanning the
    quartiles of the runs' median fitness on the held-out robots, with a black median line;
  - right: one bar per optimizer in its colour, as high as the feasible share of its held-out
    walks (the axis runs 0 to 1);
  - the reference gaits' lines (transfer_references.csv): the manual gait's dashed black line at
    its median fitness on the held-out robots, the Table 2 gait's dotted grey one at its own;
  - when transfer.csv changes (one held-out walk's fitness and feasibility), both panels change
    and show the new file, and the old picture no longer passes for it;
  - the same records render to the same pixels.
"""
import os
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from picture_util import (check, copy_folder, finish, gaitopt, num, read_rows, reports, scratch, write_rows)  # noqa: E402
from picture_pixels import (TAB10, Axes, autoscale, blobs, colour_mask, difference_box, find_frames,  # noqa: E402
                            load_png, major_ticks, np, tick_problems)
from picture_text import text_problems  # noqa: E402


def expected(campaign):
    rows = read_rows(os.path.join(campaign, "transfer.csv"))
    names = []
    for r in rows:
        if r["optimizer"] not in names:
            names.append(r["optimizer"])
    out = {"names": names, "own": {}, "medians": {}, "share": {}}
    for n in names:
        mine = [r for r in rows if r["optimizer"] == n]
        seeds = sorted({int(r["seed"]) for r in mine})
        own, medians, walks = [], [], []
        for s in seeds:
            runs = [r for r in mine if int(r["seed"]) == s]
            own += [num(r["value"]) for r in runs if r["instance"] == "0"]
            held = [r for r in runs if r["instance"] != "0"]
            values = [num(r["value"]) for r in held]
            medians.append(np.median([v if np.isfinite(v) else -np.inf for v in values]))
            walks += [r["feasible"] == "1" for r in held]
        out["own"][n], out["medians"][n], out["share"][n] = np.array(own), np.array(medians), np.mean(walks)
    references = read_rows(os.path.join(campaign, "transfer_references.csv"))
    for gait in ("manual", "paper_table2"):
        values = [num(r["value"]) for r in references if r["optimizer"] == gait and r["instance"] != "0"]
        out[gait] = float(np.median([v if np.isfinite(v) else -np.inf for v in values]))
    return out


def x_from_ticks(image, frame, count):
    """A panel's x limits from its ticks at 0, 1, ... (one per optimizer)."""
    probe = Axes(frame, (0, 1), (0, 1))
    ticks = major_ticks(image, probe, "x")
    assert len(ticks) == count, "expected %d x ticks, found %s" % (count, ticks)
    unit = (ticks[-1] - ticks[0]) / (count - 1)
    return (-(ticks[0] - frame[0]) / unit, (frame[2] - ticks[0]) / unit)


@reports
def problems(image, want):
    out = []
    frames = find_frames(image)
    if len(frames) != 2:
        return ["expected two panels, found frames %s" % (frames,)]
    names = want["names"]
    values = np.concatenate([want["own"][n] for n in names] + [want["medians"][n] for n in names] +
                            [[want["manual"], want["paper_table2"]]])
    ax = Axes(frames[0], x_from_ticks(image, frames[0], len(names)), autoscale(values))
    out += tick_problems(image, ax, "transfer, left", sides="y")
    for k, n in enumerate(names):
        c = ax.col(k)
        out += text_problems(image, "transfer, left label %d" % (k + 1), (c - 80, ax.frame[3] + 4, c + 80, ax.frame[3] + 30),
                             n, names, 10)
    dark = image.max(axis=2) < 0.35
    for k, n in enumerate(names):
        # Dots: the runs on the campaign's robot, left of the tick.
        dots = ax.inside(colour_mask(image, TAB10[k], min_alpha=0.9, tol=0.1))
        lo, hi = int(ax.col(k - 0.35)), int(ax.col(k - 0.05))
        dots[:, :lo] = False
        dots[:, hi:] = False
        found = [d for d in blobs(dots) if (d[2] - d[0] + 1) * (d[3] - d[1] + 1) >= 9]
        rows = ax.row(want["own"][n])
        for v, r in zip(want["own"][n], rows):
            if not any(d[1] - 2 <= r <= d[3] + 2 for d in found):
                out.append("%s: no dot at its fitness %.4f on the campaign's robot (row %.0f; dots at rows %s)"
                           % (n, v, r, [(d[1], d[3]) for d in found]))
        for d in found:
            if not any(d[1] - 2 <= r <= d[3] + 2 for r in rows):
                out.append("%s: a dot at rows %d-%d matches no run on the campaign's robot" % (n, d[1], d[3]))
        # The box: a light tint of the colour between the quartiles of the held-out medians.
        medians = want["medians"][n][np.isfinite(want["medians"][n])]  # (the box leaves out failed runs)
        if not len(medians):
            continue
        q1, q2, q3 = np.percentile(medians, [25, 50, 75])
        c = int(round(ax.col(k + 0.2)))
        # (right of the box's centre: the lines from the dots end at its centre)
        b = int(round(ax.col(k + 0.28)))
        tint = colour_mask(image, TAB10[k], min_alpha=0.2, max_alpha=0.5, tol=0.06)[:, b - 2:b + 3].any(axis=1)
        top, bottom = ax.row(q3), ax.row(q1)
        inside = tint[int(np.ceil(top)) + 2:int(bottom) - 1]
        spread = np.nonzero(tint)[0]
        if bottom - top > 6 and (inside.mean() < 0.8 or len(spread) == 0 or spread.min() < top - 3 or
                                 spread.max() > bottom + 3):
            out.append("%s: the held-out box does not span the medians' quartiles %.4f..%.4f (rows %.0f..%.0f; "
                       "tint at rows %s..%s)" % (n, q1, q3, bottom, top, spread.min() if len(spread) else None,
                                                 spread.max() if len(spread) else None))
        r = ax.row(q2)
        if not dark[int(r) - 2:int(r) + 3, c - 3:c + 4].any(axis=0).all():
            out.append("%s: no black median line at the held-out median %.4f (row %.0f)" % (n, q2, r))
    r = int(round(ax.row(want["manual"])))
    left, _, right, _ = (int(v) for v in ax.frame)
    if dark[r - 1:r + 2, left + 3:right - 2].any(axis=0).mean() < 0.4:
        out.append("no dashed line at the manual gait's held-out median %.4f (row %d)" % (want["manual"], r))
    grey = (np.abs(image[:, :, :3] - 0.55).max(axis=2) < 0.12)  # (anti-aliased dots)
    r = int(round(ax.row(want["paper_table2"])))
    if grey[r - 3:r + 3, left + 3:right - 2].any(axis=0).mean() < 0.15:
        out.append("no dotted grey line at the Table 2 gait's held-out median %.4f (row %d)"
                   % (want["paper_table2"], r))
    # Right: bars as high as the feasible share of the held-out walks, on a 0..1 axis.
    bx = Axes(frames[1], x_from_ticks(image, frames[1], len(names)), (0, 1))
    out += tick_problems(image, bx, "transfer, right", sides="y")
    for k, n in enumerate(names):
        c = bx.col(k)
        out += text_problems(image, "transfer, right label %d" % (k + 1), (c - 50, bx.frame[3] + 4, c + 50, bx.frame[3] + 60),
                             n, names, 10, rotation=30)
    for k, n in enumerate(names):
        c = int(round(bx.col(k)))
        bar = colour_mask(image, TAB10[k], min_alpha=0.9, tol=0.1)[:, c - 2:c + 3].all(axis=1)
        bar = bx.inside(np.repeat(bar[:, None], image.shape[1], axis=1))[:, c]
        rows = np.nonzero(bar)[0]
        want_top = bx.row(want["share"][n])
        # (the grid lines are drawn over the bars: a few rows of another shade)
        if not len(rows) or abs(rows.min() - want_top) > 1.5 or rows.max() < bx.frame[3] - 3 or \
                len(rows) < 0.95 * (rows.max() - rows.min()):
            out.append("%s: the bar should rise to the feasible share %.3f (row %.0f); its colour spans rows %s"
                       % (n, want["share"][n], want_top, (rows.min(), rows.max()) if len(rows) else None))
    return out


def change(campaign, want):
    """In transfer.csv, one held-out walk of the last optimizer's first run: a failed one becomes
    feasible with the best fitness of the file (or, when none failed, its best one fails with the
    worst fitness): the optimizer's feasible share and that run's held-out median change."""
    path = os.path.join(campaign, "transfer.csv")
    rows = read_rows(path)
    name = want["names"][-1]
    held = [r for r in rows if r["optimizer"] == name and r["instance"] != "0"]
    seed = held[0]["seed"]
    mine = [r for r in held if r["seed"] == seed]
    failed = [r for r in mine if r["feasible"] != "1"]
    if failed:  # the worst walk becomes the best: the median moves up
        target = min(failed, key=lambda r: num(r["value"]))
        target["feasible"], target["value"] = "1", repr(max(num(r["value"]) for r in rows) + 0.01)
    else:  # the best walk becomes the worst: the median moves down
        target = max(mine, key=lambda r: num(r["value"]))
        target["feasible"], target["value"] = "0", repr(min(num(r["value"]) for r in rows) - 0.05)
    target["penalized"] = target["value"]
    write_rows(path, rows)


def main(argv):
    started = time.time()
    binary, work = argv[1], scratch(argv)
    campaign = os.path.join(work, "gait")
    gaitopt(binary, "compare", "--objective", "gait", "--optimizers", "cmaes,random", "--budget", 20,
            "--seeds", 3, "--set", "sim.step_time=0.1", "--set", "sim.settle_time=0.1", "--threads", 1,
            "--out", campaign, "--quiet")
    gaitopt(binary, "transfer", campaign, "--instances", 3, "--threads", 1)
    changed = copy_folder(campaign, os.path.join(work, "changed"))
    again = copy_folder(campaign, os.path.join(work, "again"))
    want = expected(campaign)
    change(changed, want)
    want_changed = expected(changed)
    for folder in (campaign, changed, again):
        gaitopt(binary, "plot", folder)
    picture = {f: load_png(os.path.join(f, "transfer.png")) for f in (campaign, changed, again)}
    check("transfer.png draws transfer.csv (dots, held-out boxes, feasible shares, reference gaits)",
          problems(picture[campaign], want))
    check("transfer.png of a changed transfer.csv draws the new file", problems(picture[changed], want_changed))
    check("transfer.png of the old file does not pass for the changed one",
          [] if problems(picture[campaign], want_changed) else ["no difference found"])
    frames = find_frames(picture[campaign])
    changed_where = []
    for name, f in zip(("left", "right"), frames):
        a = picture[campaign][int(f[1]) + 2:int(f[3]) - 1, int(f[0]) + 2:int(f[2]) - 1]
        b = picture[changed][int(f[1]) + 2:int(f[3]) - 1, int(f[0]) + 2:int(f[2]) - 1]
        if a.shape == b.shape and np.array_equal(a, b):
            changed_where.append("the %s panel's plot area did not change" % name)
    check("changing one held-out walk changes both panels' plot areas", changed_where)
    box = difference_box(picture[campaign], picture[again])
    check("transfer.png is the same pixels when re-plotted from identical records",
          [] if box is None else ["the pictures differ in %s" % (box,)])
    finish(started)


if __name__ == "__main__":
    main(sys.argv)
