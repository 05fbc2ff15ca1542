"""Reading a figure's pixels: the axes frame (found from its black spines), data to pixels (the
axis limits follow matplotlib's default autoscaling of the data the records say are drawn: 5 %
margins, in log space on a log axis), the pixels of one colour, how far they lie from a curve,
and the values at the major tick marks."""
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

MARGIN = 0.05  # matplotlib's axes.xmargin / axes.ymargin
TAB10 = [tuple(c) for c in plt.get_cmap("tab10").colors]  # the colours of series 1..10


def load_png(path):
    image = mpimg.imread(path)
    assert image.dtype == np.float32 and image.ndim == 3, "%s is not an RGB(A) PNG" % path
    return image[..., :3].astype(float)


def _bands(lines, min_len):
    """Runs of dark pixels at least min_len long along each line, merged over neighbouring lines
    with the same span: [(centre index, start, end)]."""
    runs = []
    for i, line in enumerate(lines):
        padded = np.concatenate(([False], line, [False]))
        edges = np.flatnonzero(padded[1:] != padded[:-1])
        for a, b in zip(edges[0::2], edges[1::2]):
            if b - a >= min_len:
                runs.append((i, a, b - 1))
    bands = []
    for i, a, b in runs:
        for band in bands:
            if band[1][-1] == i - 1 and abs(band[2] - a) <= 2 and abs(band[3] - b) <= 2:
                band[1].append(i)
                band[2], band[3] = min(band[2], a), max(band[3], b)
                break
        else:
            bands.append([None, [i], a, b])
    return [(float(np.mean(b[1])), b[2], b[3]) for b in bands]


def find_frames(image, min_size=60):
    """The rectangles drawn in black (axes spines, colour bars, box plot boxes), outermost only:
    [(left, top, right, bottom)] as the centres of the spines, in pixels (column, row),
    left to right."""
    dark = image.max(axis=2) < 0.35
    rows = _bands(dark, min_size)
    cols = _bands(dark.T, min_size)
    frames = []
    for top in rows:
        for bottom in rows:
            # Tick marks at the limits lengthen a spine's run by their length (up to 8 pixels).
            if bottom[0] <= top[0] + min_size or abs(top[1] - bottom[1]) > 8 or abs(top[2] - bottom[2]) > 8:
                continue
            sides = [c for c in cols if abs(c[1] - top[0]) <= 8 and abs(c[2] - bottom[0]) <= 8]
            left = [c for c in sides if abs(c[0] - top[1]) <= 8]
            right = [c for c in sides if abs(c[0] - top[2]) <= 8]
            if left and right:
                frames.append((left[0][0], top[0], right[0][0], bottom[0]))
    outer = [f for f in frames if not any(g != f and g[0] <= f[0] and g[1] <= f[1] and g[2] >= f[2]
                                          and g[3] >= f[3] for g in frames)]
    return sorted(set(outer))


def autoscale(values, log=False):
    """matplotlib's default limits of data spanning values: 5 % margins (in log10 space on a
    log axis)."""
    v = np.asarray([x for x in np.ravel(values) if np.isfinite(x) and (x > 0 or not log)], dtype=float)
    if log:
        v = np.log10(v)
    lo, hi = v.min(), v.max()
    span = hi - lo
    lo, hi = lo - MARGIN * span, hi + MARGIN * span
    return (10 ** lo, 10 ** hi) if log else (lo, hi)


class Axes:
    """Data to pixels for one axes frame (left, top, right, bottom) and its limits."""

    def __init__(self, frame, xlim, ylim, xlog=False, ylog=False):
        self.frame, self.xlim, self.ylim, self.xlog, self.ylog = frame, xlim, ylim, xlog, ylog

    @staticmethod
    def _t(v, log):
        v = np.asarray(v, dtype=float)
        if not log:
            return v
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.log10(v)

    def col(self, x):
        a, b = self._t(self.xlim, self.xlog)
        left, _, right, _ = self.frame
        return left + (self._t(x, self.xlog) - a) / (b - a) * (right - left)

    def row(self, y):
        a, b = self._t(self.ylim, self.ylog)
        _, top, _, bottom = self.frame
        return bottom - (self._t(y, self.ylog) - a) / (b - a) * (bottom - top)

    def x_of(self, col):
        a, b = self._t(self.xlim, self.xlog)
        left, _, right, _ = self.frame
        v = a + (np.asarray(col, dtype=float) - left) / (right - left) * (b - a)
        return 10 ** v if self.xlog else v

    def y_of(self, row):
        a, b = self._t(self.ylim, self.ylog)
        _, top, _, bottom = self.frame
        v = a + (bottom - np.asarray(row, dtype=float)) / (bottom - top) * (b - a)
        return 10 ** v if self.ylog else v

    def pixels(self, xs, ys):
        return np.stack([self.col(xs), self.row(ys)], axis=-1)

    def inside(self, mask, inset=2):
        """mask with everything outside the plot area (and the spines) cleared."""
        left, top, right, bottom = (int(round(v)) for v in self.frame)
        out = np.zeros_like(mask)
        out[top + inset:bottom - inset + 1, left + inset:right - inset + 1] = \
            mask[top + inset:bottom - inset + 1, left + inset:right - inset + 1]
        return out


def colour_mask(image, rgb, min_alpha=0.6, tol=0.08, max_alpha=1.08):
    """Pixels showing colour rgb over white at an opacity a in [min_alpha, max_alpha] (antialiased
    edges and translucent lines included): the pixel is white + a (rgb - white) up to tol."""
    w = np.ones(3)
    d = np.asarray(rgb[:3], dtype=float) - w
    p = image - w
    a = p @ d / (d @ d)
    residual = np.linalg.norm(p - a[..., None] * d, axis=2)
    return (a >= min_alpha) & (a <= max_alpha) & (residual <= tol)


def polyline_distance(points, segments):
    """Distance of every pixel (col, row) in points to the nearest of the segments [(p, q)]."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    best = np.full(len(points), np.inf)
    for p, q in segments:
        p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
        d = q - p
        n = d @ d
        t = np.clip(((points - p) @ d) / n, 0, 1) if n > 0 else np.zeros(len(points))
        best = np.minimum(best, np.linalg.norm(points - (p + t[:, None] * d), axis=1))
    return best


def curve_segments(ax, xs, ys):
    """The pixel segments of a polyline through the finite points (xs, ys)."""
    pts = ax.pixels(xs, ys)
    ok = np.all(np.isfinite(pts), axis=1)
    return [(pts[i], pts[i + 1]) for i in range(len(pts) - 1) if ok[i] and ok[i + 1]]


def pixels_of(mask):
    rows, cols = np.nonzero(mask)
    return np.stack([cols, rows], axis=1).astype(float)


def strays(mask, segments, tol):
    """The pixels of mask farther than tol from every segment."""
    pts = pixels_of(mask)
    if not len(pts):
        return pts
    return pts[polyline_distance(pts, segments) > tol]


def coverage(mask, segments, tol, step=2.0):
    """The fraction of the segments' length (sampled every step pixels) with a pixel of mask
    within tol."""
    pts = pixels_of(mask)
    if not len(pts):
        return 0.0
    samples = []
    for p, q in segments:
        n = max(1, int(np.linalg.norm(q - p) / step))
        samples += [p + (q - p) * k / n for k in range(n + 1)]
    return float(np.mean(_nearest(np.array(samples), pts) <= tol))


def _nearest(samples, pts):
    """Distance of each sample to the nearest point of pts (grid lookup)."""
    index = {}
    for c, r in pts.astype(int):
        index.setdefault((c // 8, r // 8), []).append((c, r))
    out = np.empty(len(samples))
    for i, (c, r) in enumerate(samples):
        near = [q for dc in (-1, 0, 1) for dr in (-1, 0, 1)
                for q in index.get((int(c) // 8 + dc, int(r) // 8 + dr), ())]
        out[i] = min(np.hypot(c - q[0], r - q[1]) for q in near) if near else np.inf
    return out


def difference_box(a, b):
    """The bounding box (left, top, right, bottom) of the pixels in which two pictures differ,
    or None when they are identical."""
    if a.shape != b.shape:
        return "shapes differ: %s against %s" % (a.shape, b.shape)
    rows, cols = np.nonzero(np.any(a != b, axis=2))
    if not len(rows):
        return None
    return (cols.min(), rows.min(), cols.max(), rows.max())


def blobs(mask, gap=2):
    """The groups of mask's pixels that lie within gap pixels of each other (a dot split by a
    line stays one): [(left, top, right, bottom)]."""
    pts = [tuple(p) for p in pixels_of(mask).astype(int)]
    todo, found = set(pts), []
    while todo:
        seed = todo.pop()
        group, stack = [seed], [seed]
        while stack:
            c, r = stack.pop()
            for dc in range(-gap, gap + 1):
                for dr in range(-gap, gap + 1):
                    q = (c + dc, r + dr)
                    if q in todo:
                        todo.remove(q)
                        group.append(q)
                        stack.append(q)
        g = np.array(group)
        found.append((g[:, 0].min(), g[:, 1].min(), g[:, 0].max(), g[:, 1].max()))
    return sorted(found)


def line_problems(what, mask, segs, stray_tol, min_coverage, allowed_strays=2):
    """A drawn line (mask) against where the records put it (segs): no pixel of its colour far from
    it, and most of its length drawn."""
    out = []
    stray = strays(mask, segs, stray_tol)
    if len(stray) > allowed_strays:
        out.append("%s: %d pixels of its colour lie more than %.1f px off the records' curve, e.g. at %s"
                   % (what, len(stray), stray_tol, stray[:3].astype(int).tolist()))
    covered = coverage(mask, segs, stray_tol)
    if covered < min_coverage:
        out.append("%s: only %.0f %% of the records' curve is drawn (%.0f %% expected)"
                   % (what, 100 * covered, 100 * min_coverage))
    return out


def major_ticks(image, ax, side):
    """The pixel positions of the major tick marks (dark, at least 4 px long, outside the frame)
    along the bottom ("x") or left ("y") spine."""
    dark = image.max(axis=2) < 0.5
    left, top, right, bottom = (int(round(v)) for v in ax.frame)
    if side == "x":
        strip, start, stop = dark, left - 2, right + 3
        spine = bottom
    else:
        strip, start, stop = dark.T, top - 2, bottom + 3
        spine = left
    sign = 1 if side == "x" else -1
    beyond = spine + sign
    while strip[beyond, start + 3:stop - 3].mean() > 0.9:  # a spine 2 px wide
        beyond += sign
    rows = range(beyond, beyond + 8 * sign, sign)
    counts = np.array([sum(strip[r, c] for r in rows) for c in range(start, stop)])
    marks = np.concatenate(([False], counts >= 4, [False]))
    edges = np.flatnonzero(marks[1:] != marks[:-1])
    return [start + (a + b - 1) / 2 for a, b in zip(edges[0::2], edges[1::2])]


def tick_problems(image, ax, what, sides="xy"):
    """The major ticks sit at round values of the axis the records imply: multiples of a step of
    1, 2, 2.5 or 5 times a power of ten (linear), or powers of ten (log). A picture whose data
    are shifted or scaled, with limits following them, still puts its ticks at round values of
    its own (wrong) axis, which this catches."""
    out = []
    for side, log in (("x", ax.xlog), ("y", ax.ylog)):
        if side not in sides:
            continue
        marks = major_ticks(image, ax, side)
        values = np.array([ax.x_of(m) if side == "x" else ax.y_of(m) for m in marks])
        if len(values) < 2:
            out.append("%s: %d major ticks found on the %s axis" % (what, len(values), side))
            continue
        if log:
            exponent = np.log10(values)
            if np.any(np.abs(exponent - np.round(exponent)) > 0.03):
                out.append("%s: %s-axis ticks at %s, not powers of ten" % (what, side, np.round(values, 4).tolist()))
            continue
        values = np.sort(values)
        step = np.median(np.diff(values))
        power = 10 ** np.floor(np.log10(step))
        nice = min((1, 2, 2.5, 5, 10), key=lambda m: abs(step / power - m) / m)
        off = abs(step / power - nice) / nice
        step = nice * power
        if off > 0.03 or np.any(np.abs(values / step - np.round(values / step)) > 0.06):
            out.append("%s: %s-axis ticks at %s: not multiples of a round step" % (what, side, np.round(values, 5).tolist()))
    return out
