"""What the figure scripts share: matplotlib without a display, saving, reading CSV records."""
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


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    return header, rows


def number(cell):
    return float(cell) if cell not in ("", None) else np.nan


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
