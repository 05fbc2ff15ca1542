#!/usr/bin/env python3
"""The walk viewer, the report page and the videos, checked in headless Chromium.

    browser_test.py Viewer|Report|ReportSphere|ReportGait2|Videos GAITOPT SCRATCH

Viewer: gaitopt replay --html loads from file:// without console errors; screenshots at two
times (set by the URL hash #t=...&paused) differ and show the robot's orange and the floor; the
slider and the play button change the displayed time; the poses shown are trajectory.csv's
numbers; a two-gait page (gaitopt view --layout ghost) loads too. Report, ReportSphere,
ReportGait2: gaitopt report on a small gait, sphere and gait2 campaign loads without errors;
ReportViews: the views chosen in the page against the library's numbers (a chosen target's ERT
table is summarize --targets', a chosen budget's values are the traces' best-so-far there, the
convergence tooltip with bands on names every shown optimizer, a downloaded CSV is its table,
the p-value matrix is stats.csv's) and a reference campaign's own optimizer shown and marked;
every chart's canvas is drawn and shows the first optimizer's colour; the legend's none, one
switch and all change what every chart draws; the scale switch redraws; hovering shows a value;
every optimizer is named; no table number has more than 6 significant digits; the gait page's
viewer shows the robot.
Videos: ffprobe counts the expected frames and duration of --video and --gif.
Exit 77 (skipped, with the reason) when Chromium cannot start.
"""
import csv
import json
import math
import os
import pathlib
import re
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


REPORT_READY = "document.getElementById('gaitopt-report') && document.getElementById('gaitopt-report').getAttribute('data-ready')"
CHARTS = ["convergence", "ert", "fixed-budget", "ecdf", "final", "target-ecdf"]
# In the page: pixels of a chart's canvas that are drawn (not transparent), and those in the
# colour of one optimizer's series (within 10 per channel; lines are anti-aliased).
PIXELS = """(function (id, name) {
  var c = document.getElementById('gr-' + id), g = c.getContext('2d');
  var d = g.getImageData(0, 0, c.width, c.height).data;
  var rgb = gaitoptReport.style[name].color.match(/\\d+/g).map(Number), drawn = 0, series = 0;
  for (var i = 0; i < d.length; i += 4) {
    if (d[i + 3] === 0) continue;
    drawn++;
    if (Math.abs(d[i] - rgb[0]) < 10 && Math.abs(d[i + 1] - rgb[1]) < 10 &&
        Math.abs(d[i + 2] - rgb[2]) < 10 && d[i + 3] > 200) series++;
  }
  return [c.width, c.height, drawn, series];
})(%r, %r)"""
NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def significant_digits(number):
    mantissa = re.split("[eE]", number)[0]
    digits = re.sub(r"\D", "", mantissa).lstrip("0")
    if "." not in mantissa:
        digits = digits.rstrip("0")
    return len(digits)


def check_report_page(browser, page, optimizers, walk=False, two_objective=False):
    """The report page's checks: no console error, every chart drawn, the legend's switches change
    what is drawn, a value on hover, every optimizer named, table numbers of at most 6 digits."""
    print("%s: %d bytes" % (page, os.path.getsize(page)))
    browser.open(url(page, "#t=1&paused"), REPORT_READY + (" && " + READY if walk else ""))
    check(not browser.errors, "console errors: %s" % browser.errors)
    charts = CHARTS + (["fronts", "hypervolume"] if two_objective else [])
    check(sorted(browser.evaluate("Object.keys(gaitoptReport.charts)")) == sorted(charts),
          "charts: %s" % browser.evaluate("Object.keys(gaitoptReport.charts)"))
    first = browser.evaluate("gaitoptReport.shown()")[0]
    for chart in charts:
        width, height, drawn, series = browser.evaluate(PIXELS % (chart, first))
        print("  %s: %dx%d canvas, %d pixels drawn, %d in %s's colour" % (chart, width, height, drawn, series, first))
        check(width > 200 and height > 200, "%s's canvas is %dx%d" % (chart, width, height))
        check(drawn > 2000, "%s's canvas is blank (%d pixels drawn)" % (chart, drawn))
        check(series > 10, "%s draws no %s (%d pixels in its colour)" % (chart, first, series))
    # The shared legend: none hides every series in every chart, one switch brings one back.
    picture = "document.getElementById('gr-convergence').toDataURL()"
    before = browser.evaluate(picture)
    browser.evaluate("document.getElementById('gr-none').click()")
    check(browser.evaluate("gaitoptReport.shown()") == [], "'none' left optimizers shown")
    check(browser.evaluate(picture) != before, "'none' did not change the convergence chart")
    for chart in charts:
        series = browser.evaluate(PIXELS % (chart, first))[3]
        check(series <= 10, "%s still draws %s after 'none' (%d pixels)" % (chart, first, series))
    browser.evaluate("document.querySelector('#gr-legend input[value=\"%s\"]').click()" % first)
    check(browser.evaluate("gaitoptReport.shown()") == [first], "the switch did not show %s" % first)
    check(browser.evaluate(PIXELS % ("ecdf", first))[3] > 10, "the switch did not draw %s" % first)
    browser.evaluate("document.getElementById('gr-all').click()")
    check(sorted(browser.evaluate("gaitoptReport.shown()")) == sorted(optimizers), "'all' did not show all")
    # The log/linear switch redraws the chart; a value shows on hover.
    before = browser.evaluate(picture)
    browser.evaluate("document.querySelector('.gr-controls[data-for=\"convergence\"] .gr-scale').click()")
    check(browser.evaluate(picture) != before, "the scale switch did not change the chart")
    tip = browser.evaluate("""(function () {
      var chart = gaitoptReport.charts.convergence, i = chart.data.datasets.findIndex(function (d) {
        return !d.band; });
      var meta = chart.getDatasetMeta(i), k = meta.data.length - 1, p = meta.data[k];
      var box = chart.canvas.getBoundingClientRect();
      chart.canvas.dispatchEvent(new MouseEvent('mousemove', {clientX: box.left + p.x,
        clientY: box.top + p.y, bubbles: true}));
      return new Promise(function (done) {  // Chart.js handles events at the next frame
        requestAnimationFrame(function () { requestAnimationFrame(function () {
          done(chart.tooltip.getActiveElements().length ? chart.tooltip.body.map(function (b) {
            return b.lines.join(' '); }).join(' | ') : '');
        }); });
      });
    })()""")
    print("  hover: %s" % tip)
    check(tip and "median" in tip, "no value on hover: %r" % tip)
    # Every optimizer named; the tables' numbers rounded.
    text = browser.evaluate("document.body.innerText")
    ranking = browser.evaluate("document.getElementById('ranking').innerText")
    legend = browser.evaluate("document.getElementById('gr-legend').innerText")
    for name in optimizers:
        check(name in ranking and name in legend and name in text, "%s is not named on the page" % name)
    tables = browser.evaluate("Array.from(document.querySelectorAll('table')).map(function (t) { return t.innerText; })")
    numbers = [m.group(0) for t in tables for m in NUMBER.finditer(t)]
    long_numbers = [n for n in numbers if significant_digits(n) > 6]
    print("  %d tables, %d numbers, the longest %d significant digits" %
          (len(tables), len(numbers), max(significant_digits(n) for n in numbers)))
    check(len(numbers) > 10 and not long_numbers, "numbers of more than 6 digits: %s" % long_numbers[:5])
    if walk:
        browser.evaluate("document.getElementById('gaitopt-viewer').scrollIntoView()")
        browser.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        robot, _ = colour_counts(browser.screenshot())
        check(robot > 300, "the walk viewer shows no robot (%d pixels)" % robot)
    else:
        check(browser.evaluate("!document.getElementById('gaitopt-viewer')"), "a viewer without a walk")
    check(not browser.errors, "console errors: %s" % browser.errors)
    return text


def report(gaitopt, scratch, browser):
    """A small gait campaign: the page with its walk."""
    camp = scratch + "/camp"
    optimizers = ["ssga", "cmaes", "random"]
    run(gaitopt, "compare", "--optimizers", ",".join(optimizers), "--budget", "10", "--seeds", "2", "--threads", "2",
        "--quiet", "--out", camp, *FAST)
    run(gaitopt, "report", camp)
    text = check_report_page(browser, camp + "/report/index.html", optimizers, walk=True)
    check("complete: 6 of 6 runs" in browser.evaluate("document.getElementById('status').textContent"), "status")
    check("ERT to 0.25" in text, "the ERT table lacks the campaign's targets")
    # The walk on demand: without an address for it the viewer is not run at first, and runs
    # when its section comes near the screen.
    browser.open(url(camp + "/report/index.html"), REPORT_READY)
    check(not browser.evaluate("!!document.getElementById('gaitopt-viewer').getAttribute('data-ready')"),
          "the viewer ran before its section came near")
    browser.evaluate("document.getElementById('walk').scrollIntoView()")
    deadline = time.time() + 20
    while not browser.evaluate(READY) and time.time() < deadline:
        time.sleep(0.05)
    check(browser.evaluate(READY), "the viewer did not run when its section came into view")
    check(not browser.errors, "console errors: %s" % browser.errors)
    r = subprocess.run([gaitopt, "report", camp], capture_output=True, text=True)
    check(r.returncode == 2 and "report" in r.stderr, "a second report must be refused: " + r.stderr)


def report_sphere(gaitopt, scratch, browser):
    """A small sphere campaign: the same page without a walk, a named control."""
    camp = scratch + "/sphere"
    optimizers = ["cmaes", "xnes", "pagmo.de", "random"]
    run(gaitopt, "compare", "--objective", "sphere", "--dim", "4", "--optimizers", ",".join(optimizers),
        "--budget", "300", "--seeds", "3", "--threads", "2", "--quiet", "--out", camp)
    run(gaitopt, "report", camp, "--control", "random", "--out", scratch + "/sphere-report")
    text = check_report_page(browser, scratch + "/sphere-report/index.html", optimizers)
    check("random against each other optimizer" in text, "the named control's table is missing")
    check(not os.path.exists(scratch + "/sphere-report/best"), "a sphere campaign has no walk to replay")
    r = subprocess.run([gaitopt, "report", camp, "--control", "nosuch", "--out", scratch + "/x"],
                       capture_output=True, text=True)
    check(r.returncode == 2 and "nosuch" in r.stderr, r.stderr)
    check(not os.path.exists(scratch + "/x"), "a refused report was written")


def report_gait2(gaitopt, scratch, browser):
    """A small two-objective (gait2) campaign: the fronts and the hypervolume too."""
    camp = scratch + "/gait2"
    optimizers = ["pagmo.nsga2", "pagmo.moead"]
    run(gaitopt, "compare", "--objective", "gait2", "--optimizers", ",".join(optimizers), "--budget", "12",
        "--seeds", "2", "--threads", "2", "--quiet", "--out", camp, *FAST)
    run(gaitopt, "report", camp)
    text = check_report_page(browser, camp + "/report/index.html", optimizers, two_objective=True)
    check("median hypervolume" in text, "the hypervolume table is missing")
    # Ranked by the final hypervolume: the ranking's medians are hypervolume.csv's.
    check("ranked by each run's final hypervolume" in text, "the ranking is not by hypervolume")
    with open(camp + "/hypervolume.csv") as f:
        rows = [line.split(",") for line in f.read().splitlines()]
    head = rows[0]
    medians = {r[head.index("optimizer")]: float(r[head.index("median")]) for r in rows[1:]}
    for row in table_rows(browser, "ranking"):
        name = row[1].split()[0]  # without the "control" badge
        check(row[4] == fmt(browser, medians[name]), "%s: ranking median %s, hypervolume.csv %s" % (name, row[4], medians[name]))


VIEWS_READY = "document.getElementById('gaitopt-report') && document.getElementById('gaitopt-report').getAttribute('data-views') === 'ready'"


def table_rows(browser, table_id):
    return browser.evaluate("Array.from(document.getElementById('%s').tBodies[0].rows).map(function (r) {"
                            " return Array.from(r.cells).map(function (c) { return c.innerText.trim(); }); })"
                            % table_id)


def fmt(browser, value):
    """The page's own number format (4 significant digits), for comparing with the records."""
    return browser.evaluate("gaitoptReportStyle.fmt(%s)" % ("null" if value is None else repr(float(value))))


def report_views(gaitopt, scratch, browser):
    """The views chosen in the page, each against the library's numbers or the records."""
    camp = scratch + "/views"
    optimizers = ["cmaes", "xnes", "small", "random"]
    run(gaitopt, "compare", "--objective", "sphere", "--dim", "4", "--optimizers", "cmaes,xnes,small=cmaes,random",
        "--set", "small.sigma0=0.05", "--budget", "300", "--seeds", "4", "--threads", "2", "--quiet", "--out", camp)
    run(gaitopt, "report", camp, "--out", scratch + "/views-report")
    page = scratch + "/views-report/index.html"
    browser.open(url(page), VIEWS_READY)
    check(not browser.errors, "console errors: %s" % browser.errors)

    # A chosen target: the table is summarize --targets' at that target.
    target = 0.003
    browser.evaluate("(function (b) { b.value = '%s'; b.dispatchEvent(new Event('change')); })"
                     "(document.querySelector('#target-section .gr-value'))" % target)
    rows = {r[0]: r for r in table_rows(browser, "gr-target-table")}
    expected = run(gaitopt, "summarize", camp, "--targets", str(target)).splitlines()[1:]
    check(len(expected) == len(optimizers), "summarize --targets: %s" % expected)
    for line in expected:
        name, _, runs, successes, median, ert = line.split(",")
        row = rows[name]
        print("  target %s: %s ERT %s (page %s), %s of %s" % (target, name, ert, row[4], successes, runs))
        check(row[1] == runs and row[2] == successes, "%s: runs/successes %s, summarize %s/%s" % (name, row[1:3], runs, successes))
        check(row[4] == fmt(browser, float(ert) if ert else None), "%s: ERT %s, summarize %s" % (name, row[4], ert))
        check(row[7] == fmt(browser, float(median) if median else None), "%s: median runtime %s, summarize %s" % (name, row[7], median))

    # A chosen budget: each optimizer's median there is the traces' best-so-far at that budget.
    budget = 77
    browser.evaluate("(function (b) { b.value = '%d'; b.dispatchEvent(new Event('change')); })"
                     "(document.querySelector('#budget-section .gr-value'))" % budget)
    rows = {r[1]: r for r in table_rows(browser, "gr-budget-table")}
    for name in optimizers:
        values = []
        for seed in sorted(os.listdir(os.path.join(camp, "runs", name))):
            with open(os.path.join(camp, "runs", name, seed, "trace.csv")) as f:
                lines = f.read().splitlines()
            column = lines[0].split(",").index("best_feasible")
            values.append(float(lines[budget].split(",")[column]))
        values.sort()
        median = (values[1] + values[2]) / 2
        print("  budget %d: %s median %s (page %s)" % (budget, name, median, rows[name][3]))
        check(rows[name][3] == fmt(browser, median), "%s at %d: page %s, traces %s" % (name, budget, rows[name][3], median))
        check(rows[name][6] == fmt(browser, values[0]), "%s at %d: best %s, traces %s" % (name, budget, rows[name][6], values[0]))

    # The convergence tooltip with the bands on names every shown optimizer.
    check(browser.evaluate("document.querySelector('.gr-controls[data-for=\"convergence\"] .gr-bands').checked"),
          "the bands are not on")
    tip = browser.evaluate("""(function () {
      var chart = gaitoptReport.charts.convergence, i = chart.data.datasets.findIndex(function (d) {
        return !d.band; });
      var meta = chart.getDatasetMeta(i), p = meta.data[Math.floor(meta.data.length / 2)];
      var box = chart.canvas.getBoundingClientRect();
      chart.canvas.dispatchEvent(new MouseEvent('mousemove', {clientX: box.left + p.x,
        clientY: box.top + p.y, bubbles: true}));
      return new Promise(function (done) {
        requestAnimationFrame(function () { requestAnimationFrame(function () {
          done(chart.tooltip.body ? chart.tooltip.body.map(function (b) { return b.lines.join(' '); }) : []);
        }); });
      });
    })()""")
    print("  tooltip: %s" % tip)
    check(len(tip) == len(optimizers), "the tooltip lists %d lines, %d optimizers shown: %s" % (len(tip), len(optimizers), tip))
    for name in optimizers:
        check(any(line.startswith(name + ":") for line in tip), "the tooltip lacks %s: %s" % (name, tip))

    # A downloaded CSV is its table's data.
    downloads = scratch + "/downloads"
    os.makedirs(downloads, exist_ok=True)
    browser.call("Browser.setDownloadBehavior", {"behavior": "allow", "downloadPath": downloads})
    browser.evaluate("document.querySelector('#gr-budget-table + .gr-csv').click()")
    path = os.path.join(downloads, "views-gr-budget-table.csv")  # named after the campaign
    deadline = time.time() + 20
    while not os.path.exists(path) and time.time() < deadline:
        time.sleep(0.1)
    check(os.path.exists(path), "no download in %s: %s" % (downloads, os.listdir(downloads)))
    time.sleep(0.2)
    with open(path) as f:
        csv_rows = [line.split(",") for line in f.read().splitlines()]
    head = browser.evaluate("Array.from(document.getElementById('gr-budget-table').tHead.rows[0].cells).map(function (c) { return c.innerText.trim(); })")
    check(csv_rows[0] == head, "the CSV's header %s, the table's %s" % (csv_rows[0], head))
    check(csv_rows[1:] == table_rows(browser, "gr-budget-table"), "the CSV differs from the table: %s" % csv_rows)
    svg = browser.evaluate("gaitoptReport.views.svgOf(gaitoptReport.charts.convergence)")
    check(svg.startswith("<svg") and svg.count("<polyline") >= len(optimizers), "the SVG lacks the series")

    # The p-value matrix is stats.csv's p_holm.
    with open(camp + "/stats.csv") as f:
        lines = f.read().splitlines()
    head = lines[0].split(",")
    cells = browser.evaluate("""(function () {
      var t = document.getElementById('gr-pmatrix'), names = Array.from(t.tHead.rows[0].cells).slice(1)
        .map(function (c) { return c.innerText.trim(); }), out = {};
      Array.from(t.tBodies[0].rows).forEach(function (r) {
        Array.from(r.cells).slice(1).forEach(function (c, j) {
          if (c.getAttribute('data-holm') !== null) out[r.cells[0].innerText.trim() + ' ' + names[j]] = +c.getAttribute('data-holm');
        });
      });
      return out;
    })()""")
    for line in lines[1:]:
        v = dict(zip(head, line.split(",")))
        for key in (v["optimizer_a"] + " " + v["optimizer_b"], v["optimizer_b"] + " " + v["optimizer_a"]):
            check(abs(cells[key] - float(v["p_holm"])) <= 1e-12 * max(1, float(v["p_holm"])),
                  "%s: matrix %s, stats.csv %s" % (key, cells.get(key), v["p_holm"]))
    print("  p-value matrix: %d cells = stats.csv" % len(cells))
    check(len(cells) == 2 * (len(lines) - 1), "the matrix has %d cells for %d pairs" % (len(cells), len(lines) - 1))

    # Series styles stay apart at 40 optimizers: two series with the same dash and marker differ in
    # colour by a CIE76 Delta E of at least 25 (0.2.0's golden-angle hues: 7.1 at 34).
    spread = browser.evaluate("gaitoptReportStyle.minimumDifference(Array.from({length: 40}, function (_, i) { return 'o' + i; }))")
    print("  40 series: min Delta E %.1f, %.1f between the same dash and marker" % (spread["all"], spread["sameDashAndMarker"]))
    check(spread["sameDashAndMarker"] >= 25 and spread["all"] >= 15, "series too alike: %s" % spread)

    # Against a reference field of 13 optimizers, the campaign's own (ranked low) is shown and marked.
    field = scratch + "/field"
    many = ["cmaes", "xnes", "snes", "corners", "pagmo.de", "pagmo.pso", "pagmo.sea", "pagmo.sga", "nlopt.LN_BOBYQA",
            "nlopt.LN_SBPLX", "crs2", "isres", "random"]
    run(gaitopt, "compare", "--objective", "sphere", "--dim", "3", "--optimizers", ",".join(many), "--budget", "100",
        "--seeds", "2", "--threads", "2", "--quiet", "--out", field)
    run(gaitopt, "reference", "archive", field, "--name", "small", "--out", field + ".json")
    against = scratch + "/against"
    run(gaitopt, "compare", "--objective", "sphere", "--dim", "3", "--optimizers", "late=random", "--reference",
        field + ".json", "--threads", "2", "--quiet", "--out", against)
    run(gaitopt, "report", against, "--out", scratch + "/against-report")
    browser.open(url(scratch + "/against-report/index.html"), VIEWS_READY)
    check(not browser.errors, "console errors: %s" % browser.errors)
    shown = browser.evaluate("gaitoptReport.shown()")
    ranked = [r[1] for r in table_rows(browser, "ranking")]
    print("  reference campaign: late ranked %d of %d, shown %s" % (ranked.index("late") + 1, len(ranked), shown))
    check(ranked.index("late") >= 10 and "late" in shown and len(shown) == 11, "late is not shown at first: %s" % shown)
    check(browser.evaluate("Array.from(document.querySelectorAll('#ranking td.gr-mine')).map(function (c) { return c.innerText.trim(); })") == ["late"],
          "late is not the one marked optimizer of the ranking")
    # It is pinned: 'none' leaves it shown; unpinned, 'none' hides it.
    check(browser.evaluate("gaitoptReport.pinned()") == ["late"], "late is not pinned at first")
    browser.evaluate("document.getElementById('gr-none').click()")
    check(browser.evaluate("gaitoptReport.shown()") == ["late"], "'none' hid the pinned late")
    browser.evaluate("document.querySelector('.gr-pin[data-name=\"late\"]').click()")
    browser.evaluate("document.getElementById('gr-none').click()")
    check(browser.evaluate("gaitoptReport.shown()") == [], "'none' left an unpinned optimizer shown")
    status = browser.evaluate("document.getElementById('status').textContent")
    check("against the reference field small (13 optimizers, 26 archived runs)" in status, status)


def suite(gaitopt, scratch, browser):
    """A suite of two small fields (sphere, rastrigin) with two optimizers placed: the suite page
    draws the aggregated ECDF as suite_ecdf.csv holds it and the table as suite.csv."""
    problems = []
    for objective, budget, targets in [("sphere", 40, "1,0.1"), ("rastrigin", 60, "8,4")]:
        field = scratch + "/" + objective
        run(gaitopt, "compare", "--objective", objective, "--dim", "4", "--optimizers", "cmaes,random",
            "--budget", str(budget), "--seeds", "3", "--targets", targets, "--threads", "2", "--quiet",
            "--out", field)
        run(gaitopt, "reference", "archive", field, "--name", objective, "--out", field + ".json")
        problems.append({"name": objective, "reference": objective + ".json", "reason": "a test"})
    with open(scratch + "/tiny.json", "w") as f:
        json.dump({"format": "gaitopt-suite-1", "name": "tiny", "problems": problems}, f)
    out = scratch + "/suite"
    run(gaitopt, "suite", "--suite", scratch + "/tiny.json", "--optimizers", "xnes,pagmo.de",
        "--threads", "2", "--quiet", "--out", out)
    run(gaitopt, "report", out)
    browser.open(url(out + "/report/index.html"), "document.body.getAttribute('data-suite-ready') !== null")
    check(not browser.errors, "console errors: %s" % browser.errors)
    check(browser.evaluate("document.body.getAttribute('data-suite-ready')") == "4", "not 4 ECDF lines")
    written = {}
    with open(out + "/suite_ecdf.csv") as f:
        for row in csv.DictReader(f):
            written.setdefault(row["optimizer"], []).append(float(row["ecdf"]))
    drawn = browser.evaluate("gaitoptSuiteChart.data.datasets.map(function (d) {"
                             " return [d.label, d.data.map(function (p) { return p.y; })]; })")
    check(len(drawn) == 4, "datasets: %s" % [d[0] for d in drawn])
    for label, ys in drawn:
        name = label.replace("\u2605 ", "")
        check(ys == written[name], "%s: drawn ECDF differs from suite_ecdf.csv" % name)
        check(label.startswith("\u2605") == (name in ("xnes", "pagmo.de")), "mine not starred: " + label)
    width, height, painted = browser.evaluate(
        "(function () { var c = document.getElementById('suite-ecdf'), g = c.getContext('2d');"
        " var d = g.getImageData(0, 0, c.width, c.height).data, n = 0;"
        " for (var i = 3; i < d.length; i += 4) n += d[i] > 0 ? 1 : 0; return [c.width, c.height, n]; })()")
    check(width > 200 and height > 200 and painted > 2000, "the ECDF canvas is blank: %dx%d, %d" % (width, height, painted))
    with open(out + "/suite.csv") as f:
        ranks = {(r["problem"], r["optimizer"]): r["rank"] + "/" + r["of"] for r in csv.DictReader(f)}
    rows = table_rows(browser, "suite-table")
    check(len(rows) == 4, "table rows: %s" % rows)
    for row in rows:
        name = row[0]
        for k, problem in enumerate(["sphere", "rastrigin"]):
            check(row[1 + k].split()[0] == ranks[(problem, name)], "%s on %s: %s, suite.csv %s"
                  % (name, problem, row[1 + k], ranks[(problem, name)]))
    verdict = browser.evaluate("document.getElementById('suite-verdict').innerText")
    check("Friedman test over the 2 problems" in verdict and "p = " in verdict, verdict)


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
        {"Viewer": viewer, "Report": report, "ReportSphere": report_sphere, "ReportGait2": report_gait2,
         "ReportViews": report_views, "Suite": suite, "Videos": videos}[case](gaitopt, scratch, browser)
    finally:
        browser.close()
    print("%s: ok" % case)
    return 0


if __name__ == "__main__":
    sys.exit(main())
