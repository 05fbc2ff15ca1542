"""Reading a figure's text: which of some candidate labels is written at a place (matched against
the same text drawn by matplotlib at the figure's size and resolution), and a legend's entries
with the colour of their lines."""
import numpy as np

from picture_pixels import TAB10, colour_mask

_TEXT = {}


def text_ink(text, fontsize, dpi, rotation=0):
    """The ink (1 - grey) of text drawn by matplotlib as the figures draw it (default font), cropped."""
    key = (text, fontsize, dpi, rotation)
    if key not in _TEXT:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        fig = Figure(figsize=(6, 6), dpi=dpi)
        FigureCanvasAgg(fig)
        fig.text(0.5, 0.5, text, fontsize=fontsize, rotation=rotation, ha="center", va="center")
        fig.canvas.draw()
        ink = 1 - np.asarray(fig.canvas.buffer_rgba())[..., :3].mean(axis=2) / 255.0
        rows, cols = np.nonzero(ink > 0.05)
        _TEXT[key] = ink[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
    return _TEXT[key]


def best_match(region, template):
    """The highest normalized cross-correlation of template over region, and where (col, row) its
    top left corner is then."""
    h, w = template.shape
    H, W = region.shape
    if H < h or W < w:
        return -1.0, None
    t = template - template.mean()
    # sum over each window of region * t, by FFT (t has zero mean, so the window's mean drops out)
    shape = (H + h, W + w)
    corr = np.fft.irfft2(np.fft.rfft2(region, shape) * np.conj(np.fft.rfft2(t, shape)), shape)[:H - h + 1, :W - w + 1]
    # each window's variance from integral images
    s1 = np.pad(region, ((1, 0), (1, 0))).cumsum(0).cumsum(1)
    s2 = np.pad(region * region, ((1, 0), (1, 0))).cumsum(0).cumsum(1)
    box = lambda s: s[h:, w:] - s[:-h, w:] - s[h:, :-w] + s[:-h, :-w]  # noqa: E731
    var = box(s2) - box(s1) ** 2 / (h * w)
    score = corr / (np.sqrt(np.maximum(var, 0) * np.sum(t * t)) + 1e-9)
    score[var < 1e-6] = -1.0  # a blank window matches nothing
    r, c = np.unravel_index(np.argmax(score), score.shape)
    return float(score[r, c]), (c, r)


def which_text(image, box, candidates, fontsize, dpi, rotation=0):
    """Which of candidates is written inside box (left, top, right, bottom) of the picture: the
    best matching candidate, its score and where it is (col, row of its top left corner)."""
    left, top, right, bottom = (int(round(v)) for v in box)
    top, left = max(top, 0), max(left, 0)
    region = 1 - image[top:bottom, left:right].mean(axis=2)
    scored = []
    for text in candidates:
        score, at = best_match(region, text_ink(text, fontsize, dpi, rotation))
        scored.append((score, text, None if at is None else (left + at[0], top + at[1])))
    scored.sort(key=lambda s: -s[0])
    return scored[0][1], scored[0][0], scored[0][2]


def text_problems(image, what, box, expected, candidates, fontsize, dpi=110, rotation=0):
    """[] when the text written in box is one of expected (a string or a set), judged against the
    other candidates; else the problem."""
    expected = {expected} if isinstance(expected, str) else set(expected)
    text, score, _ = which_text(image, box, sorted(set(candidates) | expected), fontsize, dpi, rotation)
    if text not in expected or score < 0.98:
        return ["%s: reads %r (match %.2f), expected %s" % (what, text, score, " or ".join(map(repr, sorted(expected))))]
    return []


def legend_problems(image, what, frame, entries, fontsize, dpi=110):
    """A legend placed right of the axes frame: each (text, colour) entry is written there, in this
    order from the top, with a line of its colour just left of it (matplotlib's handle: 2 font
    sizes long, 0.8 before the text)."""
    out = []
    left = int(frame[2]) + 4
    region = 1 - image[:, left:].mean(axis=2)
    em = fontsize * dpi / 72.0
    previous = -1
    for text, colour in entries:
        template = text_ink(text, fontsize, dpi)
        score, at = best_match(region, template)
        if score < 0.98:
            out.append("%s: the legend has no entry %r (best match %.2f)" % (what, text, score))
            continue
        col, row = left + at[0], at[1] + template.shape[0] / 2
        if row <= previous:
            out.append("%s: the legend's entry %r is not below the one before it" % (what, text))
        previous = row
        c0, c1 = int(col - 0.8 * em - 2 * em) - 1, int(col - 0.8 * em) + 2
        r0, r1 = int(row - 0.35 * em), int(row + 0.35 * em) + 1
        handle = image[r0:r1, c0:c1]
        counts = [np.count_nonzero(colour_mask(handle, c, min_alpha=0.7, tol=0.12)) for c in TAB10]
        mine = np.count_nonzero(colour_mask(handle, colour, min_alpha=0.7, tol=0.12))
        if mine < 5 or mine < max(counts):
            out.append("%s: the legend's line for %r is not its colour %s (pixels of it: %d; of each tab10 "
                       "colour: %s)" % (what, text, np.round(colour, 3).tolist(), mine, counts))
    return out
