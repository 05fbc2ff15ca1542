#!/usr/bin/env python3
"""The walk viewer, the report page and the videos, checked in headless Chromium.

    browser_test.py Viewer|Report|Videos GAITOPT SCRATCH

Viewer: gaitopt replay --html loads from file:// without console errors; screenshots at two
times (set by the URL hash #t=...&paused) differ and show the robot's orange and the floor; the
slider and the play button change the displayed time; the poses shown are trajectory.csv's
numbers; a two-gait page (gaitopt view --layout ghost) loads too. Report: gaitopt report on a
small campaign loads without errors, lists every optimizer, shows its figures and the viewer.
Videos: ffprobe counts the expected frames and duration of --video and --gif.
Exit 77 (skipped, with the reason) when Chromium cannot start.
"""
import json
import math
import os
import pathlib
import shutil
import struct
import subprocess
import sys
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from cdp import Browser, BrowserError  # noqa: E402

FAST = ["--set", "sim.step_time=0.1", "--set", "sim.settle_time=0.1"]
READY = "document.getElementById('gaitopt-viewer') && document.getElementById('gaitopt-viewer').getAttribute('data-ready')"


def run(*args):
    result = subprocess.run(list(args), capture_output=True, text=True)
    if result.returncode != 0:
        raise AssertionError("%s failed (%d): %s %s" % (" ".join(args), result.returncode, result.stdout, result.stderr))
    return result.stdout


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def png_pixels(data):
    """(width, height, rows of RGB(A) tuples) of an 8-bit RGB/RGBA PNG (what Chromium writes)."""
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG")
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    check(depth == 8 and color in (2, 6), "unexpected PNG format %d/%d" % (depth, color))
    bpp = 3 if color == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def colour_counts(png):
    """Pixels of the robot's orange (0xe8702a, lit) and of the grey floor."""
    width, height, bpp, rows = png_pixels(png)
    robot = floor = 0
    for row in rows:
        for x in range(0, width * bpp, bpp):
            r, g, b = row[x], row[x + 1], row[x + 2]
            if r > 120 and r - b > 90 and r > g + 40:
                robot += 1
            elif abs(r - g) < 8 and g - 16 < b <= g + 1 and 110 < r < 240:  # grey, not the bluish sky
                floor += 1
    return robot, floor


def url(path, hash_=""):
    return pathlib.Path(os.path.abspath(path)).as_uri() + hash_


def viewer(gaitopt, scratch, browser):
    run(gaitopt, "replay", "--manual", "--out", scratch + "/manual", "--html", scratch + "/manual.html", *FAST)
    run(gaitopt, "replay", "--paper-optimized", "--out", scratch + "/paper", *FAST)
    page = scratch + "/manual.html"
    size = os.path.getsize(page)
    print("page: %d bytes" % size)
    check(size < 2 * 1024 * 1024, "page over 2 MB")
    shots = {}
    for t in ("0.3", "1.5"):
        browser.open(url(page, "#t=%s&paused" % t), READY)
        browser.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        check(browser.evaluate("gaitoptViewer.time()") == float(t), "the hash did not set t=%s" % t)
        shots[t] = browser.screenshot()
        with open(scratch + "/shot_%s.png" % t, "wb") as f:
            f.write(shots[t])
        robot, floor = colour_counts(shots[t])
        print("t=%s: %d robot pixels, %d floor pixels" % (t, robot, floor))
        check(robot > 500, "the robot's colour is missing at t=%s (%d pixels)" % (t, robot))
        check(floor > 20000, "the floor is missing at t=%s (%d pixels)" % (t, floor))
    check(shots["0.3"] != shots["1.5"], "the screenshots at two times are the same")
    check(not browser.errors, "console errors: %s" % browser.errors)
    # The poses are the trajectory's numbers.
    with open(scratch + "/manual/trajectory.csv") as f:
        rows = [line.rstrip("\n").split(",") for line in f][1:]
    for t in (0.0, 0.7, 1.2, 1.7):
        browser.evaluate("gaitoptViewer.setTime(%r)" % t)
        row = browser.evaluate("gaitoptViewer.row(0)")
        for part in (0, 5, 13):
            pose = browser.evaluate("gaitoptViewer.pose(0, %d)" % part)
            expect = [float(v) for v in rows[row][2 + 7 * part:2 + 7 * part + 7]]
            check(pose == expect, "t=%s part %d: shown %s, trajectory row %d %s" % (t, part, pose, row, expect))
        check(float(rows[row][0]) <= t + 1e-9, "frame after t")
    # The controls: the slider sets the time, play advances it, the speed multiplies.
    status = "document.getElementById('gv-status').textContent"
    browser.evaluate("var s = document.getElementById('gv-time'); s.value = 1.25; "
                     "s.dispatchEvent(new Event('input'))")
    check(browser.evaluate("gaitoptViewer.time()") == 1.25, "the slider did not set the time")
    check(browser.evaluate(status).startswith("t = 1.25 s, step"), browser.evaluate(status))
    browser.evaluate("document.getElementById('gv-speed').value = '4'")
    browser.evaluate("document.getElementById('gv-time').value = 0; "
                     "document.getElementById('gv-time').dispatchEvent(new Event('input'))")
    browser.evaluate("document.getElementById('gv-play').click()")
    time.sleep(0.25)
    played = browser.evaluate("gaitoptViewer.time()")
    browser.evaluate("document.getElementById('gv-play').click()")
    check(played > 0.3, "play at 4x advanced only to %s in 0.25 s" % played)
    paused = browser.evaluate("gaitoptViewer.time()")
    time.sleep(0.2)
    check(browser.evaluate("gaitoptViewer.time()") == paused, "pause did not stop the time")
    check(not browser.errors, "console errors: %s" % browser.errors)
    # Two gaits, as ghosts.
    run(gaitopt, "view", scratch + "/paper", scratch + "/manual", "--layout", "ghost", "--html", scratch + "/two.html")
    browser.open(url(scratch + "/two.html", "#t=1&paused"), READY)
    check(browser.evaluate("gaitoptViewer.frames().length") == 2, "two gaits expected")
    legend = browser.evaluate("document.querySelector('.gv-legend').textContent")
    check("manual gait" in legend and "paper-optimized" in legend, legend)
    check(not browser.errors, "console errors: %s" % browser.errors)
    # Refusals: an existing page, an unknown folder.
    for args in (["view", scratch + "/manual", "--html", scratch + "/two.html"],
                 ["view", scratch + "/nowhere", "--html", scratch + "/x.html"]):
        r = subprocess.run([gaitopt] + args, capture_output=True, text=True)
        check(r.returncode == 2 and ("two.html" in r.stderr or "nowhere" in r.stderr), r.stderr)
    check(not os.path.exists(scratch + "/x.html"), "a refused page was written")


def report(gaitopt, scratch, browser):
    camp = scratch + "/camp"
    optimizers = ["ssga", "cmaes", "random"]
    run(gaitopt, "compare", "--optimizers", ",".join(optimizers), "--budget", "10", "--seeds", "2", "--threads", "2",
        "--quiet", "--out", camp, *FAST)
    run(gaitopt, "report", camp)
    page = camp + "/report/index.html"
    print("report: %d bytes" % os.path.getsize(page))
    browser.open(url(page, "#t=1&paused"), READY)
    ranking = browser.evaluate("document.getElementById('ranking').textContent")
    for name in optimizers:
        check(name in ranking, "%s missing from the ranking: %s" % (name, ranking))
    check(browser.evaluate("Array.from(document.images).filter(i => i.naturalWidth > 0).length") == 3,
          "the three figures are not all shown")
    check("complete: 6 of 6 runs" in browser.evaluate("document.getElementById('status').textContent"), "status")
    robot, _ = colour_counts(browser.screenshot())
    check(not browser.errors, "console errors: %s" % browser.errors)
    r = subprocess.run([gaitopt, "report", camp], capture_output=True, text=True)
    check(r.returncode == 2 and "report" in r.stderr, "a second report must be refused: " + r.stderr)


def videos(gaitopt, scratch, browser):
    browser.close()
    for tool in ("ffmpeg", "ffprobe"):
        if not shutil.which(tool):
            print("SKIP: %s not found" % tool)
            sys.exit(77)
    run(gaitopt, "replay", "--manual", "--out", scratch + "/manual", *FAST)
    fps = 10
    run(gaitopt, "view", scratch + "/manual", "--video", scratch + "/walk.mp4", "--gif", scratch + "/walk.gif",
        "--fps", str(fps))
    with open(scratch + "/manual/trajectory.csv") as f:
        duration = float(list(f)[-1].split(",")[0])
    expected = int(math.floor(duration * fps + 1e-9)) + 1
    for name in ("walk.mp4", "walk.gif"):
        probe = json.loads(run("ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                               "stream=nb_read_frames:format=duration", "-of", "json", scratch + "/" + name))
        frames = int(probe["streams"][0]["nb_read_frames"])
        seconds = float(probe["format"]["duration"])
        print("%s: %d frames, %.2f s (expected %d frames, %.2f s)" % (name, frames, seconds, expected, expected / fps))
        check(frames == expected, "%s has %d frames, expected %d" % (name, frames, expected))
        check(abs(seconds - expected / fps) < 0.15, "%s lasts %.2f s, expected %.2f" % (name, seconds, expected / fps))
    r = subprocess.run([gaitopt, "view", scratch + "/manual", "--video", scratch + "/walk.mp4"], capture_output=True,
                       text=True)
    check(r.returncode == 2 and "walk.mp4" in r.stderr, r.stderr)


def main():
    case, gaitopt, scratch = sys.argv[1:4]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    try:
        browser = Browser(960, 600)
    except BrowserError as e:
        print("SKIP: Chromium cannot start: %s" % e)
        return 77
    try:
        {"Viewer": viewer, "Report": report, "Videos": videos}[case](gaitopt, scratch, browser)
    finally:
        browser.close()
    print("%s: ok" % case)
    return 0


if __name__ == "__main__":
    sys.exit(main())
