"""What the figure scripts share: matplotlib without a display, saving, the plot data's numbers
(null for none) and best-so-far traces as arrays, the series' styles."""
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as error:  # gaitopt plot checks first; this is for direct use
    sys.stderr.write("the gaitopt plots need matplotlib and numpy (apt-get install python3-matplotlib): %s\n" % error)
    sys.exit(2)


def save(fig, folder, name, dpi, metadata=None):
    fig.tight_layout()
    # metadata: PNG text chunks (e.g. Title), so that what a figure claims can be checked.
    # bbox_inches="tight" keeps a legend placed outside the axes in the picture.
    fig.savefig(os.path.join(folder, name), dpi=dpi, metadata=metadata, bbox_inches="tight")
    plt.close(fig)


def number(value):
    """A number of the plot data: null (None) is NaN."""
    return np.nan if value is None else float(value)


def numbers(values):
    """A list of the plot data's numbers as a float array (null is NaN)."""
    return np.array([number(v) for v in values], dtype=float)


def expand(trace, length):
    """A best-so-far trace, [evaluation, value] at each change (docs/records.md, "Plot data"), as
    one value per evaluation 1..length: NaN before the first point."""
    curve = np.full(length, np.nan)
    for evaluation, value in trace:
        curve[evaluation - 1:] = number(value)
    return curve


LINE_STYLES = ("-", "--", "-.", ":")


def series_styles(count):
    """A distinct (colour, line style) per series for any count: tab10's colours for up to 10,
    tab20 (dark shades, then light) for up to 20, evenly spaced hues beyond; the line style
    cycles every series, so neighbours differ in both and no two series share a pair."""
    if count <= 10:
        colors = list(plt.get_cmap("tab10").colors)[:count]
    elif count <= 20:
        tab20 = list(plt.get_cmap("tab20").colors)
        colors = (tab20[0::2] + tab20[1::2])[:count]
    else:
        colors = [plt.get_cmap("hsv")(k / count) for k in range(count)]
    return [(colors[k], LINE_STYLES[k % len(LINE_STYLES)]) for k in range(count)]
