#!/usr/bin/python3
"""sensitivity_heatmap.png and sensitivity_ranking.png draw what sensitivity.csv says
(docs/analysis.md, "Sensitivity").

Usage: sensitivity_test.py GAITOPT [SCRATCH_DIR]

A one-at-a-time sensitivity around the manual gait (5 parameters x 6 values, short walks) is
plotted and read back against sensitivity.csv alone:
  - heatmap: one cell per (parameter, value), parameters top to bottom in the file's order,
    values 0 to 1 left to right, each coloured viridis at its fitness scaled between the
    smallest and largest feasible fitness of the file; an infeasible point's cell is blank;
  - ranking: one bar per parameter, highest first, as high as the range of its feasible
    fitness, on an axis from 0;
  - when one point's fitness changes and another point is marked infeasible (a copy of the
    records edited), the heatmap changes in those two cells only, the changed point's cell
    takes its new colour and the other goes blank, the ranking's bars follow the new ranges, and
    the old pictures no longer pass for the new file;
  - the same records render to the same pixels.
"""
import os
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from picture_util import (check, copy_folder, finish, gaitopt, num, read_json, read_rows, reports, scratch,  # noqa: E402
                          write_rows)
from picture_pixels import (TAB10, Axes, colour_mask, difference_box, find_frames, load_png, major_ticks, np,  # noqa: E402
                            plt, tick_problems)
from picture_text import text_problems  # noqa: E402

VIRIDIS = plt.get_cmap("viridis")(np.linspace(0, 1, 256))[:, :3]


def expected(folder):
    meta = read_json(os.path.join(folder, "sensitivity.json"))
    points = int(meta["points"])
    rows = read_rows(os.path.join(folder, "sensitivity.csv"))
    names = []
    for r in rows:
        if r["parameter"] not in names:
            names.append(r["parameter"])
    grid = np.full((len(names), points), np.nan)
    for r in rows:
        j = int(round(float(r["value"]) * (points - 1)))
        if r["feasible"] == "1":
            grid[names.index(r["parameter"]), j] = num(r["fitness"])
    with np.errstate(all="ignore"):
        ranges = np.nan_to_num(np.nanmax(grid, axis=1) - np.nanmin(grid, axis=1))
    return {"names": names, "grid": grid, "ranges": ranges}


def cell_centre(frame, shape, i, j):
    left, top, right, bottom = frame
    return (left + (j + 0.5) / shape[1] * (right - left), top + (i + 0.5) / shape[0] * (bottom - top))


def heatmap_frame(image):
    frames = find_frames(image)  # (the colour bar is narrower than a frame this finds)
    assert frames, "no axes frame found in the heatmap"
    return max(frames, key=lambda f: (f[2] - f[0]) * (f[3] - f[1]))


@reports
def heatmap_problems(image, want):
    out = []
    frame = heatmap_frame(image)
    grid = want["grid"]
    ticks = major_ticks(image, Axes(frame, (0, 1), (0, 1)), "y")
    if len(ticks) != len(want["names"]):
        out.append("heatmap: %d parameters, %d row ticks" % (len(want["names"]), len(ticks)))
    else:  # each row's label: the parameters top to bottom in the file's order
        size = 6 if len(want["names"]) > 20 else 9
        for r, n in zip(sorted(ticks), want["names"]):
            out += text_problems(image, "heatmap, row label at row %.0f" % r, (0, r - 12, frame[0] - 2, r + 12),
                                 n, want["names"], size)
    lo, hi = np.nanmin(grid), np.nanmax(grid)
    for i, name in enumerate(want["names"]):
        for j in range(grid.shape[1]):
            c, r = cell_centre(frame, grid.shape, i, j)
            patch = image[int(r) - 2:int(r) + 3, int(c) - 2:int(c) + 3].reshape(-1, 3)
            colour = np.median(patch, axis=0)
            if not np.isfinite(grid[i, j]):
                if np.any(np.abs(colour - 1) > 0.02):
                    out.append("%s at x = %d/%d is infeasible but its cell is not blank: %s"
                               % (name, j, grid.shape[1] - 1, np.round(colour, 2).tolist()))
                continue
            index = int(np.argmin(np.linalg.norm(VIRIDIS - colour, axis=1)))
            miss = np.linalg.norm(VIRIDIS[index] - colour)
            want_index = min(255, int((grid[i, j] - lo) / (hi - lo) * 256)) if hi > lo else 0
            if miss > 0.03 or abs(index - want_index) > 2:
                out.append("%s at x = %d/%d: fitness %.5f should be viridis %d/255, the cell shows %s (%d/255)"
                           % (name, j, grid.shape[1] - 1, grid[i, j], want_index, np.round(colour, 3).tolist(),
                              index))
    return out


@reports
def ranking_problems(image, want):
    out = []
    frames = find_frames(image)
    if len(frames) != 1:
        return ["ranking: expected one axes frame, found %s" % (frames,)]
    heights = np.sort(want["ranges"])[::-1][:25]
    ax = Axes(frames[0], (0, 1), (0, heights.max() * 1.05))  # bars stand on 0: no margin below
    ticks = major_ticks(image, ax, "x")
    if len(ticks) != len(heights):
        return ["ranking: %d bars expected, %d x ticks found" % (len(heights), len(ticks))]
    out += tick_problems(image, ax, "ranking", sides="y")
    blue = colour_mask(image, TAB10[0], min_alpha=0.9, tol=0.1)
    for k, (c, h) in enumerate(zip(ticks, heights)):
        # its label: a parameter of that range (parameters of equal range may come in any order)
        names = [n for n, r in zip(want["names"], want["ranges"]) if r == h]
        out += text_problems(image, "ranking, label of bar %d" % (k + 1), (c - 70, ax.frame[3] + 3, c + 12, ax.frame[3] + 90),
                             names, want["names"], 8, rotation=70)
        column = ax.inside(blue)[:, int(round(c)) - 2:int(round(c)) + 3].all(axis=1)
        rows = np.nonzero(column)[0]
        top = ax.row(h)
        if not len(rows) or abs(rows.min() - top) > 1.5 or rows.max() < ax.frame[3] - 3 or \
                len(rows) < 0.95 * (rows.max() - rows.min()):
            out.append("ranking: bar %d should rise to %.5f (row %.0f), its colour spans rows %s"
                       % (k + 1, h, top, (rows.min(), rows.max()) if len(rows) else None))
    return out


def edit(folder, want):
    """Changes the fitness of one point (neither its parameter's extreme nor the file's) to the
    middle of the file's range, and marks the best point of the second most sensitive parameter
    infeasible (its range shrinks). Returns the two cells (i, j)."""
    grid = want["grid"]
    lo, hi = np.nanmin(grid), np.nanmax(grid)
    i0 = int(np.argmax(want["ranges"]))
    row = grid[i0]
    j0 = next(j for j in range(len(row)) if lo < row[j] < hi and np.nanmin(row) < row[j] < np.nanmax(row) and
              abs(row[j] - (lo + hi) / 2) > 0.2 * (hi - lo))
    i1 = int(np.argsort(-want["ranges"])[1])
    j1 = int(np.nanargmax(grid[i1]))
    assert lo < grid[i1, j1] < hi and np.count_nonzero(grid[i1] == grid[i1, j1]) == 1, \
        "the second most sensitive parameter's best point is not a unique inner value: pick another edit"
    path = os.path.join(folder, "sensitivity.csv")
    rows = read_rows(path)
    points = grid.shape[1]
    for r in rows:
        at = (want["names"].index(r["parameter"]), int(round(float(r["value"]) * (points - 1))))
        if at == (i0, j0):
            r["fitness"] = repr((lo + hi) / 2)
        if at == (i1, j1):
            r["feasible"] = "0"
    write_rows(path, rows)
    return (i0, j0), (i1, j1)


def main(argv):
    started = time.time()
    binary, work = argv[1], scratch(argv)
    folder = os.path.join(work, "sens")
    gaitopt(binary, "sensitivity", "--manual", "--method", "oat", "--params", "ks,kd,step2.joint5,step1.joint9,step2.joint2",
            "--points", 6, "--set", "sim.step_time=0.1", "--set", "sim.settle_time=0.1", "--threads", 1, "--out", folder)
    changed = copy_folder(folder, os.path.join(work, "changed"))
    again = copy_folder(folder, os.path.join(work, "again"))
    want = expected(folder)
    cells = edit(changed, want)
    want_changed = expected(changed)
    assert not np.allclose(want_changed["ranges"], want["ranges"]), "the edit should change a range"
    for f in (folder, changed, again):
        gaitopt(binary, "plot", f)
    pics = {(f, n): load_png(os.path.join(f, "sensitivity_%s.png" % n)) for f in (folder, changed, again)
            for n in ("heatmap", "ranking")}
    check("the heatmap colours each point by its fitness, infeasible points blank",
          heatmap_problems(pics[folder, "heatmap"], want))
    check("the ranking's bars are the parameters' fitness ranges, highest first",
          ranking_problems(pics[folder, "ranking"], want))
    check("after an edit the heatmap shows the new fitness and the new blank cell",
          heatmap_problems(pics[changed, "heatmap"], want_changed))
    check("after an edit the ranking shows the new ranges", ranking_problems(pics[changed, "ranking"], want_changed))
    check("the old pictures do not pass for the edited file",
          ([] if heatmap_problems(pics[folder, "heatmap"], want_changed) else ["the old heatmap passes"]) +
          ([] if ranking_problems(pics[folder, "ranking"], want_changed) else ["the old ranking passes"]))
    frame = heatmap_frame(pics[folder, "heatmap"])
    diff = np.any(pics[folder, "heatmap"] != pics[changed, "heatmap"], axis=2)
    problems = []
    shape = want["grid"].shape
    cell_w, cell_h = (frame[2] - frame[0]) / shape[1], (frame[3] - frame[1]) / shape[0]
    allowed = np.zeros_like(diff)
    for i, j in cells:
        c, r = cell_centre(frame, shape, i, j)
        if not diff[int(r), int(c)]:
            problems.append("cell (%s, %d) did not change" % (want["names"][i], j))
        allowed[int(r - cell_h / 2) - 1:int(r + cell_h / 2) + 2, int(c - cell_w / 2) - 1:int(c + cell_w / 2) + 2] = True
    if np.any(diff & ~allowed):
        rows, cols = np.nonzero(diff & ~allowed)
        problems.append("%d pixels changed outside the two edited cells, e.g. at %s"
                        % (len(rows), list(zip(cols[:3].tolist(), rows[:3].tolist()))))
    check("editing two points changes the heatmap in those two cells only", problems)
    box = difference_box(pics[folder, "ranking"], pics[changed, "ranking"])
    check("the ranking changes when a range changes", [] if box is not None else ["identical pictures"])
    for n in ("heatmap", "ranking"):
        box = difference_box(pics[folder, n], pics[again, n])
        check("sensitivity_%s.png is the same pixels when re-plotted from identical records" % n,
              [] if box is None else ["the pictures differ in %s" % (box,)])
    finish(started)


if __name__ == "__main__":
    main(sys.argv)
